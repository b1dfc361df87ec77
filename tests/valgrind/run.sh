#!/bin/sh
# `make check-valgrind`: the example runs under valgrind, in the plain build —
# every built-in style on two small frames (one node; a mirror pair with a
# bisected node, seams and an engine tag), a preview render, a Lua test, and
# the error paths of a few hostile inputs (limits hit, a broken frame, a
# broken part). Any leak (definite or indirect), invalid read or write, or use
# of an uninitialised value fails it.
#
# usage: tests/valgrind/run.sh NURNIE
set -u
NURNIE=${1:?usage: tests/valgrind/run.sh NURNIE}
HERE=$(cd "$(dirname "$0")" && pwd)
SRC=$(cd "$HERE/../.." && pwd)
WORK=$(mktemp -d "${TMPDIR:-/tmp}/nurnie-valgrind.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
# 99, not 1: nurnie itself exits 1 on an internal failure and 2 on bad input.
VG="valgrind -q --leak-check=full --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect --error-exitcode=99 --num-callers=30"
FAILS=0
RUNS=0

# check WANT_EXIT DESCRIPTION -- command...
check() {
  want=$1 what=$2
  shift 3
  RUNS=$((RUNS + 1))
  $VG "$@" >"$WORK/out" 2>"$WORK/err"
  got=$?
  if [ "$got" -eq 99 ]; then
    echo "FAIL: $what: valgrind found errors:" >&2
    grep -E '^==[0-9]+==' "$WORK/err" | head -n 40 >&2
    FAILS=$((FAILS + 1))
  elif [ "$got" -ne "$want" ]; then
    echo "FAIL: $what: exit $got, wanted $want: $(head -c 300 "$WORK/err")" >&2
    FAILS=$((FAILS + 1))
  else
    echo "ok: $what"
  fi
}

FRAMES="$SRC/examples/frames/plate.json $HERE/small.json"
for style in "$SRC"/scripts/styles/*.lua; do
  name=$(basename "$style" .lua)
  for frame in $FRAMES; do
    check 0 "$name on $(basename "$frame")" -- "$NURNIE" run "$name" "$frame" -o "$WORK/ship.obj" --threads 2 -q \
      --layout "$WORK/ship.svg" --dump-layout "$WORK/ship.json" --stats-json "$WORK/stats.json"
  done
done
check 0 "render of a small mesh" -- "$NURNIE" render "$WORK/ship.obj" -o "$WORK/ship.png" --size 160x120 --samples 2
check 0 "a Lua test in the sandbox" -- "$NURNIE" test "$SRC/tests/lua/test_sandbox.lua"

# The error paths: what a failing job leaves behind must be freed too.
HOSTILE="$SRC/tests/data/styles/hostile"
PLATE="$SRC/examples/frames/plate.json"
check 2 "the step limit" -- "$NURNIE" run "$HOSTILE/endless_pcall.lua" "$PLATE" -o "$WORK/x.obj" --max-steps 2000000
check 2 "the memory limit" -- "$NURNIE" run "$HOSTILE/memory_bomb_pcall.lua" "$PLATE" -o "$WORK/x.obj" --max-memory 16
check 2 "the face limit under pcall" -- "$NURNIE" run "$HOSTILE/face_bomb_pcall.lua" "$PLATE" -o "$WORK/x.obj" --max-faces 1000
check 2 "the cell limit" -- "$NURNIE" run imperial "$PLATE" -o "$WORK/x.obj" --set cell=0.001
check 2 "the triangle limit per run" -- "$NURNIE" run imperial "$HERE/small.json" -o "$WORK/x.obj" --threads 2 --max-triangles 5000
check 2 "a runtime error" -- "$NURNIE" run "$HOSTILE/runtime_error.lua" "$PLATE" -o "$WORK/x.obj"
check 2 "a broken frame" -- "$NURNIE" run plates "$SRC/tests/data/frames/bad/params-duplicate.json" -o "$WORK/x.obj"
mkdir -p "$WORK/broken-part"
cp "$SRC/tests/data/kitbash/bad/index-range.obj" "$WORK/broken-part/"
check 2 "a broken part" -- "$NURNIE" run imperial "$PLATE" -o "$WORK/x.obj" --kitbash "$WORK/broken-part"
check 2 "a pattern refused" -- "$NURNIE" run "$HOSTILE/pattern_backtrack.lua" "$PLATE" -o "$WORK/x.obj"
check 2 "a sub-panel limit per run" -- "$NURNIE" run imperial "$HERE/small.json" -o "$WORK/x.obj" --threads 2 --max-panels 20

if [ "$FAILS" -ne 0 ]; then echo "$FAILS of $RUNS runs failed under valgrind" >&2; exit 1; fi
echo "all $RUNS runs clean under valgrind"
