# Output formats: obj, glb and ply by extension or --format, the same mesh in
# each (counts held against the OBJ's), UVs on every face, the Khronos glTF
# validator (installed by `make deps`), and refusals that write nothing.
. "$(dirname "$0")/lib.sh"

# The glb's JSON chunk: its length is the little-endian word at byte 12.
glb_json() {
  _len=$(od -An -tu4 -j12 -N4 "$1" | tr -d ' ')
  dd if="$1" bs=1 skip=20 count="$_len" 2>/dev/null
}
# Sums of "count" over the accessors of one componentType (5125: indices).
glb_sum() {
  glb_json "$1" | grep -o "\"componentType\":$2,\"count\":[0-9]*" | awk -F: '{ s += $3 } END { print s + 0 }'
}
# Vertices: the POSITION accessors, the only ones with a min.
glb_vertices() {
  glb_json "$1" | grep -o '"count":[0-9]*,"type":"VEC3","min"' | awk -F'[:,]' '{ s += $2 } END { print s + 0 }'
}
ply_count() { head -c 4096 "$1" | grep -a "^element $2 " | awk '{ print $3 }'; }
# Corners and triangles of the OBJ's faces.
obj_corners() { awk '/^f / { s += NF - 1 } END { print s + 0 }' "$1"; }
obj_tris() { awk '/^f / { s += NF - 3 } END { print s + 0 }' "$1"; }

for seed in 1 5 9; do
  d="$WORK/s$seed"
  mkdir -p "$d"
  for ext in obj glb ply; do
    "$NURNIE" run imperial "$FRAMES/plate.json" --seed "$seed" -o "$d/x.$ext" -q || fail "seed $seed: run -o x.$ext"
  done
  tris=$(obj_tris "$d/x.obj"); corners=$(obj_corners "$d/x.obj")
  faces=$(grep -c '^f ' "$d/x.obj"); vts=$(grep -c '^vt ' "$d/x.obj")
  [ "$tris" -gt 0 ] || fail "seed $seed: no triangles in the OBJ"
  gt=$(($(glb_sum "$d/x.glb" 5125) / 3)); gv=$(glb_vertices "$d/x.glb")
  [ "$gt" -eq "$tris" ] && [ "$gv" -eq "$corners" ] &&
    pass "seed $seed: glb has the OBJ's $tris triangles, a vertex per face corner ($gv)" ||
    fail "seed $seed: glb $gt triangles / $gv vertices, OBJ $tris / $corners"
  pf=$(ply_count "$d/x.ply" face); pv=$(ply_count "$d/x.ply" vertex)
  [ "$pf" = "$faces" ] && [ "$pv" = "$vts" ] &&
    pass "seed $seed: ply has the OBJ's $faces faces and a vertex per vt ($pv)" ||
    fail "seed $seed: ply $pf faces / $pv vertices, OBJ $faces / $vts"
  # Every face corner has a finite UV, read back by tinyobjloader.
  "$OBJCHECK" "$d/x.obj" --require-uvs >"$WORK/check" 2>&1 && pass "seed $seed: objcheck with UVs: $(head -1 "$WORK/check")" ||
    fail "seed $seed: objcheck: $(head -5 "$WORK/check")"
  [ -e "$d/x.mtl" ] || fail "seed $seed: no MTL beside the OBJ"
  ls -A "$d" | grep -q '^\.' && fail "seed $seed: temporaries left: $(ls -A "$d")"
done

# The same run gives the same bytes, in every format.
for ext in glb ply; do
  "$NURNIE" run imperial "$FRAMES/plate.json" --seed 5 -o "$WORK/again.$ext" -q
  cmp -s "$WORK/again.$ext" "$WORK/s5/x.$ext" && pass "$ext: same seed, same bytes" || fail "$ext differs between runs"
done

# --format without -o: the frame's name with that extension; with -o agreeing.
( cd "$WORK" && "$NURNIE" run imperial "$FRAMES/plate.json" --seed 5 --format glb -q ) || fail "--format glb"
cmp -s "$WORK/plate.glb" "$WORK/s5/x.glb" && pass "--format glb writes plate.glb" || fail "--format glb: no plate.glb like x.glb"
[ -e "$WORK/plate.obj" ] && fail "--format glb also wrote an OBJ"
( cd "$WORK" && "$NURNIE" run imperial "$FRAMES/plate.json" --seed 5 --format=ply -o same.ply -q ) &&
  cmp -s "$WORK/same.ply" "$WORK/s5/x.ply" && pass "--format=ply with -o .ply" || fail "--format ply -o same.ply"

