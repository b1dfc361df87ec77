#!/bin/sh
# The preview benchmark of `make bench`: the destroyer (imperial) as a plain
# run (the baseline), as run --preview (the picture rendered from the
# triangles kept as the file was written) and as nurnie render of the written
# file, side by side: wall seconds and peak memory (GNU time). Asserts nothing.
#
# usage: bench/preview.sh NURNIE [FRAME (default examples/frames/destroyer.json)]
set -eu
NURNIE=${1:?usage: bench/preview.sh NURNIE [FRAME]}
FRAME=${2:-$(dirname "$0")/../examples/frames/destroyer.json}
WORK=$(mktemp -d "${TMPDIR:-/tmp}/nurnie-preview.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
[ -x /usr/bin/time ] || { echo "bench/preview.sh: needs GNU time (/usr/bin/time)" >&2; exit 1; }

row() {
  what=$1
  shift
  /usr/bin/time -f '%e %M' -o "$WORK/t" "$@" -q > /dev/null 2>&1
  read -r s kb < "$WORK/t"
  printf '%-36s %8s %10s\n' "$what" "$s" "$((kb / 1024))"
}
printf '%-36s %8s %10s\n' "preview of $(basename "$FRAME")" seconds "peak MB"
row "run (baseline)" "$NURNIE" run imperial "$FRAME" -o "$WORK/a.obj"
row "run --preview" "$NURNIE" run imperial "$FRAME" -o "$WORK/b.obj" --preview "$WORK/b.png"
row "render of the written OBJ" "$NURNIE" render "$WORK/a.obj" -o "$WORK/a.png"
