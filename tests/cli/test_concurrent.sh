# Eight runs writing the same outputs at the same moment: each output that
# remains is complete and is one run's, never a mix, and the OBJ and its MTL
# come from the same run (the last to install both wins both). Nothing else
# is left in the folder.
. "$(dirname "$0")/lib.sh"
cd "$WORK" || exit 1
mkdir ref out

# Eight different ships: four styles (different materials, so a mixed OBJ and
# MTL would show), two seeds each, written one by one first as references.
RUNS="imperial:1 imperial:2 borg:1 borg:2 steampunk:1 steampunk:2 plates:1 plates:2"
for r in $RUNS; do
  style=${r%:*} seed=${r#*:}
  "$NURNIE" run $style "$FRAMES/plate.json" --seed $seed -o ref/$style-$seed.obj -q 2>err ||
    fail "reference $r: $(head -1 err)"
  "$NURNIE" run $style "$FRAMES/plate.json" --seed $seed -o ref/$style-$seed.glb -q 2>err ||
    fail "reference $r glb: $(head -1 err)"
done

# which OBJ: the reference run whose OBJ (past its mtllib line) and MTL the
# output matches, or nothing.
which_run() {
  tail -n +3 out/ship.obj > body.out
  for r in $RUNS; do
    ref=ref/${r%:*}-${r#*:}
    tail -n +3 $ref.obj > body.ref
    cmp -s body.out body.ref && cmp -s out/ship.mtl $ref.mtl && { echo $r; return; }
  done
}
which_glb() {
  for r in $RUNS; do
    cmp -s out/ship.glb ref/${r%:*}-${r#*:}.glb && { echo $r; return; }
  done
}

for round in 1 2 3; do
  pids=""
  for r in $RUNS; do
    style=${r%:*} seed=${r#*:}
    "$NURNIE" run $style "$FRAMES/plate.json" --seed $seed -o out/ship.obj -q 2>>err.obj &
    pids="$pids $!"
    "$NURNIE" run $style "$FRAMES/plate.json" --seed $seed -o out/ship.glb -q 2>>err.glb &
    pids="$pids $!"
  done
  bad=0
  for p in $pids; do wait $p || bad=$((bad + 1)); done
  [ $bad -eq 0 ] || fail "round $round: $bad runs failed: $(head -2 err.obj err.glb)"
  head -2 out/ship.obj | grep -q '^mtllib ship.mtl$' || fail "round $round: ship.obj does not name ship.mtl"
  won=$(which_run)
  [ -n "$won" ] && pass "round $round: ship.obj and ship.mtl are both run $won's, whole" ||
    fail "round $round: ship.obj and ship.mtl are not one run's"
  won=$(which_glb)
  [ -n "$won" ] && pass "round $round: ship.glb is run $won's, whole" || fail "round $round: ship.glb is no run's"
  left=$(ls -A out | sort | tr '\n' ' ')
  [ "$left" = "ship.glb ship.mtl ship.obj " ] && pass "round $round: nothing else left" ||
    fail "round $round: the folder holds $left"
done
cd / && finish
