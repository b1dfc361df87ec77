# Nurnie kinds from a pack (issue 16): tests/data/packs/antenna registers an
# "antenna" kind in Lua alone — a mast with a dish, drawn from the engine's
# primitives — with a rule that makes antennas and a style, antenna.relay,
# that fills sub-panels with them. The antennas are in the output, the pack
# checks clean, and a broken registration (no emit, a name taken, a bad
# field) is refused: `nurnie check` names the pack file, a run stops with one
# line naming the pack, exit 2 both.
. "$(dirname "$0")/lib.sh"
PACKS="$NN_TESTS/data/packs"
unset NURNIE_PATH

# The pack checks clean: its kind drawn on test shapes, its rule (which makes
# antennas) tried, its style run on the test frame.
"$NURNIE" check antenna --pack "$PACKS" > "$WORK/out" 2>&1 && [ "$(tail -n 1 "$WORK/out")" = "antenna: ok" ] &&
  ! grep -q "^warning" "$WORK/out" && pass "nurnie check antenna: ok" || fail "check antenna: $(cat "$WORK/out")"

# A run of the pack's style: the antennas' primitives are in the output, in
# the kind's own material (four each: foot, mast, dish, feed), and some stand
# where the rule put them.
mkdir -p "$WORK/relay" "$WORK/again"
"$NURNIE" run antenna.relay "$FRAMES/plate.json" --pack "$PACKS" -o "$WORK/relay/ship.obj" -q \
  --stats-json "$WORK/relay.json" || fail "run antenna.relay"
n=$(sed -n 's/.*"antenna": \([0-9]*\).*/\1/p' "$WORK/relay.json")
[ "${n:-0}" -gt 0 ] && [ $((n % 4)) -eq 0 ] && pass "antenna.relay draws $((n / 4)) antennas ($n primitives)" ||
  fail "antenna primitives: ${n:-none}: $(cat "$WORK/relay.json")"
grep -q '"antenna.rooftop": [1-9]' "$WORK/relay.json" && pass "the pack's rule makes antennas on cuboids" ||
  fail "antenna.rooftop never applied: $(cat "$WORK/relay.json")"
grep -q "^newmtl antenna$" "$WORK/relay/ship.mtl" && grep -q "^usemtl antenna$" "$WORK/relay/ship.obj" &&
  pass "the antennas are drawn in the material 'antenna'" || fail "no material antenna in the OBJ"
"$OBJCHECK" "$WORK/relay/ship.obj" > "$WORK/check" 2>&1 && pass "the antennas' mesh faces outward" ||
  fail "objcheck: $(head -3 "$WORK/check")"
"$NURNIE" run antenna.relay "$FRAMES/plate.json" --pack "$PACKS" -o "$WORK/again/ship.obj" -q &&
  cmp -s "$WORK/relay/ship.obj" "$WORK/again/ship.obj" && pass "the same seed, the same antennas" ||
  fail "two runs of antenna.relay differ"

# docs/styles.md shows the kind as the pack has it (below its header comment).
awk '/^-- antenna\/antenna.lua$/ {on = 1; next} on && /^```$/ {exit} on' "$NN_SRC/docs/styles.md" > "$WORK/doc.lua"
sed -n '/^local shape/,$p' "$PACKS/antenna/antenna.lua" | cmp -s - "$WORK/doc.lua" &&
  pass "docs/styles.md shows the antenna kind as the pack has it" || fail "docs/styles.md's antenna.lua differs from the pack's"

