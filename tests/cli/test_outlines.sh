# Frame format version 2 on the outlined frames of tests/data/frames/good
# (v2-*.json: a triangle, a concave L, a square with a hole, a mirror pair, a
# node the plane cuts, the same with symmetry_at, a hull node and a surface):
# nothing any built-in style grows reaches outside a node's outline seen
# along its normal, over several seeds; a mirror-symmetric frame's layout and
# plates come out mirror-symmetric; the frame's surface is written as its own
# object; and the output is the same bytes whatever the thread count.
. "$(dirname "$0")/lib.sh"
: "${OUTLINECHECK:?}" "${OBJCHECK:?}"

GOOD="$NN_TESTS/data/frames/good"
EPS=0.001
at_least 6 "outlined frames" "$GOOD"/v2-*.json

# The checker itself catches detail outside an outline: the triangle's node
# without its outline fills the whole rectangle.
printf '%s\n' '{"nurnie_frame": 2, "nodes": [{"name": "tri", "origin": [0, 0, 0], "u": [1, 0, 0],' \
  '"v": [0, 0, -1], "size": [40, 30]}]}' > "$WORK/rect.json"
if expect_exit 0 "the triangle's rectangle" -- "$NURNIE" run plates "$WORK/rect.json" -o "$WORK/rect.obj"; then
  if "$OUTLINECHECK" inside "$GOOD/v2-triangle.json" "$WORK/rect.obj" "$EPS" > "$WORK/check" 2>&1; then
    fail "the checker passes a rectangle as the triangle: $(tail -1 "$WORK/check")"
  else
    pass "the checker finds detail outside an outline: $(tail -1 "$WORK/check")"
  fi
fi

# Three seeds; one under the sanitizers, where each run is several times slower
# (the plain build covers the seeds, the sanitized one the memory).
# Under the sanitizers, two styles: test_styles runs every style's code there.
SEEDS="1 2 3"; STYLES="imperial borg steampunk plates"
[ "${NN_SANITIZED:-OFF}" = ON ] && SEEDS=1 && STYLES="steampunk plates"
for style in $STYLES; do
  before=$(failures)
  for frame in "$GOOD"/v2-*.json; do
    name=$(basename "$frame" .json)
    for seed in $SEEDS; do
      expect_exit 0 "$style $name seed $seed" -- "$NURNIE" run "$style" "$frame" --seed "$seed" -o "$WORK/o.obj" || continue
      if "$OUTLINECHECK" inside "$frame" "$WORK/o.obj" "$EPS" > "$WORK/check" 2>&1; then
        grep -q '^vertices [1-9][0-9]* outside 0 objects [1-9]' "$WORK/check" ||
          fail "$style $name seed $seed: nothing was checked: $(cat "$WORK/check")"
      else
        fail "$style $name seed $seed: detail outside the outline: $(head -c 600 "$WORK/check")"
      fi
      # Clipped plates are sound faces, wound outward (tinyobjloader reads them).
      [ "$seed" = 1 ] || continue
      "$OBJCHECK" "$WORK/o.obj" > "$WORK/objcheck" 2>&1 ||
        fail "$style $name: objcheck: $(head -c 400 "$WORK/objcheck")"
    done
  done
  pass_since "$before" "$style: every vertex inside its node's outline, $(ls "$GOOD"/v2-*.json | wc -l) frames x seeds $SEEDS"
done

# --dump-layout and --layout: the cells inside and the pieces of the cells the
# outline crosses cover the outline exactly (nn_layoutcheck), and the drawing
# shows the outline and the clipped cells.
: "${LAYOUTCHECK:?}"
for frame in "$GOOD"/v2-*.json; do
  name=$(basename "$frame" .json)
  expect_exit 0 "$name layout" -- "$NURNIE" run imperial "$frame" --set cell=3 -o "$WORK/l.obj" \
    --dump-layout "$WORK/l.json" --layout "$WORK/l.svg" || continue
  if "$LAYOUTCHECK" "$WORK/l.json" "$frame" > "$WORK/check" 2>&1; then
    if grep -q 'class="outline"' "$WORK/l.svg" && grep -q 'class="hull"' "$WORK/l.svg" &&
       grep -q '"hull_cells": \[$' "$WORK/l.json"; then
      pass "$name: the layout covers the outline ($(tail -1 "$WORK/check")); the drawing shows it"
    else
      fail "$name: the drawing or the dump lacks the outline or the clipped cells"
    fi
  else
    fail "$name: layoutcheck: $(head -c 600 "$WORK/check")"
  fi
done
# The check fails a layout made for another outline: the triangle's, against
# a lower triangle on the same node.
printf '%s\n' '{"nurnie_frame": 2, "nodes": [{"name": "tri", "origin": [0, 0, 0], "u": [1, 0, 0],' \
  '"v": [0, 0, -1], "size": [40, 30], "outline": [[0, 0], [40, 0], [20, 25]]}]}' > "$WORK/lower.json"
if expect_exit 0 "triangle layout" -- "$NURNIE" run imperial "$GOOD/v2-triangle.json" --set cell=3 \
     -o "$WORK/l.obj" --dump-layout "$WORK/l.json"; then
  if "$LAYOUTCHECK" "$WORK/l.json" "$WORK/lower.json" > "$WORK/check" 2>&1; then
    fail "layoutcheck passes the triangle's layout on another outline"
  else
    pass "layoutcheck finds a layout that does not fit its outline: $(head -1 "$WORK/check" | cut -c1-160)"
  fi
