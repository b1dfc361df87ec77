#!/usr/bin/env python3
"""mirrorcheck: whether every mirror pair of a run is mirror-identical.

    mirrorcheck.py OBJ LAYOUT.json FRAME.json [PRECISION]

OBJ is what `nurnie run` wrote (one object per node, named after it), LAYOUT
its --dump-layout (which names each node's partner), FRAME the frame it ran on
(its `symmetry` and `symmetry_at` give the plane). For every pair (node,
partner) the faces of the node, reflected in the plane, must be the faces of
the partner: the same multiset of polygons, each a cycle of vertices (reversed
by the reflection), coordinates compared at the OBJ's PRECISION decimals
(default 4). The two sides are written from separate float computations, so a
coordinate may differ by a unit or two in the last decimal: faces that do not
match exactly are matched again within SLACK units.

Prints "pairs P faces F unmatched U" (and the first few unmatched faces);
exit 0 when U is 0 and P > 0, else 1.
"""
import collections
import json
import sys

SLACK = 2  # units of the last decimal


def read_obj(path, scale):
    """The vertices (integers: units of the last decimal) and each object's
    faces (tuples of 0-based vertex indices)."""
    verts, faces = [], collections.defaultdict(list)
    cur = faces[None]
    with open(path) as f:
        for line in f:
            c = line[:2]
            if c == "v ":
                x, y, z = line[2:].split()
                verts.append((round(float(x) * scale), round(float(y) * scale), round(float(z) * scale)))
            elif c == "f ":
                cur.append(tuple(map(int, line[2:].replace("/", " ").split()[::2])))
            elif c == "o ":
                cur = faces[line[2:].strip()]
    return verts, faces


def canonical(poly):
    k = poly.index(min(poly))
    return poly[k:] + poly[:k]


def polygons(ids, faces, mirrored=False):
    """The faces as a multiset of polygons, each the cycle of its vertices'
    position ids (ids[i]: the position of the 1-based vertex i, or of its
    image), started at the least; an image's cycle runs the other way."""
    out = collections.Counter()
    for face in faces:
        poly = [ids[i] for i in face]
        if mirrored:
            poly.reverse()
        out[tuple(canonical(poly))] += 1
    return out


def near(a, b):
    return len(a) == len(b) and all(abs(p[k] - q[k]) <= SLACK for p, q in zip(sorted(a), sorted(b)) for k in range(3))


def fuzzy_leftovers(want, got):
    """The faces of `want` with no face of `got` within SLACK (both lists)."""
    cell = 10 * SLACK
    buckets = collections.defaultdict(list)

    def key(poly):
        n = len(poly)
        return tuple(sum(p[k] for p in poly) // n // cell for k in range(3))

    for i, poly in enumerate(got):
        buckets[key(poly)].append(i)
    used, left = set(), []
    for poly in want:
        kx, ky, kz = key(poly)
        hit = None
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for i in buckets.get((kx + dx, ky + dy, kz + dz), ()):
                        if i not in used and near(poly, got[i]):
                            hit = i
                            break
                    if hit is not None:
                        break
                if hit is not None:
                    break
            if hit is not None:
                break
        if hit is None:
            left.append(poly)
        else:
            used.add(hit)
    return left + [got[i] for i in range(len(got)) if i not in used]


def main(argv):
    if len(argv) < 4:
        sys.exit(__doc__)
    prec = int(argv[4]) if len(argv) > 4 else 4
    scale = 10 ** prec
    with open(argv[2]) as f:
        layout = json.load(f)
    with open(argv[3]) as f:
        frame = json.load(f)
    axis = {"x": 0, "y": 1, "z": 2}.get(frame.get("symmetry", "none"))
    if axis is None:
        sys.exit("mirrorcheck: the frame has no symmetry plane")
    at2 = 2 * round(float(frame.get("symmetry_at", 0)) * scale)

    def mirror(p):
        q = list(p)
        q[axis] = at2 - q[axis]
        return tuple(q)

    verts, faces = read_obj(argv[1], scale)
    # Every position, and every image of one, gets an id: faces are compared
    # as tuples of small integers.
    pid = {}
    same = [0] + [pid.setdefault(v, len(pid)) for v in verts]
    image = [0] + [pid.setdefault(mirror(v), len(pid)) for v in verts]
    where = [None] * len(pid)
    for v, i in pid.items():
        where[i] = v
    pairs, total, unmatched, shown = 0, 0, 0, []
    for node in layout["nodes"]:
        a, b = node["name"], node.get("partner")
        if not b or a > b:  # each pair once
            continue
        pairs += 1
        want = polygons(image, faces.get(a, ()), True)
        got = polygons(same, faces.get(b, ()))
        total += sum(want.values()) + sum(got.values())
        only_want, only_got = want - got, got - want
        if only_want or only_got:
            def located(c):
                return [[where[i] for i in poly] for poly in c.elements()]
            left = fuzzy_leftovers(located(only_want), located(only_got))
            unmatched += len(left)
            if left and len(shown) < 3:
                shown.append("%s|%s: %d unmatched, e.g. %s" % (a, b, len(left), left[0]))
    print("pairs %d faces %d unmatched %d" % (pairs, total, unmatched))
    for s in shown:
        print("  " + s)
    return 0 if pairs > 0 and unmatched == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
