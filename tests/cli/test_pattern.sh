# Pattern cells (paper §3.1, §3.2): over many seeds the share of the cells
# that are pattern cells is pattern_density however small the nodes; every
# one of the six neighbour classes occurs (pattern_touch = "free", the
# paper's reading), while "apart" keeps each n-omino whole and alone; no
# tile model stands along a seam where its side yields; and a mirror pair's
# tiles are mirror images.
. "$(dirname "$0")/lib.sh"
: "${LAYOUTCHECK:?}"
# The sanitizer build runs a quarter of the seeds (Lua there is several times
# slower), with a tolerance on the share widened to match (see share_ok).
SAN=0; [ "${NN_SANITIZED:-OFF}" = ON ] && SAN=1
seeds() { if [ "$SAN" = 1 ]; then echo $(( ($1 + 3) / 4 )); else echo "$1"; fi; }

cat > "$WORK/layout.lua" <<'LUA'
local pipeline = require "nurnie.pipeline"
local P = pipeline.phases
return { name = "layout", params = pipeline.with {}, phases = { P.grid, P.pattern, P.subpanels, P.seams, P.record } }
LUA

# tally FRAME SEEDS RUN-ARGS...: "cells pattern none one opposite adjacent
# three four" over the seeds' dumps, leaving out the quiet nodes (which get
# no pattern cells by design: tags.lua).
tally() {
  frame=$1; seeds=$2; shift 2
  quiet=$(grep '"quiet"' "$frame" | sed 's/.*"name": *"\([^"]*\)".*/\1/' | tr '\n' ' ')
  : > "$WORK/dumps"
  for seed in $(seq 1 "$seeds"); do
    "$NURNIE" run "$WORK/layout.lua" "$frame" -o "$WORK/l.obj" -q --seed "$seed" --dump-layout "$WORK/l$seed.json" "$@" ||
      { fail "$frame seed $seed: run failed"; return 1; }
    echo "$WORK/l$seed.json" >> "$WORK/dumps"
  done
  # shellcheck disable=SC2046
  awk -v quiet="$quiet" '
    BEGIN { n = split(quiet, q, " "); for (k = 1; k <= n; k++) skip[q[k]] = 1 }
    /^\{"name": / { name = $0; sub(/^\{"name": "/, "", name); sub(/".*/, "", name)
                    sub(/[+-][xyz]$/, "", name); sub(/\.[0-9]+\.[0-9]+$/, "", name); busy = !(name in skip) }
    /^  \{"rect": / && busy { cells++
                    if ($0 ~ /"pattern": true/) { pattern++; t = $0; sub(/.*"type": "/, "", t); sub(/".*/, "", t); c[t]++ } }
    END { printf "%d %d %d %d %d %d %d %d\n", cells, pattern, c["none"], c["one"], c["opposite"], c["adjacent"], c["three"], c["four"] }
  ' $(cat "$WORK/dumps")
}

# The share: the stamps' expected share is pattern_density on every node
# (stochastic rounding, layout.lua); over 40 seeds of the destroyer the
# seeds' shares have a standard deviation of about 0.016, so the mean's is
# 0.0025 and 0.01 is four of them. Before, a node under 19 cells had none,
# and the destroyer came to 0.039 of its (non-quiet) cells.
share_ok() { # "cells pattern ..." label
  tol=0.01; [ "$SAN" = 1 ] && tol=0.02 # a quarter of the seeds: twice the mean's deviation
  echo "$1" | awk -v want=0.08 -v tol=$tol '{ s = $2 / $1; d = s - want; if (d < 0) d = -d; printf "%.4f\n", s; exit !(d <= tol) }'
}
all=""
for spec in destroyer:40 cube:10 trench:10 plate:20; do
  frame=${spec%%:*}; seeds=${spec#*:}
  seeds=$(seeds "$seeds")
  t=$(tally "$FRAMES/$frame.json" "$seeds") || continue
  s=$(share_ok "$t") && pass "$frame: pattern cells are $s of the cells over $seeds seeds (pattern_density 0.08)" ||
    fail "$frame: pattern cells are $s of the cells over $seeds seeds, not 0.08 +- 0.01 ($t)"
  all="$all$t
"
done

# Every one of the six classes occurs (pattern_touch = "free": stamps may
# touch and overlap, and are clipped at the border, which leaves lone cells).
# A cell closed in on four sides is rare at 0.08, so denser runs join in.
t=$(tally "$FRAMES/trench.json" "$(seeds 6)" --set pattern_density=0.3) && all="$all$t
"
sum=$(printf '%s' "$all" | awk '{ for (k = 3; k <= 8; k++) c[k] += $k } END { printf "%d %d %d %d %d %d", c[3], c[4], c[5], c[6], c[7], c[8] }')
echo "$sum" | awk '{ for (k = 1; k <= 6; k++) if ($k == 0) exit 1 }' &&
  pass "all six classes occur (none one opposite adjacent three four: $sum)" || fail "a class never occurs: $sum"

# "apart" (the old rule): whole n-ominoes that never touch, so never a lone
# cell ("none") nor one closed in ("four"); the layout checker finds every
# cluster of four cells.
before=$(failures)
for frame in trench destroyer; do
  n=$(seeds 8)
  t=$(tally "$FRAMES/$frame.json" "$n" --set pattern_touch=apart) || continue
  echo "$t" | awk '{ exit !($3 == 0 && $8 == 0 && $2 > 0) }' || fail "$frame, apart: classes $t"
  "$LAYOUTCHECK" "$WORK/l$n.json" "$FRAMES/$frame.json" --nomino 4 > "$WORK/check" 2>&1 || fail "$frame, apart: $(head -3 "$WORK/check")"
done
pass_since "$before" "pattern_touch=apart: whole tetrominoes apart, no \"none\" or \"four\""
: > "$WORK/check"
n=$(seeds 8)
t=$(tally "$FRAMES/trench.json" "$n" --set pattern_touch=touch --set pattern_density=0.3) &&
  echo "$t" | awk '{ exit !($3 == 0 && $8 > 0) }' && "$LAYOUTCHECK" "$WORK/l$n.json" "$FRAMES/trench.json" > "$WORK/check" 2>&1 &&
  pass "pattern_touch=touch: whole n-ominoes that may touch (\"four\" occurs, \"none\" not)" || fail "touch: $t $(head -3 "$WORK/check")"
expect_exit 2 "a bad pattern_touch" -- "$NURNIE" run "$WORK/layout.lua" "$FRAMES/plate.json" -o "$WORK/x.obj" --set pattern_touch=near &&
  stderr_has 'pattern_touch: must be "apart", "touch" or "free", got "near"' "a bad pattern_touch" &&
  pass "a bad pattern_touch is refused"

# Seams: on the valley (a floor and a wall meeting at 90 degrees) the side
# that yields (the one with blocked panels) carries no tile geometry above
# its plates in the cells along the seam, while the other side's tiles there
# stand. Heights and distances from the seam (the line x = y = 0): the floor
# faces +y, the wall +x.
VALLEY="$NN_TESTS/data/frames/good/corner.json"
before=$(failures)
low=0; tall=0
for seed in 1 2 3 4 5 6 7 8; do
  "$NURNIE" run imperial "$VALLEY" -o "$WORK/v.obj" -q --seed "$seed" --dump-layout "$WORK/v.json" --set pattern_density=0.4 ||
    { fail "valley seed $seed: run failed"; continue; }
  yielding=$(awk '/^\{"name": / { name = $0; sub(/^\{"name": "/, "", name); sub(/".*/, "", name) }
                  /"blocked": true/ { print name; exit }' "$WORK/v.json")
  [ -n "$yielding" ] || { fail "valley seed $seed: no side yields"; continue; }
  # The highest pattern-model vertex less than a cell (8) from the seam, per node.
  awk '
    /^o / { obj = $2 } /^usemtl / { mtl = $2 }
    /^v / { nv++; vx[nv] = $2; vy[nv] = $3; vo[nv] = obj }
    /^f / && mtl == "pattern" { for (k = 2; k <= NF; k++) { split($k, ix, "/"); i = ix[1]
        h = vo[i] == "floor" ? vy[i] : vx[i]; d = vo[i] == "floor" ? vx[i] : vy[i]
        if (d < 7.9 && h > top[vo[i]]) top[vo[i]] = h } }
    END { printf "%.4f %.4f\n", top["floor"] + 0, top["wall"] + 0 }' "$WORK/v.obj" > "$WORK/tops"
  read -r floor_top wall_top < "$WORK/tops"
  if [ "$yielding" = floor ]; then mine=$floor_top; other=$wall_top; else mine=$wall_top; other=$floor_top; fi
  awk -v h="$mine" 'BEGIN { exit !(h <= 0.12 + 1e-3) }' || fail "valley seed $seed: a tile rises to $mine on the yielding $yielding by the seam"
  awk -v h="$other" 'BEGIN { exit !(h > 1) }' && tall=$((tall + 1))
  grep -q '"pattern": true' "$WORK/v.json" && low=$((low + 1))
done
[ "$tall" -gt 0 ] && [ "$low" -gt 0 ] || fail "valley: vacuous (tall tiles by the seam on the other side in $tall runs)"
pass_since "$before" "valley: no tile model above the plates by the seam on the yielding side ($tall of 8 runs have tall ones on the other)"

# A mirror pair's tiles: with symmetric_nurnie = 1, the pattern models of
# each half of the trench are the other's mirror image across x = 0.
"$NURNIE" run imperial "$FRAMES/trench.json" -o "$WORK/t.obj" -q --seed 4 --set symmetric_nurnie=1 || fail "trench run"
awk '
  /^o / { key = $2; sub(/\.[0-9]+\.[0-9]+$/, "", key) # a tile of the node (--tile): the node as a whole
          neg = (key ~ /(-x|-l)$/); sub(/([+-]x|-[lr])$/, "", key) }
  /^usemtl / { mtl = $2 }
  /^v / { nv++; vx[nv] = $2; vy[nv] = $3; vz[nv] = $4 }
  /^f / && mtl == "pattern" { for (k = 2; k <= NF; k++) { split($k, ix, "/"); i = ix[1]
      x = (neg ? -vx[i] : vx[i]) + 0 # + 0: a vertex on the plane is 0, not -0
      printf "%s %s %.4f %.4f %.4f\n", key, neg ? "b" : "a", x, vy[i], vz[i] } }
' "$WORK/t.obj" | sort -u > "$WORK/verts"
awk '$2 == "a" { $2 = ""; print }' "$WORK/verts" | sed 's/  / /' > "$WORK/a"
awk '$2 == "b" { $2 = ""; print }' "$WORK/verts" | sed 's/  / /' > "$WORK/b"
if [ ! -s "$WORK/a" ]; then fail "trench: no pattern models to compare"
elif cmp -s "$WORK/a" "$WORK/b"; then pass "trench, symmetric_nurnie=1: each half's tiles mirror the other's ($(wc -l < "$WORK/a") vertices)"
else fail "trench: the halves' tiles differ ($(diff "$WORK/a" "$WORK/b" | head -3 | tr '\n' ' '))"; fi
finish
