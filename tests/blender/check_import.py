# Checks scripts/blender/nurnie_import.py inside Blender: what the scene shows
# after importing an instanced glb must be the plain glb of the same run.
#
#   blender -b --factory-startup --python-exit-code 1 --python tests/blender/check_import.py -- \
#       ADDON_PATH INSTANCED.glb PLAIN.glb [--blend SAVED.blend]
#
# With --blend it opens SAVED.blend (the headless script's --save of INSTANCED.glb)
# instead of importing, so what a .blend keeps is checked the same way.
#
# The scene's triangles are gathered from the evaluated depsgraph: every loose
# object's mesh and every instance's mesh through its matrix_world. PLAIN.glb is
# parsed here, on its own, not with the add-on's reader. The two must be the same
# triangles (counts, vertices within 1e-3 of the ship's size, per material) and
# the same facing: the plain file is wound outward, and Blender's renderers
# flip the winding of an instance whose matrix mirrors (Cycles and EEVEE do, as
# seen on 3.4), so an instance's triangle faces as its winding times sign det(M).
# Realize Instances does not flip, though, so the add-on gives mirror images a
# mirrored prototype of their own: no instance may mirror (det < 0) at all.
import importlib.util
import json
import os
import re
import struct
import sys
import time

import bpy
import mathutils
import numpy as np

IDENTITY = mathutils.Matrix.Identity(4)
REL_TOL = 1e-3  # of the ship's size: the most a triangle may be off its twin
STEP = 2e-5  # of the ship's size: the grid on which triangles are compared
# A --compress file's positions are on a grid of a 65535th of each chunk's
# size (a ship's chunks are smaller than it): compared on a coarser grid.
STEP_QUANTIZED = 5e-5
# and a sliver may turn over when its corners snap to that grid: at most
# this share of the triangles may face the other way.
TURNED_QUANTIZED = 1e-4
PROTOTYPES = "nurnie prototypes"


def fail(msg):
    print(f"check_import: FAIL: {msg}", file=sys.stderr)
    sys.stderr.flush()
    sys.exit(1)


def say(msg):
    print(f"check_import: {msg}")
    sys.stdout.flush()


# ---- the plain glb, read here --------------------------------------------------


MATERIALS = {}  # material name -> a small number, the same for both sides


def mat_id(name):
    return MATERIALS.setdefault(name, len(MATERIALS))