fi

# Tiles (--tile): a tile of an outlined node holds the outline's part in it;
# a tile with nothing of it (the square's middle, in its hole) is dropped.
for case in "v2-hole 15 8" "v2-triangle 12 10" "v2-cut 15 12"; do
  set -- $case
  expect_exit 0 "$1 --tile $2" -- "$NURNIE" run imperial "$GOOD/$1.json" --tile "$2" -o "$WORK/tile.obj" || continue
  objects=$(grep -c '^o ' "$WORK/tile.obj")
  if "$OUTLINECHECK" inside "$GOOD/$1.json" "$WORK/tile.obj" "$EPS" "$2" > "$WORK/check" 2>&1 &&
     grep -q "^vertices [1-9][0-9]* outside 0 objects $3\$" "$WORK/check" && [ "$objects" = "$3" ]; then
    pass "$1 --tile $2: $3 tiles, every vertex inside its tile's outline"
  else
    fail "$1 --tile $2: $objects objects (wanted $3): $(head -c 600 "$WORK/check")"
  fi
done

# Symmetry: a pair's layout is shared, so its cells and the plates of the cells
# the outline crosses mirror exactly; with only plates (quiet) and every split
# mirrored, so does the whole mesh. The plates style mirrors everything.
for name in v2-pair v2-cut; do
  sed 's/"outline"/"tags": ["quiet"], "outline"/' "$GOOD/$name.json" > "$WORK/quiet.json"
  for style in imperial borg steampunk; do
    expect_exit 0 "$style $name quiet" -- "$NURNIE" run "$style" "$WORK/quiet.json" --seed 4 \
      --set symmetric_split=1 -o "$WORK/m.obj" || continue
    if "$OUTLINECHECK" mirror "$WORK/m.obj" x 0 "$EPS" > "$WORK/check" 2>&1; then
      pass "$style $name: mirror-symmetric ($(tail -1 "$WORK/check"))"
    else
      fail "$style $name: not mirror-symmetric: $(head -c 600 "$WORK/check")"
    fi
  done
  if expect_exit 0 "plates $name" -- "$NURNIE" run plates "$GOOD/$name.json" --seed 4 -o "$WORK/m.obj"; then
    if "$OUTLINECHECK" mirror "$WORK/m.obj" x 0 "$EPS" > "$WORK/check" 2>&1; then
      pass "plates $name: mirror-symmetric ($(tail -1 "$WORK/check"))"
    else
      fail "plates $name: not mirror-symmetric: $(head -c 600 "$WORK/check")"
    fi
  fi
done
# symmetry_at: the mirror plane is x = 10, and x = 0 is not one.
if expect_exit 0 "plates v2-cut-at" -- "$NURNIE" run plates "$GOOD/v2-cut-at.json" -o "$WORK/at.obj"; then
  # The halves only: the hull node lies in the plane, and the surface is the frame's own.
  awk '/^o /{keep = $2 ~ /^nose/} keep && /^v /' "$WORK/at.obj" > "$WORK/nodes.obj"
  if "$OUTLINECHECK" mirror "$WORK/nodes.obj" x 10 "$EPS" > "$WORK/check" 2>&1; then
    pass "symmetry_at 10: mirror-symmetric about x = 10"
  else
    fail "symmetry_at 10: not mirror-symmetric about x = 10: $(head -c 600 "$WORK/check")"
  fi
  if "$OUTLINECHECK" mirror "$WORK/nodes.obj" x 0 "$EPS" > "$WORK/check" 2>&1; then
    fail "symmetry_at 10: the checker finds the output symmetric about x = 0 too"
  else
    pass "the checker tells the planes apart"
  fi
  # The surface: its own object, last, in the hull material, its one triangle.
  faces=$(awk '/^o /{o = $2} o == "surface" && /^f /{n++} END {print n + 0}' "$WORK/at.obj")
  mat=$(awk '/^o /{o = $2} o == "surface" && /^usemtl/{print $2}' "$WORK/at.obj")
  last=$(grep '^o ' "$WORK/at.obj" | tail -1)
  if [ "$faces" = 1 ] && [ "$mat" = hull ] && [ "$last" = "o surface" ]; then
    pass "the surface is the last object, 1 triangle of hull"
  else
    fail "surface: $faces faces of '$mat', last object '$last'"
  fi
  # A hull node carries plates only.
  kinds=$(awk '/^o /{o = $2} o == "fin" && /^usemtl/{print $2}' "$WORK/at.obj" | sort -u | tr '\n' ' ')
  if [ "$kinds" = "plate " ]; then pass "the hull node carries plates only"
  else fail "the hull node carries: $kinds"; fi
fi

# The same bytes whatever the thread count, in every format.
mkdir -p "$WORK/t1" "$WORK/t2"
for fmt in obj glb ply; do
  expect_exit 0 "$fmt threads 1" -- "$NURNIE" run imperial "$GOOD/v2-cut-at.json" --threads 1 -o "$WORK/t1/o.$fmt" || continue
  expect_exit 0 "$fmt threads 2" -- "$NURNIE" run imperial "$GOOD/v2-cut-at.json" --threads 2 -o "$WORK/t2/o.$fmt" || continue
  if cmp -s "$WORK/t1/o.$fmt" "$WORK/t2/o.$fmt"; then pass "$fmt: the same bytes on 1 and 2 threads"
  else fail "$fmt: 1 and 2 threads differ"; fi
done
finish
