# Frame scripts: `nurnie frames` lists the built-in generators, `nurnie frame`
# writes the frame a script builds, `nurnie run` takes a script or a
# generator's name as its FRAME (and --seeds --sheet builds each seed's own
# frame), and every hostile script — the style catalogue's cases run as frame
# scripts, and the frame scripts' own — exits 2 with one line, in seconds.
. "$(dirname "$0")/lib.sh"
HOSTILE="$NN_TESTS/data/frames/scripts/hostile"
GENERATORS="destroyer corvette freighter station fighter"

# ---- the generators ---------------------------------------------------------
"$NURNIE" frames > "$WORK/frames" 2>&1 || fail "nurnie frames: $(cat "$WORK/frames")"
before=$(failures)
for g in $GENERATORS; do
  grep -q "^$g  *[a-z]" "$WORK/frames" || fail "nurnie frames does not list $g with a description: $(cat "$WORK/frames")"
done
pass_since "$before" "nurnie frames lists the five generators, each with a line"

before=$(failures)
for g in $GENERATORS; do
  "$NURNIE" frame "$g" --seed 3 -o "$WORK/$g-a.json" 2> "$WORK/err" || fail "frame $g: $(cat "$WORK/err")"
  "$NURNIE" frame "$NN_SRC/scripts/frames/$g.lua" --seed 3 -o "$WORK/$g-b.json" || fail "frame $g.lua"
  "$NURNIE" frame "$g" --seed 4 > "$WORK/$g-c.json" || fail "frame $g to stdout"
  cmp -s "$WORK/$g-a.json" "$WORK/$g-b.json" || fail "$g: by name and by path, seed 3 differs"
  cmp -s "$WORK/$g-a.json" "$WORK/$g-c.json" && fail "$g: seeds 3 and 4 give the same frame"
  grep -q "\"name\": \"$g-3\"" "$WORK/$g-a.json" || fail "$g: the frame is not named $g-3"
done
pass_since "$before" "nurnie frame: by name or path, the same bytes for a seed, another frame for another seed"

# The frame written is a frame file: a run from it and a run from the script
# give the same mesh, and its layout pairs every mirrored node.
before=$(failures)
mkdir -p "$WORK/gen" "$WORK/file"
"$NURNIE" run plates destroyer --seed 3 -o "$WORK/gen/ship.obj" -q || fail "run plates destroyer"
"$NURNIE" run plates "$WORK/destroyer-a.json" --seed 3 -o "$WORK/file/ship.obj" -q || fail "run plates on the written frame"
cmp -s "$WORK/gen/ship.obj" "$WORK/file/ship.obj" || fail "the script's run and the written frame's run differ"
"$NURNIE" run imperial destroyer --seed 3 --tile 0 -o "$WORK/gen/imperial.obj" -q --dump-layout "$WORK/gen-layout.json" ||
  fail "run imperial destroyer"
"$LAYOUTCHECK" "$WORK/gen-layout.json" "$WORK/destroyer-a.json" > "$WORK/check" 2>&1 ||
  fail "layoutcheck on the destroyer: $(head -c 600 "$WORK/check")"
pass_since "$before" "a generator's run is its written frame's run; its imperial layout checks ($(tail -n 1 "$WORK/check"))"

# Without -o the output is named after the generator.
mkdir -p "$WORK/here"
expect_exit 0 "default output" -- in_dir "$WORK/here" "$NURNIE" run plates fighter -q &&
  { [ -s "$WORK/here/fighter.obj" ] && pass "run plates fighter writes fighter.obj" ||
      fail "no fighter.obj: $(ls "$WORK/here")"; }

# A sheet of a generator builds each seed's frame: two seeds' sheets differ
# where a frame file's would differ only by the style's own draws.
"$NURNIE" run plates fighter --seeds 1-2 --sheet "$WORK/s12.png" -q || fail "sheet of fighter 1-2"
"$NURNIE" run plates fighter --seeds 3-4 --sheet "$WORK/s34.png" -q || fail "sheet of fighter 3-4"
expect_image "$WORK/s12.png" 664x280 "sheet of a generator" &&
  { cmp -s "$WORK/s12.png" "$WORK/s34.png" && fail "fighter sheets of 1-2 and 3-4 are the same" ||
      pass "--seeds --sheet with a generator ($(cat "$WORK/image"))"; }

expect_exit 2 "unknown generator" -- "$NURNIE" run plates nosuchship -o "$WORK/x.obj" &&
  one_line "unknown generator" && stderr_has "no such frame file or generator (see nurnie frames)" "unknown generator" &&
  pass "an unknown generator: $(cat "$WORK/err")"
