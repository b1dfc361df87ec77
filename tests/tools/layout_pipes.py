#!/usr/bin/env python3
"""layout_pipes: the pipes of a layout dump (--dump-layout) against those the
layout drawing (--layout) of the same run draws, node by node.

  python3 layout_pipes.py DUMP.json DRAWING.svg

Prints "N nodes, P pipes, K points" and exits 0 when every node's pipes in
the dump, taken to pixels through the node's box in the drawing, are the
drawing's polylines point for point (within the drawing's 0.01 px rounding);
exits 1 naming the first difference."""
import json
import sys
import xml.etree.ElementTree as ET

NS = "{http://www.w3.org/2000/svg}"


def drawn(svg_path):
    """Per node, in drawing order: (label, box (x, y, w, h), [polyline points])."""
    out = []
    for g in ET.parse(svg_path).getroot().findall(NS + "g"):
        text = g.find(NS + "text")
        if text is None or g.get("class") == "legend":
            continue
        box = next(r for r in g.findall(NS + "rect") if r.get("fill") == "#ffffff")
        xywh = tuple(float(box.get(k)) for k in ("x", "y", "width", "height"))
        pipes = []
        for grp in g.findall(NS + "g"):
            if grp.get("class") != "pipes":
                continue
            for line in grp.findall(NS + "polyline"):
                pts = [tuple(map(float, p.split(","))) for p in line.get("points").split()]
                pipes.append(pts)
        out.append((text.text.split(" \u2194 ")[0], xywh, pipes))
    return out


def main():
    dump = json.load(open(sys.argv[1]))
    nodes = dump["nodes"]
    svg = drawn(sys.argv[2])
    if len(nodes) != len(svg):
        sys.exit(f"{len(nodes)} nodes in the dump, {len(svg)} drawn")
    npipes = npts = 0
    for node, (label, (x, y, w, h), pipes) in zip(nodes, svg):
        name = node["name"]
        if name != label:
            sys.exit(f"node {name} is drawn as {label}")
        if "pipes" not in node:
            sys.exit(f"node {name}: the dump has no pipes")
        got = node["pipes"]
        if len(got) != len(pipes):
            sys.exit(f"node {name}: {len(got)} pipes in the dump, {len(pipes)} drawn")
        su, sv = w / node["size"][0], h / node["size"][1]
        for k, (a, b) in enumerate(zip(got, pipes)):
            if len(a) != len(b):
                sys.exit(f"node {name} pipe {k}: {len(a)} points in the dump, {len(b)} drawn")
            for i, ((s, t), (px, py)) in enumerate(zip(a, b)):
                ex, ey = x + su * s, y + h - sv * t
                if abs(ex - px) > 0.02 or abs(ey - py) > 0.02:
                    sys.exit(f"node {name} pipe {k} point {i}: dump ({s}, {t}) is ({ex:.3f}, {ey:.3f}) px, "
                             f"drawn at ({px}, {py})")
            npts += len(a)
        npipes += len(got)
    print(f"{len(nodes)} nodes, {npipes} pipes, {npts} points")


main()
