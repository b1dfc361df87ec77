# nn_hullcheck (tests/tools/hullcheck.c), the invariant checker of
# tests/cli/test_hulls.sh, on known-bad pairs: each of its checks is shown to
# fail on the defect it is for and to pass without it, so that a hull test
# passing means something. Needs no mesh reader in nurnie: the ships here are
# written by hand.
. "$(dirname "$0")/lib.sh"
: "${HULLCHECK:?}"
HULLS="$NN_TESTS/data/hulls"

# box X0 Y0 Z0 X1 Y1 Z1 BASE [DROP]: an axis-aligned box's v and f lines, its
# vertices numbered from BASE + 1, every face wound outward; DROP (xlo, xhi,
# ylo, yhi, zlo or zhi) is a face left out.
box() {
  awk -v a="$1 $2 $3" -v b="$4 $5 $6" -v base="$7" -v drop="${8:-}" 'BEGIN {
    split(a, lo, " "); split(b, hi, " ")
    for (i = 0; i < 8; i++)
      printf "v %s %s %s\n", (i % 2 ? hi[1] : lo[1]), (int(i / 2) % 2 ? hi[2] : lo[2]), (int(i / 4) ? hi[3] : lo[3])
    f["xlo"] = "1 5 7 3"; f["xhi"] = "2 4 8 6"; f["ylo"] = "1 2 6 5"
    f["yhi"] = "3 7 8 4"; f["zlo"] = "1 3 4 2"; f["zhi"] = "5 6 8 7"
    n = split("xlo xhi ylo yhi zlo zhi", order, " ")
    for (k = 1; k <= n; k++) {
      if (order[k] == drop) continue
      split(f[order[k]], c, " ")
      printf "f %d %d %d %d\n", c[1] + base, c[2] + base, c[3] + base, c[4] + base
    }
  }'
}
# tri X Y Z BASE: a small triangle at (X, Y, Z), its vertices numbered from BASE + 1.
tri() {
  awk -v x="$1" -v y="$2" -v z="$3" -v b="$4" 'BEGIN {
    printf "v %s %s %s\nv %s %s %s\nv %s %s %s\nf %d %d %d\n", x, y, z, x + 0.1, y, z, x, y + 0.1, z, b + 1, b + 2, b + 3
  }'
}

# check NAME WANT CLASS HULL SHIP [OPTIONS]: nn_hullcheck exits WANT (0 or 1);
# CLASS is a word its stderr must hold when it fails ("-" for none), and
# stderr then has one line per failed check.
check() {
  _name=$1 _want=$2 _class=$3 _hull=$4 _ship=$5
  shift 5
  "$HULLCHECK" "$_hull" "$_ship" "$@" >"$WORK/out" 2>"$WORK/err"
  _got=$?
  if [ "$_got" -ne "$_want" ]; then
    fail "$_name: exit $_got, wanted $_want: $(cat "$WORK/err" "$WORK/out" | head -c 600)"
  elif [ "$_class" != "-" ] && ! grep -q "^hullcheck: .*: $_class: " "$WORK/err"; then
    fail "$_name: no '$_class' line: $(head -c 400 "$WORK/err")"
  else
    pass "$_name: $(head -n 1 "$WORK/err" "$WORK/out" | grep -v '^==>' | grep . | head -n 1 | cut -c1-200)"
  fi
}

box 0 0 0 40 8 12 0 > "$WORK/hull.obj"
# The hull itself, as its own ship: on its surface everywhere, covering it.
check "the hull as its ship" 0 - "$WORK/hull.obj" "$WORK/hull.obj" --height 2
grep -q ': ok$' "$WORK/out" || fail "the hull as its ship: the summary does not end in ok: $(cat "$WORK/out")"

# empty: a ship of vertices and no faces.
grep '^v ' "$WORK/hull.obj" > "$WORK/empty.obj"
check "a ship of no faces" 1 empty "$WORK/hull.obj" "$WORK/empty.obj"

# outside: a triangle 5 above the hull, beyond a box grown by 2, not by 6.
{ box 0 0 0 40 8 12 0; tri 20 13 6 8; } > "$WORK/tall.obj"
check "a vertex 5 above the hull, H 2" 1 outside "$WORK/hull.obj" "$WORK/tall.obj" --height 2
check "a vertex 5 above the hull, H 6" 0 - "$WORK/hull.obj" "$WORK/tall.obj" --height 6

