# Concave seams on a symmetric frame (paper §3.3 with §2.1.3): on the valley
# (tests/data/frames/good/valley.json: two walls rising from a floor made of
# two nodes, mirror images about x = 0), in both orders of its nodes and over
# many seeds, with symmetric_split = 1 so that the panels themselves mirror,
# the layout blocks mirror-equal numbers of panels on the two nodes of each
# pair, exactly one node of each concave seam yields, and every blocked panel
# lies along a concave seam. And on the mirror plane: a node the plane cuts
# (tests/data/frames/good/across.json) is laid out as two halves, and where
# they meet their plates make one panel line as wide as the one between two
# plates inside a node, with no gap between the halves' feet.
. "$(dirname "$0")/lib.sh"
SEEDS="1 2 3 4 5 6 7 8"; [ "${NN_SANITIZED:-OFF}" = ON ] && SEEDS="1 2 3" # Lua is slower there
command -v python3 >/dev/null 2>&1 || { fail "no python3 (make deps installs it)"; finish; }

GOOD="$NN_TESTS/data/frames/good"
cat > "$WORK/layout.lua" <<'LUA'
local pipeline = require "nurnie.pipeline"
local P = pipeline.phases
return { name = "layout", params = pipeline.with {}, phases = { P.grid, P.pattern, P.subpanels, P.seams, P.record } }
LUA

# The dump's blocked panels per node, checked against the valley's seams: the
# concave ones run along y = 0 at x = -20 (wallL | floorL) and x = 20
# (floorR | wallR); floorL | floorR at x = 0 is flat.
cat > "$WORK/valley.py" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
nodes = {n["name"]: n for n in d["nodes"]}
def world(n, s, t):
    return [n["origin"][k] + s * n["u"][k] + t * n["v"][k] for k in range(3)]
def on_seam(n, r):
    # Two corners of the panel on the foot of a wall: one edge along the seam.
    c = [world(n, s, t) for s, t in ((r[0], r[1]), (r[2], r[1]), (r[2], r[3]), (r[0], r[3]))]
    return sum(1 for p in c if abs(p[1]) < 1e-6 and abs(abs(p[0]) - 20) < 1e-6) >= 2
blocked, errors = {}, []
for name, n in nodes.items():
    panels = [p for c in n["cells"] for p in c.get("panels", [])]
    if not panels: errors.append("%s has no panels" % name)
    blocked[name] = sum(1 for p in panels if p["blocked"])
    for p in panels:
        if p["blocked"] and not on_seam(n, p["rect"]):
            errors.append("%s: blocked panel %s off the concave seams" % (name, p["rect"]))
for a, b in (("wallL", "wallR"), ("floorL", "floorR")):
    if blocked[a] != blocked[b]:
        errors.append("%s blocks %d panels, its mirror image %s %d" % (a, blocked[a], b, blocked[b]))
for wall, floor in (("wallL", "floorL"), ("wallR", "floorR")):
    if (blocked[wall] > 0) == (blocked[floor] > 0):
        errors.append("seam %s | %s: %d and %d blocked, wanted one side only" % (wall, floor, blocked[wall], blocked[floor]))
print(" ".join("%s=%d" % (k, blocked[k]) for k in ("wallL", "floorL", "floorR", "wallR")))
for e in errors: print(e)
sys.exit(1 if errors else 0)
PY

for frame in valley valley-reversed; do
  before=$(failures)
  for seed in $SEEDS; do
    "$NURNIE" run "$WORK/layout.lua" "$GOOD/$frame.json" -o "$WORK/v.obj" -q --seed "$seed" \
      --set symmetric_split=1 --dump-layout "$WORK/v.json" || { fail "$frame seed $seed: run failed"; continue; }
    python3 "$WORK/valley.py" "$WORK/v.json" > "$WORK/py" 2>&1 ||
      fail "$frame seed $seed: $(tr '\n' ';' < "$WORK/py" | head -c 400)"
  done
  pass_since "$before" "$frame: $(echo $SEEDS | wc -w) seeds block mirror-equal panels, one side of each concave seam ($(head -1 "$WORK/py"))"