# Mirror pairs in glb and ply: a small pair across x.
cat > "$WORK/pair.json" <<'EOF'
{ "nurnie_frame": 1, "name": "pair", "symmetry": "x", "nodes": [
  { "name": "left",  "origin": [-20, 0, 0], "u": [0, 0, 1], "v": [1, 0, 0], "size": [16, 12] },
  { "name": "right", "origin": [8, 0, 0],   "u": [0, 0, 1], "v": [1, 0, 0], "size": [16, 12] } ] }
EOF
for ext in obj glb ply; do
  "$NURNIE" run imperial "$WORK/pair.json" --seed 2 -o "$WORK/pair.$ext" -q || fail "pair: run -o pair.$ext"
done
[ "$(($(glb_sum "$WORK/pair.glb" 5125) / 3))" -eq "$(obj_tris "$WORK/pair.obj")" ] &&
  [ "$(ply_count "$WORK/pair.ply" face)" -eq "$(grep -c '^f ' "$WORK/pair.obj")" ] &&
  pass "mirror pair: glb and ply counts match the OBJ" || fail "mirror pair: counts differ from the OBJ"
"$OBJCHECK" "$WORK/pair.obj" --require-uvs >"$WORK/check" 2>&1 && pass "mirror pair: UVs on every face" ||
  fail "mirror pair: objcheck: $(head -5 "$WORK/check")"

# The Khronos validator, pinned in tests/tools/package.json and installed there
# by `make deps`: without it this is a failure, not a skip. (It does not know
# EXT_mesh_gpu_instancing, so of an --instances file it checks all but the
# instances' transforms.)
validate() {
  node "$NN_TESTS/tools/gltf_validate.js" "$1" >"$WORK/valid" 2>&1
}
"$NURNIE" run imperial "$WORK/pair.json" --seed 2 -o "$WORK/pair-inst.glb" --instances -q || fail "pair --instances"
if command -v node >/dev/null 2>&1 && { validate "$WORK/pair.glb"; [ $? -ne 3 ]; }; then
  for f in "$WORK/pair.glb" "$WORK/s1/x.glb" "$WORK/s9/x.glb" "$WORK/pair-inst.glb"; do
    if validate "$f"; then pass "gltf-validator $(basename "$(dirname "$f")")/$(basename "$f"): $(head -1 "$WORK/valid")"
    else fail "gltf-validator $f: $(head -5 "$WORK/valid")"; fi
  done
  # An index past the vertices (the last bytes are the last primitive's last
  # index) must be an error, or the validator is passing anything.
  cp "$WORK/pair.glb" "$WORK/bad.glb"
  printf '\377\377\377\377' | dd of="$WORK/bad.glb" bs=1 seek=$(($(stat -c %s "$WORK/bad.glb") - 4)) conv=notrunc 2>/dev/null
  validate "$WORK/bad.glb"
  [ $? -eq 1 ] && grep -q '^error ACCESSOR_INDEX_OOB' "$WORK/valid" && pass "gltf-validator finds a corrupt index" ||
    fail "gltf-validator on a corrupt index: $(head -3 "$WORK/valid")"
else
  fail "gltf-validator cannot run: $(head -2 "$WORK/valid" 2>/dev/null || echo 'no node (run make deps)')"
fi

# --preview renders from what was written, whatever the format.
for ext in glb ply; do
  "$NURNIE" run imperial "$WORK/pair.json" --seed 2 -o "$WORK/pv.$ext" -q --preview "$WORK/pv-$ext.png" &&
    [ -s "$WORK/pv-$ext.png" ] && head -c 8 "$WORK/pv-$ext.png" | od -An -c | grep -q 'P   N   G' &&
    pass "$ext --preview renders" || fail "$ext --preview"
done

# --instances: each solid kept once as a shape and placed, for ships too big
# for plain meshes. The same run, far fewer bytes; the preview (read back and
# expanded) works; the extension is required, so no viewer draws it half.
"$NURNIE" run imperial "$FRAMES/destroyer.json" --seed 4 -o "$WORK/inst.glb" --instances \
  --preview "$WORK/inst.png" 2>"$WORK/inst.err" || fail "--instances run: $(cat "$WORK/inst.err")"
