# The built-in styles on the example frames: every style runs on every frame,
# its layout passes the invariants (with the style's own min_panel and
# n-omino size) and its OBJ reads back with every face outward; the styles
# differ from one another in what they draw and in their colours; node tags
# steer them (a quiet node gets plates only, an engine node engine parts).
#
# The OBJ of every style is read back on the small frames over several seeds.
# Reading the big frames' OBJs back is slow (hundreds of MB), so there each
# style runs and passes the layout, and only the destroyer is read back, for
# one style; with NURNIE_TEST_FULL set, every style's OBJ on every frame is.
. "$(dirname "$0")/lib.sh"
: "${LAYOUTCHECK:?}" "${OBJCHECK:?}"

STYLES="imperial steampunk borg plates"

# The layout parameters a style's dump is checked against.
min_panel() { case $1 in steampunk) echo 1.4 ;; borg) echo 0.35 ;; *) echo 0.5 ;; esac; }
# (The size of each cluster of pattern cells is not checked: with the
# default pattern_touch = "free" stamps may touch, overlap and be clipped;
# test_layout and test_pattern check whole n-ominoes under "apart".)

# run STYLE FRAME_PATH SEED NAME [objcheck]: the run, the layout, the OBJ.
# lint: self-reporting
run() {
  style=$1; frame=$2; seed=$3; name=$4; read_back=${5:-}
  out="$WORK/$name.obj"
  precision=4
  [ -n "$read_back" ] || precision=1 # nobody reads it: fewer bytes to write
  if ! "$NURNIE" run "$style" "$frame" -o "$out" -q --seed "$seed" --precision $precision \
       --dump-layout "$WORK/$name.json" --stats-json "$WORK/$name-stats.json" 2>"$WORK/err"; then
    fail "$name: exit $?: $(head -c 300 "$WORK/err")"
    return 1
  fi
  if [ "$style" != plates ]; then # plates lays no sub-panels: nothing to check
    "$LAYOUTCHECK" "$WORK/$name.json" "$frame" --min-panel "$(min_panel "$style")" \
      >"$WORK/check" 2>&1 || { fail "$name: layout: $(head -5 "$WORK/check")"; return 1; }
  fi
  if [ -n "$read_back" ]; then
    "$OBJCHECK" "$out" >"$WORK/check" 2>&1 || { fail "$name: objcheck: $(head -5 "$WORK/check")"; return 1; }
  fi
  rm -f "$out"
  return 0
}

# Every style on every example frame.
for style in $STYLES; do
  before=$(failures)
  for seed in 1 2; do run "$style" "$FRAMES/plate.json" "$seed" "$style-plate-$seed" objcheck; done
  big="trench cube destroyer"
  # Under the sanitizers the plate runs every style's code; the big frames
  # take minutes there, and the plain build runs them all.
  [ "${NN_SANITIZED:-OFF}" = ON ] && big=""
  for frame in $big; do
    check=""
    if [ -n "${NURNIE_TEST_FULL:-}" ] || [ "$style-$frame" = imperial-destroyer ]; then check=objcheck; fi
    run "$style" "$FRAMES/$frame.json" 2 "$style-$frame" $check
  done
  pass_since "$before" "$style: runs on every example frame, the layouts hold, the OBJs read back"
done

# Every example frame is exercised above; a new frame must be added here too.
at_least 4 "example frames" "$FRAMES"/*.json
for f in "$FRAMES"/*.json; do
  case $(basename "$f" .json) in plate | trench | cube | destroyer) ;; *) fail "frame $f is not tested by test_styles" ;; esac
done

# The styles differ: what they draw (the kinds of the statistics) and the
# colours of their MTL.
before=$(failures)
kinds() { tr -d '\n' < "$WORK/$1-plate-1-stats.json" | sed 's/.*"kinds": {\([^}]*\)}.*/\1/; s/: [0-9]*//g'; }
for a in $STYLES; do
  for b in $STYLES; do
    if [ "$a" \< "$b" ] && [ "$(kinds "$a")" = "$(kinds "$b")" ]; then fail "$a and $b draw the same kinds: $(kinds "$a")"; fi
  done
done
pass_since "$before" "the styles draw different kinds"
"$NURNIE" run steampunk "$FRAMES/plate.json" -o "$WORK/s.obj" -q || fail "steampunk run"
grep -A1 '^newmtl brass$' "$WORK/s.mtl" | grep -q '^Kd 0.8 0.63 0.27$' && pass "steampunk's brass has its colour" ||
  fail "steampunk's MTL lacks its brass: $(grep -A1 brass "$WORK/s.mtl" | head -2)"
