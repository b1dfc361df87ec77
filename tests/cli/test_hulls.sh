# Hull meshes as users bring them (tests/data/hulls, modelled in Blender by
# make_hulls.py): `nurnie run STYLE HULL` on every hull, in every built-in
# style, on several seeds, exits 0 with a ship that nn_hullcheck passes (in
# the hull's box grown by the style's tallest nurnie, nothing grown into the
# hull, its surface covered); `nurnie frame` finds the symmetry of the
# symmetric hulls, and claims none for the others; the open, non-manifold and
# self-intersecting hulls are taken; the bytes are the same on 1 and 2
# threads, and the same through `nurnie frame` as straight from the mesh.
#
# Skipped (77) while nurnie has no `frame` command (engine/core/mesh_in).
# With Blender installed the hulls are modelled afresh into $WORK, else the
# committed fixtures are used (the same geometry: make_hulls.py is seeded).
. "$(dirname "$0")/lib.sh"
: "${HULLCHECK:?}"

if "$NURNIE" frame --help 2>&1 | grep -q "unknown command 'frame'"; then
  skip "nurnie has no frame command yet (engine/core/mesh_in)"
fi
command -v python3 >/dev/null 2>&1 || { fail "no python3 (make deps installs it)"; finish; }
t0=$(date +%s)

HULLS="$NN_TESTS/data/hulls"
if command -v blender >/dev/null 2>&1; then
  if blender -b --factory-startup --python-exit-code 1 --python "$HULLS/make_hulls.py" -- "$WORK/hulls" \
    >"$WORK/blender.out" 2>&1; then
    HULLS="$WORK/hulls"
    pass "hulls modelled afresh in Blender: $(grep -c '^make_hulls: ' "$WORK/blender.out") of them"
  else
    fail "make_hulls.py in Blender: $(grep -E 'Error|rror:' "$WORK/blender.out" | head -3)"
  fi
