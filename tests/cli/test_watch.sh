# nurnie run --watch: runs, runs again when the style, a pack it uses or the
# frame changes (re-rendering the preview), reports a broken edit and goes on
# watching, and ends on SIGINT. Every wait is bounded (a generous minute); no
# assertion is about time.
. "$(dirname "$0")/lib.sh"
PACKS="$NN_TESTS/data/packs"

mkdir -p "$WORK/packs"
cp -r "$PACKS/testpack" "$WORK/packs/"
cp "$NN_TESTS/data/styles/uses_pack.lua" "$WORK/style.lua"
cp "$FRAMES/plate.json" "$WORK/frame.json"
cd "$WORK" || exit 1

# wait_for CONDITION: polls it for up to a minute.
wait_for() {
  _i=0
  while [ $_i -lt 600 ]; do
    if eval "$1"; then return 0; fi
    kill -0 "$pid" 2>/dev/null || return 1
    sleep 0.1
    _i=$((_i + 1))
  done
  return 1
}
runs() { grep -c "changed: running again" watch.log; }
# settled N: the Nth re-run was announced and has finished (written, or failed).
settled() { [ "$(runs)" -ge "$1" ] && [ "$(grep -c '^nurnie: wrote ship.png\|^nurnie: still watching' watch.log)" -gt "$1" ]; }

interruptible "$NURNIE" run style.lua frame.json -o ship.obj --preview ship.png --pack packs --watch > watch.log 2>&1 &
pid=$!
wait_for '[ -s ship.png ] && grep -q "watching [0-9]* files" watch.log' && pass "the first run, then it watches" ||
  fail "no first run: $(cat watch.log)"
cp ship.obj first.obj
cp ship.png first.png

# The style: a change of parameters, a different ship and preview.
sed 's/rule_depth = 3/rule_depth = 1/' style.lua > style.tmp && mv style.tmp style.lua
wait_for 'settled 1' && ! cmp -s ship.obj first.obj && ! cmp -s ship.png first.png &&
  grep -q "style.lua changed: running again" watch.log && pass "an edited style runs again, with the preview" ||
  fail "style edit: $(tail -5 watch.log)"
cp ship.obj second.obj

# A broken edit: reported, the last ship stays, the watch goes on.
printf 'this is not Lua\n' >> style.lua
wait_for 'settled 2' && grep -q "style.lua:[0-9]*: " watch.log && kill -0 $pid && cmp -s ship.obj second.obj &&
  pass "a broken style is reported and the watch goes on" || fail "broken edit: $(tail -5 watch.log)"
sed '$d' style.lua > style.tmp && mv style.tmp style.lua
wait_for 'settled 3' && cmp -s ship.obj second.obj && pass "fixed again, the same ship as before" ||
  fail "fixed edit: $(tail -5 watch.log)"

# A pack the style uses.
sed 's/s.height \* 0.8/s.height * 0.5/' packs/testpack/pack.lua > pack.tmp && mv pack.tmp packs/testpack/pack.lua
wait_for 'settled 4' && grep -q "testpack/pack.lua changed" watch.log && ! cmp -s ship.obj second.obj &&
  pass "an edited pack runs again" || fail "pack edit: $(tail -5 watch.log)"
cp ship.obj third.obj

# The frame.
sed 's/"size": \[64, 48\]/"size": [40, 48]/' frame.json > frame.tmp && mv frame.tmp frame.json
wait_for 'settled 5' && grep -q "frame.json changed" watch.log && ! cmp -s ship.obj third.obj &&
  pass "an edited frame runs again" || fail "frame edit: $(tail -5 watch.log)"

# SIGINT ends it, with status 0.
kill -INT $pid
wait_for '! kill -0 $pid 2>/dev/null' || true
if kill -0 $pid 2>/dev/null; then
  fail "still running after SIGINT"; kill -KILL $pid
else
  wait $pid; rc=$?
  [ $rc -eq 0 ] && grep -q "stopped watching" watch.log && pass "SIGINT ends the watch" || fail "exit $rc after SIGINT"
fi
[ "$(find . -name '.ship*' | wc -l)" -eq 0 ] && pass "no temporary files left" || fail "temporary files left"
cd / && finish
