# Jobs run on a thread pool, and the output is the same bytes for any thread
# count: the mesh, the MTL, the layout dump, the statistics and the error
# a failing style gives (the first failing node in frame order, always).
. "$(dirname "$0")/lib.sh"

# Twelve mirror pairs of small square nodes: 12 jobs of uneven length.
{
  printf '{ "nurnie_frame": 1, "symmetry": "x", "nodes": ['
  for i in $(seq 0 23); do
    side=$((12 + (i * 7) % 17)); z=$(( (i / 2) * 32 ))
    if [ $((i % 2)) -eq 0 ]; then x=0.5; else x=-$((side + 1)); fi
    [ "$i" -gt 0 ] && printf ','
    printf '{"name":"n%d","origin":[%s,0,%d],"u":[0,0,1],"v":[1,0,0],"size":[%d,%d]}' "$i" "$x" "$z" "$side" "$side"
  done
  printf ']}\n'
} > "$WORK/many.json"

for t in 1 2 7; do
  mkdir -p "$WORK/t$t"
  "$NURNIE" run imperial "$WORK/many.json" -o "$WORK/t$t/ship.obj" --seed 5 --threads "$t" -q \
    --dump-layout "$WORK/t$t/layout.json" --stats-json "$WORK/t$t/stats.json" || fail "--threads $t failed"
done
for t in 2 7; do
  for f in ship.obj ship.mtl layout.json stats.json; do
    cmp -s "$WORK/t1/$f" "$WORK/t$t/$f" && pass "--threads $t: $f identical to 1 thread" || fail "--threads $t: $f differs from 1 thread"
  done
done
# Every format is the same bytes on any thread count.
for ext in glb ply; do
  "$NURNIE" run imperial "$WORK/many.json" -o "$WORK/t1/ship.$ext" --seed 5 --threads 1 -q || fail "$ext, 1 thread"
  "$NURNIE" run imperial "$WORK/many.json" -o "$WORK/t7/ship.$ext" --seed 5 --threads 7 -q || fail "$ext, 7 threads"
  cmp -s "$WORK/t1/ship.$ext" "$WORK/t7/ship.$ext" && pass "$ext: the same bytes on 1 and 7 threads" || fail "$ext differs across threads"
done
for t in 1 2 7; do
  "$NURNIE" run imperial "$WORK/many.json" -o "$WORK/t$t/inst.glb" --instances --seed 5 --threads "$t" -q || fail "--instances, $t threads"
done
cmp -s "$WORK/t1/inst.glb" "$WORK/t2/inst.glb" && cmp -s "$WORK/t1/inst.glb" "$WORK/t7/inst.glb" &&
  pass "glb with instances: the same bytes on 1, 2 and 7 threads" || fail "glb with instances differs across threads"
# The preview (its solids as instances, shaded on --threads threads) and
# nurnie render of the instanced glb are the same PNG bytes on any count.
for t in 1 7; do
  "$NURNIE" run imperial "$WORK/many.json" -o "$WORK/t$t/p.obj" --seed 5 --threads "$t" -q --preview "$WORK/t$t/p.png" ||
    fail "--preview, $t threads"
  "$NURNIE" run imperial "$WORK/many.json" -o "$WORK/t$t/p.glb" --instances --seed 5 --threads "$t" -q \
    --preview "$WORK/t$t/pi.png" || fail "--instances --preview, $t threads"
  "$NURNIE" render "$WORK/t1/inst.glb" -o "$WORK/t$t/r.png" --size 400x300 --threads "$t" -q || fail "render, $t threads"
done
for f in p.png pi.png r.png; do
  cmp -s "$WORK/t1/$f" "$WORK/t7/$f" && pass "$f: the same bytes on 1 and 7 threads" || fail "$f differs across threads"
done
objects=$(grep -c '^o ' "$WORK/t1/ship.obj")
[ "$objects" -eq 24 ] && pass "every node written once" || fail "$objects objects for 24 nodes"
grep '^o ' "$WORK/t1/ship.obj" | sed 's/^o //' > "$WORK/order"
grep -o '"name":"n[0-9]*"' "$WORK/many.json" | sed 's/"name":"\(.*\)"/\1/' > "$WORK/want"
cmp -s "$WORK/order" "$WORK/want" && pass "objects in frame order" || fail "objects out of frame order"

# Two nodes fail; whatever the thread count, the first in frame order is named.
cat > "$WORK/fails.lua" <<'LUA'
local pipeline = require "nurnie.pipeline"
local function boom(ctx)
  if ctx.node.name == "n10" or ctx.node.name == "n4" then error("cannot detail " .. ctx.node.name) end
end
local phases = { boom }
for _, p in ipairs(pipeline.default) do phases[#phases + 1] = p end
return { name = "fails", params = pipeline.with {}, phases = phases }
LUA
echo "earlier output" > "$WORK/keep.obj"
for t in 1 2 7; do
  expect_exit 2 "failing style, $t threads" -- "$NURNIE" run "$WORK/fails.lua" "$WORK/many.json" -o "$WORK/keep.obj" --threads "$t" &&
    stderr_has "cannot detail n4" "first failure, $t threads" && pass "$t threads: the first failing node is reported"
  grep -q "cannot detail n10" "$WORK/err" && fail "$t threads: a later failure was reported too"
  [ "$(cat "$WORK/keep.obj")" = "earlier output" ] || fail "$t threads: the earlier output was touched"
done
ls "$WORK" | grep -q '\.tmp' && fail "a temporary file was left behind"

# The progress bar: on a terminal only, and not with -q. `script` gives the
# run a terminal; NURNIE_PROGRESS_DELAY=0 draws the bar from the first job
# on, however fast the machine gets through them (by default it waits half a
# second), and a delay longer than the run draws none.
grep -q "$(printf '\r')" "$WORK/err" && fail "progress drawn on a stderr that is not a terminal"
command -v script >/dev/null 2>&1 || fail "no script(1) to give a run a terminal (util-linux)"
tty_run() { # DELAY ARGS...: the run's terminal output in $WORK/tty
  _delay=$1; shift
  NURNIE_PROGRESS_DELAY=$_delay script -qec "'$NURNIE' run imperial '$WORK/many.json' -o '$WORK/tty.obj' --threads 1 $*" \
    /dev/null > "$WORK/tty" 2>&1 || fail "the run on a terminal (delay $_delay $*): $(tail -c 300 "$WORK/tty")"
}
tty_run 0
grep -q "nurnie \[#*-*\] *[0-9]*% .* jobs, [0-9]* sub-panels" "$WORK/tty" && pass "a progress bar on a terminal" ||
  fail "no progress bar on a terminal: $(tr '\r' '\n' < "$WORK/tty" | tail -n 3)"
tty_run 60
grep -q "nurnie \[" "$WORK/tty" && fail "a bar drawn before its delay: $(tr '\r' '\n' < "$WORK/tty" | tail -n 3)" ||
  pass "no bar before NURNIE_PROGRESS_DELAY"
tty_run 0 -q
[ -s "$WORK/tty" ] && fail "-q still printed: $(head -c 200 "$WORK/tty")" || pass "-q: silent on a terminal too"

expect_exit 2 "--threads 0" -- "$NURNIE" run imperial "$WORK/many.json" -o "$WORK/x.obj" --threads 0 &&
  stderr_has "--threads: '0' is not an integer from 1 to 1024" "--threads 0" && pass "--threads 0 refused"
finish
