# Blender import: scripts/blender/nurnie_import.py reads nurnie's glb, plain,
# --instances and --compress, and what Blender's scene shows after an instanced import is the
# plain file of the same run (tests/blender/check_import.py, run inside Blender);
# every level of a --lod file imports, with the add-on and with Blender's own
# importer (tests/blender/check_lod.py); sockets become empty arrows
# (tests/blender/check_sockets.py);
# its "nurnie on selection" writes the selection as a hull, runs nurnie and
# imports the ship (tests/blender/check_on_selection.py).
# Skipped (77) without a blender on PATH, or one whose Python lacks numpy.
. "$(dirname "$0")/lib.sh"

command -v blender >/dev/null 2>&1 || skip "blender is not installed"
ADDON="$NN_SRC/scripts/blender/nurnie_import.py"
CHECK="$NN_TESTS/blender/check_import.py"
# --factory-startup: no user add-ons or preferences; exit code 1 on a Python error.
bl() { blender -b --factory-startup --python-exit-code 1 "$@"; }
# Debian's blender package does not depend on python3-numpy.
bl --python-expr "import numpy" >/dev/null 2>&1 || skip "blender's Python has no numpy (apt-get install python3-numpy)"

# check NAME INSTANCED PLAIN [--blend SAVED]: the check's closing line, or a failure.
check() {
  _name=$1; shift
  if bl --python "$CHECK" -- "$ADDON" "$@" >"$WORK/check" 2>&1; then
    pass "$_name: $(grep '^check_import: same' "$WORK/check" | cut -c15-)"
  else
    fail "$_name: $(grep -E 'FAIL|Error|rror:' "$WORK/check" | head -5)"
  fi
}

# The instanced form against the plain one, seed for seed.
for frame in destroyer cube; do
  "$NURNIE" run imperial "$FRAMES/$frame.json" -o "$WORK/$frame-i.glb" --instances --seed 3 -q ||
    fail "$frame: run --instances"
  "$NURNIE" run imperial "$FRAMES/$frame.json" -o "$WORK/$frame-p.glb" --seed 3 -q || fail "$frame: run"
  check "$frame instanced" "$WORK/$frame-i.glb" "$WORK/$frame-p.glb"
done

# Levels of detail (--lod 3): the add-on and Blender's own importer import
# every level, each with the triangles --stats-json counts for it.
"$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/lod.glb" --lod 3 --seed 3 --stats-json "$WORK/lod.json" -q &&
  "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/lodi.glb" --lod 3 --instances --seed 3 -q || fail "plate --lod 3"
levels=$(tr -d '\n' < "$WORK/lod.json" | sed -n 's/^[^[]*"level_triangles": \[\([0-9, ]*\)\].*/\1/p' | tr -d ' ')
if bl --python "$NN_TESTS/blender/check_lod.py" -- "$ADDON" "$WORK/lod.glb" "$WORK/lodi.glb" "$levels" >"$WORK/lod" 2>&1; then
  pass "levels of detail: $(grep '^check_lod: same' "$WORK/lod" | cut -c11-); $(grep -c '^check_lod: ' "$WORK/lod") checks"
else
  fail "levels of detail: $(grep -E 'FAIL|Error|rror:' "$WORK/lod" | head -5)"
fi

# --compress (KHR_mesh_quantization, EXT_meshopt_compression, node transforms),
# loose and instanced, against the plain file: the same triangles within the
# quantization's grid. (The loose form on the plate: the cube's 2.3 million
# loose triangles take Blender minutes to compare.)
"$NURNIE" run imperial "$FRAMES/destroyer.json" -o "$WORK/destroyer-ci.glb" --compress --instances --seed 3 -q \
  --stats-json "$WORK/destroyer-ci.json" ||
  fail "destroyer: run --compress --instances"
"$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/plate-c.glb" --compress --seed 3 -q || fail "plate: run --compress"
"$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/plate-p.glb" --seed 3 -q || fail "plate: run"
check "destroyer compressed and instanced" "$WORK/destroyer-ci.glb" "$WORK/destroyer-p.glb"
check "plate compressed" "$WORK/plate-c.glb" "$WORK/plate-p.glb"

# Sockets (the destroyer's engines and windows) become empty arrows, each
# where --stats-json says, of its kind, size and direction.
if bl --python "$NN_TESTS/blender/check_sockets.py" -- "$ADDON" "$WORK/destroyer-ci.glb" "$WORK/destroyer-ci.json" \
  >"$WORK/sockets" 2>&1; then
  pass "sockets: $(grep '^check_sockets: same' "$WORK/sockets" | cut -c16-)"
else
  fail "sockets: $(grep -E 'FAIL|Error|rror:' "$WORK/sockets" | head -5)"
fi

