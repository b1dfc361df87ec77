# Output formats: obj, glb and ply by extension or --format, the same mesh in
# each (counts read back from each file and held against the OBJ's), UVs on
# every face, the Khronos glTF validator (installed by `make deps`), and
# refusals that write nothing.
. "$(dirname "$0")/lib.sh"
: "${READBACK:?}"

# The glb's JSON chunk: its length is the little-endian word at byte 12.
glb_json() {
  _len=$(od -An -tu4 -j12 -N4 "$1" | tr -d ' ')
  dd if="$1" bs=1 skip=20 count="$_len" 2>/dev/null
}
# count KIND FILE WHAT: one count nn_readback reads from a glb or ply (what
# the writer emitted: a glb's scene walked, instances expanded, every index
# checked; a ply's faces walked to its end), or "unreadable". Each file is
# read once (some are hundreds of MB) into $WORK/rb-NAME, again only when it
# changes (its time and size, the first line there).
count() {
  _rb="$WORK/rb-$(printf '%s' "$2" | tr / _)"
  _sig=$(stat -c '%y %s' "$2" 2>/dev/null)
  if [ ! -f "$_rb" ] || [ "$(head -n 1 "$_rb")" != "$_sig" ]; then
    { echo "$_sig"; "$READBACK" "$1" "$2" 2>&1 || echo unreadable; } > "$_rb"
  fi
  if grep -q unreadable "$_rb"; then echo unreadable; return; fi
  sed 1d "$_rb" | awk -v w="$3" '{ for (i = 1; i < NF; i++) if ($i == w) print $(i + 1) }'
}
# Corners and triangles of the OBJ's faces.
obj_corners() { awk '/^f / { s += NF - 1 } END { print s + 0 }' "$1"; }
obj_tris() { awk '/^f / { s += NF - 3 } END { print s + 0 }' "$1"; }

# Under the sanitizers one seed: the writers' paths are the same at each, and
# the plain build holds the three formats against each other on all three.
SEEDS="1 5 9" VALIDATE="$WORK/s1/x.glb $WORK/s9/x.glb"
[ "${NN_SANITIZED:-OFF}" = ON ] && SEEDS=5 VALIDATE="$WORK/s5/x.glb"
for seed in $SEEDS; do
  d="$WORK/s$seed"
  mkdir -p "$d"
  for ext in obj glb ply; do
    "$NURNIE" run imperial "$FRAMES/plate.json" --seed "$seed" -o "$d/x.$ext" -q || fail "seed $seed: run -o x.$ext"
  done
  tris=$(obj_tris "$d/x.obj"); corners=$(obj_corners "$d/x.obj")
  faces=$(grep -c '^f ' "$d/x.obj"); vts=$(grep -c '^vt ' "$d/x.obj")
  [ "$tris" -gt 0 ] || fail "seed $seed: no triangles in the OBJ"
  gt=$(count glb "$d/x.glb" triangles); gv=$(count glb "$d/x.glb" vertices)
  [ "$gt" = "$tris" ] && [ "$gv" = "$corners" ] &&
    pass "seed $seed: glb has the OBJ's $tris triangles, a vertex per face corner ($gv)" ||
    fail "seed $seed: glb $gt triangles / $gv vertices, OBJ $tris / $corners"
  pf=$(count ply "$d/x.ply" faces); pt=$(count ply "$d/x.ply" triangles); pv=$(count ply "$d/x.ply" vertices)
  [ "$pf" = "$faces" ] && [ "$pt" = "$tris" ] && [ "$pv" = "$vts" ] &&
    pass "seed $seed: ply has the OBJ's $faces faces ($tris triangles) and a vertex per vt ($pv)" ||
    fail "seed $seed: ply $pf faces / $pt triangles / $pv vertices, OBJ $faces / $tris / $vts"
  # Every face corner has a finite UV, read back by tinyobjloader.
  "$OBJCHECK" "$d/x.obj" --require-uvs >"$WORK/check" 2>&1 && pass "seed $seed: objcheck with UVs: $(head -1 "$WORK/check")" ||
    fail "seed $seed: objcheck: $(head -5 "$WORK/check")"
  [ -e "$d/x.mtl" ] || fail "seed $seed: no MTL beside the OBJ"
  ls -A "$d" | grep -q '^\.' && fail "seed $seed: temporaries left: $(ls -A "$d")"
