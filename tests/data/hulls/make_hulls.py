# The hull fixtures of tests/cli/test_hulls.sh, modelled in Blender as a user
# would and written by Blender's own exporters, so that nurnie's mesh readers
# are fed what artists' files really hold (quads, n-gons, normals, UVs, the
# exporters' headers and axis conventions).
#
#   blender --background --factory-startup --python tests/data/hulls/make_hulls.py -- OUTDIR
#
# Ship scale: one unit is one metre (a corvette is some 60 m long). Blender is
# Z-up with -Y forward; every file is exported Y-up (the OBJ and glTF
# exporters' default, and the ply exporter told so), so the three formats of a
# hull hold the same coordinates, and x stays x: every hull that is symmetric
# is symmetric about x = 0.
#
# The hulls (OBJ each; glb and ply for a few):
#   corvette     several overlapping boxes joined into one object (no booleans)
#   wedge        a prism whose top and bottom faces are triangles
#   bow          a box with a tapered bow
#   tank         a 24-sided cylinder lying on a box
#   monkey       Suzanne, scaled up: the organic case (not closed: eyes apart)
#   segments     a SpaceshipGenerator-style hull: a box extruded in segments
#                of seeded random scale, with inset and extruded details,
#                mirrored about x
#   open         a box without its top
#   nonmanifold  two boxes sharing one edge (four faces on it)
#   crossing     two boxes crossing each other at an angle (self-intersecting)
import math
import os
import random
import sys

import bmesh
import bpy
from mathutils import Matrix, Vector

SEED = 1  # segments' details; changing it changes the committed fixtures
GLB = ("corvette", "wedge", "monkey")
PLY = ("bow", "tank", "segments")


def fresh_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def mesh_object(name, bm):
    me = bpy.data.meshes.new(name)
    bm.to_mesh(me)
    bm.free()
    ob = bpy.data.objects.new(name, me)
    bpy.context.scene.collection.objects.link(ob)
    return ob


def add_box(bm, lo, hi):
    """An axis-aligned box from corner lo to corner hi, outward quads."""
    m = Matrix.Diagonal([(h - l) / 2 for l, h in zip(lo, hi)] + [1]).to_4x4()
    m.translation = Vector([(l + h) / 2 for l, h in zip(lo, hi)])
    return bmesh.ops.create_cube(bm, size=2, matrix=m)["verts"]


def add_box_sorted(bm, x, y, z):
    return add_box(bm, (x[0], y[0], z[0]), (x[1], y[1], z[1]))


def corvette():
    # Several boxes overlapping as a kitbasher leaves them: a hull, a keel, a
    # superstructure, a bridge, two engine pods and an engine block, joined.
    bm = bmesh.new()
    add_box(bm, (-7, -30, 0), (7, 30, 8))
    add_box(bm, (-4, -26, -3), (4, 24, 1))
    add_box(bm, (-4, -8, 6), (4, 14, 13))
    add_box(bm, (-3, 10, 12), (3, 16, 15))
    add_box_sorted(bm, (6, 11), (-28, 1), (1, 7))
    add_box_sorted(bm, (-11, -6), (-28, 1), (1, 7))
    add_box(bm, (-5, -33, 1), (5, -28, 7))
    return mesh_object("corvette", bm)


def wedge():
    # A triangular prism, apex forward (+y): top and bottom are triangles.
    bm = bmesh.new()
    tri = [(-12, -20), (12, -20), (0, 34)]
    bot = [bm.verts.new((x, y, 0)) for x, y in tri]
    top = [bm.verts.new((x, y, 5)) for x, y in tri]
    bm.faces.new(list(reversed(bot)))
    bm.faces.new(top)
    for i in range(3):
        j = (i + 1) % 3
        bm.faces.new((bot[i], bot[j], top[j], top[i]))
    bmesh.ops.recalc_face_normals(bm, faces=bm.faces)
    return mesh_object("wedge", bm)


def front_face(bm, y):
    return next(f for f in bm.faces if abs(f.calc_center_median().y - y) < 1e-6 and f.normal.y > 0.5)