# Blender's own importer takes a --compress file once the add-on is enabled
# (which decodes EXT_meshopt_compression for it): the plain file's triangles.
mkdir -p "$WORK/userscripts/addons"
cp "$ADDON" "$WORK/userscripts/addons/"
if BLENDER_USER_SCRIPTS="$WORK/userscripts" bl --python "$NN_TESTS/blender/check_builtin.py" -- \
  "$WORK/plate-c.glb" "$WORK/plate-p.glb" >"$WORK/builtin" 2>&1; then
  pass "plate compressed, Blender's importer: $(grep '^check_builtin:' "$WORK/builtin" | cut -c16-)"
else
  fail "plate compressed, Blender's importer: $(grep -E 'FAIL|Error|rror:' "$WORK/builtin" | head -5)"
fi

# A plain file imports as itself (the loose path alone).
"$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/plate.glb" --seed 3 -q || fail "plate: run"
check "plate plain" "$WORK/plate.glb" "$WORK/plate.glb"

# The headless script: one summary line, and a .blend that keeps it all (into
# an empty scene first, so that the check sees no default cube).
empty="import bpy; bpy.ops.wm.read_factory_settings(use_empty=True)"
if bl --python-expr "$empty" --python "$ADDON" -- "$WORK/cube-i.glb" --save "$WORK/cube.blend" >"$WORK/out" 2>&1 &&
  [ -s "$WORK/cube.blend" ]; then
  cp "$WORK/out" "$WORK/save.out"
  pass "script --save: $(grep '^nurnie_import:' "$WORK/out")"
  check "cube.blend reopened" "$WORK/cube-i.glb" "$WORK/cube-p.glb" --blend "$WORK/cube.blend"
else
  fail "script --save: $(tail -3 "$WORK/out")"
fi

# The add-on as a user meets it: registered, then File > Import's operator.
op="import bpy; r = bpy.ops.import_scene.nurnie_glb(filepath='$WORK/cube-i.glb'); print('operator:', r, len(bpy.data.objects))"
want=$(grep -o '^nurnie_import: cube-i.glb: [0-9]* objects' "$WORK/save.out" | awk '{ print $3 }')
if bl --python-expr "$empty" --python "$ADDON" --python-expr "$op" >"$WORK/out" 2>&1 &&
  grep -q "operator: {'FINISHED'} ${want:-none}\$" "$WORK/out"; then
  pass "the registered operator imports: $(grep -o "operator:.*" "$WORK/out")"
else
  fail "the registered operator: $(grep -E 'operator:|rror' "$WORK/out" | head -3)"
fi

# nurnie on selection, the operator: the hull it writes of the selection,
# nurnie's errors, a run and its import through a stand-in nurnie (which runs
# the real one on a plate); the real nurnie on a modelled hull too once nurnie
# reads meshes (`nurnie frame`).
cat > "$WORK/fake-nurnie" <<'EOF'
#!/bin/sh
# A stand-in nurnie for check_on_selection.py: run STYLE HULL OPTIONS...
printf '%s\n' "$@" > "$FAKE_LOG"
cp "$3" "$FAKE_HULL"
if [ "$FAKE_MODE" = fail ]; then
  echo "nurnie: $3: has no faces" >&2
  echo "second line" >&2
  exit 2
fi
style=$2
shift 3
set -- "$@" end
while [ "$1" != end ]; do
  case $1 in
    --symmetry | --scale) shift 2 ;; # options of a mesh, not of the plate's frame
    *) set -- "$@" "$1"; shift ;;
  esac
done
shift
exec "$REAL_NURNIE" run "$style" "$PLATE" "$@"
EOF
chmod +x "$WORK/fake-nurnie"
real=1
"$NURNIE" frame --help 2>&1 | grep -q "unknown command 'frame'" && real=0
if bl --python "$NN_TESTS/blender/check_on_selection.py" -- "$ADDON" "$WORK/fake-nurnie" "$NURNIE" \
  "$FRAMES/plate.json" "$real" >"$WORK/sel" 2>&1; then
  pass "nurnie on selection: $(grep -c '^check_on_selection: ' "$WORK/sel") steps; $(grep 'real nurnie' "$WORK/sel" | head -1 | cut -c21-)"
else
  fail "nurnie on selection: $(grep -E 'FAIL|Error|rror:' "$WORK/sel" | head -5)"
fi

# A file that is not whole: exit 2, the file named, nothing saved.
head -c 100000 "$WORK/plate.glb" >"$WORK/cut.glb"
bl --python "$ADDON" -- "$WORK/cut.glb" --save "$WORK/cut.blend" >"$WORK/out" 2>"$WORK/err"
rc=$?
[ "$rc" -eq 2 ] && grep -q "cut.glb: .*header says" "$WORK/err" && [ ! -e "$WORK/cut.blend" ] &&
  pass "a truncated glb: exit 2, '$(grep -o 'cut.glb:.*' "$WORK/err" | head -1)'" ||
  fail "a truncated glb: exit $rc, stderr $(head -c 300 "$WORK/err")"
finish