done

# The same run gives the same bytes, in every format.
for ext in glb ply; do
  "$NURNIE" run imperial "$FRAMES/plate.json" --seed 5 -o "$WORK/again.$ext" -q || fail "$ext: the second run"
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
[ "$(count glb "$WORK/pair.glb" triangles)" = "$(obj_tris "$WORK/pair.obj")" ] &&
  [ "$(count ply "$WORK/pair.ply" faces)" = "$(grep -c '^f ' "$WORK/pair.obj")" ] &&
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
  for f in "$WORK/pair.glb" $VALIDATE "$WORK/pair-inst.glb"; do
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

# --preview renders from what was written, whatever the format (1200x800 by default).
for ext in glb ply; do
  "$NURNIE" run imperial "$WORK/pair.json" --seed 2 -o "$WORK/pv.$ext" -q --preview "$WORK/pv-$ext.png" ||
    fail "$ext --preview: the run"
  expect_image "$WORK/pv-$ext.png" 1200x800 "$ext --preview" && pass "$ext --preview renders ($(cat "$WORK/image"))"
done

# --instances: each solid kept once as a shape and placed, for ships too big
# for plain meshes. The same run, far fewer bytes; the preview (read back and
# expanded) works; the extension is required, so no viewer draws it half.
# The destroyer's preview is rendered small: at --preview's 1200x800 and 16
# samples it took most of this test's time under the sanitizers.
"$NURNIE" run imperial "$FRAMES/destroyer.json" --seed 4 -o "$WORK/inst.glb" --instances \
  2>"$WORK/inst.err" || fail "--instances run: $(cat "$WORK/inst.err")"
"$NURNIE" run imperial "$WORK/pair.json" --seed 2 -o "$WORK/pair-i.glb" --instances -q --preview "$WORK/pair-i.png" ||
  fail "--instances --preview: the run"
# nurnie render of the destroyer's instanced and compressed files is most of
# this test's time under the sanitizers, for the reader's paths that the mirror
# pair's small files take too: there it renders those.
RI="$WORK/inst.glb" RC="$WORK/comp.glb"
[ "${NN_SANITIZED:-OFF}" = ON ] && RI="$WORK/pair-i.glb" RC="$WORK/pair-c.glb"
"$NURNIE" render "$RI" -o "$WORK/inst.png" --size 240x160 --samples 1 -q || fail "render of the instanced glb"
"$NURNIE" run imperial "$FRAMES/destroyer.json" --seed 4 -o "$WORK/flat.glb" 2>"$WORK/flat.err" || fail "plain glb run"
isz=$(stat -c %s "$WORK/inst.glb"); fsz=$(stat -c %s "$WORK/flat.glb")
[ $((isz * 8)) -lt "$fsz" ] && pass "--instances: $isz bytes against $fsz" || fail "--instances: $isz bytes against $fsz"
# Read back from both files: the instanced one, its instances expanded, holds
# the plain one's triangles and vertices.
it=$(count glb "$WORK/inst.glb" triangles); iv=$(count glb "$WORK/inst.glb" vertices)
ft=$(count glb "$WORK/flat.glb" triangles); fv=$(count glb "$WORK/flat.glb" vertices)
[ "${ft:-0}" != unreadable ] && [ "${ft:-0}" -gt 0 ] && [ "$it" = "$ft" ] && [ "$iv" = "$fv" ] &&
  pass "--instances: expands to the plain file's $ft triangles and $fv vertices" ||
  fail "--instances: $it triangles / $iv vertices expanded, the plain file $ft / $fv"
[ "$(count glb "$WORK/inst.glb" instanced)" -gt 0 ] 2>/dev/null && [ "$(count glb "$WORK/flat.glb" instanced)" = 0 ] &&
  pass "--instances: $(count glb "$WORK/inst.glb" instanced) instanced nodes, none in the plain file" ||
  fail "--instances: instanced nodes: $(sed 1d "$WORK"/rb-*inst.glb) / plain: $(sed 1d "$WORK"/rb-*flat.glb)"
glb_json "$WORK/inst.glb" | grep -q '"extensionsRequired":\["EXT_mesh_gpu_instancing"\]' &&
  pass "--instances: EXT_mesh_gpu_instancing required" || fail "--instances: the extension is not required"
