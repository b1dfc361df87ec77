# nurnie render: an ambient-occlusion PNG of a mesh, and clear errors.
. "$(dirname "$0")/lib.sh"

"$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/p.obj" -q || fail "run"
expect_exit 0 "render" -- "$NURNIE" render "$WORK/p.obj" -o "$WORK/p.png" --size 320x200 --samples 4 &&
  expect_image "$WORK/p.png" 320x200 "render" && pass "render writes a 320x200 PNG ($(cat "$WORK/image"))"
# Every named view: its own PNG of the asked size, something drawn, and no
# two views the same picture.
for view in iso top front side closeup; do
  "$NURNIE" render "$WORK/p.obj" -o "$WORK/v-$view.png" --size 160x100 --samples 2 --view "$view" -q ||
    fail "view $view: exit $?"
  expect_image "$WORK/v-$view.png" 160x100 "view $view" && pass "view $view: $(cat "$WORK/image")"
done
for a in iso top front side closeup; do
  for b in iso top front side closeup; do
    [ "$a" \< "$b" ] || continue
    cmp -s "$WORK/v-$a.png" "$WORK/v-$b.png" && fail "views $a and $b are the same picture"
  done
done
expect_exit 2 "unknown view" -- "$NURNIE" render "$WORK/p.obj" -o "$WORK/x.png" --view sideways && stderr_has "iso" "views listed" && pass "an unknown view lists the valid ones"
expect_exit 2 "missing mesh" -- "$NURNIE" render "$WORK/nope.obj" -o "$WORK/x.png" && stderr_has "nope.obj" "missing mesh" && pass "a missing mesh is named"
: > "$WORK/empty.obj"
expect_exit 2 "empty mesh" -- "$NURNIE" render "$WORK/empty.obj" -o "$WORK/x.png" && stderr_has "empty.obj" "empty mesh" && pass "an empty mesh is named"
expect_exit 2 "bad size" -- "$NURNIE" render "$WORK/p.obj" -o "$WORK/x.png" --size 0x10 &&
  stderr_has "--size" "bad size" && one_line "bad size" && pass "a bad size"
[ -e "$WORK/x.png" ] && fail "a failed render wrote x.png"
"$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/q.obj" -q --preview "$WORK/q.png" || fail "run --preview"
# The preview is the iso view of what was written, at the default size.
"$NURNIE" render "$WORK/q.obj" -o "$WORK/q-render.png" -q || fail "render of q.obj"
# The preview's solids are instances of their shapes, the OBJ's their faces:
# the same picture but for float rounding.
expect_image "$WORK/q.png" 1200x800 "run --preview" && {
  like_image "$WORK/q-render.png" "$WORK/q.png" > "$WORK/like" &&
    pass "run --preview renders the result, as nurnie render does ($(cat "$WORK/like"))" ||
    fail "run --preview differs from nurnie render of its output ($(cat "$WORK/like"))"
}
expect_exit 2 "preview kind" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/y.obj" --preview "$WORK/y.jpg" &&
  stderr_has ".png" "preview kind" && pass "--preview wants .png"
finish
