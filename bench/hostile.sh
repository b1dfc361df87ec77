#!/bin/sh
# How soon the step limit stops each hostile script of the catalogue
# (tests/data/styles/hostile) that runs into it, at the default limits,
# beside the baseline measured in the same run: `while true do end`, the
# loop the budget was made for. A script well above the baseline spends
# time the step count does not see. Prints a table; asserts nothing.
#
# usage: bench/hostile.sh NURNIE [SRC]
set -eu
NURNIE=${1:?usage: bench/hostile.sh NURNIE [SRC]}
SRC=${2:-$(dirname "$0")/..}
WORK=$(mktemp -d "${TMPDIR:-/tmp}/nurnie-hostile.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
FRAME="$SRC/examples/frames/plate.json"
printf 'while true do end\n' > "$WORK/baseline.lua"

# seconds SCRIPT: wall seconds to the step limit at the default limits (its
# own --max-steps dropped), or "-" when something else stopped it.
seconds() {
  t0=$(date +%s.%N)
  "$NURNIE" run "$1" "$FRAME" -o "$WORK/ship.obj" --max-seconds 300 2> "$WORK/err" > /dev/null || true
  t1=$(date +%s.%N)
  if grep -q "step limit" "$WORK/err"; then echo "$t0 $t1" | awk '{ printf "%.2f", $2 - $1 }'; else echo "-"; fi
}

base=$(seconds "$WORK/baseline.lua")
printf '%-28s %8s %8s\n' script seconds "x base"
printf '%-28s %8s %8s\n' "(baseline) while true" "$base" 1.00
for s in "$SRC"/tests/data/styles/hostile/*.lua; do
  grep -q '^-- expect: step limit' "$s" || continue
  t=$(seconds "$s")
  ratio=$(echo "$t $base" | awk '$1 == "-" { print "-"; next } { printf "%.2f", $1 / $2 }')
  printf '%-28s %8s %8s\n' "$(basename "$s" .lua)" "$t" "$ratio"
done