expect_image "$WORK/inst.png" 240x160 "render of an instanced glb" && pass "--instances: nurnie render reads it ($(cat "$WORK/image"))"
expect_image "$WORK/pair-i.png" 1200x800 "--instances --preview" && pass "--instances: --preview renders ($(cat "$WORK/image"))"

# --compress: quantized positions and normals (KHR_mesh_quantization, the
# dequantisation in each chunk node's translation and scale), welded vertices,
# meshopt-compressed views (EXT_meshopt_compression), both required. A third of
# the plain file at most; read back (nn_readback and nurnie render) with the
# triangles --stats counts; validator-clean, with --instances too; the same
# bytes whatever --threads.
"$NURNIE" run imperial "$FRAMES/destroyer.json" --seed 4 -o "$WORK/comp.glb" --compress --stats 2>"$WORK/comp.err" ||
  fail "--compress run: $(cat "$WORK/comp.err")"
"$NURNIE" run imperial "$FRAMES/destroyer.json" --seed 4 -o "$WORK/compi.glb" --compress --instances -q ||
  fail "--compress --instances run"
csz=$(stat -c %s "$WORK/comp.glb"); bsz=$(stat -c %s "$WORK/compi.glb")
[ $((csz * 3)) -le "$fsz" ] && pass "--compress: $csz bytes against the plain $fsz" || fail "--compress: $csz bytes against the plain $fsz"
[ "$bsz" -lt "$isz" ] && pass "--compress --instances: $bsz bytes against --instances' $isz" ||
  fail "--compress --instances: $bsz bytes against --instances' $isz"
st=$(sed -n 's/^nurnie: [0-9]* vertices, \([0-9]*\) triangles.*/\1/p' "$WORK/comp.err")
ct=$(count glb "$WORK/comp.glb" triangles); bt=$(count glb "$WORK/compi.glb" triangles)
[ -n "$st" ] && [ "$ct" = "$st" ] && [ "$bt" = "$st" ] && [ "$st" = "$ft" ] &&
  pass "--compress: read back, $ct triangles (--instances too), as --stats says" ||
  fail "--compress: read back $ct / with --instances $bt triangles, --stats $st, the plain file $ft"
for f in comp compi; do
  glb_json "$WORK/$f.glb" | grep -q '"extensionsRequired":\[[^]]*"KHR_mesh_quantization","EXT_meshopt_compression"\]' &&
    pass "$f.glb: KHR_mesh_quantization and EXT_meshopt_compression required" || fail "$f.glb: the extensions are not required"
done
"$NURNIE" run imperial "$WORK/pair.json" --seed 2 -o "$WORK/pair-c.glb" --compress -q --preview "$WORK/pair-c.png" ||
  fail "--compress --preview: the run"
"$NURNIE" render "$RC" -o "$WORK/comp.png" --size 240x160 --samples 1 -q || fail "render of a compressed glb"
expect_image "$WORK/comp.png" 240x160 "render of a compressed glb" && pass "--compress: nurnie render reads it ($(cat "$WORK/image"))"
expect_image "$WORK/pair-c.png" 1200x800 "--compress --preview" && pass "--compress: --preview renders ($(cat "$WORK/image"))"
[ "$(count glb "$WORK/pair-c.glb" triangles)" = "$(obj_tris "$WORK/pair.obj")" ] &&
  pass "--compress: a mirror pair keeps the OBJ's triangles" || fail "--compress: mirror pair triangles differ from the OBJ's"
"$NURNIE" run imperial "$WORK/pair.json" --seed 2 -o "$WORK/pair-ci1.glb" --compress --instances --threads 1 -q &&
  "$NURNIE" run imperial "$WORK/pair.json" --seed 2 -o "$WORK/pair-ci4.glb" --compress --instances --threads 4 -q &&
  cmp -s "$WORK/pair-ci1.glb" "$WORK/pair-ci4.glb" && pass "--compress --instances: same bytes on 1 and 4 threads" ||
  fail "--compress --instances: bytes differ between --threads 1 and 4"
