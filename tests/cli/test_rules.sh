# Secondary geometry (paper §3.4): rule packs found on the search path, rules
# counted in the statistics, the depth limit, failing rules named, connectors.
. "$(dirname "$0")/lib.sh"
PACKS="$NN_TESTS/data/packs"
STYLES="$NN_TESTS/data/styles"

# The built-in core rules at work on the imperial style.
"$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/i.obj" -q --stats-json "$WORK/i.json" || fail "imperial run"
for rule in stepped grille row rim cap subdivide tiered; do
  grep -q "\"core.$rule\": [1-9]" "$WORK/i.json" || fail "core.$rule never applied on the plate"
done
grep -q '"connector": [1-9]' "$WORK/i.json" && pass "core rules and connectors at work" || fail "no connectors"
"$OBJCHECK" "$WORK/i.obj" > "$WORK/check" 2>&1 && pass "rules' output faces outward" || fail "objcheck: $(head -3 "$WORK/check")"

# A pack from --pack, and the same from NURNIE_PATH.
"$NURNIE" run "$STYLES/uses_pack.lua" "$FRAMES/plate.json" -o "$WORK/p.obj" -q --pack "$PACKS" --stats-json "$WORK/p.json" ||
  fail "--pack run: $(cat "$WORK/err" 2>/dev/null)"
grep -q '"testpack.halve": [1-9]' "$WORK/p.json" && pass "a pack found through --pack" || fail "testpack not applied"
NURNIE_PATH="/nonexistent:$PACKS" "$NURNIE" run "$STYLES/uses_pack.lua" "$FRAMES/plate.json" -o "$WORK/q.obj" -q \
  --stats-json "$WORK/q.json" || fail "NURNIE_PATH run"
cmp -s "$WORK/p.json" "$WORK/q.json" && pass "the same pack through NURNIE_PATH" || fail "NURNIE_PATH gave something else"

# The depth limit: halving always applies, so rule_depth bounds the pieces.
for depth in 0 1 2 3; do
  "$NURNIE" run "$STYLES/uses_pack.lua" "$FRAMES/plate.json" -o "$WORK/d.obj" -q --pack "$PACKS" \
    --set rule_depth=$depth --stats-json "$WORK/d$depth.json" || fail "depth $depth"
done
c0=$(sed -n 's/.*"cuboid": \([0-9]*\).*/\1/p' "$WORK/d0.json"); c3=$(sed -n 's/.*"cuboid": \([0-9]*\).*/\1/p' "$WORK/d3.json")
h3=$(sed -n 's/.*"testpack.halve": \([0-9]*\).*/\1/p' "$WORK/d3.json")
[ "$c3" -eq $((c0 * 8)) ] && [ "$h3" -eq $((c0 * 7)) ] && pass "rule_depth=3 turns each cuboid into 8, by 7 applications" ||
  fail "depth limit: $c0 cuboids at depth 0, $c3 at depth 3, $h3 applications"

# Failing rules and packs: named, exit 2, nothing written.
expect_exit 2 "failing rule" -- "$NURNIE" run "$STYLES/uses_broken.lua" "$FRAMES/plate.json" -o "$WORK/x.obj" --pack "$PACKS" &&
  stderr_has "rule broken.boom failed" "failing rule" && stderr_has "pack.lua:3" "failing rule traceback" && pass "a failing rule names its pack, its name and where"
expect_exit 2 "bad manifest" -- "$NURNIE" run "$STYLES/uses_badmanifest.lua" "$FRAMES/plate.json" -o "$WORK/x.obj" --pack "$PACKS" &&
  stderr_has "pack 'badmanifest': description" "bad manifest" && pass "a bad pack manifest"
expect_exit 2 "missing pack" -- "$NURNIE" run "$STYLES/uses_missing.lua" "$FRAMES/plate.json" -o "$WORK/x.obj" &&
  stderr_has "pack 'nosuchpack'" "missing pack" && pass "a missing pack"
expect_exit 2 "missing --pack folder" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/x.obj" --pack "$WORK/nope" &&
  stderr_has "no such folder" "--pack folder" && pass "a missing --pack folder"
[ -e "$WORK/x.obj" ] && fail "a failed run wrote x.obj"
finish
