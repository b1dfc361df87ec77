# Concave seams on a symmetric frame (paper §3.3 with §2.1.3): on the valley
# (tests/data/frames/good/valley.json: two walls rising from a floor made of
# two nodes, mirror images about x = 0), in both orders of its nodes and over
# many seeds, with symmetric_split = 1 so that the panels themselves mirror,
# the layout blocks mirror-equal numbers of panels on the two nodes of each
# pair, exactly one node of each concave seam yields, and every blocked panel
# lies along a concave seam.
. "$(dirname "$0")/lib.sh"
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
  for seed in 1 2 3 4 5 6 7 8; do
    "$NURNIE" run "$WORK/layout.lua" "$GOOD/$frame.json" -o "$WORK/v.obj" -q --seed "$seed" \
      --set symmetric_split=1 --dump-layout "$WORK/v.json" || { fail "$frame seed $seed: run failed"; continue; }
    python3 "$WORK/valley.py" "$WORK/v.json" > "$WORK/py" 2>&1 ||
      fail "$frame seed $seed: $(tr '\n' ';' < "$WORK/py" | head -c 400)"
  done
  pass_since "$before" "$frame: 8 seeds block mirror-equal panels, one side of each concave seam ($(head -1 "$WORK/py"))"
done

finish