done

cat > "$WORK/groove.py" <<'PY'
# The plates of a flat deck (normal +y) that the plane x = 0 cuts: each plate
# (a connected group of plate faces) as its foot and top rectangles in (x, z);
# the groove between two plates whose feet share a side along z is the gap
# between their tops, and the gap between their feet must be 0.
import json, sys, collections
V, faces, mat, obj = [], [], None, None
for l in open(sys.argv[1]):
    if l.startswith("v "): V.append(tuple(map(float, l.split()[1:4])))
    elif l.startswith("usemtl"): mat = l.split()[1]
    elif l.startswith("o "): obj = l.split()[1]
    elif l.startswith("f ") and mat == "plate":
        faces.append((obj, [int(t.split("/")[0]) - 1 for t in l.split()[1:]]))
parent = {}
def find(a):
    while parent.setdefault(a, a) != a: a = parent[a]
    return a
for _, f in faces:
    for i in f[1:]: parent[find(i)] = find(f[0])
plates = collections.defaultdict(set); owner = {}
for o, f in faces:
    for i in f: plates[find(f[0])].add(i); owner[find(f[0])] = o
def rect(pts): return (min(p[0] for p in pts), min(p[2] for p in pts), max(p[0] for p in pts), max(p[2] for p in pts))
P = []
for k, idx in plates.items():
    pts = [V[i] for i in idx]; lo = min(p[1] for p in pts); hi = max(p[1] for p in pts)
    if hi - lo < 1e-9: continue
    P.append((owner[k], rect([p for p in pts if p[1] - lo < 1e-9]), rect([p for p in pts if hi - p[1] < 1e-9])))
inner, plane, bad = [], [], []
for oa, fa, ta in P:
    for ob, fb, tb in P:
        if abs(fa[2] - fb[0]) > 1e-6 or min(fa[3], fb[3]) - max(fa[1], fb[1]) <= 1e-6: continue
        g = tb[0] - ta[2]
        (plane if abs(fa[2]) < 1e-6 and oa != ob else inner).append(g)
# Feet meeting across the plane: the last foot on the -x side ends where the first on +x begins.
neg = max(f[2] for o, f, t in P if f[2] <= 1e-6); pos = min(f[0] for o, f, t in P if f[0] >= -1e-6)
if not inner or not plane: bad.append("no grooves found: %d inside, %d at the plane" % (len(inner), len(plane)))
else:
    ref = max(set(round(g, 6) for g in inner), key=[round(g, 6) for g in inner].count)
    for g in plane:
        if abs(g - ref) > 1e-6: bad.append("groove at the plane %.6f, between plates %.6f" % (g, ref))
    if abs(pos - neg) > 1e-6: bad.append("a gap of %.6f between the halves' feet" % (pos - neg))
print("grooves: %d inside (%.4f), %d at the plane (%s), feet gap %.6f" % (len(inner), ref if inner else 0, len(plane),
      ", ".join(sorted(set("%.4f" % g for g in plane))), pos - neg))
for b in bad[:5]: print(b)
sys.exit(1 if bad else 0)
PY
for style in plates imperial; do
  before=$(failures)
  for seed in 1 2 3 4; do
    "$NURNIE" run "$style" "$GOOD/across.json" -o "$WORK/a.obj" -q --seed "$seed" ||
      { fail "across $style seed $seed: run failed"; continue; }
    python3 "$WORK/groove.py" "$WORK/a.obj" > "$WORK/py" 2>&1 ||
      fail "across $style seed $seed: $(tr '\n' ';' < "$WORK/py" | head -c 400)"
  done
  pass_since "$before" "across, $style: one panel line at the mirror plane ($(head -1 "$WORK/py"))"
done

finish
