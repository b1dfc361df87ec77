# What a preview shows: the ship fills the picture in every view, and a
# material's colour reads as that colour (tests/tools/png_look.py reads the PNGs).
. "$(dirname "$0")/lib.sh"
command -v python3 >/dev/null 2>&1 || skip "no python3"
LOOK="$NN_TESTS/tools/png_look.py"

# Every view of a few frames: the drawing spans 85% of the width or the height
# (the camera fitted the bounding sphere, and an iso view was more than half
# empty). The closeup is a close view, and fills the picture anyway.
for frame in plate cube; do
  "$NURNIE" run imperial "$FRAMES/$frame.json" -o "$WORK/$frame.obj" --set cell=24 -q || fail "run $frame"
  for view in iso top front side closeup; do
    "$NURNIE" render "$WORK/$frame.obj" -o "$WORK/$frame-$view.png" --size 240x160 --samples 1 --view "$view" -q ||
      fail "render $frame $view"
    span=$(python3 "$LOOK" span "$WORK/$frame-$view.png") || fail "png_look $frame $view"
    echo "$span" | awk '{ exit !($1 >= 0.85 || $2 >= 0.85) }' &&
      pass "$frame, $view: spans $span of the width and height" ||
      fail "$frame, $view: the drawing spans only $span of the width and height"
  done
done

# An orange plate (Kd 0.9 0.45 0.1, hue 26 degrees) is drawn orange, not a
# pale peach; the Check suite check_render has the greys.
cat > "$WORK/orange.obj" <<'OBJ'
mtllib orange.mtl
v -2 0 -1
v 2 0 -1
v 2 0 1
v -2 0 1
usemtl orange
f 1 4 3 2
OBJ
printf 'newmtl orange\nKd 0.9 0.45 0.1\n' > "$WORK/orange.mtl"
"$NURNIE" render "$WORK/orange.obj" -o "$WORK/orange.png" --size 240x160 --samples 4 -q || fail "render orange"
out=$(python3 "$LOOK" hue "$WORK/orange.png" 26.25 0.4 2>&1) && pass "an orange plate reads orange ($out)" ||
  fail "an orange plate: $out"
finish
