# Checks "nurnie on selection" (scripts/blender/nurnie_import.py) inside Blender:
# the hull it writes of the selection, nurnie's errors shown with nurnie's one
# line, a run and its import with a stand-in nurnie, the settings remembered
# in the scene; and, given REAL=1, the real nurnie on a modelled hull, whose
# ship must land on the hull.
#
#   blender -b --factory-startup --python-exit-code 1 --python tests/blender/check_on_selection.py -- \
#       ADDON_PATH FAKE_NURNIE REAL_NURNIE PLATE_FRAME REAL
#
# FAKE_NURNIE (made by tests/cli/test_blender.sh) logs its arguments to
# $FAKE_LOG, keeps the hull it was given as $FAKE_HULL, and then fails with one
# line ($FAKE_MODE=fail) or runs REAL_NURNIE on PLATE_FRAME in the hull's
# place, so that the operator is tested before nurnie reads meshes.
import importlib.util
import os
import sys

import bpy
from mathutils import Vector


def fail(msg):
    print(f"check_on_selection: FAIL: {msg}", file=sys.stderr)
    sys.stderr.flush()
    sys.exit(1)


def say(msg):
    print(f"check_on_selection: {msg}")
    sys.stdout.flush()


def read_obj(path):
    verts, faces = [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if w and w[0] == "v":
                verts.append(tuple(float(x) for x in w[1:4]))
            elif w and w[0] == "f":
                faces.append([int(x.split("/")[0]) for x in w[1:]])
    return verts, faces


def box_of(points):
    return [min(p[k] for p in points) for k in range(3)], [max(p[k] for p in points) for k in range(3)]


def close(a, b, tol=1e-4):
    return all(abs(x - y) <= tol for x, y in zip(a, b))


def select(objs, active):
    if bpy.context.mode != "OBJECT":
        bpy.ops.object.mode_set(mode="OBJECT")
    for o in bpy.context.view_layer.objects:
        o.select_set(o in objs)
    bpy.context.view_layer.objects.active = active


def collections_now():
    return {c.name for c in bpy.data.collections}


def imported_box(new_collections):
    """World bounding box of everything the new collections show, instances included."""
    names = set()
    for c in bpy.data.collections:
        if c.name in new_collections:
            names |= {o.name for o in c.all_objects}
    pts = []
    for inst in bpy.context.evaluated_depsgraph_get().object_instances:
        ob = inst.object
        owner = inst.parent.original.name if inst.is_instance and inst.parent else ob.original.name
        # An instancer's own mesh is its points, with no faces: only what it instances counts.
        if owner not in names or ob.type != "MESH" or not len(ob.data.polygons):
            continue
        m = inst.matrix_world
        pts += [m @ Vector(c) for c in ob.bound_box]
    if not pts:
        fail(f"the import shows nothing: collections {sorted(new_collections)}")
    return box_of(pts), len(pts) // 8


def operator(**kw):
    """The operator as a script calls it: FINISHED, or the RuntimeError its ERROR report raises."""
    try:
        return bpy.ops.object.nurnie_on_selection(**kw), None
    except RuntimeError as e:
        return None, str(e)


def main(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    if len(args) != 5:
        fail("usage: ... -- ADDON_PATH FAKE_NURNIE REAL_NURNIE PLATE_FRAME REAL")
    addon_path, fake, real_nurnie, plate, real = args
    work = os.path.dirname(os.path.abspath(fake))
    bpy.ops.wm.read_factory_settings(use_empty=True)
    sys.dont_write_bytecode = True
    spec = importlib.util.spec_from_file_location("nurnie_import", addon_path)
    addon = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(addon)
    addon.register()
    if not hasattr(bpy.types.Scene, "nurnie") or not hasattr(bpy.ops.object, "nurnie_on_selection"):
        fail("register() added no scene settings or no operator")

    # A hull 40 x 10 x 6 m, moved and scaled as an object (not applied), a
    # second cube, and a camera the selection must skip.
    bpy.ops.mesh.primitive_cube_add(size=2, location=(10, 0, 0))
    hull = bpy.context.active_object
    hull.name = "hull"
    hull.scale = (20, 5, 3)
    bpy.ops.mesh.primitive_cube_add(size=2, location=(0, 40, 0))
    other = bpy.context.active_object
    bpy.ops.object.camera_add(location=(0, -50, 0))
    camera = bpy.context.active_object

    # -- the hull written: world space, Y-up, (x, y, z) -> (x, z, -y)
    path = os.path.join(work, "written.obj")
    select([hull, camera], hull)
    addon.write_hull(bpy.context, path)
    v, f = read_obj(path)
    lo, hi = box_of(v)
    if len(v) != 8 or len(f) != 6 or not close(lo, (-10, -3, -5)) or not close(hi, (30, 3, 5)):
        fail(f"object mode: {len(v)} vertices, {len(f)} faces, box {lo} {hi}; wanted 8, 6, (-10, -3, -5) (30, 3, 5)")
    say(f"object mode: the hull written in world space, Y-up: box {lo} .. {hi}, the camera skipped")
    select([hull, other], hull)
    addon.write_hull(bpy.context, path)
    v, f = read_obj(path)
    if len(v) != 16 or len(f) != 12:
        fail(f"two objects: {len(v)} vertices, {len(f)} faces, wanted 16 and 12")

    select([hull], hull)
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mesh.select_all(action="DESELECT")
    bpy.ops.object.mode_set(mode="OBJECT")
    for p in hull.data.polygons:
        p.select = p.normal.z > 0.5  # the top face alone
    bpy.ops.object.mode_set(mode="EDIT")
    addon.write_hull(bpy.context, path)
    v, f = read_obj(path)
    if len(v) != 4 or len(f) != 1 or any(abs(p[1] - 3) > 1e-4 for p in v):
        fail(f"edit mode, the top face: {len(v)} vertices, {len(f)} faces, heights {sorted({p[1] for p in v})}")
    say("edit mode: the selected face alone written, at its world height")
    bpy.ops.mesh.select_all(action="DESELECT")
    try:
        addon.write_hull(bpy.context, path)
        fail("edit mode with nothing selected: a hull was written")
    except addon.NurnieError as e:
        say(f"edit mode with nothing selected: '{e}'")
    bpy.ops.object.mode_set(mode="OBJECT")

    # -- a failing nurnie: its one line, the temporary folder left out, nothing imported, nothing remembered
    os.environ.update(FAKE_LOG=os.path.join(work, "args"), FAKE_HULL=os.path.join(work, "hull-seen.obj"),
                      REAL_NURNIE=real_nurnie, PLATE=plate, FAKE_MODE="fail")
    select([hull], hull)
    before = collections_now()
    r, err = operator(program=fake, style="borg", seed=5)
    if r is not None or not err:
        fail(f"a failing nurnie: {r}, no error reported")
    if "nurnie: hull.obj: has no faces" not in err or "second line" in err:
        fail(f"a failing nurnie: the report is not nurnie's first line: {err!r}")
    if collections_now() != before or bpy.context.scene.nurnie.seed != 1 or bpy.context.scene.nurnie.style != "imperial":
        fail("a failing nurnie: something was imported or remembered")
    say(f"a failing nurnie: reported as '{err.strip().splitlines()[-1]}', nothing imported or remembered")

    # -- a working (stand-in) nurnie: its command line, the import, the settings kept
    os.environ["FAKE_MODE"] = "ok"
    r, err = operator(program=fake, style="borg", seed=5, symmetry="none")
    if r != {"FINISHED"}:
        fail(f"the run: {r} {err}")
    with open(os.environ["FAKE_LOG"]) as fh:
        got = fh.read().split("\n")[:-1]
    if got[:2] != ["run", "borg"] or os.path.basename(got[2]) != "hull.obj" or got[3:5] != ["--seed", "5"] or \
            "--instances" not in got or got[got.index("--symmetry") + 1] != "none" or "--scale" in got:
        fail(f"the command line: {got}")
    if os.path.exists(got[2]):
        fail(f"the temporary hull {got[2]} is left behind")
    v, f = read_obj(os.environ["FAKE_HULL"])
    if len(v) != 8 or len(f) != 6:
        fail(f"the hull nurnie was given: {len(v)} vertices, {len(f)} faces")
    new = collections_now() - before
    (lo, hi), n = imported_box(new)
    s = bpy.context.scene.nurnie
    if (s.style, s.seed, s.symmetry, s.instances) != ("borg", 5, "none", True):
        fail(f"the settings kept: {s.style} {s.seed} {s.symmetry} {s.instances}")
    say(f"a run: nurnie {' '.join(os.path.basename(a) for a in got)}; {len(new)} collections, {n} meshes shown")
    # Again with the seed alone: the rest as last time.
    r, err = operator(program=fake, seed=6)
    with open(os.environ["FAKE_LOG"]) as fh:
        got = fh.read().split("\n")[:-1]
    if r != {"FINISHED"} or got[1] != "borg" or got[got.index("--seed") + 1] != "6" or "--symmetry" not in got:
        fail(f"a second run with the seed alone: {r} {err} {got}")
    say("a second run with the seed alone: style and symmetry as last time")

    if real != "1":
        say("the real nurnie on a hull: not run (nurnie has no frame command yet)")
        return
    # -- the real nurnie on the hull: the ship lands on it, in world space
    bpy.context.scene.nurnie.symmetry = "auto"
    for name, mode in (("object", "OBJECT"), ("top face", "EDIT")):
        select([hull], hull)
        if mode == "EDIT":
            bpy.ops.object.mode_set(mode="EDIT")
            bpy.ops.mesh.select_all(action="DESELECT")
            bpy.ops.object.mode_set(mode="OBJECT")
            for p in hull.data.polygons:
                p.select = p.normal.z > 0.5
            bpy.ops.object.mode_set(mode="EDIT")
        before = collections_now()
        r, err = operator(program=real_nurnie, style="plates", seed=2)
        if r != {"FINISHED"}:
            fail(f"the real nurnie on the {name}: {r} {err}")
        (lo, hi), n = imported_box(collections_now() - before)
        want_lo, want_hi = (-10, -5, -3), (30, 5, 3)
        if name == "top face":
            want_lo = (-10, -5, 3)
        grown = 5  # the plates style's tallest nurnie, and some
        inside = all(want_lo[k] - grown <= lo[k] and hi[k] <= want_hi[k] + grown for k in range(3))
        covers = all(lo[k] <= want_lo[k] + 1 and hi[k] >= want_hi[k] - 1 for k in range(3))
        if not inside or not covers:
            fail(f"the real nurnie on the {name}: the ship's box {lo} .. {hi} is not on the hull's "
                 f"{want_lo} .. {want_hi}")
        say(f"the real nurnie on the {name}: {n} meshes, box {[round(x, 2) for x in lo]} .. "
            f"{[round(x, 2) for x in hi]}")
        if mode == "EDIT":
            bpy.ops.object.mode_set(mode="OBJECT")

    # -- the corvette of the hull fixtures, modelled here by make_hulls.py: seven
    # boxes pushed into one another, as a user leaves them
    spec = importlib.util.spec_from_file_location(
        "make_hulls", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "hulls", "make_hulls.py"))
    make_hulls = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(make_hulls)
    corvette = make_hulls.corvette()
    corvette.location = (0, 100, 0)  # away from the other hull, so that the two cannot be confused
    select([corvette], corvette)
    before = collections_now()
    r, err = operator(program=real_nurnie, style="imperial", seed=3)
    if r != {"FINISHED"}:
        fail(f"the real nurnie on the corvette: {r} {err}")
    (lo, hi), n = imported_box(collections_now() - before)
    want_lo, want_hi = (-11, 67, -3), (11, 130, 15)
    grown = 5
    inside = all(want_lo[k] - grown <= lo[k] and hi[k] <= want_hi[k] + grown for k in range(3))
    covers = all(lo[k] <= want_lo[k] + 1 and hi[k] >= want_hi[k] - 1 for k in range(3))
    if not inside or not covers:
        fail(f"the real nurnie on the corvette: the ship's box {lo} .. {hi} is not on the hull's {want_lo} .. {want_hi}")
    say(f"the real nurnie on the corvette: {n} meshes, box {[round(x, 2) for x in lo]} .. {[round(x, 2) for x in hi]}")


main(sys.argv)
say("all good")