def bow():
    # A box whose front is extruded and scaled down twice: a tapered bow.
    bm = bmesh.new()
    add_box(bm, (-8, -25, 0), (8, 20, 9))
    face = front_face(bm, 20)
    for length, shrink in ((12, 0.6), (9, 0.35)):
        r = bmesh.ops.extrude_face_region(bm, geom=[face])
        verts = [e for e in r["geom"] if isinstance(e, bmesh.types.BMVert)]
        bmesh.ops.translate(bm, verts=verts, vec=(0, length, 0))
        c = sum((v.co for v in verts), Vector()) / len(verts)
        # Narrower and lower towards the tip, its keel line rising.
        bmesh.ops.scale(bm, verts=verts, vec=(shrink, 1, shrink), space=Matrix.Translation(-c))
        bmesh.ops.translate(bm, verts=verts, vec=(0, 0, 1.5))
        bmesh.ops.delete(bm, geom=[face], context="FACES")
        face = next(e for e in r["geom"] if isinstance(e, bmesh.types.BMFace))
    bmesh.ops.recalc_face_normals(bm, faces=bm.faces)
    return mesh_object("bow", bm)


def tank():
    # A 24-sided cylinder lying along the ship on a box, sunk into it a little.
    bpy.ops.mesh.primitive_cube_add(size=1)
    base = bpy.context.active_object
    base.scale = (14, 44, 5)
    base.location = (0, 0, 2.5)
    bpy.ops.mesh.primitive_cylinder_add(vertices=24, radius=5, depth=36, location=(0, -1, 9),
                                        rotation=(math.pi / 2, 0, 0))
    cyl = bpy.context.active_object
    for ob in (base, cyl):
        ob.select_set(True)
    bpy.context.view_layer.objects.active = base
    bpy.ops.object.transform_apply(location=True, rotation=True, scale=True)
    bpy.ops.object.join()
    base.name = "tank"
    return base


def monkey():
    bpy.ops.mesh.primitive_monkey_add(size=2)
    ob = bpy.context.active_object
    ob.scale = (12, 12, 12)  # some 32 m across the ears
    bpy.ops.object.transform_apply(location=True, rotation=True, scale=True)
    ob.name = "monkey"
    return ob


def segments():
    # After Michael Davies' SpaceshipGenerator: a box, its front face extruded
    # in segments of random length and scale; then, on the +x half, random
    # faces inset or pulled out for detail; then mirrored about x.
    rng = random.Random(SEED)
    bm = bmesh.new()
    add_box(bm, (-5, -4, 0), (5, 4, 6))
    face = front_face(bm, 4)
    for _ in range(7):
        r = bmesh.ops.extrude_face_region(bm, geom=[face])
        verts = [e for e in r["geom"] if isinstance(e, bmesh.types.BMVert)]
        bmesh.ops.translate(bm, verts=verts, vec=(0, rng.uniform(5, 10), 0))
        c = sum((v.co for v in verts), Vector()) / len(verts)
        s = rng.uniform(0.75, 1.25)
        bmesh.ops.scale(bm, verts=verts, vec=(s, 1, rng.uniform(0.8, 1.2)), space=Matrix.Translation(-c))
        bmesh.ops.delete(bm, geom=[face], context="FACES")
        face = next(e for e in r["geom"] if isinstance(e, bmesh.types.BMFace))
    # The +x half alone; the mirror makes the other.
    bmesh.ops.bisect_plane(bm, geom=bm.verts[:] + bm.edges[:] + bm.faces[:], plane_co=(0, 0, 0),
                           plane_no=(1, 0, 0), clear_inner=True)
    # A lengthwise cut off the centre line, so that the deck and belly have
    # faces of their own on the +x half to detail.
    bmesh.ops.bisect_plane(bm, geom=bm.verts[:] + bm.edges[:] + bm.faces[:], plane_co=(1.5, 0, 0),
                           plane_no=(1, 0, 0))
    # In an order of their own (by centre), not of Blender's memory pools, so
    # that the seed alone decides which faces get detail.
    half = sorted((f for f in bm.faces if min(v.co.x for v in f.verts) > 1e-4),
                  key=lambda f: tuple(round(c, 4) for c in f.calc_center_median()))
    rng.shuffle(half)
    for k, f in enumerate(half[:12]):
        if not f.is_valid:
            continue
        r = bmesh.ops.inset_individual(bm, faces=[f], thickness=rng.uniform(0.3, 0.8), depth=0)
        if k % 2 == 0:  # pulled out: a block standing on the face
            out = bmesh.ops.extrude_face_region(bm, geom=[f])
            verts = [e for e in out["geom"] if isinstance(e, bmesh.types.BMVert)]
            bmesh.ops.translate(bm, verts=verts, vec=f.normal * rng.uniform(0.5, 2.0))
            bmesh.ops.delete(bm, geom=[f], context="FACES")
        else:  # pushed in: a recess
            bmesh.ops.translate(bm, verts=f.verts, vec=-f.normal * rng.uniform(0.2, 0.6))
    # Close the cut at x = 0 by mirroring, welding the seam.
    bmesh.ops.mirror(bm, geom=bm.verts[:] + bm.edges[:] + bm.faces[:], axis="X", merge_dist=1e-4)
    bmesh.ops.remove_doubles(bm, verts=bm.verts, dist=1e-4)
    bmesh.ops.recalc_face_normals(bm, faces=bm.faces)
    return mesh_object("segments", bm)


