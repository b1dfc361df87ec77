# nurnie render: an ambient-occlusion PNG of a mesh, and clear errors.
. "$(dirname "$0")/lib.sh"

"$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/p.obj" -q || fail "run"
expect_exit 0 "render" -- "$NURNIE" render "$WORK/p.obj" -o "$WORK/p.png" --size 320x200 --samples 4 &&
  [ -s "$WORK/p.png" ] && head -c 8 "$WORK/p.png" | od -An -c | grep -q 'P   N   G' && pass "render writes a PNG"
for view in iso top front side closeup; do
  "$NURNIE" render "$WORK/p.obj" -o "$WORK/v.png" --size 160x100 --samples 2 --view "$view" || fail "view $view"
done
pass "every named view renders"
expect_exit 2 "unknown view" -- "$NURNIE" render "$WORK/p.obj" -o "$WORK/x.png" --view sideways && stderr_has "iso" "views listed" && pass "an unknown view lists the valid ones"
expect_exit 2 "missing mesh" -- "$NURNIE" render "$WORK/nope.obj" -o "$WORK/x.png" && stderr_has "nope.obj" "missing mesh" && pass "a missing mesh is named"
: > "$WORK/empty.obj"
expect_exit 2 "empty mesh" -- "$NURNIE" render "$WORK/empty.obj" -o "$WORK/x.png" && stderr_has "empty.obj" "empty mesh" && pass "an empty mesh is named"
expect_exit 2 "bad size" -- "$NURNIE" render "$WORK/p.obj" -o "$WORK/x.png" --size 0x10 && pass "a bad size"
[ -e "$WORK/x.png" ] && fail "a failed render wrote x.png"
"$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/q.obj" -q --preview "$WORK/q.png" && [ -s "$WORK/q.png" ] &&
  pass "run --preview renders the result" || fail "run --preview"
expect_exit 2 "preview kind" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/y.obj" --preview "$WORK/y.jpg" &&
  stderr_has ".png" "preview kind" && pass "--preview wants .png"
finish
