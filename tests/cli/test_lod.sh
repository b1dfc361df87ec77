# Levels of detail: --lod N (one glb, MSFT_lod nodes NODE_LOD0 .. NODE_LODN),
# --lod-files (a file per level), --budget N (one level). Every level read
# back (nn_readback, and nurnie render --level through the engine's reader)
# has the triangles --stats-json counts for it; each is at most a quarter of
# the one before; the bytes are the same whatever the threads; level 0 apart
# is the plain file; bad combinations exit 2 with one line and write nothing.
. "$(dirname "$0")/lib.sh"
: "${READBACK:?}"

CUBE="$FRAMES/cube.json"
PLATE="$FRAMES/plate.json"

# levels FILE.json: the run's triangles per level, "a b c d".
levels() { tr -d '\n' < "$1" | sed -n 's/^[^[]*"level_triangles": \[\([0-9, ]*\)\].*/\1/p' | tr -d ','; }
# readback FILE LEVEL: the triangles nn_readback counts at that level.
readback() { "$READBACK" glb "$1" "$2" | awk '{ print $2 }'; }

"$NURNIE" run imperial "$CUBE" -o "$WORK/c.glb" --lod 3 --stats-json "$WORK/c.json" --threads 1 -q ||
  fail "cube --lod 3"
want=$(levels "$WORK/c.json")
set -- $want
[ $# -eq 4 ] && pass "cube --lod 3: levels $want" || fail "cube --lod 3: --stats-json has levels '$want'"

# The quarter rule, level by level.
prev=""
bad=0
for t in $want; do
  [ -z "$prev" ] || [ $((4 * t)) -le "$prev" ] || bad=1
  prev=$t
done
[ "$bad" -eq 0 ] && pass "each level at most a quarter of the one before: $want" || fail "the quarter rule: $want"

# Read back level by level, plain and instanced; the names Unity groups.
"$NURNIE" run imperial "$CUBE" -o "$WORK/ci.glb" --lod 3 --instances -q || fail "cube --lod 3 --instances"
k=0
for t in $want; do
  got=$(readback "$WORK/c.glb" $k)
  goti=$(readback "$WORK/ci.glb" $k)
  [ "$got" = "$t" ] && [ "$goti" = "$t" ] && pass "level $k reads back: $t triangles, plain and instanced" ||
    fail "level $k: --stats-json $t, read back $got (instanced $goti)"
  k=$((k + 1))
done
"$READBACK" glb "$WORK/c.glb" 4 >/dev/null 2>&1 && fail "cube --lod 3 has a level 4" || pass "no level 4 in a --lod 3 file"
n0=$(grep -ao '"name":"[^"]*_LOD0"' "$WORK/c.glb" | wc -l)
n3=$(grep -ao '"name":"[^"]*_LOD3"' "$WORK/c.glb" | wc -l)
grep -aq '"extensionsUsed":\["MSFT_lod"\]' "$WORK/c.glb" && ! grep -aq 'extensionsRequired' "$WORK/c.glb" &&
  [ "$n0" -gt 0 ] && [ "$n0" -eq "$n3" ] && pass "MSFT_lod used (not required), $n0 nodes _LOD0 and _LOD3" ||
  fail "MSFT_lod: extensions or names ($n0 _LOD0, $n3 _LOD3)"

# The Khronos validator (a failure, not a skip, when it is missing: make deps).
validate() { node "$NN_TESTS/tools/gltf_validate.js" "$1" >"$WORK/valid" 2>&1; }
for f in c.glb ci.glb; do
  if validate "$WORK/$f" && grep -q '^errors=0 warnings=0 ' "$WORK/valid"; then
    pass "gltf-validator $f: $(head -1 "$WORK/valid")"
  else fail "gltf-validator $f: $(head -5 "$WORK/valid")"; fi
done

# The engine's reader: nurnie render --level renders each level, and refuses one the file lacks.
for k in 0 3; do
  "$NURNIE" render "$WORK/c.glb" --level $k -o "$WORK/c$k.png" --size 160x120 --samples 16 -q &&
    expect_image "$WORK/c$k.png" 160x120 "render --level $k" && pass "render --level $k" || fail "render --level $k"
done
expect_exit 2 "render --level 4 of a --lod 3 file" -- "$NURNIE" render "$WORK/c.glb" --level 4 -o "$WORK/c4.png" &&
  grep -q "levels of detail 0 to 3" "$WORK/err" && [ ! -e "$WORK/c4.png" ] && pass "render --level 4: exit 2, $(cat "$WORK/err")" ||
  fail "render --level 4: $(cat "$WORK/err")"

# The same bytes on any number of threads, in one file and apart. The
# sanitizer build leaves the thread counts to the plain one (which runs the
# same code paths), and keeps level 0's equality with the plain files.
THREADS=1; [ "${NN_SANITIZED:-OFF}" = ON ] || THREADS=3
if [ "$THREADS" = 3 ]; then
  "$NURNIE" run imperial "$CUBE" -o "$WORK/c3.glb" --lod 3 --threads 3 -q || fail "--threads 3"
  cmp -s "$WORK/c.glb" "$WORK/c3.glb" && pass "--lod 3: same bytes on 1 and 3 threads" || fail "--lod 3: threads change the bytes"
fi
mkdir -p "$WORK/t1" "$WORK/t3"
"$NURNIE" run imperial "$CUBE" -o "$WORK/t1/c.obj" --lod 3 --lod-files --threads 1 -q || fail "--lod-files obj, 1 thread"
[ "$THREADS" = 3 ] || cp "$WORK"/t1/c* "$WORK/t3/"
[ "$THREADS" = 1 ] ||
  "$NURNIE" run imperial "$CUBE" -o "$WORK/t3/c.obj" --lod 3 --lod-files --threads 3 -q || fail "--lod-files obj, 3 threads"
"$NURNIE" run imperial "$CUBE" -o "$WORK/t1/p.obj" --threads 2 -q || fail "plain obj"
"$NURNIE" run imperial "$CUBE" -o "$WORK/t1/c.glb" --lod 3 --lod-files -q || fail "--lod-files glb"
"$NURNIE" run imperial "$CUBE" -o "$WORK/t1/p.glb" -q || fail "plain glb"
for k in 0 1 2 3; do
  cmp -s "$WORK/t1/c_LOD$k.obj" "$WORK/t3/c_LOD$k.obj" && cmp -s "$WORK/t1/c_LOD$k.mtl" "$WORK/t3/c_LOD$k.mtl" ||
    fail "--lod-files: c_LOD$k.obj differs between 1 and 3 threads"
done
# (but for the name of its .mtl on the second line)
tail -n +3 "$WORK/t1/c_LOD0.obj" > "$WORK/t1/l0" && tail -n +3 "$WORK/t1/p.obj" > "$WORK/t1/p0" &&
  cmp -s "$WORK/t1/l0" "$WORK/t1/p0" && cmp -s "$WORK/t1/c_LOD0.mtl" "$WORK/t1/p.mtl" &&
  cmp -s "$WORK/t1/c_LOD0.glb" "$WORK/t1/p.glb" &&
  pass "--lod-files: the same files on 1 and $THREADS threads; level 0 is the plain .obj, .mtl and .glb" ||
  fail "--lod-files: level 0 is not the plain file"
k=0
for t in $want; do
  got=$(readback "$WORK/t1/c_LOD$k.glb" 0)
  faces=$("$OBJCHECK" "$WORK/t1/c_LOD$k.obj" 2>&1 | head -1)
  [ "$got" = "$t" ] && pass "c_LOD$k.glb: $t triangles; c_LOD$k.obj: $faces" || fail "c_LOD$k.glb: $got triangles, wanted $t"
  k=$((k + 1))
done

# --budget: the finest level under it, the same bytes as that level apart
# with plain node names; below the coarsest level: exit 2, nothing written.
set -- $want
"$NURNIE" run imperial "$CUBE" -o "$WORK/b.glb" --budget "$3" 2>"$WORK/err" || fail "--budget $3: $(cat "$WORK/err")"
cmp -s "$WORK/b.glb" "$WORK/t1/c_LOD2.glb" && grep -q "level 2 of 3" "$WORK/err" &&
  pass "--budget $3: level 2 ($(cat "$WORK/err"))" || fail "--budget $3: not level 2: $(cat "$WORK/err")"
small=$(($4 - 1))
expect_exit 2 "--budget below the coarsest level" -- "$NURNIE" run imperial "$CUBE" -o "$WORK/b2.glb" --budget "$small" &&
  [ "$(wc -l < "$WORK/err")" -eq 1 ] && [ ! -e "$WORK/b2.glb" ] && pass "--budget $small: exit 2, $(cat "$WORK/err")" ||
  fail "--budget $small: $(cat "$WORK/err")"

# More levels than the ship has: those that keep to the quarter, and a line saying so.
"$NURNIE" run imperial "$PLATE" -o "$WORK/p8.glb" --lod 8 --stats-json "$WORK/p8.json" 2>"$WORK/err" || fail "plate --lod 8"
kept=$(levels "$WORK/p8.json" | wc -w)
grep -q "^nurnie: --lod 8: level $kept would have" "$WORK/err" && "$READBACK" glb "$WORK/p8.glb" $((kept - 1)) >/dev/null &&
  ! "$READBACK" glb "$WORK/p8.glb" "$kept" >/dev/null 2>&1 && validate "$WORK/p8.glb" &&
  pass "plate --lod 8: $kept levels ($(levels "$WORK/p8.json")), '$(grep -o 'level [0-9]* would.*' "$WORK/err")'" ||
  fail "plate --lod 8: $(cat "$WORK/err") / $(levels "$WORK/p8.json")"

# Bad combinations: one line, exit 2, nothing written.
bad() {
  _what=$1; shift
  expect_exit 2 "$_what" -- "$NURNIE" run imperial "$PLATE" "$@" &&
    [ "$(wc -l < "$WORK/err")" -eq 1 ] && [ -z "$(ls "$WORK/bad")" ] && pass "$_what: $(cat "$WORK/err")" ||
    fail "$_what: $(cat "$WORK/err"); wrote $(ls "$WORK/bad")"
}
mkdir "$WORK/bad"
bad "--lod with .obj" -o "$WORK/bad/x.obj" --lod 2
bad "--lod with .ply" -o "$WORK/bad/x.ply" --lod 2
bad "--lod-files without --lod" -o "$WORK/bad/x.glb" --lod-files
bad "--budget with --lod-files" -o "$WORK/bad/x.glb" --lod 2 --lod-files --budget 100
bad "--lod 0" -o "$WORK/bad/x.glb" --lod 0
bad "--lod 9" -o "$WORK/bad/x.glb" --lod 9
bad "--budget 0" -o "$WORK/bad/x.glb" --budget 0
bad "--lod with --sheet" --sheet "$WORK/bad/s.png" --lod 2
finish
