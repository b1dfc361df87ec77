#!/bin/sh
# The benchmark's frame of about 10^EXP sub-panels (EXP 3..6), on stdout: square
# nodes of side 76 (57 for 10^3) in mirror pairs across x = 0, 2 apart along z.
# bench/scale.sh runs these; `sh bench/frame.sh 6 > ship.json` gives the
# million-sub-panel ship to try by hand.
#
# usage: bench/frame.sh EXP
set -eu
exp=${1:?usage: bench/frame.sh EXP (3..6)}
case $exp in
  3) count=2 side=57 ;;
  4) count=10 side=76 ;;
  5) count=100 side=76 ;;
  6) count=1000 side=76 ;;
  *) echo "bench/frame.sh: EXP must be 3, 4, 5 or 6, got '$exp'" >&2; exit 2 ;;
esac
awk -v n="$count" -v s="$side" 'BEGIN {
  printf "{\"nurnie_frame\": 1, \"name\": \"bench\", \"symmetry\": \"x\", \"nodes\": ["
  for (i = 0; i < n; i++) {
    x = (i % 2) ? -0.5 - s : 0.5; z = int(i / 2) * (s + 2)
    printf "%s{\"name\": \"n%d\", \"origin\": [%g, 0, %g], \"u\": [0, 0, 1], \"v\": [1, 0, 0], \"size\": [%d, %d]}",
      (i ? ", " : ""), i, x, z, s, s
  }
  print "]}"
}'
