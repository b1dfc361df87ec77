# Same inputs and seed give the same bytes in separate processes; seeds and
# --set change the output; parameter mistakes are named with a suggestion.
. "$(dirname "$0")/lib.sh"

mkdir -p "$WORK/a" "$WORK/b" "$WORK/c"
for frame in plate trench cube; do
  "$NURNIE" run plates "$FRAMES/$frame.json" -o "$WORK/a/ship.obj" --seed 11 -q
  "$NURNIE" run plates "$FRAMES/$frame.json" -o "$WORK/b/ship.obj" --seed 11 -q
  cmp -s "$WORK/a/ship.obj" "$WORK/b/ship.obj" && cmp -s "$WORK/a/ship.mtl" "$WORK/b/ship.mtl" &&
    pass "$frame: seed 11 twice, identical" || fail "$frame: same seed differs"
  "$NURNIE" run plates "$FRAMES/$frame.json" -o "$WORK/c/ship.obj" --seed 12 -q
  cmp -s "$WORK/a/ship.obj" "$WORK/c/ship.obj" && fail "$frame: seeds 11 and 12 gave the same output" || pass "$frame: seeds differ"
done

# Many seeds: every run succeeds, and no two of them agree.
for seed in 1 2 3 4 5 6 7 8; do
  "$NURNIE" run plates "$FRAMES/trench.json" -o "$WORK/s$seed.obj" --seed "$seed" -q || fail "seed $seed failed"
done
distinct=$(for s in 1 2 3 4 5 6 7 8; do sed 1,2d "$WORK/s$s.obj" | md5sum; done | sort -u | wc -l)
[ "$distinct" -eq 8 ] && pass "8 seeds, 8 different ships" || fail "only $distinct distinct outputs of 8 seeds"

"$NURNIE" run plates "$FRAMES/plate.json" -o "$WORK/cell4.obj" --seed 11 --set cell=4 -q
"$NURNIE" run plates "$FRAMES/plate.json" -o "$WORK/cell8.obj" --seed 11 -q
n4=$(grep -c '^f ' "$WORK/cell4.obj"); n8=$(grep -c '^f ' "$WORK/cell8.obj")
[ "$n4" -gt "$n8" ] && pass "--set cell=4 gives more faces ($n4 > $n8)" || fail "--set cell=4 did not change the grid ($n4 vs $n8)"
"$NURNIE" run plates "$FRAMES/plate.json" -o "$WORK/list.obj" --set height=1,2 -q || fail "--set of a list"

expect_exit 2 "typo in --set" -- "$NURNIE" run plates "$FRAMES/plate.json" -o "$WORK/x.obj" --set cel=4 &&
  stderr_has "unknown parameter 'cel'" "typo in --set" && stderr_has "did you mean 'cell'?" "typo suggestion" && pass "--set typo suggests 'cell'"
expect_exit 2 "wrong kind in --set" -- "$NURNIE" run plates "$FRAMES/plate.json" -o "$WORK/x.obj" --set cell=big &&
  stderr_has "'big' is not a number" "--set kind" && pass "--set of the wrong kind"
expect_exit 2 "short list in --set" -- "$NURNIE" run plates "$FRAMES/plate.json" -o "$WORK/x.obj" --set height=1 &&
  stderr_has "list of 2 numbers" "--set list length" && pass "--set list of the wrong length"
expect_exit 2 "malformed --set" -- "$NURNIE" run plates "$FRAMES/plate.json" -o "$WORK/x.obj" --set cell &&
  stderr_has "KEY=VALUE" "--set form" && pass "--set without ="

# A frame's params are checked the same way, naming the node.
cat > "$WORK/badparam.json" <<'JSON'
{ "nurnie_frame": 1, "nodes": [
  { "name": "hull", "origin": [0,0,0], "u": [1,0,0], "v": [0,0,-1], "size": [10,10], "params": { "cel": 4 } } ] }
JSON
expect_exit 2 "frame param typo" -- "$NURNIE" run plates "$WORK/badparam.json" -o "$WORK/x.obj" &&
  stderr_has "node 0 'hull': unknown parameter 'cel' (did you mean 'cell'?)" "frame param" && pass "frame param typo names the node"
cat > "$WORK/badkind.json" <<'JSON'
{ "nurnie_frame": 1, "nodes": [
  { "name": "hull", "origin": [0,0,0], "u": [1,0,0], "v": [0,0,-1], "size": [10,10], "params": { "cell": "big" } } ] }
JSON
expect_exit 2 "frame param kind" -- "$NURNIE" run plates "$WORK/badkind.json" -o "$WORK/x.obj" &&
  stderr_has "params.cell: must be a number, got a string" "frame param kind" && pass "frame param of the wrong kind"
[ -e "$WORK/x.obj" ] && fail "a failed run wrote x.obj"
finish
