# Checks that Blender 3.4 imports every level of detail of a glb written with
# --lod: the add-on (scripts/blender/nurnie_import.py), plain and instanced
# files, and Blender's own glTF importer, each level with the triangles nurnie
# counted for it.
#
#   blender -b --factory-startup --python-exit-code 1 --python tests/blender/check_lod.py -- \
#       ADDON_PATH PLAIN.glb INSTANCED.glb T0,T1,...
#
# The add-on puts level k in the collection "STEM LODk" (level 0 in "STEM"
# itself): its loose objects' triangles and, for each instancer, its points
# times its prototype's triangles. Blender's importer makes an object per
# node, NODE_LODk: their triangles summed per k.
import importlib.util
import os
import re
import sys

import bpy


def fail(msg):
    print(f"check_lod: FAIL: {msg}", file=sys.stderr)
    sys.stderr.flush()
    sys.exit(1)


def say(msg):
    print(f"check_lod: {msg}")
    sys.stdout.flush()


args = sys.argv[sys.argv.index("--") + 1:]
addon_path, plain, instanced, want = args[0], args[1], args[2], [int(x) for x in args[3].split(",")]
spec = importlib.util.spec_from_file_location("nurnie_import", addon_path)
addon = importlib.util.module_from_spec(spec)
spec.loader.exec_module(addon)


def triangles(obj, socket):
    mesh = obj.data
    mod = next((m for m in obj.modifiers if m.type == "NODES"), None)
    if mod is None:
        return sum(len(p.vertices) - 2 for p in mesh.polygons)
    proto = mod[socket]
    return len(mesh.vertices) * sum(len(p.vertices) - 2 for p in proto.data.polygons)


def addon_levels(path):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    s = addon.import_glb(path)
    if s.get("levels") != len(want) - 1:
        fail(f"{path}: the add-on found {s.get('levels')} coarser levels, not {len(want) - 1}")
    _, socket = addon._instancer_group()
    stem = s["collection"]
    got = []
    for k in range(len(want)):
        coll = bpy.data.collections[stem if k == 0 else f"{stem} LOD{k}"]
        got.append(sum(triangles(o, socket) for o in coll.objects))
    layer = bpy.context.view_layer.layer_collection
    shown = [c.name for c in layer.children[stem].children if not c.exclude]
    if shown:
        fail(f"{path}: coarser levels shown at import: {shown}")
    return got, s


for path in (plain, instanced):
    got, s = addon_levels(path)
    if got != want:
        fail(f"{os.path.basename(path)}: the add-on's levels have {got} triangles, nurnie counted {want}")
    say(f"add-on {os.path.basename(path)}: levels {got} ({addon.summary_line(s)})")

# Blender's own importer (3.4's uses numpy's bool alias, gone from numpy 1.24 on).
import warnings  # noqa: E402

import numpy  # noqa: E402

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    if not hasattr(numpy, "bool"):
        numpy.bool = bool
bpy.ops.wm.read_factory_settings(use_empty=True)
if bpy.ops.import_scene.gltf(filepath=plain) != {"FINISHED"}:
    fail(f"{plain}: Blender's importer did not finish")
got = [0] * len(want)
for obj in bpy.data.objects:
    m = re.search(r"_LOD(\d+)$", obj.name)
    if obj.type == "MESH" and m and int(m.group(1)) < len(want):
        got[int(m.group(1))] += sum(len(p.vertices) - 2 for p in obj.data.polygons)
if got != want:
    fail(f"Blender's importer: levels of {got} triangles, nurnie counted {want}")
say(f"Blender's importer {os.path.basename(plain)}: levels {got}, {len(bpy.data.objects)} objects")
say(f"same levels: {want}")
