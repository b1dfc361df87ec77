#!/bin/sh
# The fleet benchmark of `make bench`: 100 corvettes (imperial) into a folder,
# on one core and on two: as one command with --threads 1 and 2, and as GNU
# parallel with 2 jobs of one thread each (a scheduler's way). Wall seconds
# and ships per second; the one-core run is the baseline. Asserts nothing.
#
# usage: bench/fleet.sh NURNIE [SHIPS (default 100)]
set -eu
NURNIE=${1:?usage: bench/fleet.sh NURNIE [SHIPS]}
SHIPS=${2:-100}
WORK=$(mktemp -d "${TMPDIR:-/tmp}/nurnie-fleet.XXXXXX")
trap 'rm -rf "$WORK"' EXIT

seconds() {
  t0=$(date +%s.%N)
  "$@" > /dev/null 2>&1
  t1=$(date +%s.%N)
  echo "$t0 $t1" | awk '{ printf "%.2f", $2 - $1 }'
}
row() { printf '%-34s %8s %10s %8s\n' "$1" "$2" "$(echo "$SHIPS $2" | awk '{ printf "%.1f", $1 / $2 }')" "$(echo "$base $2" | awk '{ printf "%.2f", $1 / $2 }')"; }

printf '%-34s %8s %10s %8s\n' "fleet of $SHIPS corvettes" seconds ships/s speedup
base=$(seconds "$NURNIE" run imperial corvette --seeds "1-$SHIPS" --out-dir "$WORK/a" --threads 1 -q)
row "one command, 1 thread (baseline)" "$base"
row "one command, 2 threads" "$(seconds "$NURNIE" run imperial corvette --seeds "1-$SHIPS" --out-dir "$WORK/b" --threads 2 -q)"
if command -v parallel > /dev/null; then
  t=$(seconds sh -c "seq 1 $SHIPS | parallel --will-cite -j 2 '$NURNIE' run imperial corvette --threads 1 -q --seeds {} --out-dir '$WORK/c'")
  row "GNU parallel -j 2, 1 thread each" "$t"
fi
