#!/bin/sh
# The levels-of-detail benchmark of `make bench`: the destroyer, then the
# benchmark frames of 10^5 .. 10^MAX sub-panels (bench/frame.sh; MAX as
# BENCH_MAX, 6 unless given), imperial, seed 1, all threads: per level its
# triangles, the size of its file apart (--lod 3 --lod-files, glb) and the
# seconds spent writing it (its views included, --stats); then the plain
# glb and the one glb with every level (--lod 3), plainly and with
# --instances (a plain 10^6 ship is past glb's 4 GiB: instanced only, its
# levels apart too). Prints
# a table; asserts nothing.
#
# usage: bench/lod.sh NURNIE [MAX_EXPONENT (5..6, default 6)]
set -eu
NURNIE=${1:?usage: bench/lod.sh NURNIE [MAX_EXPONENT]}
MAX=${2:-6}
HERE=$(dirname "$0")
WORK=$(mktemp -d "${TMPDIR:-/tmp}/nurnie-lod.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
OUT=${BENCH_OUT:-$WORK}
TIME=/usr/bin/time
[ -x "$TIME" ] || { echo "bench/lod.sh: needs GNU time (apt-get install time)" >&2; exit 1; }

# one LABEL FRAME.json [EXTRA]: a run into $OUT/ship.glb; prints "seconds MB".
one() {
  $TIME -f "%e" -o "$WORK/time" "$NURNIE" run imperial "$2" -o "$OUT/ship.glb" --seed 1 -q $3
  printf '%s %.0f\n' "$(cat "$WORK/time")" "$(($(stat -c %s "$OUT/ship.glb") / 1000000))"
  rm -f "$OUT/ship.glb"
}

ship() {
  label=$1 json=$2 plain=$3
  apart="--lod 3 --lod-files"
  [ "$plain" = 1 ] || apart="$apart --instances" # its level 0 is past 4 GiB plainly
  "$NURNIE" run imperial "$json" -o "$OUT/ship.glb" --seed 1 $apart --stats 2>"$WORK/stats"
  echo "$label: $apart (glb)"
  printf '  %-5s %12s %10s %9s\n' level triangles MB write_s
  for k in 0 1 2 3; do
    f="$OUT/ship_LOD$k.glb"
    [ -e "$f" ] || continue
    awk -v k="$k" -v mb="$(stat -c %s "$f")" '
      /triangles by level/ { for (i = 1; i <= NF; i++) if ($i == "LOD" k) tri = $(i + 1) }
      /write seconds by level/ { for (i = 1; i <= NF; i++) if ($i == "LOD" k) s = $(i + 1) }
      END { gsub(",", "", tri); gsub(",", "", s); printf "  LOD%-2d %12d %10.1f %9.2f\n", k, tri, mb / 1e6, s }' "$WORK/stats"
    rm -f "$f"
  done
  if [ "$plain" = 1 ]; then
    set -- $(one "$label" "$json" "")
    echo "  plain glb:                 $1 s, $2 MB"
    set -- $(one "$label" "$json" "--lod 3")
    echo "  --lod 3, one glb:          $1 s, $2 MB"
  fi
  set -- $(one "$label" "$json" "--instances")
  echo "  --instances:               $1 s, $2 MB"
  set -- $(one "$label" "$json" "--instances --lod 3")
  echo "  --instances --lod 3:       $1 s, $2 MB"
}

ship destroyer "$HERE/../examples/frames/destroyer.json" 1
exp=5
while [ "$exp" -le "$MAX" ]; do
  sh "$HERE/frame.sh" "$exp" > "$WORK/frame.json"
  ship "1e$exp" "$WORK/frame.json" "$([ "$exp" -lt 6 ] && echo 1 || echo 0)"
  exp=$((exp + 1))
done
