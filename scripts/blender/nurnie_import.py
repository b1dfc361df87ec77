# nurnie ship importer for Blender: reads the glb files nurnie writes, plain or
# with EXT_mesh_gpu_instancing, at the size of a whole ship.
#
# As an add-on: File > Import > nurnie ship (.glb); and "nurnie on selection"
#               (Object menu, edit mode's Face menu, the sidebar's nurnie tab):
#               the selected faces or objects written as a hull, `nurnie run
#               STYLE HULL.obj --instances`, and the ship imported.
# Headless:     blender -b --python nurnie_import.py -- ship.glb [--save ship.blend]
# As a module:  import_glb(path, context=None) -> summary dict
#
# Blender's own glTF importer refuses files that require EXT_mesh_gpu_instancing
# (3.x) or makes one object per instance (4.x), which is useless at millions;
# here every prototype mesh gets one point cloud-like mesh object for the whole
# ship and a Geometry Nodes modifier that instances the prototype on its points.
#
# A file written with --lod (MSFT_lod) has its coarser levels imported too,
# each in a collection of its own under the ship's ("ship LOD1", ...),
# excluded from the view layer, so that the scene shows the finest level and
# a level is one checkbox away.
#
# `nurnie run --compress` files (KHR_mesh_quantization, EXT_meshopt_compression)
# are read here too, decoded by the meshoptimizer library (libmeshoptimizer2d on
# Debian; NURNIE_MESHOPT may name the library file) through ctypes. Enabled as
# an add-on, this module also teaches Blender's own glTF importer
# EXT_meshopt_compression (glTF2ImportUserExtension, below), which it lacks.

bl_info = {
    "name": "nurnie ship importer",
    "author": "nurnie",
    "version": (1, 1, 0),
    "blender": (3, 4, 0),
    "location": "File > Import > nurnie ship (.glb); Object > nurnie on selection; Sidebar > nurnie",
    "description": "Import nurnie's glb ships, with their instanced shapes as Geometry Nodes instances, "
                   "and grow a ship on the selection",
    "category": "Import-Export",
}

import json
import os
import struct
import sys
import time

import bpy

try:
    import numpy as np
except ImportError:  # Debian's Blender does not pull numpy in by itself
    np = None

GLB_MAGIC = 0x46546C67  # "glTF"
CHUNK_JSON = 0x4E4F534A
CHUNK_BIN = 0x004E4942
GL_FLOAT = 5126
GL_UNSIGNED_INT = 5125
GL_TRIANGLES = 4
INSTANCING = "EXT_mesh_gpu_instancing"
LOD = "MSFT_lod"
COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}
GL_BYTE = 5120
GL_UNSIGNED_SHORT = 5123
DTYPES = {GL_FLOAT: "<f4", GL_UNSIGNED_INT: "<u4", GL_UNSIGNED_SHORT: "<u2", GL_BYTE: "i1"}
SIZES = {GL_FLOAT: 4, GL_UNSIGNED_INT: 4, GL_UNSIGNED_SHORT: 2, GL_BYTE: 1}
QUANTIZATION = "KHR_mesh_quantization"
MESHOPT = "EXT_meshopt_compression"

ROTATION_ATTR = "nurnie_rotation"
SCALE_ATTR = "nurnie_scale"
GROUP_NAME = "nurnie instancer"
GROUP_TAG = "nurnie_instancer"
PROTOTYPES_NAME = "nurnie prototypes"


class NurnieImportError(Exception):
    """A file that is not what nurnie writes; the message names the file."""


def _is_index(v):
    return isinstance(v, int) and not isinstance(v, bool) and v >= 0


# ---- EXT_meshopt_compression, through the meshoptimizer library ----------------

_MESHOPT_LIB = None


def _meshopt():
    """The meshoptimizer library's two decoders, or None when it is not found."""
    global _MESHOPT_LIB
    if _MESHOPT_LIB is None:
        import ctypes
        import ctypes.util
        _MESHOPT_LIB = False
        for name in (os.environ.get("NURNIE_MESHOPT"), ctypes.util.find_library("meshoptimizer"),
                     "libmeshoptimizer.so.2d", "libmeshoptimizer.so", "libmeshoptimizer.dylib", "meshoptimizer.dll"):
            if not name:
                continue
            try:
                lib = ctypes.CDLL(name)
            except OSError:
                continue
            for f in (lib.meshopt_decodeVertexBuffer, lib.meshopt_decodeIndexBuffer):
                f.restype = ctypes.c_int
                f.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.c_size_t, ctypes.c_char_p, ctypes.c_size_t]
            _MESHOPT_LIB = lib
            break
    return _MESHOPT_LIB or None


def meshopt_decode(src, ext, length, fail):
    """The bytes of a buffer view from its EXT_meshopt_compression object ext
    (src: the compressed buffer), length bytes; fail(msg) raises."""
    import ctypes
    lib = _meshopt()
    if lib is None:
        fail(f"it is compressed ({MESHOPT}) and the meshoptimizer library is not found "
             "(install libmeshoptimizer2d, or set NURNIE_MESHOPT to the library file)")
    off, n, stride, count = ext.get("byteOffset", 0), ext.get("byteLength"), ext.get("byteStride"), ext.get("count")
    mode, filt = ext.get("mode"), ext.get("filter", "NONE")
    if not all(_is_index(x) for x in (off, n, stride, count)) or off + n > len(src) or stride * count != length \
            or filt != "NONE" or mode not in ("ATTRIBUTES", "TRIANGLES"):
        fail(f"a {MESHOPT} buffer view is malformed or of a kind nurnie does not write")
    out = bytearray(length or 1)
    dst = (ctypes.c_char * len(out)).from_buffer(out)
    decode = lib.meshopt_decodeVertexBuffer if mode == "ATTRIBUTES" else lib.meshopt_decodeIndexBuffer
    if decode(ctypes.addressof(dst), count, stride, bytes(src[off:off + n]), n) != 0:
        fail(f"a {MESHOPT} buffer view does not decode")
    del dst
    return memoryview(out)[:length]


class glTF2ImportUserExtension:
    """Blender's own glTF importer, with this add-on enabled, takes
    EXT_meshopt_compression: the compressed views are decoded into their
    fallback buffers before it reads any (it knows KHR_mesh_quantization)."""

    def __init__(self):
        from io_scene_gltf2.io.com.gltf2_io_extensions import Extension
        self.extensions = [Extension(name=MESHOPT, extension={}, required=True)]

    def gather_import_gltf_before_hook(self, gltf):
        filled = {}
        for view in gltf.data.buffer_views or []:
            ext = (view.extensions or {}).get(MESHOPT)
            if ext is None:
                continue
            src_i = ext.get("buffer")
            if src_i not in gltf.buffers:
                gltf.load_buffer(src_i)
            if view.buffer not in filled:
                filled[view.buffer] = bytearray(gltf.data.buffers[view.buffer].byte_length)
            start = view.byte_offset or 0

            def fail(msg):
                raise ImportError(f"{gltf.filename}: {msg}")
            filled[view.buffer][start:start + view.byte_length] = meshopt_decode(
                gltf.buffers[src_i], ext, view.byte_length, fail)
        for i, data in filled.items():
            gltf.buffers[i] = memoryview(data)


