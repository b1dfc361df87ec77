# nurnie frame: a hull mesh becomes a frame file, written atomically; bad
# meshes and bad arguments exit 2 with one line and write nothing.
. "$(dirname "$0")/lib.sh"

# A 40 x 10 x 20 box, each side a quad, as an artist's tool writes it.
cat > "$WORK/box.obj" <<'OBJ'
# box
o hull
v -20 -5 -10
v 20 -5 -10
v 20 5 -10
v -20 5 -10
v -20 -5 10
v 20 -5 10
v 20 5 10
v -20 5 10
vn 0 0 1
usemtl steel
f 1//1 4//1 3//1 2//1
f 5//1 6//1 7//1 8//1
f 1//1 2//1 6//1 5//1
f 2//1 3//1 7//1 6//1
f 3//1 4//1 8//1 7//1
f 4//1 1//1 5//1 8//1
OBJ

expect_exit 0 "frame of a box" -- "$NURNIE" frame "$WORK/box.obj" -o "$WORK/box.json" &&
  grep -q '"nurnie_frame": 2' "$WORK/box.json" && [ "$(grep -c '"name": "region-' "$WORK/box.json")" -eq 6 ] &&
  grep -q '"source": {"mesh": "box.obj", "angle": 1, "symmetry": "auto", "scale": 1}' "$WORK/box.json" &&
  pass "a box is six nodes, its source recorded" || fail "the box's frame: $(head -c 600 "$WORK/box.json")"

expect_exit 0 "frame with options" -- "$NURNIE" frame "$WORK/box.obj" --angle 5 --symmetry=none --scale 2 -o "$WORK/b2.json" &&
  grep -q '"angle": 5, "symmetry": "none", "scale": 2' "$WORK/b2.json" && ! grep -q '"symmetry_at"' "$WORK/b2.json" &&
  grep -q '"size": \[80, 20\]' "$WORK/b2.json" && pass "--angle, --symmetry and --scale" ||
  fail "options: $(head -c 600 "$WORK/b2.json")"

"$NURNIE" frame "$WORK/box.obj" -o "$WORK/again.json" 2>/dev/null
cmp -s "$WORK/box.json" "$WORK/again.json" && pass "the same bytes again" || fail "two runs differ"

# Bad input: exit 2, one line naming the file, nothing written, an earlier
# file left as it was, no temporary behind.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n' > "$WORK/bad.obj"
printf 'old\n' > "$WORK/keep.json"
expect_exit 2 "a bad mesh" -- "$NURNIE" frame "$WORK/bad.obj" -o "$WORK/keep.json" &&
  stderr_has "bad.obj" "a bad mesh" && one_line "a bad mesh" && [ "$(cat "$WORK/keep.json")" = old ] &&
  [ -z "$(ls -A "$WORK" | grep '^\.' | grep -v '^\.nn-failures$')" ] &&
  pass "a bad mesh writes nothing and keeps the old file" || fail "a bad mesh touched the output"

: > "$WORK/empty.ply"
expect_exit 2 "an empty ply" -- "$NURNIE" frame "$WORK/empty.ply" -o "$WORK/e.json" && one_line "an empty ply" &&
  [ ! -e "$WORK/e.json" ] && pass "an empty ply: refused" || fail "an empty ply wrote $WORK/e.json"

for args in "frame" "frame $WORK/box.json -o $WORK/x.json" "frame $WORK/box.obj -o $WORK/x.json --angle 0" \
  "frame $WORK/box.obj -o $WORK/x.json --angle 90" "frame $WORK/box.obj -o $WORK/x.json --symmetry w" \
  "frame $WORK/box.obj -o $WORK/x.json --scale -1" "frame $WORK/box.obj -o $WORK/x.json --frobnicate" \
  "frame $WORK/box.obj $WORK/box.obj -o $WORK/x.json" "frame $WORK/box.obj -o $WORK/no/such/dir/x.json"; do
  # shellcheck disable=SC2086
  expect_exit 2 "nurnie $args" -- "$NURNIE" $args && one_line "nurnie $args"
done
[ ! -e "$WORK/x.json" ] && pass "bad arguments exit 2 with one line" || fail "bad arguments wrote x.json"

expect_exit 0 "--help" -- "$NURNIE" --help && grep -q 'nurnie frame FRAME.lua|GENERATOR|HULL.obj' "$WORK/out" &&
  pass "--help lists nurnie frame" || fail "--help lacks nurnie frame"
expect_exit 0 "frame --help" -- "$NURNIE" frame --help && grep -q -- '--symmetry' "$WORK/out" &&
  pass "nurnie frame --help" || fail "nurnie frame --help lacks --symmetry"
finish
