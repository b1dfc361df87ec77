# The layout (paper §3.1) on every example frame over many seeds: the dump
# passes the invariants, partners mirror as symmetric_split says, the SVG draws
# every node, and the same seed gives the same layout.
. "$(dirname "$0")/lib.sh"
: "${LAYOUTCHECK:?}"

# The many-seed checks run the layout phases alone, which make the very
# layout imperial makes (checked below) without the time of its geometry.
cat > "$WORK/layout.lua" <<'LUA'
local pipeline = require "nurnie.pipeline"
local P = pipeline.phases
return { name = "layout", params = pipeline.with {}, phases = { P.grid, P.pattern, P.subpanels, P.seams, P.record } }
LUA
for frame in plate trench cube; do
  "$NURNIE" run imperial "$FRAMES/$frame.json" -o "$WORK/i.obj" -q --seed 3 --dump-layout "$WORK/i.json" &&
    "$NURNIE" run "$WORK/layout.lua" "$FRAMES/$frame.json" -o "$WORK/o.obj" -q --seed 3 --dump-layout "$WORK/o.json" ||
    fail "$frame: a run for the layout comparison failed"
  cmp -s "$WORK/i.json" "$WORK/o.json" && pass "$frame: imperial's layout is that of the layout phases alone" ||
    fail "$frame: imperial's layout differs from the layout phases'"
done

# check FRAME SEED CHECKER-ARGS... -- RUN-ARGS...: the run and its layout.
# lint: self-reporting
check() {
  frame=$1; seed=$2; shift 2
  cargs=""; while [ $# -gt 0 ] && [ "$1" != "--" ]; do cargs="$cargs $1"; shift; done
  [ $# -gt 0 ] && shift
  "$NURNIE" run "$WORK/layout.lua" "$FRAMES/$frame.json" -o "$WORK/l.obj" -q --seed "$seed" --dump-layout "$WORK/l.json" "$@" ||
    { fail "$frame seed $seed: run failed"; return 1; }
  # shellcheck disable=SC2086
  "$LAYOUTCHECK" "$WORK/l.json" "$FRAMES/$frame.json" $cargs > "$WORK/check" 2>&1 ||
    { fail "$frame seed $seed$cargs: $(head -5 "$WORK/check")"; return 1; }
  return 0
}

# Clusters of exactly n cells only where stamps stay whole and apart
# (pattern_touch = "apart"); by default they may touch, overlap and be
# clipped (test_pattern checks that).
for frame in plate trench cube; do
  before=$(failures)
  for seed in 1 2 3 4 5 6 7 8 9 10 11 12; do
    check "$frame" "$seed" --min-panel 0.5
    check "$frame" "$seed" --min-panel 0.5 --nomino 4 -- --set pattern_touch=apart
  done
  pass_since "$before" "$frame: 12 seeds pass the invariants ($(cat "$WORK/check"))"
done

for nomino in 1 3 5; do
  check cube 4 --nomino "$nomino" -- --set nomino="$nomino" --set pattern_density=0.2 --set pattern_touch=apart &&
    pass "n-ominoes of $nomino"
done
check trench 5 --min-panel 1.5 -- --set min_panel=1.5 --set splits=20 && pass "min_panel holds with many splits"

before=$(failures)
for seed in 1 2 3 4 5; do check trench "$seed" --mirror-exact -- --set symmetric_split=1; done
pass_since "$before" "symmetric_split=1: partners mirror exactly"
before=$(failures)
for seed in 1 2 3 4 5; do check cube "$seed" --mirror-differs -- --set symmetric_split=0; done
pass_since "$before" "symmetric_split=0: partners differ"

# Concave seams block panels on one side: the trench walls meet the floor at 90°.
# Each run is checked, and the plate's dump must hold panels, so that a run
# that wrote nothing cannot pass as a layout without blocked panels.
"$NURNIE" run imperial "$FRAMES/trench.json" -o "$WORK/t.obj" -q --dump-layout "$WORK/t.json" --layout "$WORK/t.svg" ||
  fail "the trench run"
grep -q '"blocked": *true' "$WORK/t.json" && pass "the trench has blocked panels" || fail "no blocked panels in the trench"
"$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/p.obj" -q --dump-layout "$WORK/p.json" || fail "the plate run"
unblocked=$(grep -c '"blocked": *false' "$WORK/p.json")
if grep -q '"blocked": *true' "$WORK/p.json"; then fail "a lone plate has blocked panels"
elif [ "$unblocked" -gt 0 ]; then pass "a lone plate has none of its $unblocked sub-panels blocked"
else fail "the plate's layout has no sub-panels: $(head -c 200 "$WORK/p.json")"; fi

# The SVG draws and labels every node.
before=$(failures)
head -c 200 "$WORK/t.svg" | grep -q '<svg' || fail "t.svg is not an SVG"
for name in floor+x floor-x wall-l wall-r deck-l deck-r; do
  grep -q ">$name" "$WORK/t.svg" || fail "t.svg has no label $name"
done
pass_since "$before" "the SVG labels every node"

# The same seed gives the same layout, in separate processes.
"$NURNIE" run imperial "$FRAMES/trench.json" -o "$WORK/t2.obj" -q --dump-layout "$WORK/t2.json" --layout "$WORK/t2.svg" ||
  fail "the second trench run"
cmp -s "$WORK/t.json" "$WORK/t2.json" && cmp -s "$WORK/t.svg" "$WORK/t2.svg" && pass "layout is deterministic" ||
  fail "the same seed gave a different layout"

# Bad layout parameters are named.
expect_exit 2 "bad split_scale" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/x.obj" --set split_scale=0 &&
  stderr_has "split_scale" "bad split_scale" && pass "split_scale=0 is refused"
expect_exit 2 "bad output kind" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/x.obj" --layout "$WORK/x.png" &&
  stderr_has ".svg" "layout kind" && pass "--layout wants .svg"
[ -e "$WORK/x.obj" ] && fail "a failed run wrote x.obj"
finish