if command -v node >/dev/null 2>&1 && { validate "$WORK/pair.glb"; [ $? -ne 3 ]; }; then
  for f in "$WORK/comp.glb" "$WORK/compi.glb" "$WORK/pair-c.glb" "$WORK/pair-ci1.glb"; do
    if validate "$f" && grep -q '^errors=0 warnings=0 ' "$WORK/valid"; then
      pass "gltf-validator $(basename "$f"): $(head -1 "$WORK/valid")"
    else fail "gltf-validator $f: $(head -5 "$WORK/valid")"; fi
  done
fi

expect_exit 0 "--help" -- "$NURNIE" --help && grep -qF -- "--format obj|glb|ply" "$WORK/out" &&
  pass "--help names --format" || fail "--help does not name --format obj|glb|ply"

# Refusals: exit 2, one line, nothing written.
mkdir -p "$WORK/empty"
expect_exit 2 "bad --format" -- "$NURNIE" run imperial "$FRAMES/plate.json" --format fbx -o "$WORK/empty/x.obj" &&
  stderr_has "--format: 'fbx' is not obj, glb or ply" "bad --format" && one_line "bad --format" &&
  pass "bad --format: exit 2, one line"
( cd "$WORK/empty" && "$NURNIE" run imperial "$FRAMES/plate.json" --format stl ) 2>"$WORK/err"
[ $? -eq 2 ] && [ "$(wc -l < "$WORK/err")" -eq 1 ] && pass "bad --format without -o: exit 2, one line" ||
  fail "bad --format without -o: $(cat "$WORK/err")"
expect_exit 2 "empty --format" -- "$NURNIE" run imperial "$FRAMES/plate.json" --format= -o "$WORK/empty/x.obj" &&
  stderr_has "--format: '' is not obj, glb or ply" "empty --format" && one_line "empty --format" &&
  pass "empty --format: exit 2, one line naming it"
expect_exit 2 "mismatch" -- "$NURNIE" run imperial "$FRAMES/plate.json" --format glb -o "$WORK/empty/x.obj" &&
  stderr_has "x.obj: --format glb writes a .glb file" "mismatch" && pass "--format against the extension: exit 2"
expect_exit 2 "unknown extension" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/empty/x.gltf" &&
  stderr_has ".obj, .glb or .ply" "unknown extension" && pass "an output of no known format: exit 2"
for ext in obj ply; do
  expect_exit 2 "--instances .$ext" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/empty/x.$ext" --instances &&
    stderr_has "x.$ext: only glb output keeps instances" "--instances .$ext" && one_line "--instances .$ext" &&
    pass "--instances with .$ext: exit 2, one line"
done
for ext in obj ply; do
  expect_exit 2 "--compress .$ext" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/empty/x.$ext" --compress &&
    stderr_has "x.$ext: only glb output is compressed" "--compress .$ext" && one_line "--compress .$ext" &&
    pass "--compress with .$ext: exit 2, one line"
done
expect_exit 2 "--compress fleet of ply" -- "$NURNIE" run imperial "$FRAMES/plate.json" --out-dir "$WORK/empty" \
  --seeds 1-2 --format ply --compress && one_line "--compress fleet of ply" && pass "--compress with a ply fleet: exit 2, one line"
[ -z "$(ls -A "$WORK/empty")" ] && pass "refused runs wrote nothing" || fail "refused runs left: $(ls -A "$WORK/empty")"

# A glb or ply output may not overwrite an input either.
cp "$FRAMES/plate.json" "$WORK/frame.glb"
expect_exit 2 "clobber" -- "$NURNIE" run imperial "$WORK/frame.glb" -o "$WORK/frame.glb" &&
  stderr_has "refusing to overwrite" "clobber" && one_line "clobber" && pass "a glb output onto the frame is refused"
cmp -s "$WORK/frame.glb" "$FRAMES/plate.json" && pass "the frame is untouched" || fail "clobber: the frame was changed"
# nurnie render reads what nurnie wrote in each format.
for ext in glb ply; do
  "$NURNIE" render "$WORK/pair.$ext" -o "$WORK/pair-$ext.png" --size 160x120 --samples 2 -q ||
    fail "nurnie render of a .$ext"
  expect_image "$WORK/pair-$ext.png" 160x120 "render of a .$ext" && pass "nurnie render of a .$ext ($(cat "$WORK/image"))"
done
finish