def open_box():
    bm = bmesh.new()
    add_box(bm, (-8, -20, 0), (8, 20, 6))
    top = [f for f in bm.faces if f.normal.z > 0.5]
    bmesh.ops.delete(bm, geom=top, context="FACES_ONLY")
    return mesh_object("open", bm)


def nonmanifold():
    # The second box touches the first along one edge only, welded: that edge
    # has four faces.
    bm = bmesh.new()
    add_box(bm, (-10, -10, 0), (0, 10, 8))
    add_box(bm, (0, -10, 8), (10, 10, 16))
    bmesh.ops.remove_doubles(bm, verts=bm.verts, dist=1e-4)
    return mesh_object("nonmanifold", bm)


def crossing():
    # Two long boxes crossing at 40 degrees through each other, one object.
    bm = bmesh.new()
    add_box(bm, (-4, -25, 0), (4, 25, 6))
    verts = add_box(bm, (-3, -22, 1), (3, 22, 7))
    bmesh.ops.rotate(bm, verts=verts, cent=(0, 0, 0), matrix=Matrix.Rotation(math.radians(40), 3, "Z"))
    return mesh_object("crossing", bm)


HULLS = {
    "corvette": corvette,
    "wedge": wedge,
    "bow": bow,
    "tank": tank,
    "monkey": monkey,
    "segments": segments,
    "open": open_box,
    "nonmanifold": nonmanifold,
    "crossing": crossing,
}


def select_only(ob):
    for o in bpy.context.scene.objects:
        o.select_set(o == ob)
    bpy.context.view_layer.objects.active = ob


def export(ob, name, out):
    select_only(ob)
    path = os.path.join(out, name)
    # Blender 3.4's own OBJ exporter (C++), as File > Export > Wavefront writes it.
    bpy.ops.wm.obj_export(filepath=path + ".obj", export_selected_objects=True, export_materials=False,
                          export_uv=True, export_normals=True, apply_modifiers=True)
    if name in GLB:
        bpy.ops.export_scene.gltf(filepath=path + ".glb", export_format="GLB", use_selection=True,
                                  export_materials="NONE", export_texcoords=False, export_normals=True,
                                  export_animations=False)
    if name in PLY:
        bpy.ops.export_mesh.ply(filepath=path + ".ply", use_selection=True, use_normals=True,
                                use_uv_coords=False, use_colors=False, axis_forward="-Z", axis_up="Y")


def main(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    if len(args) != 1:
        print("usage: blender -b --factory-startup --python make_hulls.py -- OUTDIR", file=sys.stderr)
        sys.exit(2)
    out = args[0]
    os.makedirs(out, exist_ok=True)
    for name, make in HULLS.items():
        fresh_scene()
        ob = make()
        export(ob, name, out)
        me = ob.data
        print(f"make_hulls: {name}: {len(me.vertices)} vertices, {len(me.polygons)} faces")


if __name__ == "__main__":  # not when tests/blender/check_on_selection.py borrows a hull
    main(sys.argv)