# inside: a triangle in the middle of the hull; one on its surface is not.
{ box 0 0 0 40 8 12 0; tri 20 4 6 8; } > "$WORK/deep.obj"
check "a vertex moved inside" 1 inside "$WORK/hull.obj" "$WORK/deep.obj"
{ box 0 0 0 40 8 12 0; tri 20 7.995 6 8; } > "$WORK/skin.obj"
check "a vertex 0.005 under the surface, tolerance 0.01" 0 - "$WORK/hull.obj" "$WORK/skin.obj"
check "a vertex 0.005 under the surface, tolerance 0.001" 1 inside "$WORK/hull.obj" "$WORK/skin.obj" --inside-tol 0.001
# A non-manifold hull (two boxes on one edge) is closed: its inside counts.
{ cat "$HULLS/nonmanifold.obj"; tri 5 12 0 14; } > "$WORK/deep-nm.obj"
check "a vertex inside the non-manifold hull" 1 inside "$HULLS/nonmanifold.obj" "$WORK/deep-nm.obj"
# An open hull (a box without its top) has no inside.
{ cat "$HULLS/open.obj"; tri 0 3 0 8; } > "$WORK/in-open.obj"
check "a vertex in the open box" 0 - "$HULLS/open.obj" "$WORK/in-open.obj"

# uncovered: the ship lacks the hull's top (a quarter of its area, more or less).
box 0 0 0 40 8 12 0 yhi > "$WORK/holed.obj"
check "a face removed" 1 uncovered "$WORK/hull.obj" "$WORK/holed.obj"
check "a face removed, 40% allowed" 0 - "$WORK/hull.obj" "$WORK/holed.obj" --max-uncovered 0.4
# A lid 3 above the top covers it seen along the top's normal, within H only.
{ box 0 0 0 40 8 12 0 yhi; box 0 11 0 40 11.01 12 8; } > "$WORK/lid.obj"
check "a lid 3 above a missing face, H 5" 0 - "$WORK/hull.obj" "$WORK/lid.obj" --height 5
check "a lid 3 above a missing face, H 2.5" 1 uncovered "$WORK/hull.obj" "$WORK/lid.obj" --height 2.5

# A face hidden inside another closed part is exempt: a block sunk into the
# deck, its bottom missing from the ship (its sides dip into the hull, so the
# inside check is widened away here).
{ box 0 0 0 40 8 12 0; box 10 6 4 20 12 8 8; } > "$WORK/sunk.obj"
{ box 0 0 0 40 8 12 0; box 10 6 4 20 12 8 8 ylo; } > "$WORK/sunk-ship.obj"
check "a hidden face missing from the ship" 0 - "$WORK/sunk.obj" "$WORK/sunk-ship.obj" --inside-tol 100
exempt=$(sed -n 's/.* \([0-9]*\) hidden in the hull, exempt.*/\1/p' "$WORK/out")
[ "${exempt:-0}" -gt 0 ] && pass "hidden samples exempt: $exempt" || fail "no sample exempt: $(cat "$WORK/out")"
check "the same ship: its sunk sides are inside" 1 inside "$WORK/sunk.obj" "$WORK/sunk-ship.obj"
{ box 0 0 0 40 8 12 0 yhi; box 10 6 4 20 12 8 8; } > "$WORK/deckless.obj"
check "a visible face missing beside a sunk block" 1 uncovered "$WORK/sunk.obj" "$WORK/deckless.obj" --inside-tol 100

# One line per failed check, all three at once.
{ box 0 0 0 40 8 12 0 yhi; tri 20 4 6 8; tri 20 30 6 11; } > "$WORK/everything.obj"
check "three defects" 1 outside "$WORK/hull.obj" "$WORK/everything.obj" --height 2
lines=$(grep -c '^hullcheck: ' "$WORK/err")
classes=$(sed -n 's/^hullcheck: [^:]*: \([a-z]*\): .*/\1/p' "$WORK/err" | tr '\n' ' ')
[ "$lines" -eq 3 ] && [ "$classes" = "outside inside uncovered " ] && pass "one line each: $classes" ||
  fail "three defects: $lines lines ($classes): $(cat "$WORK/err")"

# The fixtures as their own ships: the crossing boxes hide parts of each
# other (exempt), the corvette's boxes hide their own corners (inside).
check "crossing as its own ship" 0 - "$HULLS/crossing.obj" "$HULLS/crossing.obj"
check "corvette as its own ship" 1 inside "$HULLS/corvette.obj" "$HULLS/corvette.obj"

# Files it cannot read, and bad usage: exit 2.
expect_exit 2 "a missing ship" -- "$HULLCHECK" "$WORK/hull.obj" "$WORK/no-such.obj" &&
  stderr_has "no-such.obj" "a missing ship" && pass "a missing ship: exit 2, named"
expect_exit 2 "bad usage" -- "$HULLCHECK" "$WORK/hull.obj" && pass "one file only: exit 2"
finish
