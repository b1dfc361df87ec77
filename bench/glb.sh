#!/bin/sh
# The glb benchmark of `make bench`: the destroyer (imperial, seed 1) written
# as a plain glb (the baseline, measured in the same run), with --instances,
# with --compress and with both: bytes, the share of the plain file, wall
# seconds and peak memory (GNU time). With a MAX_EXPONENT of 6 also the 10^6
# sub-panel ship of bench/frame.sh 6, with --instances and with
# --instances --compress (plain or compressed alone it passes glb's 4 GiB).
# Asserts nothing.
#
# usage: bench/glb.sh NURNIE [MAX_EXPONENT (default 6)]
set -eu
NURNIE=${1:?usage: bench/glb.sh NURNIE [MAX_EXPONENT]}
MAX=${2:-6}
HERE=$(dirname "$0")
WORK=$(mktemp -d "${TMPDIR:-/tmp}/nurnie-glb.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
[ -x /usr/bin/time ] || { echo "bench/glb.sh: needs GNU time (/usr/bin/time)" >&2; exit 1; }

base=0
row() {
  what=$1 frame=$2
  shift 2
  /usr/bin/time -f '%e %M' -o "$WORK/t" "$NURNIE" run imperial "$frame" --seed 1 -o "$WORK/x.glb" -q "$@" \
    > /dev/null 2>&1
  read -r s kb < "$WORK/t"
  bytes=$(stat -c %s "$WORK/x.glb")
  [ "$base" -gt 0 ] || base=$bytes
  printf '%-40s %12s %7s %8s %8s\n' "$what" "$bytes" "$(awk -v a="$bytes" -v b="$base" 'BEGIN { printf "%.3f", a / b }')" \
    "$s" "$((kb / 1024))"
  rm -f "$WORK/x.glb"
}
printf '%-40s %12s %7s %8s %8s\n' "glb of destroyer.json" bytes "/plain" seconds "peak MB"
D="$HERE/../examples/frames/destroyer.json"
row "plain (baseline)" "$D"
row "--instances" "$D" --instances
row "--compress" "$D" --compress
row "--compress --instances" "$D" --compress --instances
if [ "$MAX" -ge 6 ]; then
  sh "$HERE/frame.sh" 6 > "$WORK/million.json"
  echo
  base=0
  printf '%-40s %12s %7s %8s %8s\n' "glb of the 10^6 ship" bytes "/inst" seconds "peak MB"
  row "--instances (baseline)" "$WORK/million.json" --instances
  row "--compress --instances" "$WORK/million.json" --compress --instances
fi
