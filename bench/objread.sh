#!/bin/sh
# The OBJ read-back benchmark of `make bench`: one large OBJ (a square
# imperial node, SIDE units a side; 482 makes about 1.0 GB), read by the
# engine's reader (what `nurnie render` reads a .obj with) beside
# tinyobjloader's LoadObj on the same file, page cache warm (bench/
# nn_objread_bench.cpp); then `nurnie render` of it end to end (read, BVH,
# 1200x800 at 16 samples) on one thread and on every core. Beside them, the
# bare read: the file's bytes copied to /dev/null. Asserts nothing.
#
# usage: bench/objread.sh NURNIE OBJREAD_BENCH [SIDE (default 482)]
set -eu
NURNIE=${1:?usage: bench/objread.sh NURNIE OBJREAD_BENCH [SIDE]}
READER=${2:?usage: bench/objread.sh NURNIE OBJREAD_BENCH [SIDE]}
SIDE=${3:-482}
CORES=$(nproc)
WORK=$(mktemp -d "${TMPDIR:-/tmp}/nurnie-objread.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
OUT=${BENCH_OUT:-$WORK}
TIME=/usr/bin/time
[ -x "$TIME" ] || { echo "bench/objread.sh: needs GNU time (apt-get install time)" >&2; exit 1; }

printf '{"nurnie_frame": 1, "name": "node%s", "nodes": [{"name": "plate", "origin": [0, 0, 0], "u": [1, 0, 0], "v": [0, 0, -1], "size": [%s, %s]}]}\n' \
  "$SIDE" "$SIDE" "$SIDE" > "$WORK/frame.json"
obj="$OUT/objread.obj"
"$NURNIE" run imperial "$WORK/frame.json" -o "$obj" --seed 1 -q
mb=$(stat -c %s "$obj" | awk '{ printf "%.0f", $1 / 1e6 }')

echo "OBJ read-back: one imperial node of $SIDE a side, $mb MB"
"$READER" "$obj" 1 "$CORES"
$TIME -f "%e %U %S" -o "$WORK/time" cat "$obj" > /dev/null
awk -v mb="$mb" '{ printf "%-28s %8.2f s %8.0f MB/s (cat to /dev/null: the bare read)\n", "bare read", $1, ($1 > 0 ? mb / $1 : 0) }' "$WORK/time"
echo
echo "nurnie render $mb MB OBJ, 1200x800, 16 samples: wall, user and system seconds"
for threads in 1 $CORES; do
  [ "$threads" = 1 ] || [ "$CORES" -gt 1 ] || continue
  $TIME -f "%e %U %S %M" -o "$WORK/time" "$NURNIE" render "$obj" -o "$WORK/r.png" --threads "$threads" -q
  awk -v t="$threads" '{ printf "  --threads %-3d %8.2f s wall %8.2f s user %6.2f s sys, peak RSS %.0f MB\n", t, $1, $2, $3, $4 / 1024 }' "$WORK/time"
done
echo "(--threads is the shading's; the reader and Embree's BVH build use every core)"
rm -f "$obj" "$OUT/objread.mtl"