expect_exit 2 "frame of a json" -- "$NURNIE" frame "$FRAMES/plate.json" &&
  stderr_has "not a frame script" "frame of a json" && pass "nurnie frame wants a script or a generator"

cp "$NN_SRC/scripts/frames/fighter.lua" "$WORK/own.lua"
cp "$WORK/own.lua" "$WORK/own.orig"
expect_exit 2 "-o onto the script" -- "$NURNIE" frame "$WORK/own.lua" -o "$WORK/own.lua" &&
  stderr_has "refusing to overwrite an input file" "-o onto the script" &&
  { cmp -s "$WORK/own.lua" "$WORK/own.orig" && pass "nurnie frame will not write over its script" ||
      fail "the script was overwritten"; }
expect_exit 2 "-o in no folder" -- "$NURNIE" frame fighter -o "$WORK/none/x.json" &&
  one_line "-o in no folder" && pass "an output in a missing folder: exit 2"

# ---- hostile scripts ----------------------------------------------------------
printf 'an earlier frame\n' > "$WORK/keep.json"
cp "$WORK/keep.json" "$WORK/keep.orig"

# hostile NAME SCRIPT WANT ARGS [frame]: `nurnie frame` (and, unless told
# "frame", `nurnie run`) on it exit 2 within 30 s, the first line the message;
# WANT (if any) in it.
hostile() {
  _name=$1 _script=$2 _want=$3 _args=$4 _only=${5:-}
  _before=$(failures)
  _t0=$(date +%s)
  # shellcheck disable=SC2086
  if expect_exit 2 "$_name" -- "$NURNIE" frame "$_script" -o "$WORK/keep.json" $_args; then
    one_line "$_name"
    [ -z "$_want" ] || stderr_has "$_want" "$_name"
    case $(head -n 1 "$WORK/err") in "nurnie: "*"$(basename "$_script")"*) ;;
      *) fail "$_name: the message does not name the script: $(head -n 1 "$WORK/err")" ;; esac
  fi
  _t=$(($(date +%s) - _t0))
  [ "$_t" -le 30 ] || fail "$_name: took $_t s"
  # shellcheck disable=SC2086
  [ -n "$_only" ] || { expect_exit 2 "$_name, run" -- "$NURNIE" run plates "$_script" -o "$WORK/keep.obj" $_args &&
    { [ -z "$_want" ] || stderr_has "$_want" "$_name, run"; }; }
  cmp -s "$WORK/keep.json" "$WORK/keep.orig" || fail "$_name: the earlier frame was changed"
  [ -e "$WORK/keep.obj" ] && fail "$_name: a run wrote keep.obj"
  pass_since "$_before" "$_name: exit 2, one line, ${_t} s"
}

# The style catalogue's cases: those that go wrong as the chunk runs (loops,
# bombs, the library's missing pieces, binary chunks, recursion) must say the
# same as a frame script; the rest return a style table, which is no frame.
STYLE_ONLY=" bad_default bad_primitive bad_rect cells_pcall endless_in_phase face_bomb face_bomb_pcall
  material_range missing_pack name_number no_phases node_number not_a_table params_string phase_not_function
  phases_string returns_nothing runtime_error unknown_key "
at_least 50 "hostile styles" "$NN_TESTS"/data/styles/hostile/*.lua
same=0
for style in "$NN_TESTS"/data/styles/hostile/*.lua; do
  name=$(basename "$style" .lua)
  want=$(sed -n 's/^-- expect: //p' "$style" | head -n 1)
  # the limits a frame takes; the others (--max-faces) are the style's own
  args=$(sed -n 's/^-- args: //p' "$style" | head -n 1 | grep -o -- '--max-\(steps\|memory\|seconds\) [0-9]*' | tr '\n' ' ')
  # shellcheck disable=SC2086
  case " $(echo $STYLE_ONLY) " in *" $name "*) want="" ;; *) same=$((same + 1)) ;; esac
  hostile "style $name" "$style" "$want" "$args --max-seconds 30" frame
done
[ "$same" -ge 30 ] && pass "$same of the style catalogue's cases give a frame script the style's message" ||
  fail "only $same style cases checked for their message"

at_least 8 "hostile frame scripts" "$HOSTILE"/*.lua
for script in "$HOSTILE"/*.lua; do
  want=$(sed -n 's/^-- expect: //p' "$script" | head -n 1)
  [ -n "$want" ] || { fail "$script: no '-- expect:' line"; continue; }
  hostile "frame $(basename "$script" .lua)" "$script" "$want" "$(sed -n 's/^-- args: //p' "$script" | head -n 1)"
done
finish
