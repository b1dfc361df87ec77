# The hard limits: each has a flag and a default (listed by --help), each
# stops a run with exit 2 and a message naming the flag that raises it, and
# writes nothing; the limits per run hold for the whole ship, whatever the
# thread count, and are met exactly (the ship's own total passes).
. "$(dirname "$0")/lib.sh"

PLATE="$FRAMES/plate.json"
"$NURNIE" --help > "$WORK/help" || fail "--help"
for flag in --max-steps --max-memory --max-faces --max-cells --max-panels --max-triangles; do
  grep -q -- "^  $flag .*(default [0-9]*)" "$WORK/help" && pass "--help lists $flag and its default" ||
    fail "--help does not list $flag with a default"
done

printf 'an earlier ship\n' > "$WORK/ship.obj"
cp "$WORK/ship.obj" "$WORK/ship.obj.orig"

# limit FLAG VALUE MESSAGE STYLE FRAME [options...]
limit() {
  flag=$1 value=$2 want=$3 style=$4 frame=$5
  shift 5
  for threads in 1 2; do
    what="$flag $value ($threads thread(s))"
    if expect_exit 2 "$what" -- "$NURNIE" run "$style" "$frame" -o "$WORK/ship.obj" "$flag" "$value" --threads "$threads" "$@"; then
      head -n 1 "$WORK/err" | grep -qF -- "$want" && pass "$what" || fail "$what: got $(head -n 1 "$WORK/err")"
    fi
    cmp -s "$WORK/ship.obj" "$WORK/ship.obj.orig" || fail "$what: the earlier ship.obj was changed"
    [ -e "$WORK/ship.mtl" ] && fail "$what: ship.mtl was written"
  done
}

limit --max-steps 100000 "step limit of 100000 exceeded: an endless loop? (raise it with --max-steps)" imperial "$PLATE"
limit --max-memory 1 "memory limit of 1 MB exceeded (raise it with --max-memory)" imperial "$PLATE"
limit --max-faces 500 "node 0 'plate': face limit of 500 per node exceeded (raise it with --max-faces)" imperial "$PLATE"
limit --max-cells 40 "node 0 'plate': cell 8 makes 48 cells on a 64 x 48 node, more than the limit of 40 per node (raise cell, or the limit with --max-cells)" imperial "$PLATE"

# The limits per run, on eight nodes: the whole ship is over them though no
# node is. Its own totals (from --stats-json) pass; one less fails.
awk 'BEGIN {
  printf "{\"nurnie_frame\": 1, \"name\": \"decks\", \"nodes\": ["
  for (i = 0; i < 8; i++)
    printf "%s{\"name\": \"deck%d\", \"origin\": [0, %d, 0], \"u\": [1, 0, 0], \"v\": [0, 0, -1], \"size\": [16, 16]}",
      (i ? ", " : ""), i, 20 * i
  print "]}"
}' > "$WORK/decks.json"
"$NURNIE" run imperial "$WORK/decks.json" -o "$WORK/decks.obj" --stats-json "$WORK/decks-stats.json" -q ||
  fail "the decks run"
total() { sed -n "1s/.*\"$1\": *\([0-9]*\).*/\1/p" "$WORK/decks-stats.json"; }
tris=$(total triangles)
panels=$(total panels)
[ "$tris" -gt 8 ] && [ "$panels" -gt 8 ] || fail "decks: $tris triangles, $panels sub-panels"
limit --max-triangles $((tris - 1)) "triangle limit of $((tris - 1)) per run exceeded (raise it with --max-triangles)" \
  imperial "$WORK/decks.json"
limit --max-panels $((panels - 1)) "sub-panel limit of $((panels - 1)) per run exceeded (raise it with --max-panels)" \
  imperial "$WORK/decks.json"
mkdir -p "$WORK/exact" # the same file name: the OBJ names its MTL
for t in 1 2; do
  "$NURNIE" run imperial "$WORK/decks.json" -o "$WORK/exact/decks.obj" --max-triangles "$tris" --max-panels "$panels" \
    --threads "$t" -q && cmp -s "$WORK/exact/decks.obj" "$WORK/decks.obj" && pass "the ship's own totals pass ($t thread(s))" ||
    fail "a run at exactly the ship's totals failed or differed ($t thread(s))"
done

# Raising a limit lets the run through.
"$NURNIE" run imperial "$PLATE" -o "$WORK/cells.obj" --max-cells 48 -q && pass "--max-cells 48 lets 48 cells through" ||
  fail "--max-cells 48"

# Flag values are checked before anything runs.
for bad in "--max-cells 0" "--max-panels -5" "--max-triangles many" "--max-cells 99999999999"; do
  # shellcheck disable=SC2086
  if expect_exit 2 "$bad" -- "$NURNIE" run imperial "$PLATE" -o "$WORK/ship.obj" $bad; then
    stderr_has "is not an integer from 1 to" "$bad" && pass "$bad is refused"
  fi
done
# Steps bound instructions, not what one costs: a loop comparing two long
# strings takes few steps and much time. The wall clock stops it, soon after
# --max-seconds passes (the hook period drops when instructions are slow).
echo "earlier" > "$WORK/keep.obj"
start=$(date +%s)
expect_exit 2 "--max-seconds" -- "$NURNIE" run "$NN_TESTS/data/styles/limits/slow_compare.lua" "$PLATE" -o "$WORK/keep.obj" --max-seconds 2 &&
  stderr_has "time limit of 2 s exceeded (raise it with --max-seconds)" "--max-seconds" && pass "a slow loop meets --max-seconds"
took=$(( $(date +%s) - start ))
[ "$took" -le 60 ] && pass "stopped after $took s" || fail "the time limit took $took s to stop the run"
[ "$(cat "$WORK/keep.obj")" = "earlier" ] || fail "the timed-out run touched the output"

# The style's file also runs once before the jobs, to find its packs: the limit holds there too.
start=$(date +%s)
expect_exit 2 "--max-seconds while loading" -- "$NURNIE" run "$NN_TESTS/data/styles/limits/slow_load.lua" "$PLATE" -o "$WORK/keep.obj" --max-seconds 2 &&
  stderr_has "time limit of 2 s exceeded (raise it with --max-seconds)" "--max-seconds while loading" && pass "a slow style file meets --max-seconds"
took=$(( $(date +%s) - start ))
[ "$took" -le 60 ] && pass "stopped after $took s" || fail "the time limit took $took s to stop the load"
[ "$(cat "$WORK/keep.obj")" = "earlier" ] || fail "the timed-out load touched the output"
start=$(date +%s)
expect_exit 2 "check --max-seconds" -- "$NURNIE" check "$NN_TESTS/data/styles/limits/slow_load.lua" --max-seconds 2 && {
  grep -qF "time limit of 2 s exceeded (raise it with --max-seconds)" "$WORK/out" "$WORK/err" &&
    pass "nurnie check keeps --max-seconds" || fail "check --max-seconds: $(cat "$WORK/out" "$WORK/err" | head -c 300)"
}
took=$(( $(date +%s) - start ))
[ "$took" -le 60 ] && pass "check stopped after $took s" || fail "check took $took s to stop"
finish
