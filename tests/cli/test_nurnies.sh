# The placement half of the paper (§3.2-3.3) end to end: every example frame
# gives an OBJ whose pieces all face outward, statistics that add up, kitbash
# parts from the library and from --kitbash folders, and clear errors for bad
# parts.
. "$(dirname "$0")/lib.sh"

for frame in plate trench cube; do
  "$NURNIE" run imperial "$FRAMES/$frame.json" -o "$WORK/$frame.obj" -q --seed 5 \
    --stats-json "$WORK/$frame-stats.json" --dump-layout "$WORK/$frame-layout.json" || { fail "$frame: run"; continue; }
  # Reading the trench's 376 MB back takes minutes under the sanitizers; the
  # plain build does it.
  if [ "$frame" != trench ] || [ "${NN_SANITIZED:-OFF}" != ON ]; then
    "$OBJCHECK" "$WORK/$frame.obj" > "$WORK/check" 2>&1 && pass "$frame: $(head -1 "$WORK/check")" ||
      fail "$frame: objcheck: $(head -5 "$WORK/check")"
  fi
  for kind in plate cuboid wedge kitbash pattern; do
    grep -q "\"$kind\": [1-9]" "$WORK/$frame-stats.json" || fail "$frame: no $kind in the statistics"
  done
  panels=$(grep -o '"blocked"' "$WORK/$frame-layout.json" | wc -l)
  grep -q "\"panels\": $panels," "$WORK/$frame-stats.json" && pass "$frame: statistics count the $panels sub-panels" ||
    fail "$frame: the statistics do not count $panels sub-panels: $(head -2 "$WORK/$frame-stats.json")"
done
grep -q '"nodes": \[' "$WORK/trench-stats.json" && grep -q '"name": "floor.0.0+x"' "$WORK/trench-stats.json" ||
  fail "statistics lack the nodes"

expect_exit 0 "--stats" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/s.obj" --stats &&
  stderr_has "sub-panels" "--stats" && stderr_has "cuboid" "--stats kinds" && pass "--stats prints a summary"

# A user's own parts: a folder of OBJ files, with or without a manifest.
mkdir -p "$WORK/mine"
cat > "$WORK/mine/crate.obj" <<'OBJ'
v 0 0 0
v 2 0 0
v 2 0 -2
v 0 0 -2
v 0 1 0
v 2 1 0
v 2 1 -2
v 0 1 -2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
OBJ
cat > "$WORK/mine/manifest.json" <<'JSON'
{"nurnie_kitbash": 1, "parts": [
  {"name": "crate", "file": "crate.obj", "tags": ["mine"], "footprint": [2, 2], "height": 1, "tops": []}
]}
JSON
"$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/mine.obj" -q --kitbash "$WORK/mine" --set kitbash_tag=mine \
  --set kitbash_chance=1 --stats-json "$WORK/mine.json" || fail "run with --kitbash"
grep -q '"kitbash": [1-9]' "$WORK/mine.json" && pass "--kitbash parts are placed" || fail "no user parts placed"
"$OBJCHECK" "$WORK/mine.obj" > "$WORK/check" 2>&1 || fail "user parts: objcheck: $(head -3 "$WORK/check")"
# A bare folder: its parts have no tags, so leaving out every tag of the
# library leaves them alone to place; without the folder the same run places
# no part at all, so the parts counted are the folder's.
rm "$WORK/mine/manifest.json"
tags=$(grep -o '"tags": *\[[^]]*\]' "$NN_SRC/kitbash/manifest.json" | sed 's/"tags": *//' | grep -o '"[^"]*"' | tr -d '"' |
  sort -u | paste -sd, -)
[ "$(printf '%s' "$tags" | tr ',' '\n' | wc -l)" -ge 10 ] || fail "only these tags in the library: $tags"
only_mine="--set kitbash_exclude=$tags --set kitbash_chance=1"
# shellcheck disable=SC2086
"$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/bare.obj" -q --kitbash "$WORK/mine" $only_mine \
  --stats-json "$WORK/bare.json" || fail "a bare folder of OBJs"
# shellcheck disable=SC2086
"$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/none.obj" -q $only_mine --stats-json "$WORK/none.json" ||
  fail "the run without the folder"
bare=$(sed -n 's/.*"kitbash": \([0-9]*\).*/\1/p' "$WORK/bare.json")
if [ "${bare:-0}" -gt 0 ] && [ -s "$WORK/none.json" ] && ! grep -q '"kitbash": [1-9]' "$WORK/none.json"; then
  pass "a bare folder's parts are placed: $bare, and none without it"
else
  fail "bare folder: ${bare:-no} parts placed; without it: $(grep -o '"kitbash": [0-9]*' "$WORK/none.json")"
fi
"$OBJCHECK" "$WORK/bare.obj" > "$WORK/check" 2>&1 || fail "bare parts: objcheck: $(head -3 "$WORK/check")"

# Bad parts: the message names the file, exit 2, nothing written.
printf 'v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n' > "$WORK/mine/bad.obj"
expect_exit 2 "non-finite part" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/x.obj" --kitbash "$WORK/mine" &&
  stderr_has "bad.obj" "non-finite part" && pass "a non-finite part is named"
: > "$WORK/mine/bad.obj"
expect_exit 2 "empty part" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/x.obj" --kitbash "$WORK/mine" &&
  stderr_has "bad.obj" "empty part" && pass "an empty part is named"
expect_exit 2 "missing folder" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/x.obj" --kitbash "$WORK/nope" &&
  stderr_has "no such folder" "missing kitbash folder" && pass "a missing --kitbash folder"
[ -e "$WORK/x.obj" ] && fail "a failed run wrote x.obj"
finish
