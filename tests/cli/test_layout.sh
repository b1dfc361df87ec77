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
  # imperial routes pipes, which the layout phases alone do not: all else is the same.
  python3 -c 'import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
for n in a["nodes"] + b["nodes"]: n.pop("pipes")
sys.exit(a != b)' "$WORK/i.json" "$WORK/o.json" && pass "$frame: imperial's layout is that of the layout phases alone" ||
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
# Under the sanitizers, where Lua runs several times slower, 2 seeds: they
# check memory, and the plain build checks the invariants over all 12.
SEEDS="1 2 3 4 5 6 7 8 9 10 11 12"; [ "${NN_SANITIZED:-OFF}" = ON ] && SEEDS="1 2"
for frame in plate trench cube; do
  before=$(failures)
  for seed in $SEEDS; do
    check "$frame" "$seed" --min-panel 0.5
    check "$frame" "$seed" --min-panel 0.5 --nomino 4 -- --set pattern_touch=apart
  done
  pass_since "$before" "$frame: seeds $SEEDS pass the invariants ($(cat "$WORK/check"))"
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
# The trench's nodes are 400 long, so tiled at the default --tile 128: the
# dump names them (floor.0.0+x ... deck-r.3.0).
names=$(sed -n 's/^{"name": "\([^"]*\)".*/\1/p' "$WORK/t.json")
[ "$(echo "$names" | wc -l)" -eq 24 ] || fail "the trench's dump has not its 24 tiles: $names"
for name in $names; do
  grep -q ">$name[ <]" "$WORK/t.svg" || fail "t.svg has no label $name"
done
pass_since "$before" "the SVG labels every node"

# The same seed gives the same layout, in separate processes.
"$NURNIE" run imperial "$FRAMES/trench.json" -o "$WORK/t2.obj" -q --dump-layout "$WORK/t2.json" --layout "$WORK/t2.svg" ||
  fail "the second trench run"
cmp -s "$WORK/t.json" "$WORK/t2.json" && cmp -s "$WORK/t.svg" "$WORK/t2.svg" && pass "layout is deterministic" ||
  fail "the same seed gave a different layout"

# The dump holds the pipes the drawing draws (Figure 1g), node by node and
# point by point, mirror partners included; pipe_destinations=0 leaves every
# node's "pipes" empty. Each run must have some pipes, so that a dump and a
# drawing both without any cannot pass.
pipes_match() {
  label=$1; shift
  "$NURNIE" run "$@" -o "$WORK/pp.obj" -q --dump-layout "$WORK/pp.json" --layout "$WORK/pp.svg" ||
    { fail "$label: run failed"; return 1; }
  python3 "$NN_TESTS/tools/layout_pipes.py" "$WORK/pp.json" "$WORK/pp.svg" > "$WORK/pp.out" 2>&1 ||
    { fail "$label: $(cat "$WORK/pp.out")"; return 1; }
}
before=$(failures)
RUNS='"imperial trench 1" "imperial trench 4" "borg cube 2" "steampunk destroyer 3" "imperial destroyer 5"'
# The destroyers' geometry is the most of this test's time under the sanitizers.
[ "${NN_SANITIZED:-OFF}" = ON ] && RUNS='"imperial trench 1" "borg cube 2"'
eval "set -- $RUNS"
for run in "$@"; do
  set -- $run
  pipes_match "$1 on $2 seed $3" "$1" "$FRAMES/$2.json" --seed "$3" || continue
  grep -q ' 0 pipes' "$WORK/pp.out" && fail "$1 on $2 seed $3: no pipes at all ($(cat "$WORK/pp.out"))"
  "$LAYOUTCHECK" "$WORK/pp.json" "$FRAMES/$2.json" > "$WORK/check" 2>&1 ||
    fail "$1 on $2 seed $3: layoutcheck: $(head -3 "$WORK/check")"
done
pass_since "$before" "the dump's pipes are the drawing's, and pass layoutcheck ($(cat "$WORK/pp.out"))"
if pipes_match "pipe_destinations=0" borg "$FRAMES/cube.json" --seed 2 --set pipe_destinations=0; then
  if grep -q ' 0 pipes' "$WORK/pp.out" && [ "$(grep -c '"pipes": \[\]' "$WORK/pp.json")" -eq "$(grep -c '"name"' "$WORK/pp.json")" ]; then
    pass "pipe_destinations=0: every node's pipes are []"
  else
    fail "pipe_destinations=0 left pipes: $(cat "$WORK/pp.out")"
  fi
fi

# split_pick: either pick passes the invariants; the default is the paper's
# reading ("percentile"), and "top" lays the cells out differently.
before=$(failures)
for pick in top percentile default; do
  set --; [ "$pick" = default ] || set -- --set split_pick="$pick"
  if check trench 4 --min-panel 0.5 -- "$@"; then cp "$WORK/l.json" "$WORK/pick-$pick.json"; fi
done
pass_since "$before" "split_pick top, percentile and the default pass the layout checks"
cmp -s "$WORK/pick-percentile.json" "$WORK/pick-default.json" && pass "split_pick defaults to percentile" ||
  fail "the default layout is not split_pick=percentile's"
cmp -s "$WORK/pick-percentile.json" "$WORK/pick-top.json" && fail "split_pick=top lays out as percentile does" ||
  pass "split_pick=top and percentile differ"

# Bad layout parameters are named.
expect_exit 2 "bad split_pick" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/x.obj" --set split_pick=largest &&
  stderr_has 'params.split_pick: must be "percentile" or "top", got "largest"' "bad split_pick" &&
  one_line "bad split_pick" && pass "split_pick=largest is refused, in one line"
expect_exit 2 "bad split_scale" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/x.obj" --set split_scale=0 &&
  stderr_has "split_scale" "bad split_scale" && pass "split_scale=0 is refused"
expect_exit 2 "bad output kind" -- "$NURNIE" run imperial "$FRAMES/plate.json" -o "$WORK/x.obj" --layout "$WORK/x.png" &&
  stderr_has ".svg" "layout kind" && pass "--layout wants .svg"
[ -e "$WORK/x.obj" ] && fail "a failed run wrote x.obj"
finish
