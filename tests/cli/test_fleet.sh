# Fleets (docs/fleets.md): a ship per seed into a folder. A 24-ship fleet
# made by GNU parallel with 2 jobs, one seed per task as a batch scheduler
# would run it, is byte-identical to the serial run; a second run skips every
# ship; an interrupted fleet resumes to the same files; bad uses exit 2.
. "$(dirname "$0")/lib.sh"
cd "$WORK" || exit 1
command -v parallel >/dev/null || fail "GNU parallel is not installed (make deps installs it)"
# 24 ships; 12 under the sanitizers, where each is several times slower.
N=24; [ "${NN_SANITIZED:-OFF}" = ON ] && N=12

"$NURNIE" run plates corvette --seeds 1-$N --out-dir serial/ 2>err || fail "the serial fleet: $(head -2 err)"
at_least $N "serial ships" serial/corvette-*.glb
grep -q "$N ships made, 0 already there" err && pass "the serial fleet: $N ships" ||
  fail "the serial fleet's summary: $(cat err)"

seq 1 $N | parallel --will-cite -j 2 "$NURNIE" run plates corvette --threads 1 -q --seeds {} --out-dir spread/ 2>err ||
  fail "the fleet under parallel: $(head -2 err)"
diff -r serial spread > diff.txt && pass "$N ships by GNU parallel with 2 jobs: the same bytes as the serial fleet" ||
  fail "parallel's fleet differs: $(head -5 diff.txt)"

"$NURNIE" run plates corvette --seeds 1-$N --out-dir serial/ 2>err && grep -q "0 ships made, $N already there" err &&
  pass "a second run skips every ship" || fail "a second run: $(cat err)"

# Interrupted after a few ships: the folder holds whole ships only, and the
# same command makes the rest, the same bytes as the serial fleet.
interruptible "$NURNIE" run plates corvette --seeds 1-$N --out-dir resumed/ -q 2>err &
pid=$!
for _ in $(seq 1 3000); do
  [ "$(ls resumed 2>/dev/null | wc -l)" -ge 3 ] && break
  sleep 0.01
done
kill -INT $pid 2>/dev/null
wait $pid
made=$(ls resumed | wc -l)
[ "$made" -lt $N ] || echo "note: the fleet ended before the signal"
ls -A resumed | grep -v '^corvette-[0-9]*\.glb$' > stray.txt && fail "an interrupted fleet left $(cat stray.txt)"
"$NURNIE" run plates corvette --seeds 1-$N --out-dir resumed/ 2>err || fail "resuming: $(head -2 err)"
grep -q "already there" err && diff -r serial resumed > diff.txt &&
  pass "an interrupted fleet ($made ships) resumes to the serial fleet's bytes" || fail "resumed fleet: $(cat err; head -3 diff.txt)"

# OBJ ships, by --format: each with its MTL.
"$NURNIE" run plates plate --seeds 3,5 --out-dir objs --format obj -q 2>err; rc=$?
[ $rc -eq 2 ] && one_line "an unknown generator" || fail "an unknown generator: exit $rc"
cp "$FRAMES/plate.json" plate.json
"$NURNIE" run plates plate.json --seeds 3,5 --out-dir objs --format obj -q 2>err || fail "OBJ fleet: $(head -1 err)"
[ -s objs/plate-3.obj ] && [ -s objs/plate-3.mtl ] && [ -s objs/plate-5.obj ] && pass "--format obj: plate-3.obj and its MTL" ||
  fail "OBJ fleet: $(ls objs)"

# Bad uses: one line, exit 2, nothing made.
for args in "--out-dir x" "--out-dir x --seeds 1-3 -o ship.glb" "--out-dir x --seeds 1-3 --sheet s.png" \
  "--out-dir x --seeds 5-1" "--out-dir x --seeds 1-2000000" "--out-dir no/such/x --seeds 1"; do
  expect_exit 2 "run $args" -- "$NURNIE" run plates corvette $args && one_line "run $args"
done
[ ! -e x ] && pass "bad fleet arguments: exit 2, one line, no folder" || fail "a bad fleet made x/"
cd / && finish