def plain_triangles(path):
    """World triangles (n, 3, 3) in Blender's Z-up, their materials, and their
    corners as (x, y, z, u, v) float32 rows with Blender's v."""
    with open(path, "rb") as f:
        d = f.read()
    magic, version, total = struct.unpack_from("<III", d, 0)
    if magic != 0x46546C67 or version != 2 or total != len(d):
        fail(f"{path}: not a whole glb 2.0 file")
    jlen, jtype = struct.unpack_from("<II", d, 12)
    doc = json.loads(d[20:20 + jlen])
    blen, btype = struct.unpack_from("<II", d, 20 + jlen)
    if jtype != 0x4E4F534A or btype != 0x004E4942:
        fail(f"{path}: chunks are not JSON then BIN")
    binary = memoryview(d)[28 + jlen:28 + jlen + blen]
    if doc.get("extensionsRequired"):
        fail(f"{path}: the plain file requires {doc['extensionsRequired']}")

    def view(i, ncomp, dtype):
        a = doc["accessors"][i]
        v = doc["bufferViews"][a["bufferView"]]
        stride = v.get("byteStride", 4 * ncomp)
        off = v.get("byteOffset", 0) + a.get("byteOffset", 0)
        if a["count"] and off + stride * (a["count"] - 1) + 4 * ncomp > len(binary):
            fail(f"{path}: accessor {i} reaches past the BIN chunk")
        return np.ndarray((a["count"], ncomp), dtype, binary, off, (stride, 4))

    tris, mats, corners = [], [], []
    ids = np.array([mat_id(m.get("name", "")) for m in doc.get("materials", [])] + [mat_id("")])
    stack = list(doc["scenes"][doc.get("scene", 0)].get("nodes", []))
    while stack:
        node = doc["nodes"][stack.pop()]
        stack += node.get("children", [])
        if "mesh" not in node and not node.get("children"):
            continue  # a socket (an empty node at a point): no triangles
        if "extensions" in node or any(k in node for k in ("matrix", "translation", "rotation", "scale")):
            fail(f"{path}: the plain file has a transformed or extended node {node.get('name')}")
        if "mesh" not in node:
            continue
        for p in doc["meshes"][node["mesh"]]["primitives"]:
            pos = np.array(view(p["attributes"]["POSITION"], 3, "<f4"))[:, [0, 2, 1]]
            pos[:, 1] *= -1  # (x, y, z) -> (x, -z, y), exact in float32
            idx = view(p["indices"], 1, "<u4")[:, 0].astype(np.int64)
            tris.append(pos.astype(np.float64)[idx].reshape(-1, 3, 3))
            uv = np.array(view(p["attributes"]["TEXCOORD_0"], 2, "<f4"))
            uv[:, 1] = np.float32(1) - uv[:, 1]  # Blender's v runs up; float32 as the add-on's
            corners.append(np.concatenate([pos[idx], uv[idx]], 1))
            mats.append(np.full(len(idx) // 3, ids[p.get("material", -1)]))
    if not tris:
        return np.zeros((0, 3, 3)), np.zeros(0, int), np.zeros((0, 5), np.float32)
    return np.concatenate(tris), np.concatenate(mats), np.concatenate(corners)


# ---- what the scene shows ------------------------------------------------------


def mesh_triangles(mesh):
    """Local triangles (n, 3, 3) of a mesh, each one's material, and its
    corners as (x, y, z, u, v) float32 rows (None without UVs)."""
    if hasattr(mesh, "calc_loop_triangles"):  # computed on demand from 4.1 on
        mesh.calc_loop_triangles()
    n = len(mesh.loop_triangles)
    idx = np.empty(3 * n, np.int32)
    mesh.loop_triangles.foreach_get("vertices", idx)
    mi = np.empty(n, np.int32)
    mesh.loop_triangles.foreach_get("material_index", mi)
    co = np.empty(3 * len(mesh.vertices), np.float32)
    mesh.vertices.foreach_get("co", co)
    # Blender adds .001 to a name already taken; the glTF name is what counts.
    ids = np.array([mat_id(re.sub(r"\.\d{3}$", "", m.name) if m else "") for m in mesh.materials] + [mat_id("")])
    mi = np.where((mi >= 0) & (mi < len(mesh.materials)), mi, len(mesh.materials))
    corners = None
    if mesh.uv_layers.active is not None:
        loops = np.empty(3 * n, np.int32)
        mesh.loop_triangles.foreach_get("loops", loops)
        uv = np.empty(2 * len(mesh.loops), np.float32)
        mesh.uv_layers.active.data.foreach_get("uv", uv)
        corners = np.concatenate([co.reshape(-1, 3)[idx], uv.reshape(-1, 2)[loops]], 1)
    return co.reshape(-1, 3).astype(np.float64)[idx.reshape(-1, 3)], ids[mi], corners


def scene_triangles(depsgraph, prototypes):
    """World triangles, materials and a flip flag per triangle (the
    renderer's flip for a mirroring matrix), with counts of what was seen."""
    groups = {}  # evaluated mesh -> [local tris, materials, corners, [matrices]]
    seen = {"loose": 0, "instances": 0, "mirrored": 0, "shown_prototypes": [], "corners": []}
    for inst in depsgraph.object_instances:
        ob = inst.object
        if not inst.is_instance and ob.original.name in prototypes:
            seen["shown_prototypes"].append(ob.original.name)
        if ob.type != "MESH":
            continue
        mesh = ob.data
        key = mesh.as_pointer()
        if key not in groups:
            groups[key] = list(mesh_triangles(mesh)) + [[]]
        groups[key][3].append(inst.matrix_world.copy())
        if inst.is_instance:
            seen["instances"] += 1
        elif len(groups[key][0]):
            seen["loose"] += 1
            # Loose objects stand where the file put them: their corners as they are.
            if inst.matrix_world != IDENTITY or groups[key][2] is None:
                fail(f"loose object {ob.original.name} is moved or has no UVs")
            seen["corners"].append(groups[key][2])
    tris, names, flips = [], [], []
    for local, mnames, _, mats in groups.values():
        if not len(local):
            continue
        m = np.array(mats, np.float64)  # (k, 4, 4)
        det = np.linalg.det(m[:, :3, :3])
        seen["mirrored"] += int((det < 0).sum())
        world = np.einsum("kij,nvj->knvi", m[:, :3, :3], local) + m[:, None, None, :3, 3]
        tris.append(world.reshape(-1, 3, 3))
        names.append(np.tile(mnames, len(m)))
        flips.append(np.repeat(det < 0, len(local)))
    if not tris:
        return np.zeros((0, 3, 3)), np.zeros(0, int), np.zeros(0, bool), seen
    return np.concatenate(tris), np.concatenate(names), np.concatenate(flips), seen


# ---- matching two triangle sets --------------------------------------------------

MIX = [np.uint64(0x9E3779B97F4A7C15), np.uint64(0xC2B2AE3D27D4EB4F), np.uint64(0x165667B19E3779F9)]


def keys(t, step, offset):
    """Per triangle: a hash of its quantized vertex set (free of corner order);
    the parity of the sort of its corners, which is its winding against the
    set's order; and whether its corners lie in three cells (if not, it has no
    facing to compare)."""
    q = np.floor((t - offset) / step).astype(np.int64) + (1 << 20)
    if q.min() < 0 or q.max() >= 1 << 21:
        fail("coordinates out of the quantizer's range")
    vk = (q[..., 0] << 42) | (q[..., 1] << 21) | q[..., 2]
    k0, k1, k2 = vk[:, 0], vk[:, 1], vk[:, 2]
    # The parity of the stable sort of three keys is that of their inversions.
    parity = (k0 > k1) ^ (k0 > k2) ^ (k1 > k2)
    lo_k = np.minimum(np.minimum(k0, k1), k2)
    hi_k = np.maximum(np.maximum(k0, k1), k2)
    mid_k = k0 ^ k1 ^ k2 ^ lo_k ^ hi_k
    distinct = (lo_k != mid_k) & (mid_k != hi_k)
    s = [x.astype(np.uint64) for x in (lo_k, mid_k, hi_k)]
    h = s[0] * MIX[0]
    h = (h ^ (h >> np.uint64(29))) * MIX[1] + s[1]
    h = (h ^ (h >> np.uint64(31))) * MIX[2] + s[2]
    return h ^ (h >> np.uint64(32)), parity, distinct


def match(a, a_flip, b, size, rel_step=STEP):
    """Pair the triangles of a (the scene) with those of b (the plain file).

    Triangles are bucketed by their quantized vertex sets, at a step far below
    the tolerance but far above float noise; noise can still put a vertex across
    a cell boundary, so the leftovers are bucketed again on shifted grids (a
    coordinate near a boundary of one grid is far from those of the others),
    and the last few are paired one by one. A bucket matches when it holds as
    many triangles on each side, so each one has a twin within a step in every
    coordinate; and its facing when as many of them are wound one way on each
    side. Returns (unmatched in a, unmatched in b, facing mismatches, step,
    how many were paired one by one and the largest deviation among them)."""
    tol = REL_TOL * size
    step = rel_step * size
    lo = np.minimum(a.min((0, 1)), b.min((0, 1))) - step
    ra, rb = np.arange(len(a)), np.arange(len(b))
    bad_facing = 0
    for shift in (0.0, 0.5, 0.25, 0.75):
        if not len(ra) or not len(rb):
            break
        whole = len(ra) == len(a) and len(rb) == len(b)  # the first pass: no copies
        ka, pa, da = keys(a if whole else a[ra], step, lo + shift * step)
        kb, pb, db = keys(b if whole else b[rb], step, lo + shift * step)
        pa ^= a_flip if whole else a_flip[ra]
        ua, ia, ca = np.unique(ka, return_inverse=True, return_counts=True)
        ub, ib, cb = np.unique(kb, return_inverse=True, return_counts=True)
        _, xa, xb = np.intersect1d(ua, ub, assume_unique=True, return_indices=True)
        ok = ca[xa] == cb[xb]
        xa, xb = xa[ok], xb[ok]
        fa = np.bincount(ia, weights=(pa & da), minlength=len(ua))
        fb = np.bincount(ib, weights=(pb & db), minlength=len(ub))
        bad_facing += int((fa[xa] != fb[xb]).sum())
        good_a = np.zeros(len(ua), bool)
        good_a[xa] = True
        good_b = np.zeros(len(ub), bool)
        good_b[xb] = True
        ra, rb = ra[~good_a[ia]], rb[~good_b[ib]]
    dev, alone = 0.0, 0
    if len(ra) and len(rb) and max(len(ra), len(rb)) <= 20000:
        before = len(ra)
        ra, rb, more_bad, dev = pair_rest(a, a_flip, b, ra, rb, tol)
        bad_facing += more_bad
        alone = before - len(ra)
    return ra, rb, bad_facing, step, alone, dev


PERMS = [(0, 1, 2), (1, 2, 0), (2, 0, 1), (0, 2, 1), (2, 1, 0), (1, 0, 2)]  # 3 even, then 3 odd


def pair_rest(a, a_flip, b, ra, rb, tol):
    left_b = list(rb)
    tb = b[rb]
    used = np.zeros(len(rb), bool)
    unmatched_a, bad, dev = [], 0, 0.0
    for i in ra:
        perms = a[i][np.array(PERMS)]  # (6, 3, 3)
        d = np.abs(tb[:, None] - perms[None]).max(axis=(2, 3))  # (nb, 6)
        d[used] = np.inf
        j, k = np.unravel_index(np.argmin(d), d.shape)
        if d[j, k] > tol:
            unmatched_a.append(i)
            continue
        used[j] = True
        dev = max(dev, float(d[j, k]))
        na = np.cross(a[i][1] - a[i][0], a[i][2] - a[i][0]) * (-1 if a_flip[i] else 1)
        nb = np.cross(b[left_b[j]][1] - b[left_b[j]][0], b[left_b[j]][2] - b[left_b[j]][0])
        if np.linalg.norm(na) > 1e-12 * tol and np.dot(na, nb) <= 0:
            bad += 1
    return np.array(unmatched_a, int), rb[~used], bad, dev


# ---- main ------------------------------------------------------------------------


def same_rows(x, y):
    """Equal multisets of float32 rows, -0.0 taken as 0.0."""
    if x.shape != y.shape:
        return False
    x, y = (np.ascontiguousarray(a + np.float32(0)).view(np.uint32) for a in (x, y))
    x = x[np.lexsort(x.T[::-1])]
    y = y[np.lexsort(y.T[::-1])]
    return bool((x == y).all())


def quantized(path):
    """Whether the glb at path requires KHR_mesh_quantization (nurnie --compress)."""
    with open(path, "rb") as f:
        head = f.read(20)
        doc = json.loads(f.read(struct.unpack_from("<I", head, 12)[0]))
    return "KHR_mesh_quantization" in doc.get("extensionsRequired", [])


def main(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    blend = None
    if "--blend" in args:
        k = args.index("--blend")
        blend = args[k + 1]
        del args[k:k + 2]
    if len(args) != 3:
        fail("usage: blender -b --python check_import.py -- ADDON_PATH INSTANCED.glb PLAIN.glb [--blend X.blend]")
    addon_path, inst_path, plain_path = args
    t0 = time.perf_counter()
    if blend:
        bpy.ops.wm.open_mainfile(filepath=os.path.abspath(blend))
        what = os.path.basename(blend)
    else:
        bpy.ops.wm.read_factory_settings(use_empty=True)
        sys.dont_write_bytecode = True  # no __pycache__ left in the source tree
        spec = importlib.util.spec_from_file_location("nurnie_import", addon_path)
        addon = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(addon)
        summary = addon.import_glb(inst_path)
        say(addon.summary_line(summary))
        what = os.path.basename(inst_path)
        if summary["instances"] and "nurnie instancer" not in bpy.data.node_groups:
            fail("no 'nurnie instancer' node group after an instanced import")

    prototypes = {o.name for c in bpy.data.collections if c.name.startswith(PROTOTYPES) for o in c.all_objects}
    for name in prototypes:
        ob = bpy.data.objects[name]
        if ob.visible_get() or name in bpy.context.view_layer.objects:
            fail(f"prototype {name} is in the view layer: it would show at the origin")

    depsgraph = bpy.context.evaluated_depsgraph_get()
    t1 = time.perf_counter()
    got, got_mat, flips, seen = scene_triangles(depsgraph, prototypes)
    t2 = time.perf_counter()
    if seen["mirrored"]:
        fail(f"{seen['mirrored']} instances mirror (det < 0): Realize Instances would turn them inside out")
    if seen["shown_prototypes"]:
        fail(f"prototype objects are drawn themselves (at the origin): {sorted(seen['shown_prototypes'])[:5]}")
    want, want_mat, want_corners = plain_triangles(plain_path)
    say(f"{what}: the scene shows {len(got)} triangles ({seen['loose']} loose objects, "
        f"{seen['instances']} instances, {seen['mirrored']} mirrored); {os.path.basename(plain_path)} has {len(want)}")
    if len(got) != len(want):
        fail(f"{len(got)} triangles in the scene, {len(want)} in {plain_path}")
    if not len(want):
        fail("no triangles at all")
    lo = np.minimum(got.min((0, 1)), want.min((0, 1)))
    hi = np.maximum(got.max((0, 1)), want.max((0, 1)))
    size = float(np.linalg.norm(hi - lo))
    # Per material, as many triangles.
    gm = np.bincount(got_mat, minlength=len(MATERIALS))
    wm = np.bincount(want_mat, minlength=len(MATERIALS))
    if (gm != wm).any():
        names = list(MATERIALS)
        fail("triangles per material differ: " + ", ".join(
            f"{names[k]!r} scene {gm[k]} plain {wm[k]}" for k in np.flatnonzero(gm != wm)))
    rel_step = STEP_QUANTIZED if quantized(inst_path) else STEP
    ra, rb, bad_facing, step, alone, dev = match(got, flips, want, size, rel_step)
    t3 = time.perf_counter()
    if len(ra) or len(rb):
        ex_a = got[ra[:3]].round(4).tolist()
        ex_b = want[rb[:3]].round(4).tolist()
        fail(f"{len(ra)} scene triangles and {len(rb)} plain ones have no match within "
             f"{REL_TOL} of the ship's size {size:.4g}; e.g. scene {ex_a}, plain {ex_b}")
    turned = ""
    if bad_facing and quantized(inst_path) and bad_facing <= TURNED_QUANTIZED * len(want):
        turned = f", {bad_facing} slivers turned over by the quantization"
        bad_facing = 0
    if bad_facing:
        fail(f"{bad_facing} triangles face the other way than the plain file's (mirrored instances inward?)")
    uvs = ""
    if quantized(inst_path):
        # --compress: positions on a grid of a 65535th of each chunk, UVs of
        # a 65535th; matched above within the tolerance, not bit for bit.
        uvs = f", quantized (KHR_mesh_quantization{turned})"
    elif not seen["instances"]:
        # All loose: every corner's position and UV, bit for bit (the add-on only
        # swaps, negates and computes 1 - v in float32, as done here).
        if not same_rows(np.concatenate(seen["corners"]), want_corners):
            fail("the corners' positions and UVs differ from the plain file's")
        uvs = ", UVs bit for bit"
    alone = f", {alone} paired one by one within {dev / size:.2g}" if alone else ""
    say(f"same {len(got)} triangles as the plain file, per material and facing, within {rel_step:g} of the "
        f"ship's size{alone}{uvs}; {seen['instances']} instances ({seen['mirrored']} mirrored), prototypes hidden; "
        f"{t1 - t0:.1f} + {t2 - t1:.1f} + {t3 - t2:.1f} s")
    return 0


if __name__ == "__main__":
    main(sys.argv)