# ---- reading the glb ---------------------------------------------------------


class Glb:
    """The checked JSON and BIN chunks of one glb, with numpy views of its accessors."""

    def __init__(self, path):
        self.path = path
        try:
            with open(path, "rb") as f:
                self.data = f.read()
        except OSError as e:
            raise NurnieImportError(f"{path}: cannot read it: {e.strerror or e}") from None
        self._split()
        self._check_top()
        self._views = {}
        self._decoded = {}

    def fail(self, what):
        raise NurnieImportError(f"{self.path}: {what}")

    def _split(self):
        d = self.data
        if len(d) < 20:
            self.fail("not a glb file (too short for its header)")
        magic, version, total = struct.unpack_from("<III", d, 0)
        if magic != GLB_MAGIC:
            self.fail("not a glb file (no glTF magic)")
        if version != 2:
            self.fail(f"glb version {version}, not 2")
        if total != len(d):
            self.fail(f"its header says {total} bytes but the file has {len(d)} (truncated or padded)")
        jlen, jtype = struct.unpack_from("<II", d, 12)
        if jtype != CHUNK_JSON:
            self.fail("the first chunk is not JSON")
        if jlen % 4 or 20 + jlen > total:
            self.fail("the JSON chunk's length is wrong")
        try:
            self.doc = json.loads(d[20:20 + jlen].decode("utf-8"))
        except (UnicodeDecodeError, ValueError) as e:
            self.fail(f"its JSON does not parse: {e}")
        at = 20 + jlen
        self.bin = memoryview(b"")
        if at < total:
            if at + 8 > total:
                self.fail("truncated chunk header after the JSON")
            blen, btype = struct.unpack_from("<II", d, at)
            if btype != CHUNK_BIN:
                self.fail("the second chunk is not BIN")
            if blen % 4 or at + 8 + blen != total:
                self.fail("the BIN chunk's length does not match the file")
            self.bin = memoryview(d)[at + 8:at + 8 + blen]

    def _check_top(self):
        doc = self.doc
        if not isinstance(doc, dict) or not isinstance(doc.get("asset"), dict):
            self.fail("its JSON is not a glTF document")
        if doc["asset"].get("version") != "2.0":
            self.fail(f"glTF version {doc['asset'].get('version')!r}, not 2.0")
        for ext in doc.get("extensionsRequired", []):
            if ext not in (INSTANCING, QUANTIZATION, MESHOPT):
                self.fail(f"it requires the extension {ext}, which nurnie does not write")
        buffers = doc.get("buffers", [])
        # --compress: a second buffer, the fallback of EXT_meshopt_compression,
        # without bytes: its views are decoded from the first.
        if isinstance(buffers, list) and len(buffers) == 2 and isinstance(buffers[1], dict) and \
                buffers[1].get("extensions", {}).get(MESHOPT, {}).get("fallback") is True:
            buffers = buffers[:1]
        if not isinstance(buffers, list) or len(buffers) > 1:
            self.fail("nurnie writes one buffer at most")
        if buffers:
            b = buffers[0]
            if not isinstance(b, dict) or "uri" in b or not _is_index(b.get("byteLength")):
                self.fail("its buffer is not the glb's BIN chunk")
            # The chunk is the buffer padded to a multiple of 4.
            if not (b["byteLength"] <= len(self.bin) < b["byteLength"] + 4):
                self.fail(f"its buffer is {b['byteLength']} bytes but the BIN chunk {len(self.bin)}")
            self.bin = self.bin[:b["byteLength"]]

    def item(self, array, i, what):
        a = self.doc.get(array)
        if not isinstance(a, list) or not _is_index(i) or i >= len(a) or not isinstance(a[i], dict):
            self.fail(f"{what} refers to {array}[{i}], which does not exist")
        return a[i]

    def view_bytes(self, vi, v, name):
        """A buffer view's bytes and where they start: the BIN chunk, or its
        EXT_meshopt_compression data decoded (once)."""
        ext = v.get("extensions", {}).get(MESHOPT) if isinstance(v.get("extensions"), dict) else None
        if ext is None:
            if v.get("buffer") != 0:
                self.fail(f"the buffer view of {name} is malformed")
            return self.bin, v.get("byteOffset", 0)
        if vi not in self._decoded:
            self._decoded[vi] = meshopt_decode(self.bin, ext, v.get("byteLength"), self.fail)
        return self._decoded[vi], 0

    def accessor(self, i, type_, ctype, what, ctypes_ok=()):
        """Accessor i as an (count, components) array viewing the BIN chunk, checked.
        ctypes_ok: other componentTypes taken (KHR_mesh_quantization's), as floats
        (normalized ones mapped to [0, 1] or [-1, 1])."""
        key = (i, type_, ctype)
        if key in self._views:
            return self._views[key]
        a = self.item("accessors", i, what)
        name = f"accessor {i} ({what})"
        got = a.get("componentType")
        if a.get("type") != type_ or (got != ctype and got not in ctypes_ok):
            self.fail(f"{name} is {a.get('type')}/{a.get('componentType')}, wanted {type_}/{ctype}")
        if (a.get("normalized") and got == ctype) or "sparse" in a:
            self.fail(f"{name} is normalized or sparse, which nurnie does not write")
        count, aoff = a.get("count"), a.get("byteOffset", 0)
        if not _is_index(count) or not _is_index(aoff) or aoff % SIZES[got]:
            self.fail(f"{name} has a bad count or byteOffset")
        vi = a.get("bufferView")
        v = self.item("bufferViews", vi, name)
        voff, vlen, stride = v.get("byteOffset", 0), v.get("byteLength"), v.get("byteStride")
        ncomp = COMPONENTS[type_]
        size = SIZES[got] * ncomp
        if not _is_index(voff) or not _is_index(vlen) or voff % 4:
            self.fail(f"the buffer view of {name} is malformed")
        if stride is None:
            stride = size
        elif not _is_index(stride) or stride % 4 or not size <= stride <= 252:
            self.fail(f"the buffer view of {name} has a bad byteStride")
        data, start = self.view_bytes(vi, v, name)
        if start + vlen > len(data):
            self.fail(f"the buffer view of {name} reaches past the BIN chunk")
        if count and aoff + stride * (count - 1) + size > vlen:
            self.fail(f"{name} reaches past its buffer view")
        arr = np.ndarray((count, ncomp), DTYPES[got], data, start + aoff if count else 0, (stride, SIZES[got]))
        if got != ctype:
            arr = arr.astype(np.float32)
            if a.get("normalized"):
                arr = arr / np.float32(65535 if got == GL_UNSIGNED_SHORT else 127)
                np.maximum(arr, -1, out=arr)
        self._views[key] = arr
        return arr


# ---- geometry helpers --------------------------------------------------------