"$NURNIE" run imperial "$FRAMES/destroyer.json" --seed 4 -o "$WORK/flat.glb" 2>"$WORK/flat.err" || fail "plain glb run"
isz=$(stat -c %s "$WORK/inst.glb"); fsz=$(stat -c %s "$WORK/flat.glb")
[ $((isz * 8)) -lt "$fsz" ] && pass "--instances: $isz bytes against $fsz" || fail "--instances: $isz bytes against $fsz"
[ "$(grep 'wrote .*glb' "$WORK/inst.err" | sed 's/.*glb//')" = "$(grep 'wrote .*glb' "$WORK/flat.err" | sed 's/.*glb//')" ] &&
  pass "--instances: the same objects, vertices and faces reported" || fail "--instances: counts differ"
glb_json "$WORK/inst.glb" | grep -q '"extensionsRequired":\["EXT_mesh_gpu_instancing"\]' &&
  pass "--instances: EXT_mesh_gpu_instancing required" || fail "--instances: the extension is not required"
head -c 8 "$WORK/inst.png" | od -An -c | grep -q 'P   N   G' && pass "--instances: --preview renders" ||
  fail "--instances: no preview"

expect_exit 0 "--help" -- "$NURNIE" --help && grep -qF -- "--format obj|glb|ply" "$WORK/out" &&
  pass "--help names --format" || fail "--help does not name --format obj|glb|ply"

# Refusals: exit 2, one line, nothing written.
mkdir -p "$WORK/empty"
expect_exit 2 "bad --format" -- "$NURNIE" run imperial "$FRAMES/plate.json" --format fbx -o "$WORK/empty/x.obj" &&
  stderr_has "--format: 'fbx' is not obj, glb or ply" "bad --format" && [ "$(wc -l < "$WORK/err")" -eq 1 ] &&
  pass "bad --format: exit 2, one line"
( cd "$WORK/empty" && "$NURNIE" run imperial "$FRAMES/plate.json" --format stl ) 2>"$WORK/err"
[ $? -eq 2 ] && [ "$(wc -l < "$WORK/err")" -eq 1 ] && pass "bad --format without -o: exit 2, one line" ||
  fail "bad --format without -o: $(cat "$WORK/err")"
expect_exit 2 "empty --format" -- "$NURNIE" run imperial "$FRAMES/plate.json" --format= -o "$WORK/empty/x.obj" &&
  pass "empty --format: exit 2"
expect_exit 2 "mismatch" -- "$NURNIE" run imperial "$FRAMES/plate.json" --format glb -o "$WORK/empty/x.obj" &&
  stderr_has "x.obj: --format glb writes a .glb file" "mismatch" && pass "--format against the extension: exit 2"
expect_exit 2 "unknown extension" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/empty/x.gltf" &&
  stderr_has ".obj, .glb or .ply" "unknown extension" && pass "an output of no known format: exit 2"
for ext in obj ply; do
  expect_exit 2 "--instances .$ext" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/empty/x.$ext" --instances &&
    stderr_has "x.$ext: only glb output keeps instances" "--instances .$ext" && [ "$(wc -l < "$WORK/err")" -eq 1 ] &&
    pass "--instances with .$ext: exit 2, one line"
done
[ -z "$(ls -A "$WORK/empty")" ] && pass "refused runs wrote nothing" || fail "refused runs left: $(ls -A "$WORK/empty")"

# A glb or ply output may not overwrite an input either.
cp "$FRAMES/plate.json" "$WORK/frame.glb"
expect_exit 2 "clobber" -- "$NURNIE" run imperial "$WORK/frame.glb" -o "$WORK/frame.glb" &&
  stderr_has "refusing to overwrite" "clobber" && cmp -s "$WORK/frame.glb" "$FRAMES/plate.json" &&
  pass "a glb output never overwrites the frame"
# nurnie render reads what nurnie wrote in each format.
for ext in glb ply; do
  "$NURNIE" render "$WORK/pair.$ext" -o "$WORK/pair-$ext.png" --size 160x120 --samples 2 -q &&
    [ -s "$WORK/pair-$ext.png" ] && pass "nurnie render of a .$ext" || fail "nurnie render of a .$ext"
done
finish
