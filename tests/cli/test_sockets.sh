# Sockets: where a style says (engine parts, window panels, `hardpoint`
# nodes), a glb gets empty nodes socket_KIND_N with extras {kind, size,
# direction}, and --stats-json lists the same sockets at the same places
# (tests/tools/sockets.py holds one against the other), with --compress and
# --instances too; the same bytes whatever --threads; a frame without such
# nodes has none; OBJ and ply carry none.
. "$(dirname "$0")/lib.sh"
SOCKETS="$NN_TESTS/tools/sockets.py"

# check NAME GLB JSON: the tool's line, or a failure.
check() {
  if python3 "$SOCKETS" "$2" "$3" >"$WORK/s" 2>&1; then pass "$1: $(cat "$WORK/s")"
  else fail "$1: $(cat "$WORK/s")"; fi
}

"$NURNIE" run imperial "$FRAMES/destroyer.json" --seed 4 -o "$WORK/d.glb" --stats-json "$WORK/d.json" -q ||
  fail "destroyer: run"
check "destroyer" "$WORK/d.glb" "$WORK/d.json"
grep -q '"kind": "engine"' "$WORK/d.json" && grep -q '"kind": "window"' "$WORK/d.json" &&
  pass "destroyer: engine and window sockets" || fail "destroyer: no engine or no window sockets"
"$NURNIE" run imperial "$FRAMES/destroyer.json" --seed 4 -o "$WORK/dc.glb" --stats-json "$WORK/dc.json" -q \
  --compress --instances || fail "destroyer: run --compress --instances"
check "destroyer --compress --instances" "$WORK/dc.glb" "$WORK/dc.json"
cmp -s "$WORK/d.json" "$WORK/dc.json" && pass "--compress --instances: the same stats" ||
  fail "--compress --instances changed the stats"

# A hardpoint, and a mirror pair: the partner's socket is the mirror image.
cat > "$WORK/pair.json" <<'JSON'
{ "nurnie_frame": 1, "name": "pair", "symmetry": "x", "nodes": [
  { "name": "left",  "origin": [-20, 0, 0], "u": [0, 0, 1], "v": [1, 0, 0], "size": [16, 12], "tags": ["hardpoint"] },
  { "name": "right", "origin": [8, 0, 0],   "u": [0, 0, 1], "v": [1, 0, 0], "size": [16, 12], "tags": ["hardpoint"] } ] }
JSON

# Levels of detail keep every socket: in one file (--lod) and in each file of
# --lod-files, whose LOD0 is then the plain file's bytes.
"$NURNIE" run imperial "$WORK/pair.json" --seed 2 -o "$WORK/pl.glb" --stats-json "$WORK/pl.json" -q ||
  fail "pair: plain run"
"$NURNIE" run imperial "$WORK/pair.json" --seed 2 -o "$WORK/pl-lod.glb" --lod 2 -q || fail "pair: --lod 2"
"$NURNIE" run imperial "$WORK/pair.json" --seed 2 -o "$WORK/lf.glb" --lod 2 --lod-files -q || fail "pair: --lod-files"
check "--lod 2" "$WORK/pl-lod.glb" "$WORK/pl.json"
for k in 0 1 2; do check "--lod-files, level $k" "$WORK/lf_LOD$k.glb" "$WORK/pl.json"; done
cmp -s "$WORK/pl.glb" "$WORK/lf_LOD0.glb" && pass "--lod-files: LOD0 is the plain file, sockets included" ||
  fail "--lod-files: LOD0 differs from the plain file"
"$NURNIE" run imperial "$WORK/pair.json" --seed 2 -o "$WORK/p1.glb" --stats-json "$WORK/p1.json" --threads 1 -q ||
  fail "pair: run"
"$NURNIE" run imperial "$WORK/pair.json" --seed 2 -o "$WORK/p4.glb" --stats-json "$WORK/p4.json" --threads 4 -q ||
  fail "pair: run on 4 threads"
check "hardpoint pair" "$WORK/p1.glb" "$WORK/p1.json"
cmp -s "$WORK/p1.glb" "$WORK/p4.glb" && cmp -s "$WORK/p1.json" "$WORK/p4.json" &&
  pass "hardpoint pair: same bytes on 1 and 4 threads" || fail "hardpoint pair: bytes differ between --threads 1 and 4"
python3 - "$WORK/p1.json" <<'PY' && pass "hardpoint pair: two hardpoints, mirror images across x = 0" || fail "hardpoint pair: $(cat "$WORK/err")"
import json, sys
s = json.load(open(sys.argv[1]))["sockets"]
h = [x for x in s if x["kind"] == "hardpoint"]
ok = len(h) == 2 and abs(h[0]["position"][0] + h[1]["position"][0]) < 1e-4 and \
    abs(h[0]["position"][1] - h[1]["position"][1]) < 1e-4 and abs(h[0]["position"][2] - h[1]["position"][2]) < 1e-4
sys.exit(0 if ok else 1)
PY
if command -v node >/dev/null 2>&1 && [ -d "$NN_TESTS/tools/node_modules/gltf-validator" ]; then
  for f in d dc p1; do
    node "$NN_TESTS/tools/gltf_validate.js" "$WORK/$f.glb" >"$WORK/valid" 2>&1 && grep -q '^errors=0 warnings=0 ' "$WORK/valid" &&
      pass "gltf-validator $f.glb: $(head -1 "$WORK/valid")" || fail "gltf-validator $f.glb: $(head -5 "$WORK/valid")"
  done
fi

# No tagged node, no socket: the plate has none, in the glb or the stats.
"$NURNIE" run imperial "$FRAMES/plate.json" --seed 2 -o "$WORK/plate.glb" --stats-json "$WORK/plate.json" -q ||
  fail "plate: run"
check "plate" "$WORK/plate.glb" "$WORK/plate.json"
grep -q '"sockets": \[\]' "$WORK/plate.json" && pass "plate: no sockets" || fail "plate: sockets where none was asked for"

# A style's own: mesh:socket from a phase, and its refusal of a bad kind.
cat > "$WORK/style.lua" <<'LUA'
local pipeline = require "nurnie.pipeline"
local function mark(ctx)
  for _, side in ipairs(ctx.sides) do side.mesh:socket("light", 1, 2, 0.5, { size = 0.25, dir = { 1, 0, 0 } }) end
end
return { name = "marked", packs = { "core" }, params = pipeline.with {},
  phases = pipeline.insert(pipeline.default, "emit", mark) }
LUA
"$NURNIE" run "$WORK/style.lua" "$FRAMES/plate.json" --seed 2 -o "$WORK/own.glb" --stats-json "$WORK/own.json" -q ||
  fail "a style's own socket: run"
check "a style's own socket" "$WORK/own.glb" "$WORK/own.json"
grep -q '"name": "socket_light_0", "kind": "light"' "$WORK/own.json" && grep -q '"size": 0.25' "$WORK/own.json" &&
  pass "a style's own socket: socket_light_0, size 0.25" || fail "a style's own socket: $(grep -o '"sockets".*' "$WORK/own.json")"
sed 's/"light"/"no such"/' "$WORK/style.lua" > "$WORK/bad.lua"
expect_exit 2 "a bad socket kind" -- "$NURNIE" run "$WORK/bad.lua" "$FRAMES/plate.json" -o "$WORK/bad.glb" &&
  stderr_has "mesh:socket: a kind is 1 to 31" "a bad socket kind" && pass "a bad socket kind: exit 2, named"
[ -e "$WORK/bad.glb" ] && fail "a bad socket kind left a file"
finish
