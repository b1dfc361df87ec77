# Same inputs and seed give the same bytes in separate processes; seeds and
# --set change the output; parameter mistakes are named with a suggestion.
. "$(dirname "$0")/lib.sh"

# Each run is checked and writes to a folder of its own (the same file name
# in each: the OBJ names its MTL), so that no comparison can be of a file an
# earlier run left.
# run_to NAME ARGS...: a run of plates into $WORK/NAME/ship.obj.
# lint: self-reporting
run_to() {
  _dir="$WORK/$1"; shift
  mkdir "$_dir" || { fail "$_dir exists already"; return 1; }
  "$NURNIE" run plates "$@" -o "$_dir/ship.obj" -q 2>"$WORK/run.err" && [ -s "$_dir/ship.obj" ] && return 0
  fail "run plates $*: $(head -c 300 "$WORK/run.err")"
  return 1
}
for frame in plate trench cube; do
  run_to "$frame-a" "$FRAMES/$frame.json" --seed 11 && run_to "$frame-b" "$FRAMES/$frame.json" --seed 11 && {
    cmp -s "$WORK/$frame-a/ship.obj" "$WORK/$frame-b/ship.obj" && cmp -s "$WORK/$frame-a/ship.mtl" "$WORK/$frame-b/ship.mtl" &&
      pass "$frame: seed 11 twice, identical" || fail "$frame: same seed differs"
  }
  run_to "$frame-c" "$FRAMES/$frame.json" --seed 12 && {
    cmp -s "$WORK/$frame-a/ship.obj" "$WORK/$frame-c/ship.obj" && fail "$frame: seeds 11 and 12 gave the same output" ||
      pass "$frame: seeds differ"
  }
done

# Many seeds: every run succeeds, and no two of them agree.
for seed in 1 2 3 4 5 6 7 8; do run_to "s$seed" "$FRAMES/trench.json" --seed "$seed"; done
distinct=$(for s in 1 2 3 4 5 6 7 8; do md5sum < "$WORK/s$s/ship.obj"; done | sort -u | wc -l)
[ "$distinct" -eq 8 ] && pass "8 seeds, 8 different ships" || fail "only $distinct distinct outputs of 8 seeds"

run_to cell4 "$FRAMES/plate.json" --seed 11 --set cell=4 && run_to cell8 "$FRAMES/plate.json" --seed 11 && {
  n4=$(grep -c '^f ' "$WORK/cell4/ship.obj"); n8=$(grep -c '^f ' "$WORK/cell8/ship.obj")
  [ "$n4" -gt "$n8" ] && pass "--set cell=4 gives more faces ($n4 > $n8)" || fail "--set cell=4 did not change the grid ($n4 vs $n8)"
}
# A list: the primitives' heights. The tallest top is the plate's depth (0.2)
# plus a height from the range, so it moves with the range.
top() { awk '/^v / && (m == "" || $3 > m) { m = $3 } END { print m + 0 }' "$WORK/$1/ship.obj"; }
within() { awk -v x="$1" -v lo="$2" -v hi="$3" 'BEGIN { exit !(x >= lo && x <= hi) }'; }
run_to h12 "$FRAMES/plate.json" --seed 11 --set height=1,2 && run_to h34 "$FRAMES/plate.json" --seed 11 --set height=3,4 && {
  cmp -s "$WORK/h12/ship.obj" "$WORK/cell8/ship.obj" && fail "--set height=1,2 gave the default ship"
  within "$(top h12)" 1.2 2.2 && within "$(top h34)" 3.2 4.2 &&
    pass "--set height=1,2 and 3,4: the tallest tops $(top h12) and $(top h34)" ||
    fail "--set height: the tallest tops are $(top h12) for 1,2 and $(top h34) for 3,4"
}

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