fi
at_least 9 "hull OBJ files" "$HULLS"/*.obj
at_least 3 "hull glb files" "$HULLS"/*.glb
at_least 3 "hull ply files" "$HULLS"/*.ply

ALL="corvette wedge bow tank monkey segments open nonmanifold crossing"
# Each hull's mirror planes, as make_hulls.py models them: the open box is
# symmetric about z as well as x, the two boxes on an edge about z alone.
MIRRORS="corvette:x wedge:x bow:x tank:x monkey:x segments:x open:x,z nonmanifold:z crossing:none"
# The sanitized build runs several times slower: two styles, one seed there.
if [ "${NN_SANITIZED:-OFF}" = ON ]; then
  STYLES="imperial plates" SEEDS="3"
else
  STYLES="imperial borg steampunk plates" SEEDS="1 7"
fi

# The tallest a style grows above the hull (its nurnies, tiles, engine parts
# and pipes, and some room): nn_hullcheck's --height.
height() {
  case $1 in
    steampunk) echo 12 ;;
    borg) echo 6 ;;
    *) echo 5 ;;
  esac
}

# ship STYLE HULL_FILE SEED OUT [OPTIONS]: the run, exit 0 and a non-empty
# OUT; stderr in $WORK/err. Reports its own failure (lint: self-reporting).
ship() {
  _style=$1 _hull=$2 _seed=$3 _out=$4
  shift 4
  mkdir -p "$(dirname "$_out")"
  expect_exit 0 "$(basename "$_hull") $_style seed $_seed" -- \
    "$NURNIE" run "$_style" "$_hull" --seed "$_seed" -o "$_out" -q "$@" || return 1
  [ -s "$_out" ] || { fail "$(basename "$_hull") $_style seed $_seed: $_out is empty"; return 1; }
  return 0
}

# hullcheck HULL.obj SHIP.obj STYLE: nn_hullcheck passes. A plate may meet
# the next face at a valley inside the hull by up to its depth (0.2 at most,
# in plates), and a region's plane may stand off the faces merged into it by
# a little (up to --angle): hence an inside tolerance of 0.25, which a nurnie
# or a part grown into the hull still exceeds. Reports its own failure (lint:
# self-reporting).
hullcheck() {
  "$HULLCHECK" "$1" "$2" --height "$(height "$3")" --inside-tol 0.25 --max-uncovered 0.01 >"$WORK/hc" 2>&1 &&
    return 0
  fail "hullcheck $(basename "$2") on $(basename "$1"): $(head -c 600 "$WORK/hc")"
  return 1
}

# Every hull in every style on every seed: a ship that nn_hullcheck passes.
before=$(failures)
n=0
for hull in $ALL; do
  for style in $STYLES; do
    for seed in $SEEDS; do
      out="$WORK/ships/$hull-$style-$seed.obj"
      ship "$style" "$HULLS/$hull.obj" "$seed" "$out" && hullcheck "$HULLS/$hull.obj" "$out" "$style"
      n=$((n + 1))
      rm -f "$out" "${out%.obj}.mtl" # a few MB each
    done
  done
done
pass_since "$before" "$n ships from $(echo "$ALL" | wc -w) hulls in $(echo "$STYLES" | wc -w) styles pass nn_hullcheck"

# The glb and ply Blender wrote of some of the hulls: the same checks
# against the OBJ of the same hull (nn_hullcheck reads OBJ).
before=$(failures)
n=0
for hull in corvette wedge monkey bow tank segments; do
  for ext in glb ply; do
    [ -e "$HULLS/$hull.$ext" ] || continue
    out="$WORK/ships/$hull-$ext.obj"
    ship plates "$HULLS/$hull.$ext" 5 "$out" && hullcheck "$HULLS/$hull.obj" "$out" plates
    n=$((n + 1))
    rm -f "$out" "${out%.obj}.mtl"
  done
done
[ "$n" -ge 6 ] || fail "only $n glb and ply hulls run"
pass_since "$before" "$n glb and ply hulls pass nn_hullcheck against their OBJ twins"

# `nurnie frame`: a symmetric hull's frame has its mirror plane, every node
# paired with its mirror image or cut by the plane (which nurnie bisects); an
# asymmetric one has none. The frame's JSON is read here.
cat > "$WORK/mirror.py" <<'EOF'
import json, sys

f = json.load(open(sys.argv[1]))
want = sys.argv[2].split(",")
sym = f.get("symmetry", "none")
if sym not in want:
    sys.exit(f"symmetry {sym!r}, wanted {' or '.join(want)}")
if sym == "none":
    sys.exit(print(f"{len(f['nodes'])} nodes, no mirror plane"))
axis = "xyz".index(sym)
at = f.get("symmetry_at", 0)
nodes = f["nodes"]
size = max([abs(c) for n in nodes for c in n["origin"]], default=1) or 1
tol = 1e-4 * size


def unit(v):
    n = sum(c * c for c in v) ** 0.5
    return [c / n for c in v]


def simplified(pts):
    """The outline without its collinear points: the engine pairs outlines by
    area, so a point in the middle of an edge on one side only is no matter."""
    pts = [list(p) for p in pts]
    k = 0
    while len(pts) > 3 and k < len(pts):
        a, b, c = pts[k - 1], pts[k], pts[(k + 1) % len(pts)]
        ab, ac = [b[0] - a[0], b[1] - a[1]], [c[0] - a[0], c[1] - a[1]]
        length = (ac[0] ** 2 + ac[1] ** 2) ** 0.5 or 1
        if abs(ab[0] * ac[1] - ab[1] * ac[0]) / length <= tol:
            del pts[k]
        else:
            k += 1
    return pts


def points(n, mirror):
    """The node's corners (or outline) and a point off its detail side, in the world."""
    u, v = unit(n["u"]), unit(n["v"])
    w, h = n["size"]
    pts = simplified(n["outline"]) if n.get("outline") else [[0, 0], [w, 0], [w, h], [0, h]]
    nrm = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    world = [[n["origin"][k] + p[0] * u[k] + p[1] * v[k] for k in range(3)] for p in pts]
    c = [sum(p[k] for p in world) / len(world) for k in range(3)]
    world.append([c[k] + nrm[k] * 0.01 * size for k in range(3)])  # the detail side
    if mirror:
        for p in world:
            p[axis] = 2 * at - p[axis]
    return world


def same(a, b):
    pa, pb = sorted(map(tuple, a[:-1])), sorted(map(tuple, b[:-1]))
    close = lambda p, q: max(abs(x - y) for x, y in zip(p, q)) <= tol
    return len(pa) == len(pb) and all(close(p, q) for p, q in zip(pa, pb)) and close(a[-1], b[-1])


unpaired = []
for i, n in enumerate(nodes):
    m = points(n, True)
    lo = min(p[axis] for p in points(n, False)[:-1])
    hi = max(p[axis] for p in points(n, False)[:-1])
    if lo < at - tol and hi > at + tol:
        continue  # cut by the plane: nurnie bisects it
    if not any(same(m, points(o, False)) for o in nodes):
        unpaired.append(n["name"])
if unpaired:
    sys.exit(f"{len(unpaired)} of {len(nodes)} nodes have no mirror image: {unpaired[:5]}")
print(f"{len(nodes)} nodes, symmetric about {sym} = {at}")
EOF
before=$(failures)
for pair in $MIRRORS; do
  hull=${pair%%:*}
  if expect_exit 0 "nurnie frame $hull" -- "$NURNIE" frame "$HULLS/$hull.obj" -o "$WORK/$hull.json"; then
    python3 "$WORK/mirror.py" "$WORK/$hull.json" "${pair#*:}" >"$WORK/py" 2>&1 || fail "$hull: $(tail -n 1 "$WORK/py")"
  fi
done
pass_since "$before" "each hull's frame has the mirror plane it was modelled with, its nodes in mirror pairs"
# --symmetry none: no mirror plane, even on a symmetric hull.
if expect_exit 0 "nurnie frame --symmetry none" -- "$NURNIE" frame "$HULLS/corvette.obj" -o "$WORK/nosym.json" --symmetry none; then
  python3 "$WORK/mirror.py" "$WORK/nosym.json" none >"$WORK/py" 2>&1 && pass "--symmetry none: no mirror plane" ||
    fail "--symmetry none: $(tail -n 1 "$WORK/py")"
fi

# The same frame through `nurnie frame` as straight from the mesh, and the
# same bytes every time and on any thread count.
before=$(failures)
for hull in corvette monkey segments crossing; do
  ship imperial "$HULLS/$hull.obj" 4 "$WORK/t1/ship.obj" --threads 1 || continue
  ship imperial "$HULLS/$hull.obj" 4 "$WORK/t2/ship.obj" --threads 2 || continue
  cmp -s "$WORK/t1/ship.obj" "$WORK/t2/ship.obj" || fail "$hull: --threads 1 and 2 differ"
  "$NURNIE" frame "$HULLS/$hull.obj" -o "$WORK/f1.json" && "$NURNIE" frame "$HULLS/$hull.obj" -o "$WORK/f2.json" ||
    fail "$hull: nurnie frame failed"
  cmp -s "$WORK/f1.json" "$WORK/f2.json" || fail "$hull: two nurnie frame runs differ"
  ship imperial "$WORK/f1.json" 4 "$WORK/tf/ship.obj" --threads 2 &&
    { cmp -s "$WORK/t1/ship.obj" "$WORK/tf/ship.obj" || fail "$hull: the run through nurnie frame differs"; }
done
pass_since "$before" "the same bytes on 1 and 2 threads, and through nurnie frame"

# The awkward hulls are taken by `nurnie frame` as well (the runs above took them).
before=$(failures)
mkdir -p "$WORK/aw"
for hull in open nonmanifold crossing; do
  expect_exit 0 "nurnie frame $hull" -- "$NURNIE" frame "$HULLS/$hull.obj" -o "$WORK/$hull.json" &&
    expect_exit 0 "$hull: its frame runs" -- "$NURNIE" run plates "$WORK/$hull.json" -o "$WORK/aw/ship.obj" -q
done
pass_since "$before" "the open, non-manifold and self-intersecting hulls give frames that run"
echo "test_hulls: $(($(date +%s) - t0)) s"
finish
