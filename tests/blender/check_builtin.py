# Checks that Blender's own glTF importer (io_scene_gltf2) imports a nurnie
# --compress glb once the nurnie add-on is enabled (it decodes
# EXT_meshopt_compression for the importer, which knows KHR_mesh_quantization
# but not that), and that it shows what the plain file of the same run shows:
# as many triangles, within the same box.
#
#   BLENDER_USER_SCRIPTS=DIR blender -b --factory-startup --python-exit-code 1 \
#       --python tests/blender/check_builtin.py -- COMPRESSED.glb PLAIN.glb
#
# DIR/addons/nurnie_import.py is the add-on, enabled here as a user would.
# Blender 3.4's importer calls np.bool, which numpy 1.24 removed: on such a
# numpy the alias is put back first, or it imports nothing at all.
import sys
import warnings

import addon_utils
import bpy
import numpy as np


def fail(msg):
    print(f"check_builtin: FAIL: {msg}", file=sys.stderr)
    sys.stderr.flush()
    sys.exit(1)


def imported(path):
    """Triangles and the world box of what the importer makes of path."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    if not addon_utils.enable("nurnie_import", default_set=True, handle_error=lambda e: fail(f"the add-on: {e}")):
        fail("the nurnie add-on does not enable")
    try:
        r = bpy.ops.import_scene.gltf(filepath=path)
    except RuntimeError as e:
        fail(f"{path}: the importer refuses it: {str(e).splitlines()[0]}")
    if r != {"FINISHED"}:
        fail(f"{path}: the importer returned {r}")
    dg = bpy.context.evaluated_depsgraph_get()
    tris, lo, hi = 0, np.full(3, np.inf), np.full(3, -np.inf)
    for ob in bpy.context.scene.objects:
        if ob.type != "MESH":
            continue
        ev = ob.evaluated_get(dg)
        m = ev.to_mesh()
        m.calc_loop_triangles()
        tris += len(m.loop_triangles)
        co = np.empty(3 * len(m.vertices), np.float64)
        m.vertices.foreach_get("co", co)
        if len(co):
            w = np.array(ev.matrix_world)
            p = co.reshape(-1, 3) @ w[:3, :3].T + w[:3, 3]
            lo, hi = np.minimum(lo, p.min(0)), np.maximum(hi, p.max(0))
        ev.to_mesh_clear()
    return tris, lo, hi


def main(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    if len(args) != 2:
        fail("usage: blender -b --python check_builtin.py -- COMPRESSED.glb PLAIN.glb")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if not hasattr(np, "bool"):
            np.bool = bool
    ct, clo, chi = imported(args[0])
    pt, plo, phi = imported(args[1])
    if ct != pt or not ct:
        fail(f"{ct} triangles imported from {args[0]}, {pt} from {args[1]}")
    size = float(np.linalg.norm(phi - plo))
    off = float(max(np.abs(clo - plo).max(), np.abs(chi - phi).max()))
    if off > 1e-3 * size:
        fail(f"the boxes differ by {off:.4g} (the ship is {size:.4g}): {clo}..{chi} against {plo}..{phi}")
    print(f"check_builtin: Blender's glTF importer: {ct} triangles in both, boxes within {off / size:.2g} of the "
          f"ship's size {size:.4g}")
    return 0


if __name__ == "__main__":
    main(sys.argv)