def _weld(pos):
    """Corners at exactly equal positions merged: (unique positions, index per corner)."""
    n = len(pos)
    if n == 0:
        return pos, np.zeros(0, np.int64)
    p = pos + np.float32(0)  # -0.0 becomes +0.0, so the bits below compare as the floats do
    bits = p.view(np.uint32).astype(np.uint64)
    # A 64-bit mix of the three words sorts far faster than the 12-byte triples;
    # a collision is caught by the check below and settled by an exact sort.
    h = (bits[:, 0] * np.uint64(0x9E3779B97F4A7C15)) ^ (bits[:, 1] * np.uint64(0xC2B2AE3D27D4EB4F)) ^ \
        (bits[:, 2] * np.uint64(0x165667B19E3779F9))
    order = np.argsort(h, kind="stable")
    sh = h[order]
    first = np.empty(n, bool)
    first[0] = True
    np.not_equal(sh[1:], sh[:-1], out=first[1:])
    inverse = np.empty(n, np.int64)
    inverse[order] = np.cumsum(first) - 1
    uniq = p[order[first]]
    if np.array_equal(uniq[inverse], p):
        return uniq, inverse
    key = (bits[:, 0] << np.uint64(32)) | bits[:, 1]
    order = np.lexsort((bits[:, 2], key))
    sk, sz = key[order], bits[order, 2]
    first[1:] = (sk[1:] != sk[:-1]) | (sz[1:] != sz[:-1])
    inverse[order] = np.cumsum(first) - 1
    return p[order[first]], inverse


def _to_z_up(v):
    """glTF's Y-up to Blender's Z-up, as Blender's importer does: (x, y, z) -> (x, -z, y)."""
    out = np.empty_like(v)
    out[:, 0] = v[:, 0]
    out[:, 1] = -v[:, 2]
    out[:, 2] = v[:, 1]
    return out


def _euler_xyz_z_up(q):
    """Blender Euler XYZ angles (R = Rz Ry Rx) of C R(q), C the Y-up to Z-up turn.

    The conversion is folded in here so that the prototype meshes stay raw in
    their unit cube: an instance's world is C T R S p = (C t) + (C R) S p.
    """
    # Normalized in float64: the formulas below assume an exact rotation, and a
    # float32 quaternion's 1e-7 off unit would swamp the small terms at gimbal lock.
    q = q.astype(np.float64)
    q /= np.sqrt((q * q).sum(1))[:, None]
    x, y, z, w = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    # Only the entries the angles need (row 0 of R enters as m00 alone).
    r00 = 1 - 2 * (y * y + z * z)
    r10 = 2 * (x * y + z * w)
    r11 = 1 - 2 * (x * x + z * z)
    r12 = 2 * (y * z - x * w)
    r20 = 2 * (x * z - y * w)
    r21 = 2 * (y * z + x * w)
    r22 = 1 - 2 * (x * x + y * y)
    # C's rows are (1,0,0), (0,0,-1), (0,1,0): M = C R has rows r0, -r2, r1.
    m00, m10, m20 = r00, -r20, r10
    m11, m12 = -r21, -r22
    m21, m22 = r11, r12
    cy = np.hypot(m00, m10)
    out = np.empty((len(q), 3), np.float64)
    out[:, 1] = np.arctan2(-m20, cy)
    # At gimbal lock (cos y = 0) only x - z or x + z is defined; put it all on x.
    # Either branch is off by about 1e-8 at this bound (sqrt of float64's epsilon).
    ok = cy > 1e-8
    out[:, 0] = np.where(ok, np.arctan2(m21, m22), np.arctan2(-m12, m11))
    out[:, 2] = np.where(ok, np.arctan2(m10, m00), 0.0)
    return out.astype(np.float32)


def _flat_faces(mesh, nfaces):
    """Flat shading: 3.4 keeps it as a face flag that is off on new faces; 3.5
    and later store a sharp_face attribute whose absence means smooth."""
    if bpy.app.version >= (3, 5, 0):
        a = mesh.attributes.get("sharp_face") or mesh.attributes.new("sharp_face", "BOOLEAN", "FACE")
        a.data.foreach_set("value", np.ones(nfaces, bool))


_LOOP_TOTAL_WRITABLE = None


def _build_mesh(name, verts, tris, uvs, slot_of_face):
    """A Blender mesh of triangles from numpy arrays, with no per-element Python."""
    global _LOOP_TOTAL_WRITABLE
    mesh = bpy.data.meshes.new(name)
    nf = len(tris)
    mesh.vertices.add(len(verts))
    mesh.vertices.foreach_set("co", np.ascontiguousarray(verts, np.float32).ravel())
    mesh.loops.add(3 * nf)
    mesh.loops.foreach_set("vertex_index", np.ascontiguousarray(tris, np.int32).ravel())
    mesh.polygons.add(nf)
    mesh.polygons.foreach_set("loop_start", np.arange(0, 3 * nf, 3, dtype=np.int32))
    if _LOOP_TOTAL_WRITABLE is None:
        # In later versions a face's size follows from the next face's start, read-only.
        _LOOP_TOTAL_WRITABLE = not bpy.types.MeshPolygon.bl_rna.properties["loop_total"].is_readonly
    if _LOOP_TOTAL_WRITABLE:
        mesh.polygons.foreach_set("loop_total", np.full(nf, 3, np.int32))
    if nf and slot_of_face.any():
        # A generic face attribute since 3.4: the fast raw path, unlike polygons' property.
        a = mesh.attributes.get("material_index") or mesh.attributes.new("material_index", "INT", "FACE")
        a.data.foreach_set("value", np.ascontiguousarray(slot_of_face, np.int32))
    _flat_faces(mesh, nf)
    if uvs is not None:
        uv = mesh.uv_layers.new(name="UVMap", do_init=False)
        uv.data.foreach_set("uv", np.ascontiguousarray(uvs, np.float32).ravel())
    mesh.update(calc_edges=True)
    return mesh


# ---- the importer ------------------------------------------------------------