"$NURNIE" run borg "$FRAMES/plate.json" -o "$WORK/b.obj" -q || fail "borg run"
grep -A1 '^newmtl borg_hull$' "$WORK/b.mtl" | grep -q '^Kd 0.17 0.18 0.18$' && pass "borg's hull is dark" ||
  fail "borg's MTL lacks its dark hull: $(grep -A1 borg_hull "$WORK/b.mtl" | head -2)"

# The same seed gives the same bytes, style colours and all.
mkdir -p "$WORK/d1" "$WORK/d2" # the same file name in both: the OBJ names its MTL
for style in steampunk borg; do
  if "$NURNIE" run "$style" "$FRAMES/plate.json" -o "$WORK/d1/x.obj" -q --seed 4 &&
     "$NURNIE" run "$style" "$FRAMES/plate.json" -o "$WORK/d2/x.obj" -q --seed 4 &&
     cmp -s "$WORK/d1/x.obj" "$WORK/d2/x.obj" && cmp -s "$WORK/d1/x.mtl" "$WORK/d2/x.mtl"; then
    pass "$style: the same seed gives the same bytes"
  else
    fail "$style: the same seed gave different output"
  fi
done

# Node tags. The destroyer's bridge has its windows and its stern its engines.
if [ "${NN_SANITIZED:-OFF}" != ON ]; then
  grep -q '"window": [1-9]' "$WORK/imperial-destroyer-stats.json" && grep -q '"engine": [1-9]' "$WORK/imperial-destroyer-stats.json" &&
    pass "the destroyer has windows and engines" || fail "the destroyer lacks windows or engines"
fi
# A quiet node gets its plates and nothing else (10 triangles a
# plate, no pattern cells); an engine node gets engine parts, which an
# untagged one does not.
before=$(failures)
cat > "$WORK/tags.json" <<'EOF'
{ "nurnie_frame": 1, "nodes": [
  { "name": "calm", "origin": [0, 0, 0], "u": [1, 0, 0], "v": [0, 0, -1], "size": [40, 24], "tags": ["quiet"] },
  { "name": "busy", "origin": [0, 10, 0], "u": [1, 0, 0], "v": [0, 0, -1], "size": [40, 24] },
  { "name": "aft", "origin": [0, -10, 0], "u": [1, 0, 0], "v": [0, 1, 0], "size": [40, 10], "tags": ["engine"] } ] }
EOF
sed 's/, "tags": \["engine"\]//' "$WORK/tags.json" > "$WORK/untagged.json"
node_field() { # stats node field
  tr -d '\n' < "$1" | sed "s/.*{\"name\": \"$2\", \"panels\": \([0-9]*\), \"triangles\": \([0-9]*\)}.*/\1 \2/"
}
for style in imperial steampunk borg; do
  for seed in 1 2; do
    "$NURNIE" run "$style" "$WORK/tags.json" -o "$WORK/t.obj" -q --seed "$seed" --set rivet_spacing=0 \
      --stats-json "$WORK/t.json" --dump-layout "$WORK/tl.json" || { fail "$style on tags.json: run"; continue; }
    set -- $(node_field "$WORK/t.json" calm)
    if [ "$1" -gt 0 ] && [ "$2" -eq $((10 * $1)) ]; then :; else fail "$style seed $seed: the quiet node has $1 panels, $2 triangles"; fi
    set -- $(node_field "$WORK/t.json" busy)
    [ "$2" -gt $((20 * $1)) ] || fail "$style seed $seed: the busy node has only $2 triangles for $1 panels"
    grep -q '"engine": [1-9]' "$WORK/t.json" || fail "$style seed $seed: the engine node has no engine parts"
    "$OBJCHECK" "$WORK/t.obj" >"$WORK/check" 2>&1 || fail "$style on tags.json: objcheck: $(head -3 "$WORK/check")"
    "$LAYOUTCHECK" "$WORK/tl.json" "$WORK/tags.json" >"$WORK/check" 2>&1 ||
      fail "$style on tags.json: layout: $(head -3 "$WORK/check")"
    "$NURNIE" run "$style" "$WORK/untagged.json" -o "$WORK/u.obj" -q --seed "$seed" --stats-json "$WORK/u.json" ||
      fail "$style on untagged.json: run"
    grep -q '"engine":' "$WORK/u.json" && fail "$style seed $seed: engine parts without the engine tag"
  done
done
pass_since "$before" "quiet nodes get plates only, engine nodes engine parts"
# Riveted plates are plates too: steampunk's quiet node is more than bare plates.
"$NURNIE" run steampunk "$WORK/tags.json" -o "$WORK/t.obj" -q --stats-json "$WORK/t.json" || fail "steampunk on tags.json"
set -- $(node_field "$WORK/t.json" calm)
[ "$2" -gt $((10 * $1)) ] && pass "steampunk rivets its quiet plates" || fail "steampunk's quiet plates have no rivets"
finish