# docs/styles.md's table of the built-in kinds is the registry's.
cat > "$WORK/rows.lua" <<'EOF'
local kinds = require "nurnie.kinds"
local function cell(text) return text == "" and " |" or " " .. text .. " |" end
local function yes(v) return cell(v and "yes" or "") end
for _, row in ipairs(kinds.list) do
  local fields = {}
  for f in pairs(row.fields or {}) do fields[#fields + 1] = "`" .. f .. "`" end
  table.sort(fields)
  print("|" .. cell("`" .. row.name .. "`") .. yes(row.shape) .. yes(row.rewritten) .. yes(row.fill) .. yes(row.round)
    .. cell(table.concat(fields, ", ")) .. cell(row.material and "`" .. row.material .. "`" or "") .. yes(row.hull)
    .. yes(row.covers_edges))
end
EOF
"$NURNIE" test "$WORK/rows.lua" > "$WORK/rows" || fail "rows.lua: $(cat "$WORK/rows")"
sed -i '$d' "$WORK/rows" # its "ok" line
sed -n '/^| kind | shape | rewritten |/,/^$/p' "$NN_SRC/docs/styles.md" | sed '1,2d; /^$/d' > "$WORK/doc_rows"
[ -s "$WORK/rows" ] && cmp -s "$WORK/rows" "$WORK/doc_rows" &&
  pass "docs/styles.md lists the built-in kinds as the registry has them" ||
  fail "docs/styles.md's table of kinds differs from the registry: $(diff "$WORK/rows" "$WORK/doc_rows")"

# The kind joins with its pack: a style that does not list it cannot fill with it.
expect_exit 2 "antenna without its pack" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/x.obj" \
  --set fill_primitives=antenna && stderr_has "fill_primitives: 'antenna' is not one of cylinder, cone, pyramid" \
  "antenna without its pack" && pass "without its pack, antenna is no kind to fill with"

# Broken registrations, one pack each: `nurnie check` names the pack file, a
# run of a style that lists the pack stops with one line naming the pack.
DRAW='local function draw(mesh, s, base, height) mesh:cuboid(s.rect, height, { base = base }) end'
broken() { # NAME MESSAGE KINDS: a pack whose manifest lists KINDS; MESSAGE is what both must say
  name=$1; msg=$2
  mkdir -p "$WORK/packs/$name"
  printf '%s\nreturn { name = "%s", version = "0.1.0", description = "a broken kind", kinds = { %s } }\n' \
    "$DRAW" "$name" "$3" > "$WORK/packs/$name/pack.lua"
  printf 'local p = require "nurnie.pipeline"\nreturn { packs = { "%s" }, params = p.with {}, phases = p.default }\n' \
    "$name" > "$WORK/uses_$name.lua"
  expect_exit 2 "check $name" -- "$NURNIE" check "$WORK/packs/$name" &&
    grep -qF -- "$WORK/packs/$name/pack.lua: $msg" "$WORK/out" &&
    pass "check $name: $msg" || fail "check $name: wanted '$msg': $(cat "$WORK/out" "$WORK/err")"
  expect_exit 2 "run $name" -- "$NURNIE" run "$WORK/uses_$name.lua" "$FRAMES/plate.json" -o "$WORK/x.obj" \
    --pack "$WORK/packs" && [ "$(wc -l < "$WORK/err")" -eq 1 ] && stderr_has "pack '$name': $msg" "run $name" &&
    pass "run $name: one line, naming the pack" || fail "run $name: $(cat "$WORK/err")"
  [ -e "$WORK/x.obj" ] && fail "run $name wrote x.obj"
}
broken noemit "kind 'mast': emit: must be a function(mesh, s, base, height, ctx)" '{ name = "mast", shape = true }'
broken twice "two kinds are named 'mast'" '{ name = "mast", emit = draw }, { name = "mast", emit = draw }'
broken builtin "kind 'cuboid': the name is taken by a built-in kind" '{ name = "cuboid", emit = draw }'
broken badfield "kind 'mast': hull: must be true or false, got a number" '{ name = "mast", emit = draw, hull = 1 }'
broken typo "kind 'mast': unknown key 'emitt' (did you mean 'emit'?)" '{ name = "mast", emitt = draw }'
broken notshape "kind 'mast': rewritten: only a kind of shape (shape = true) may have it" \
  '{ name = "mast", emit = draw, rewritten = true }'

# Two packs may not both register a kind of one name.
mkdir -p "$WORK/packs/antenna2"
sed 's/name = "antenna",/name = "antenna2",/; s/antenna\.antenna/antenna2.antenna/; s/ rules = .*//; s/ styles = .*//' \
  "$PACKS/antenna/pack.lua" > "$WORK/packs/antenna2/pack.lua"
cp "$PACKS/antenna/antenna.lua" "$WORK/packs/antenna2/antenna.lua"
printf 'local p = require "nurnie.pipeline"\nreturn { packs = { "antenna", "antenna2" }, params = p.with {}, phases = p.default }\n' \
  > "$WORK/both.lua"
expect_exit 2 "two packs with an antenna" -- "$NURNIE" run "$WORK/both.lua" "$FRAMES/plate.json" -o "$WORK/x.obj" \
  --pack "$PACKS" --pack "$WORK/packs" &&
  stderr_has "pack 'antenna2': kind 'antenna': the name is taken by pack 'antenna'" "two packs with an antenna" &&
  pass "a kind's name taken by another pack is refused"
finish