class _Importer:
    def __init__(self, path, context):
        if np is None:
            raise NurnieImportError(f"{path}: this Blender's Python has no numpy "
                                    "(on Debian: apt-get install python3-numpy)")
        self.t0 = time.perf_counter()
        self.path = path
        self.context = context
        self.glb = Glb(path)
        self.materials = {}      # glTF material index -> bpy material
        self.loose_meshes = {}   # glTF mesh index -> (bpy mesh, faces)
        self.geometry = {}       # prototype geometry key -> bpy mesh
        self.prototypes = {}     # (glTF mesh index, mirrored) -> prototype object
        self.instances = {}      # (glTF mesh index, mirrored) -> list of (T, R, S) arrays
        self.objects = []        # loose objects, in file order
        self.instancers = []     # the points objects
        self.meshes = []         # meshes made for prototypes and instancers
        self.collections = []
        self.labels = set()      # prototype names given so far
        self.loose_faces = 0
        self.level = 0           # of detail being walked
        self.sockets = 0

    def discard(self):
        """Remove what a failed import made, so no half a ship is left behind."""
        for obj in self.objects + list(self.prototypes.values()) + self.instancers:
            bpy.data.objects.remove(obj)
        meshes = [m for m, _ in self.loose_meshes.values()] + list(self.geometry.values()) + self.meshes
        for mesh in meshes:
            if mesh.users == 0:
                bpy.data.meshes.remove(mesh)
        for mat in self.materials.values():
            if mat.users == 0:
                bpy.data.materials.remove(mat)
        for coll in self.collections:
            bpy.data.collections.remove(coll)

    # -- materials

    def material(self, i):
        if i is None:
            return None
        if i in self.materials:
            return self.materials[i]
        m = self.glb.item("materials", i, "a primitive")
        pbr = m.get("pbrMetallicRoughness", {})
        if not isinstance(pbr, dict):
            self.glb.fail(f"material {i} has a malformed pbrMetallicRoughness")
        color = pbr.get("baseColorFactor", [1, 1, 1, 1])
        rough, metal = pbr.get("roughnessFactor", 1), pbr.get("metallicFactor", 1)
        nums = color + [rough, metal] if isinstance(color, list) else None
        if not nums or len(color) != 4 or not all(isinstance(x, (int, float)) and not isinstance(x, bool)
                                                  for x in nums):
            self.glb.fail(f"material {i} has a malformed colour, roughness or metallic")
        mat = bpy.data.materials.new(str(m.get("name") or f"material {i}"))
        rgba = [min(1.0, max(0.0, float(c))) for c in color]
        mat.diffuse_color = rgba  # linear, as baseColorFactor is: the viewport's solid colour
        mat.roughness = float(rough)
        mat.metallic = float(metal)
        mat.use_nodes = True
        bsdf = next((n for n in mat.node_tree.nodes if n.type == "BSDF_PRINCIPLED"), None)
        if bsdf is not None:
            bsdf.inputs["Base Color"].default_value = rgba
            bsdf.inputs["Roughness"].default_value = float(rough)
            bsdf.inputs["Metallic"].default_value = float(metal)
        self.materials[i] = mat
        return mat

    # -- meshes

    def primitives(self, mesh_index, what):
        m = self.glb.item("meshes", mesh_index, what)
        prims = m.get("primitives")
        if not isinstance(prims, list) or not prims:
            self.glb.fail(f"mesh {mesh_index} has no primitives")
        out = []
        for k, p in enumerate(prims):
            where = f"mesh {mesh_index} primitive {k}"
            if not isinstance(p, dict) or p.get("mode", GL_TRIANGLES) != GL_TRIANGLES:
                self.glb.fail(f"{where} is not a list of triangles")
            if "targets" in p or "extensions" in p:
                self.glb.fail(f"{where} has morph targets or extensions, which nurnie does not write")
            attrs = p.get("attributes")
            if not isinstance(attrs, dict) or "POSITION" not in attrs:
                self.glb.fail(f"{where} has no POSITION")
            mat = p.get("material")
            if mat is not None:
                self.glb.item("materials", mat, where)
            out.append((where, attrs["POSITION"], attrs.get("TEXCOORD_0"), p.get("indices"), mat))
        return m.get("name"), out

    def read_primitive(self, where, pos_i, uv_i, idx_i):
        g = self.glb
        pos = np.array(g.accessor(pos_i, "VEC3", GL_FLOAT, f"POSITION of {where}", (GL_UNSIGNED_SHORT,)), np.float32)
        if not np.isfinite(pos).all():
            g.fail(f"{where} has a position that is not finite")
        uv = None
        if uv_i is not None:
            uv = np.array(g.accessor(uv_i, "VEC2", GL_FLOAT, f"TEXCOORD_0 of {where}", (GL_UNSIGNED_SHORT,)), np.float32)
            if len(uv) != len(pos):
                g.fail(f"{where}: TEXCOORD_0 and POSITION counts differ")
            if not np.isfinite(uv).all():
                g.fail(f"{where} has a texture coordinate that is not finite")
        if idx_i is None:
            idx = np.arange(len(pos), dtype=np.int64)
        else:
            idx = g.accessor(idx_i, "SCALAR", GL_UNSIGNED_INT, f"indices of {where}")[:, 0].astype(np.int64)
        if len(idx) % 3:
            g.fail(f"{where}: its index count {len(idx)} is not a multiple of 3")
        if len(idx) and idx.max() >= len(pos):
            g.fail(f"{where}: an index is past its {len(pos)} vertices")
        return pos, uv, idx

    def mesh_data(self, mesh_index, what, convert, xf=None):
        """All primitives of a glTF mesh as one welded triangle mesh: vertices,
        triangles, per-loop UVs, slot per face, and the materials of the slots.
        xf: the node's (translation, scale) to place the positions by first."""
        name, prims = self.primitives(mesh_index, what)
        slots, pos_l, uv_l, tri_l, slot_l, base = [], [], [], [], [], 0
        any_uv = any(p[2] is not None for p in prims)
        for where, pos_i, uv_i, idx_i, mat in prims:
            pos, uv, idx = self.read_primitive(where, pos_i, uv_i, idx_i)
            if mat not in slots:
                slots.append(mat)
            pos_l.append(pos)
            if any_uv:
                uv_l.append(uv[idx] if uv is not None else np.zeros((len(idx), 2), np.float32))
            tri_l.append(idx + base)
            slot_l.append(np.full(len(idx) // 3, slots.index(mat), np.int32))
            base += len(pos)
        pos = np.concatenate(pos_l)
        corners = np.concatenate(tri_l)
        if xf is not None:
            pos = (xf[0] + xf[1] * pos.astype(np.float64)).astype(np.float32)
        if convert:
            pos = _to_z_up(pos)
        verts, inverse = _weld(pos)
        tris = inverse[corners].reshape(-1, 3)
        # A face whose corners meet (zero area) cannot share its vertices, as a
        # face may not use one vertex twice: it keeps corners of its own.
        bad = (tris[:, 0] == tris[:, 1]) | (tris[:, 1] == tris[:, 2]) | (tris[:, 0] == tris[:, 2])
        if bad.any():
            nb = int(bad.sum())
            tris[bad] = len(verts) + np.arange(3 * nb).reshape(nb, 3)
            verts = np.concatenate([verts, pos[corners.reshape(-1, 3)[bad].ravel()]])
        uvs = None
        if any_uv:
            uvs = np.concatenate(uv_l)
            uvs[:, 1] = 1 - uvs[:, 1]  # glTF's v runs down the image, Blender's up
        return name, verts, tris, uvs, np.concatenate(slot_l), slots, prims

    def add_materials(self, mesh, slots):
        for mat in slots:
            mesh.materials.append(self.material(mat))

    def loose_mesh(self, mesh_index, what, xf=None):
        key = (mesh_index, None if xf is None else (tuple(xf[0]), tuple(xf[1])))
        if key not in self.loose_meshes:
            name, verts, tris, uvs, slot_of_face, slots, _ = self.mesh_data(mesh_index, what, convert=True, xf=xf)
            mesh = _build_mesh(name or what, verts, tris, uvs, slot_of_face)
            self.add_materials(mesh, slots)
            self.loose_meshes[key] = (mesh, len(tris))
        return self.loose_meshes[key]

    def prototype(self, mesh_index, what, mirrored):
        """The hidden object instanced for glTF mesh mesh_index, raw in its unit
        cube, or its mirror image across z = 0 for the instances that mirror."""
        if (mesh_index, mirrored) in self.prototypes:
            return self.prototypes[(mesh_index, mirrored)]
        name, prims = self.primitives(mesh_index, what)
        # Prototypes of one shape in different materials share accessors: build
        # the geometry once and give each a copy with its own materials.
        slots = []
        for p in prims:
            if p[4] not in slots:
                slots.append(p[4])
        key = (mirrored,) + tuple((p[1], p[2], p[3], slots.index(p[4])) for p in prims)
        base = self.geometry.get(key)
        if base is None:
            name, verts, tris, uvs, slot_of_face, slots, _ = self.mesh_data(mesh_index, what, convert=False)
            if mirrored:
                verts = verts * np.float32([1, 1, -1])
                tris = tris[:, ::-1]  # re-wound, so the mirror image faces outward
                if uvs is not None:
                    uvs = uvs.reshape(-1, 3, 2)[:, ::-1].reshape(-1, 2)
            mesh = _build_mesh(name or f"prototype {mesh_index}", verts, tris, uvs, slot_of_face)
            self.geometry[key] = mesh
        else:
            mesh = base.copy()
            self.meshes.append(mesh)
            mesh.materials.clear()
        self.add_materials(mesh, slots)
        # nurnie names a prototype shape:material; another writer's names may
        # repeat over materials, so those get the material names too.
        label = str(name or f"prototype {mesh_index}") + (" mirrored" if mirrored else "")
        if label in self.labels:
            mats = [str(self.glb.doc["materials"][m].get("name", m)) for m in slots if m is not None]
            label += f" ({', '.join(mats)})"
        self.labels.add(label)
        mesh.name = label
        obj = bpy.data.objects.new(label, mesh)
        self.prototypes[(mesh_index, mirrored)] = obj
        return obj

    # -- nodes

    def instanced_node(self, i, node, ext, xf=None):
        g = self.glb
        where = f"node {i} ({node.get('name', '')})"
        if not isinstance(ext, dict) or not isinstance(ext.get("attributes"), dict):
            g.fail(f"{where}: its {INSTANCING} has no attributes")
        attrs = ext["attributes"]
        for k in attrs:
            if k not in ("TRANSLATION", "ROTATION", "SCALE"):
                g.fail(f"{where}: instance attribute {k} is not one nurnie writes")
        if not attrs:
            g.fail(f"{where}: its {INSTANCING} has no attributes")
        t = attrs.get("TRANSLATION")
        r = attrs.get("ROTATION")
        s = attrs.get("SCALE")
        t = None if t is None else g.accessor(t, "VEC3", GL_FLOAT, f"TRANSLATION of {where}")
        if xf is not None and not (xf[1][0] == xf[1][1] == xf[1][2]):
            g.fail(f"{where}: an instanced node under a scale that is not uniform")
        r = None if r is None else g.accessor(r, "VEC4", GL_FLOAT, f"ROTATION of {where}")
        s = None if s is None else g.accessor(s, "VEC3", GL_FLOAT, f"SCALE of {where}")
        counts = {len(a) for a in (t, r, s) if a is not None}
        if len(counts) != 1:
            g.fail(f"{where}: its instance attributes have different counts")
        n = counts.pop()
        t = np.zeros((n, 3), np.float32) if t is None else np.array(t, np.float32)
        r = np.tile(np.float32([0, 0, 0, 1]), (n, 1)) if r is None else np.array(r, np.float32)
        s = np.ones((n, 3), np.float32) if s is None else np.array(s, np.float32)
        for a, what in ((t, "TRANSLATION"), (r, "ROTATION"), (s, "SCALE")):
            if not np.isfinite(a).all():
                g.fail(f"{where}: a {what} is not finite")
        length = np.sqrt((r.astype(np.float64) ** 2).sum(1))
        if n and np.abs(length - 1).max() > 1e-3:
            g.fail(f"{where}: a ROTATION is not a unit quaternion")
        r = r / length[:, None].astype(np.float32)
        if xf is not None:
            # Under a node's translation tn and uniform scale sn (--compress's
            # dequantisation): tn + sn (T R S p) = (tn + sn T) R (sn S) p.
            t = (xf[0] + xf[1][0] * t.astype(np.float64)).astype(np.float32)
            s = (xf[1][0] * s.astype(np.float64)).astype(np.float32)
        # An instance that mirrors (negative determinant: the port side of a
        # symmetric ship) places the mirrored prototype with its z scale turned
        # positive: T R S p = T R S' (Z p), S' = S Z, Z the flip of z. Blender
        # would re-wind a mirroring instance when it draws it, but not when
        # Realize Instances makes it real, which would leave it inside out.
        flips = np.prod(np.sign(s), axis=1) < 0
        for mirrored in (False, True):
            sel = flips == mirrored
            if not sel.any():
                continue
            sc = s[sel].copy()
            if mirrored:
                sc[:, 2] = -sc[:, 2]
            self.prototype(node["mesh"], where, mirrored)
            self.instances.setdefault((node["mesh"], mirrored), []).append((t[sel], r[sel], sc))

    def walk(self, i, seen, up=None):
        g = self.glb
        node = g.item("nodes", i, "the scene")
        if i in seen:
            g.fail(f"node {i} appears twice in the scene graph")
        seen.add(i)
        where = f"node {i} ({node.get('name', '')})"
        for k in ("matrix", "rotation", "skin", "camera", "weights"):
            if k in node:
                g.fail(f"{where} has a {k}, which nurnie does not write")
        # A translation and a scale: --compress's dequantisation, (t, s) with
        # the world position t + s p, composed down the tree.
        xf = up
        if "translation" in node or "scale" in node:
            t, s = node.get("translation", [0, 0, 0]), node.get("scale", [1, 1, 1])
            for v, what in ((t, "translation"), (s, "scale")):
                if not isinstance(v, list) or len(v) != 3 or not all(isinstance(x, (int, float)) for x in v):
                    g.fail(f"{where} has a malformed {what}")
            t, s = np.float64(t), np.float64(s)
            xf = (t, s) if up is None else (up[0] + up[1] * t, up[1] * s)
        exts = node.get("extensions", {})
        if not isinstance(exts, dict) or any(k not in (INSTANCING, LOD) for k in exts):
            g.fail(f"{where} has an extension nurnie does not write")
        if INSTANCING in exts:
            if "mesh" not in node:
                g.fail(f"{where} is instanced but has no mesh")
            self.instanced_node(i, node, exts[INSTANCING], xf)
        elif "mesh" in node:
            name = str(node.get("name") or f"node {i}")
            mesh, faces = self.loose_mesh(node["mesh"], where, xf)
            self.objects.append(bpy.data.objects.new(name, mesh))
            self.loose_faces += faces if self.level == 0 else 0  # the summary counts the finest level
        elif isinstance(node.get("extras"), dict) and "kind" in node["extras"]:
            self.socket(node, xf)
        children = node.get("children", [])
        if not isinstance(children, list):
            g.fail(f"{where} has a malformed children list")
        for c in children:
            self.walk(c, seen, xf)

    def socket(self, node, xf):
        """A socket (docs/formats.md): an empty arrow at its place, along its
        direction, its kind and size as custom properties."""
        from mathutils import Vector
        e = node["extras"]
        d = e.get("direction", [0, 0, 1])
        if not isinstance(d, list) or len(d) != 3 or not all(isinstance(x, (int, float)) for x in d):
            self.glb.fail(f"socket {node.get('name')} has a malformed direction")
        at = _to_z_up(np.array([xf[0] if xf is not None else [0, 0, 0]], np.float64))[0]
        dz = _to_z_up(np.array([d], np.float64))[0]
        ob = bpy.data.objects.new(str(node.get("name") or "socket"), None)
        ob.empty_display_type = "SINGLE_ARROW"
        size = e.get("size", 1)
        ob.empty_display_size = float(size) if isinstance(size, (int, float)) and size > 0 else 1.0
        ob.location = Vector(at.tolist())
        if np.linalg.norm(dz) > 0:
            ob.rotation_euler = Vector((0, 0, 1)).rotation_difference(Vector(dz.tolist())).to_euler()
        ob["nurnie_kind"] = str(e["kind"])
        ob["nurnie_size"] = ob.empty_display_size
        ob["nurnie_direction"] = [float(x) for x in d]
        self.objects.append(ob)
        self.sockets += 1

    # -- instancing

    def points_object(self, key, proto, group, socket):
        parts = self.instances[key]
        t = np.concatenate([p[0] for p in parts])
        r = np.concatenate([p[1] for p in parts])
        s = np.concatenate([p[2] for p in parts])
        n = len(t)
        mesh = bpy.data.meshes.new(f"{proto.name} instances")
        self.meshes.append(mesh)
        mesh.vertices.add(n)
        mesh.vertices.foreach_set("co", _to_z_up(t).ravel())
        rot = mesh.attributes.new(ROTATION_ATTR, "FLOAT_VECTOR", "POINT")
        rot.data.foreach_set("vector", _euler_xyz_z_up(r).ravel())
        scl = mesh.attributes.new(SCALE_ATTR, "FLOAT_VECTOR", "POINT")
        scl.data.foreach_set("vector", np.ascontiguousarray(s).ravel())
        mesh.update()
        obj = bpy.data.objects.new(f"{proto.name} instances", mesh)
        self.instancers.append(obj)
        mod = obj.modifiers.new("nurnie instances", "NODES")
        mod.node_group = group
        mod[socket] = proto
        return obj, n

    def level_roots(self, roots):
        """The roots of each level of detail: the scene's, then in turn each
        one's MSFT_lod ids (a root without as many levels is left out of it)."""
        g = self.glb
        ids = []
        for i in roots:
            exts = g.item("nodes", i, "the scene").get("extensions", {})
            lod = exts.get(LOD, {}) if isinstance(exts, dict) else {}
            got = lod.get("ids", []) if isinstance(lod, dict) else []
            if not isinstance(got, list) or not all(_is_index(x) for x in got):
                g.fail(f"node {i}: its {LOD} ids are malformed")
            ids.append(got)
        levels = [list(roots)]
        for k in range(max((len(x) for x in ids), default=0)):
            levels.append([x[k] for x in ids if k < len(x)])
        return levels

    def run(self):
        g = self.glb
        doc = g.doc
        scene_i = doc.get("scene", 0)
        scene = g.item("scenes", scene_i, "the document") if doc.get("scenes") else {"nodes": []}
        roots = scene.get("nodes", [])
        if not isinstance(roots, list):
            g.fail("its scene's node list is malformed")
        stem = os.path.splitext(os.path.basename(self.path))[0] or "nurnie"
        coll = bpy.data.collections.new(stem)
        self.collections.append(coll)
        ninst = 0
        protos = group = socket = None
        coarser = []  # the collections of levels 1, 2, ...
        for k, level in enumerate(self.level_roots(roots)):
            first, self.instances, self.level = len(self.objects), {}, k
            seen = set()
            for i in level:
                self.walk(i, seen)
            into = coll
            if k:
                into = bpy.data.collections.new(f"{stem} LOD{k}")
                self.collections.append(into)
                coll.children.link(into)
                coarser.append(into)
            # Objects go in before the collection joins the scene: every link to a
            # collection that a view layer shows re-syncs the view layers.
            for obj in self.objects[first:]:
                into.objects.link(obj)
            if self.instances and protos is None:
                group, socket = _instancer_group()
                protos = bpy.data.collections.new(PROTOTYPES_NAME)
                self.collections.append(protos)
                coll.children.link(protos)
            for key, parts in self.instances.items():
                proto = self.prototypes[key]
                if proto.name not in protos.objects:
                    protos.objects.link(proto)
                obj, n = self.points_object(key, proto, group, socket)
                into.objects.link(obj)
                ninst += n if k == 0 else 0
        scene = self.context.scene
        scene.collection.children.link(coll)
        # Excluded from every view layer, the prototypes neither render nor
        # show at the origin (Object Info still pulls them into the
        # depsgraph), and the coarser levels wait for a click.
        for hidden in ([protos] if protos is not None else []) + coarser:
            for layer in scene.view_layers:
                lc = _layer_collection(layer.layer_collection, hidden)
                if lc is not None:
                    lc.exclude = True
        nobj = len(self.objects) + len(self.prototypes) + len(self.instancers)
        return {
            "file": self.path,
            "collection": coll.name,
            "objects": nobj,
            "loose_objects": len(self.objects),
            "prototypes": len(self.prototypes),
            "instancers": len(self.instancers),
            "loose_faces": self.loose_faces,
            "sockets": self.sockets,
            "instances": ninst,
            "levels": len(coarser),
            "materials": len(self.materials),
            "seconds": time.perf_counter() - self.t0,
        }


def _layer_collection(lc, coll):
    if lc.collection == coll:
        return lc
    for child in lc.children:
        found = _layer_collection(child, coll)
        if found is not None:
            return found
    return None


def _group_sockets(ng):
    """(name, identifier, in_out) of a node group's interface, in 3.x and 4.x."""
    if hasattr(ng, "interface"):  # 4.0 and later
        return [(s.name, s.identifier, s.in_out) for s in ng.interface.items_tree if s.item_type == "SOCKET"]
    return [(s.name, s.identifier, "INPUT") for s in ng.inputs] + \
           [(s.name, s.identifier, "OUTPUT") for s in ng.outputs]


def _new_socket(ng, in_out, type_, name):
    if hasattr(ng, "interface"):
        return ng.interface.new_socket(name, in_out=in_out, socket_type=type_)
    return (ng.inputs if in_out == "INPUT" else ng.outputs).new(type_, name)


def _instancer_group():
    """The one node group every instancer shares, and the identifier of its
    object input, which each modifier sets to its own prototype."""
    for ng in bpy.data.node_groups:
        if ng.get(GROUP_TAG) == 1 and ng.bl_idname == "GeometryNodeTree":
            ident = ng.get("nurnie_object_input")
            if any(s[1] == ident and s[2] == "INPUT" for s in _group_sockets(ng)):
                return ng, ident
    ng = bpy.data.node_groups.new(GROUP_NAME, "GeometryNodeTree")
    geo_in = _new_socket(ng, "INPUT", "NodeSocketGeometry", "Geometry")
    obj_in = _new_socket(ng, "INPUT", "NodeSocketObject", "Prototype")
    _new_socket(ng, "OUTPUT", "NodeSocketGeometry", "Geometry")
    nodes, links = ng.nodes, ng.links
    gin = nodes.new("NodeGroupInput")
    gout = nodes.new("NodeGroupOutput")
    info = nodes.new("GeometryNodeObjectInfo")
    info.inputs["As Instance"].default_value = True
    iop = nodes.new("GeometryNodeInstanceOnPoints")

    def named(attr, y):
        n = nodes.new("GeometryNodeInputNamedAttribute")
        n.data_type = "FLOAT_VECTOR"
        n.inputs["Name"].default_value = attr
        n.location = (-300, y)
        # 3.x has an output per data type, all called Attribute; 4.x has one.
        return next((s for s in n.outputs if s.type == "VECTOR"), n.outputs[0])

    def out_of(node, ident):
        return next(s for s in node.outputs if s.identifier == ident)

    links.new(out_of(gin, geo_in.identifier), iop.inputs["Points"])
    links.new(out_of(gin, obj_in.identifier), info.inputs["Object"])
    links.new(info.outputs["Geometry"], iop.inputs["Instance"])
    # A float-vector Euler into 4.x's rotation socket converts implicitly.
    links.new(named(ROTATION_ATTR, -200), iop.inputs["Rotation"])
    links.new(named(SCALE_ATTR, -400), iop.inputs["Scale"])
    links.new(iop.outputs["Instances"], gout.inputs[0])
    gin.location, info.location, iop.location, gout.location = (-600, 0), (-300, 150), (0, 0), (250, 0)
    ng[GROUP_TAG] = 1
    ng["nurnie_object_input"] = obj_in.identifier
    return ng, obj_in.identifier


def import_glb(path, context=None):
    """Import one nurnie glb into the scene of context (bpy.context by default)
    in a new collection named after the file; returns a summary dict."""
    importer = _Importer(path, context or bpy.context)
    try:
        return importer.run()
    except BaseException:
        importer.discard()
        raise


def summary_line(s):
    return (f"nurnie_import: {os.path.basename(s['file'])}: {s['objects']} objects "
            f"({s['loose_objects']} loose, {s['prototypes']} prototypes, {s['instancers']} instancers), "
            f"{s['loose_faces']} loose faces, {s['instances']} instances, {s['sockets']} sockets, "
            + (f"{s['levels']} coarser levels, " if s.get("levels") else "") + f"{s['seconds']:.2f} s")


# ---- the add-on --------------------------------------------------------------

from bpy_extras.io_utils import ImportHelper  # noqa: E402 (only the add-on part needs it)


class IMPORT_SCENE_OT_nurnie_glb(bpy.types.Operator, ImportHelper):
    """Import a ship written by nurnie (.glb, plain or instanced)"""

    bl_idname = "import_scene.nurnie_glb"
    bl_label = "Import nurnie ship"
    bl_options = {"REGISTER", "UNDO"}

    filename_ext = ".glb"
    filter_glob: bpy.props.StringProperty(default="*.glb", options={"HIDDEN"})

    def execute(self, context):
        try:
            s = import_glb(self.filepath, context)
        except NurnieImportError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        self.report({"INFO"}, summary_line(s))
        return {"FINISHED"}


def _menu_import(self, context):
    self.layout.operator(IMPORT_SCENE_OT_nurnie_glb.bl_idname, text="nurnie ship (.glb)")


# ---- nurnie on selection -------------------------------------------------------
#
# The selection (faces in edit mode, else the selected mesh objects with their
# modifiers) is written as a hull OBJ in world space, `nurnie run STYLE
# HULL.obj` makes a ship of it (docs/hulls.md), and the ship comes back
# through import_glb. Blender is Z-up and nurnie's glb Y-up: the hull is
# written Y-up, (x, y, z) -> (x, z, -y), as Blender's own OBJ exporter does,
# and import_glb turns the ship back, so it lands on the hull it was grown on.

# Named in Blender's axes, kept as nurnie's words: nurnie's y is Blender's Z,
# its z Blender's -Y.
SYMMETRY_ITEMS = [
    ("auto", "Auto", "The mirror plane nurnie finds in the hull, if any"),
    ("x", "X (left-right)", "Mirror across Blender's YZ plane (nurnie --symmetry x)"),
    ("z", "Y (front-back)", "Mirror across Blender's XZ plane (nurnie --symmetry z)"),
    ("y", "Z (top-bottom)", "Mirror across Blender's XY plane (nurnie --symmetry y)"),
    ("none", "None", "No mirror plane"),
]


class NurnieError(Exception):
    """A step of nurnie on selection failed; the message is for the user."""


def _hull_faces(context):
    """The selection as (name, world-space vertices, faces) per object: the
    selected faces of the objects in edit mode, or every face of the selected
    mesh objects (modifiers applied) in object mode."""
    parts = []
    if context.mode == "EDIT_MESH":
        import bmesh
        for ob in context.objects_in_mode or [context.edit_object]:
            if ob is None or ob.type != "MESH":
                continue
            bm = bmesh.from_edit_mesh(ob.data)
            m = ob.matrix_world
            index, verts, faces = {}, [], []
            for f in bm.faces:
                if not f.select:
                    continue
                face = []
                for v in f.verts:
                    if v.index not in index:
                        index[v.index] = len(verts)
                        verts.append(m @ v.co)
                    face.append(index[v.index])
                faces.append(face)
            if faces:
                parts.append((ob.name, verts, faces))
        if not parts:
            raise NurnieError("no faces selected: select the faces to grow detail on")
        return parts
    depsgraph = context.evaluated_depsgraph_get()
    for ob in context.selected_objects:
        if ob.type != "MESH":
            continue
        ev = ob.evaluated_get(depsgraph)
        me = ev.to_mesh()
        try:
            m = ev.matrix_world.copy()  # the evaluated one: current even just after a script moved the object
            verts = [m @ v.co for v in me.vertices]
            faces = [list(p.vertices) for p in me.polygons]
        finally:
            ev.to_mesh_clear()
        if faces:
            parts.append((ob.name, verts, faces))
    if not parts:
        raise NurnieError("nothing to grow detail on: select a mesh object, or faces in edit mode")
    return parts


def write_hull(context, path):
    """The selection written to path as a hull OBJ (Y-up, world space);
    returns (vertices, faces) written."""
    parts = _hull_faces(context)
    nv = nf = 0
    with open(path, "w", encoding="utf-8") as f:
        f.write("# the selection, written by nurnie_import.py for nurnie\n")
        for name, verts, faces in parts:
            safe = "".join(c if c.isalnum() or c in "_.-" else "_" for c in name) or "hull"
            f.write(f"o {safe}\n")
            for v in verts:
                f.write(f"v {v.x:.7g} {v.z:.7g} {-v.y:.7g}\n")
            for face in faces:
                f.write("f " + " ".join(str(nv + i + 1) for i in face) + "\n")
            nv += len(verts)
            nf += len(faces)
    return nv, nf


def find_program(configured):
    """The nurnie program: the one configured, else $NURNIE, else nurnie on PATH."""
    import shutil
    for cand in (configured, os.environ.get("NURNIE", "")):
        if cand:
            path = bpy.path.abspath(cand)
            if os.path.isfile(path) and os.access(path, os.X_OK):
                return path
            raise NurnieError(f"{path}: not an executable nurnie program")
    path = shutil.which("nurnie")
    if not path:
        raise NurnieError("no nurnie program: put it on PATH, or set it in the nurnie panel")
    return path


def nurnie_command(program, style, hull, seed, ship, instances=True, symmetry="auto", scale=1.0):
    """The `nurnie run` command line for a hull; mesh options only when not the default."""
    cmd = [program, "run", style, hull, "--seed", str(seed), "-o", ship, "-q"]
    if instances:
        cmd.append("--instances")
    if symmetry != "auto":
        cmd += ["--symmetry", symmetry]
    if scale != 1.0:
        cmd += ["--scale", repr(float(scale))]
    return cmd


def run_on_selection(context, program, style, seed, instances=True, symmetry="auto", scale=1.0):
    """nurnie on the selection: the hull written, nurnie run, the ship imported.
    Returns the import's summary dict; raises NurnieError with nurnie's own
    line when nurnie fails."""
    import subprocess
    import tempfile
    prog = find_program(program)
    with tempfile.TemporaryDirectory(prefix="nurnie-") as tmp:
        hull = os.path.join(tmp, "hull.obj")
        write_hull(context, hull)
        active = context.active_object
        stem = "".join(c if c.isalnum() or c in "_.-" else "_" for c in (active.name if active else "ship"))
        ship = os.path.join(tmp, f"{stem}-{os.path.splitext(os.path.basename(style))[0]}-{seed}.glb")
        cmd = nurnie_command(prog, style, hull, seed, ship, instances, symmetry, scale)
        try:
            r = subprocess.run(cmd, capture_output=True, text=True, errors="replace")
        except OSError as e:
            raise NurnieError(f"{prog}: cannot run it: {e.strerror or e}") from None
        if r.returncode != 0:
            lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
            line = lines[0] if lines else f"exit status {r.returncode}, and no message"
            # The temporary folder means nothing to the user: the hull is the selection.
            raise NurnieError(line.replace(tmp + os.sep, ""))
        if not os.path.isfile(ship):
            raise NurnieError(f"{prog} wrote no ship")
        return import_glb(ship, context)


def _setting_props():
    """The settings, as properties: fresh ones for each class that has them."""
    return {
        "program": bpy.props.StringProperty(name="Program", subtype="FILE_PATH",
                                            description="The nurnie program (empty: $NURNIE, or nurnie on PATH)"),
        "style": bpy.props.StringProperty(name="Style", default="imperial",
                                          description="A built-in style (imperial, borg, steampunk, plates) "
                                                      "or a style's .lua file"),
        "seed": bpy.props.IntProperty(name="Seed", default=1, min=0),
        "instances": bpy.props.BoolProperty(name="Instances", default=True,
                                            description="Keep solids as instances (Geometry Nodes): far smaller"),
        "symmetry": bpy.props.EnumProperty(name="Symmetry", items=SYMMETRY_ITEMS, default="auto"),
        "scale": bpy.props.FloatProperty(name="Scale", default=1.0, min=1e-6,
                                         description="Hull units to nurnie's metres (nurnie's --scale)"),
    }


_SETTINGS = tuple(_setting_props())


class NurnieSettings(bpy.types.PropertyGroup):
    """What nurnie on selection last ran with, kept in the scene (and the .blend)."""
    __annotations__ = _setting_props()


class OBJECT_OT_nurnie_on_selection(bpy.types.Operator):
    """Grow nurnie's detail on the selected faces (edit mode) or objects, and import the ship"""

    bl_idname = "object.nurnie_on_selection"
    bl_label = "nurnie on selection"
    bl_options = {"REGISTER", "UNDO"}
    __annotations__ = _setting_props()

    @classmethod
    def poll(cls, context):
        return context.mode in ("OBJECT", "EDIT_MESH")

    def invoke(self, context, event):
        settings = context.scene.nurnie
        for k in _SETTINGS:
            setattr(self, k, getattr(settings, k))
        return context.window_manager.invoke_props_dialog(self)

    def execute(self, context):
        settings = context.scene.nurnie
        # Called from a script with some options: the rest as last time.
        for k in _SETTINGS:
            if not self.properties.is_property_set(k):
                setattr(self, k, getattr(settings, k))
        try:
            s = run_on_selection(context, self.program, self.style, self.seed, self.instances, self.symmetry,
                                 self.scale)
        except (NurnieError, NurnieImportError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        for k in _SETTINGS:
            setattr(settings, k, getattr(self, k))
        self.report({"INFO"}, summary_line(s))
        return {"FINISHED"}


class VIEW3D_PT_nurnie(bpy.types.Panel):
    """The sidebar's nurnie tab: the settings and the button."""
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "nurnie"
    bl_label = "nurnie"

    def draw(self, context):
        layout = self.layout
        settings = context.scene.nurnie
        for k in _SETTINGS:
            layout.prop(settings, k)
        # Straight to execute, which takes the settings shown above.
        layout.operator_context = "EXEC_DEFAULT"
        layout.operator(OBJECT_OT_nurnie_on_selection.bl_idname)


def _menu_on_selection(self, context):
    self.layout.operator(OBJECT_OT_nurnie_on_selection.bl_idname)


_CLASSES = (IMPORT_SCENE_OT_nurnie_glb, NurnieSettings, OBJECT_OT_nurnie_on_selection, VIEW3D_PT_nurnie)
_MENUS = (("TOPBAR_MT_file_import", _menu_import), ("VIEW3D_MT_object", _menu_on_selection),
          ("VIEW3D_MT_edit_mesh_faces", _menu_on_selection))


def register():
    for c in _CLASSES:
        bpy.utils.register_class(c)
    bpy.types.Scene.nurnie = bpy.props.PointerProperty(type=NurnieSettings)
    for menu, fn in _MENUS:
        getattr(bpy.types, menu).append(fn)


def unregister():
    for menu, fn in _MENUS:
        getattr(bpy.types, menu).remove(fn)
    del bpy.types.Scene.nurnie
    for c in reversed(_CLASSES):
        bpy.utils.unregister_class(c)


def _main(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    if not args:
        register()  # run from Blender's text editor or --python without a file: add the menu entry
        return 0
    usage = "usage: blender -b --python nurnie_import.py -- SHIP.glb [--save SHIP.blend]"
    path, save = None, None
    k = 0
    while k < len(args):
        if args[k] == "--save" and k + 1 < len(args):
            save = args[k + 1]
            k += 2
        elif args[k].startswith("-") or path is not None:
            print(usage, file=sys.stderr)
            return 2
        else:
            path = args[k]
            k += 1
    if path is None:
        print(usage, file=sys.stderr)
        return 2
    try:
        s = import_glb(path)
    except NurnieImportError as e:
        print(f"nurnie_import: {e}", file=sys.stderr)
        return 2
    print(summary_line(s))
    if save:
        bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(save), check_existing=False)
    return 0


if __name__ == "__main__":
    _rc = _main(sys.argv)
    if _rc:
        sys.exit(_rc)
