#!/bin/sh
# The preview benchmark of `make bench`: wall seconds and peak memory (GNU
# time) of the destroyer (imperial, all cores) as a plain run (the baseline),
# as run --preview (solids drawn as instances of their shapes, the other faces
# as the triangles kept while the file was written), and as nurnie render of
# the written file: of the OBJ, where every solid is its faces (what a preview
# cost before instances), and of a glb --instances (read as placements). Then
# the same for the 10^MAX sub-panel ship of bench/frame.sh as a glb
# --instances, run alone and with --preview, when MAX is 6 (it takes minutes;
# an OBJ of it would be some 35 GB). Asserts nothing.
#
# usage: bench/preview.sh NURNIE [FRAME (default examples/frames/destroyer.json)]
#   BENCH_MAX (default 6): below 6, no 10^6 ship.
#   BENCH_OUT (default a temporary folder): where the meshes go.
set -eu
NURNIE=${1:?usage: bench/preview.sh NURNIE [FRAME]}
FRAME=${2:-$(dirname "$0")/../examples/frames/destroyer.json}
MAX=${BENCH_MAX:-6}
WORK=$(mktemp -d "${TMPDIR:-/tmp}/nurnie-preview.XXXXXX")
OUT=${BENCH_OUT:-$WORK}
trap 'rm -rf "$WORK" "$OUT/nn-preview-a.obj" "$OUT/nn-preview-a.mtl" "$OUT/nn-preview-b.obj" "$OUT/nn-preview-b.mtl" "$OUT/nn-preview-i.glb" "$OUT/nn-preview-j.glb"' EXIT
[ -x /usr/bin/time ] || { echo "bench/preview.sh: needs GNU time (/usr/bin/time)" >&2; exit 1; }

row() {
  what=$1
  shift
  /usr/bin/time -f '%e %M' -o "$WORK/t" "$@" -q > /dev/null 2>&1
  read -r s kb < "$WORK/t"
  printf '%-44s %8s %10s\n' "$what" "$s" "$((kb / 1024))"
}
printf '%-44s %8s %10s\n' "preview of $(basename "$FRAME")" seconds "peak MB"
row "run (baseline)" "$NURNIE" run imperial "$FRAME" -o "$OUT/nn-preview-a.obj"
row "run --preview" "$NURNIE" run imperial "$FRAME" -o "$OUT/nn-preview-b.obj" --preview "$WORK/b.png"
row "render of the OBJ (every solid its faces)" "$NURNIE" render "$OUT/nn-preview-a.obj" -o "$WORK/a.png"
rm -f "$OUT/nn-preview-a.obj" "$OUT/nn-preview-a.mtl" "$OUT/nn-preview-b.obj" "$OUT/nn-preview-b.mtl"
row "run --instances (baseline)" "$NURNIE" run imperial "$FRAME" -o "$OUT/nn-preview-i.glb" --instances
row "run --instances --preview" "$NURNIE" run imperial "$FRAME" -o "$OUT/nn-preview-j.glb" --instances \
  --preview "$WORK/j.png"
row "render of the instanced glb" "$NURNIE" render "$OUT/nn-preview-i.glb" -o "$WORK/i.png"
rm -f "$OUT/nn-preview-i.glb" "$OUT/nn-preview-j.glb"
[ "$MAX" -ge 6 ] || exit 0

echo
sh "$(dirname "$0")/frame.sh" 6 > "$WORK/ship.json"
printf '%-44s %8s %10s\n' "preview of the 10^6 sub-panel ship" seconds "peak MB"
row "run --instances (baseline)" "$NURNIE" run imperial "$WORK/ship.json" -o "$OUT/nn-preview-i.glb" --instances \
  --seed 1
rm -f "$OUT/nn-preview-i.glb"
row "run --instances --preview" "$NURNIE" run imperial "$WORK/ship.json" -o "$OUT/nn-preview-j.glb" --instances \
  --seed 1 --preview "$WORK/ship.png"
rm -f "$OUT/nn-preview-j.glb"
