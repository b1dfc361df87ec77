# Checks that the add-on (scripts/blender/nurnie_import.py) turns a glb's
# sockets into empty arrows that a game or a scene can attach to: one per
# socket that --stats-json lists, under the same name, at its position (glTF's
# Y-up turned to Blender's Z-up), pointing along its direction, with its kind
# and size as custom properties.
#
#   blender -b --factory-startup --python-exit-code 1 --python tests/blender/check_sockets.py -- \
#       ADDON_PATH SHIP.glb STATS.json
import importlib.util
import json
import math
import sys

import bpy


def fail(msg):
    print(f"check_sockets: FAIL: {msg}", file=sys.stderr)
    sys.stderr.flush()
    sys.exit(1)


args = sys.argv[sys.argv.index("--") + 1:]
addon_path, ship, stats = args
spec = importlib.util.spec_from_file_location("nurnie_import", addon_path)
addon = importlib.util.module_from_spec(spec)
spec.loader.exec_module(addon)

want = json.load(open(stats))["sockets"]
if not want:
    fail(f"{stats} lists no sockets: nothing would be checked")
bpy.ops.wm.read_factory_settings(use_empty=True)
s = addon.import_glb(ship)
bpy.context.view_layer.update()  # matrix_world from the objects' location and rotation
if s.get("sockets") != len(want):
    fail(f"the add-on made {s.get('sockets')} sockets, --stats-json lists {len(want)}")
kinds = {}
for w in want:
    ob = bpy.data.objects.get(w["name"])
    if ob is None:
        fail(f"no object {w['name']}")
    if ob.type != "EMPTY" or ob.empty_display_type != "SINGLE_ARROW":
        fail(f"{w['name']} is a {ob.type} ({getattr(ob, 'empty_display_type', '')}), not an empty arrow")
    x, y, z = w["position"]
    at = (x, -z, y)
    if any(abs(a - b) > 1e-3 * max(1.0, abs(b)) for a, b in zip(ob.matrix_world.translation, at)):
        fail(f"{w['name']} is at {tuple(ob.matrix_world.translation)}, not {at}")
    dx, dy, dz = w["direction"]
    d = (dx, -dz, dy)
    n = math.sqrt(sum(c * c for c in d))
    arrow = ob.matrix_world.to_3x3().col[2].normalized()
    if n > 0 and sum(a * b / n for a, b in zip(arrow, d)) < 0.999:
        fail(f"{w['name']} points along {tuple(arrow)}, not {d}")
    if ob.get("nurnie_kind") != w["kind"]:
        fail(f"{w['name']} has kind {ob.get('nurnie_kind')!r}, not {w['kind']!r}")
    if abs(ob.get("nurnie_size", 0) - w["size"]) > 1e-5 * max(1.0, w["size"]):
        fail(f"{w['name']} has size {ob.get('nurnie_size')}, not {w['size']}")
    kinds[w["kind"]] = kinds.get(w["kind"], 0) + 1
print("check_sockets: same " + ", ".join(f"{n} {k}" for k, n in sorted(kinds.items())) + " sockets as --stats-json")
