"""sockets.py: the sockets of a nurnie glb beside those of its --stats-json.

    python3 tests/tools/sockets.py SHIP.glb STATS.json

Prints "sockets N kinds KIND:COUNT,... " and exits 0 when the glb's socket
nodes (empty scene nodes named socket_KIND_N, extras kind, size, direction)
are exactly the stats' sockets: the same names in the same order, the same
positions bit for bit (both are the float32 the engine stored), kinds, sizes
and unit directions. Exit 1 with the first difference on stderr.
"""
import json
import struct
import sys


def fail(msg):
    print(f"sockets.py: {msg}", file=sys.stderr)
    sys.exit(1)


def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def main(glb, stats):
    d = open(glb, "rb").read()
    n = struct.unpack_from("<I", d, 12)[0]
    doc = json.loads(d[20:20 + n])
    nodes = doc.get("nodes", [])
    roots = doc["scenes"][doc.get("scene", 0)].get("nodes", [])
    got = [nodes[i] for i in roots if nodes[i].get("name", "").startswith("socket_")]
    for s in got:
        if "mesh" in s or "children" in s:
            fail(f"{s['name']}: a socket node has a mesh or children")
    want = json.load(open(stats))["sockets"]
    if len(got) != len(want):
        fail(f"{len(got)} socket nodes in {glb}, {len(want)} sockets in {stats}")
    kinds = {}
    for g, w in zip(got, want):
        e = g.get("extras", {})
        if g["name"] != w["name"] or e.get("kind") != w["kind"] or g["name"] != f"socket_{w['kind']}_{kinds.get(w['kind'], 0)}":
            fail(f"{g['name']} / {e.get('kind')} against {w['name']} / {w['kind']}")
        kinds[w["kind"]] = kinds.get(w["kind"], 0) + 1
        if [f32(x) for x in g["translation"]] != [f32(x) for x in w["position"]]:
            fail(f"{g['name']}: at {g['translation']} in the glb, {w['position']} in the stats")
        if f32(e.get("size", -1)) != f32(w["size"]) or not w["size"] > 0:
            fail(f"{g['name']}: size {e.get('size')} against {w['size']}")
        dv = e.get("direction", [])
        if [f32(x) for x in dv] != [f32(x) for x in w["direction"]] or abs(sum(x * x for x in dv) - 1) > 1e-5:
            fail(f"{g['name']}: direction {dv} against {w['direction']}")
    print(f"sockets {len(got)} kinds " + ",".join(f"{k}:{v}" for k, v in sorted(kinds.items())))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        fail("usage: python3 tests/tools/sockets.py SHIP.glb STATS.json")
    main(sys.argv[1], sys.argv[2])
