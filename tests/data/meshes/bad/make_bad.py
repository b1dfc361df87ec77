# The binary bad meshes of tests/data/catalogue.txt ("hull meshes"), written
# byte for byte: each is a whole, well-formed file but for its one defect, so
# that the reader's message is about that defect.
#
#   python3 make_bad.py DIR           cyclic.glb, huge-faces.ply (10^8 faces declared),
#                                     short-faces.ply (10^6), png.obj, png.glb
#   python3 make_bad.py --deep FILE   a glb whose nodes nest 10^4 deep (some 190 KB,
#                                     so tests/cli/test_catalogue.sh makes it)
import json
import os
import struct
import sys
import zlib

# One triangle, for the files whose defect is elsewhere.
TRIANGLE = struct.pack("<9f", 0, 0, 0, 10, 0, 0, 0, 10, 0)


def glb(doc, binary=TRIANGLE):
    """A glb of doc (given its one triangle's buffer, accessor and mesh) and binary."""
    doc = dict(doc)
    doc.setdefault("asset", {"version": "2.0", "generator": "make_bad.py"})
    doc["buffers"] = [{"byteLength": len(binary)}]
    doc["bufferViews"] = [{"buffer": 0, "byteLength": len(binary)}]
    doc["accessors"] = [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                         "min": [0, 0, 0], "max": [10, 10, 0]}]
    doc["meshes"] = [{"primitives": [{"attributes": {"POSITION": 0}}]}]
    j = json.dumps(doc, separators=(",", ":")).encode()
    j += b" " * (-len(j) % 4)
    b = binary + b"\0" * (-len(binary) % 4)
    total = 12 + 8 + len(j) + 8 + len(b)
    return (struct.pack("<III", 0x46546C67, 2, total) + struct.pack("<II", len(j), 0x4E4F534A) + j +
            struct.pack("<II", len(b), 0x004E4942) + b)


def cyclic():
    # Node 0 (the scene's root, with the mesh) has child 1, whose child is 0.
    return glb({"scene": 0, "scenes": [{"nodes": [0]}],
                "nodes": [{"name": "hull", "mesh": 0, "children": [1]}, {"name": "loop", "children": [0]}]})


def deep(n=10000):
    # A chain of n nodes, each the only child of the one before; the last holds the mesh.
    nodes = [{"children": [i + 1]} for i in range(n - 1)] + [{"mesh": 0}]
    return glb({"scene": 0, "scenes": [{"nodes": [0]}], "nodes": nodes})


def many_faces(n):
    # Its header declares n faces; the file holds one.
    header = ("ply\nformat binary_little_endian 1.0\ncomment made by make_bad.py\n"
              "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
              f"element face {n}\nproperty list uchar uint vertex_indices\nend_header\n").encode()
    return header + TRIANGLE + struct.pack("<B3I", 3, 0, 1, 2)


def png():
    # The start of a real PNG (a 16 x 16 image's signature and header chunk).
    ihdr = struct.pack(">IIBBBBB", 16, 16, 8, 2, 0, 0, 0)
    chunk = struct.pack(">I", len(ihdr)) + b"IHDR" + ihdr + struct.pack(">I", zlib.crc32(b"IHDR" + ihdr))
    raw = b"".join(b"\0" + b"\x80\x40\x20" * 16 for _ in range(16))
    data = zlib.compress(raw)
    idat = struct.pack(">I", len(data)) + b"IDAT" + data + struct.pack(">I", zlib.crc32(b"IDAT" + data))
    iend = struct.pack(">I", 0) + b"IEND" + struct.pack(">I", zlib.crc32(b"IEND"))
    return b"\x89PNG\r\n\x1a\n" + chunk + idat + iend


def main(args):
    if len(args) == 2 and args[0] == "--deep":
        with open(args[1], "wb") as f:
            f.write(deep())
        return
    if len(args) != 1:
        sys.exit("usage: make_bad.py DIR | make_bad.py --deep FILE")
    for name, data in (("cyclic.glb", cyclic()), ("huge-faces.ply", many_faces(10**8)),
                       ("short-faces.ply", many_faces(10**6)), ("png.obj", png()), ("png.glb", png())):
        with open(os.path.join(args[0], name), "wb") as f:
            f.write(data)


main(sys.argv[1:])
