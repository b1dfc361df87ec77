# The command line: help, version, arguments, default output, built-in styles.
. "$(dirname "$0")/lib.sh"

before=$(failures)
expect_exit 0 "--help" -- "$NURNIE" --help && {
  for word in "run" "test" "--help" "--version" "-o" "--output" "--seed" "--set" "--precision" \
              "--max-steps" "--max-memory" "--max-faces" "--quiet"; do
    grep -qF -- "$word" "$WORK/out" || fail "--help does not mention $word"
  done
  pass_since "$before" "--help lists every subcommand and flag"
}
expect_exit 0 "--version" -- "$NURNIE" --version && {
  grep -q '^nurnie [0-9]' "$WORK/out" && pass "--version: $(head -n 1 "$WORK/out")" || fail "--version printed: $(head -c 200 "$WORK/out")"
}
expect_exit 2 "no arguments" -- "$NURNIE" && stderr_has "usage: nurnie run" "no arguments" && pass "no arguments: exit 2, the usage"
expect_exit 2 "unknown command" -- "$NURNIE" frobnicate && stderr_has "unknown command 'frobnicate'" "unknown command" && pass "unknown command"
expect_exit 2 "run without frame" -- "$NURNIE" run plates && stderr_has "needs a STYLE and a FRAME" "run without frame" && pass "run needs two arguments"
expect_exit 2 "unknown option" -- "$NURNIE" run plates "$FRAMES/plate.json" --frob && stderr_has "unknown option '--frob'" "unknown option" && pass "unknown option"
expect_exit 2 "bad seed" -- "$NURNIE" run plates "$FRAMES/plate.json" --seed -3 -o "$WORK/x.obj" && stderr_has "--seed" "bad seed" && pass "bad seed"
expect_exit 2 "bad precision" -- "$NURNIE" run plates "$FRAMES/plate.json" --precision 12 -o "$WORK/x.obj" &&
  stderr_has "--precision: '12' is not an integer from 0 to 9" "bad precision" && one_line "bad precision" && pass "bad precision"
expect_exit 2 "missing style" -- "$NURNIE" run "$WORK/nope.lua" "$FRAMES/plate.json" -o "$WORK/x.obj" && stderr_has "no such style file" "missing style" && pass "missing style file"
expect_exit 2 "unknown style name" -- "$NURNIE" run nosuchstyle "$FRAMES/plate.json" -o "$WORK/x.obj" && stderr_has "no such style" "unknown style" && pass "unknown built-in style"
expect_exit 2 "missing frame" -- "$NURNIE" run plates "$WORK/nope.json" -o "$WORK/x.obj" && stderr_has "nope.json" "missing frame" && pass "missing frame"
expect_exit 2 "not obj" -- "$NURNIE" run plates "$FRAMES/plate.json" -o "$WORK/x.stl" && stderr_has ".obj" "output kind" && pass "output must be .obj"
[ -e "$WORK/x.obj" ] && fail "a failed run left $WORK/x.obj"

# Without -o the output is named after the frame, in the current folder.
( cd "$WORK" && "$NURNIE" run plates "$FRAMES/trench.json" --quiet ) 2>"$WORK/err" || fail "default output run: $(cat "$WORK/err")"
[ -s "$WORK/trench.obj" ] && [ -s "$WORK/trench.mtl" ] && pass "default output trench.obj + trench.mtl" || fail "no trench.obj"
[ -s "$WORK/err" ] && fail "--quiet printed: $(cat "$WORK/err")"

# Built-in by name and by path give the same bytes.
mkdir -p "$WORK/by-path"
"$NURNIE" run "$NN_SRC/scripts/styles/plates.lua" "$FRAMES/trench.json" -o "$WORK/by-path/trench.obj" -q || fail "the run by path"
cmp -s "$WORK/trench.obj" "$WORK/by-path/trench.obj" && pass "style by name = by path" || fail "style by name differs from by path"

# One object per node, materials per kind, quads kept.
grep -q '^mtllib trench.mtl$' "$WORK/trench.obj" || fail "no mtllib line"
objects=$(grep -c '^o ' "$WORK/trench.obj")
# The trench's nodes are 400 long: at the default --tile 128 each is 4 tiles,
# and the floor's tiles are halved by the mirror plane.
[ "$objects" -eq 24 ] && pass "an o per node, the floor's halves included: $objects" || fail "expected 24 objects, got $objects"
grep -q '^o floor.0.0+x$' "$WORK/trench.obj" && grep -q '^o floor.0.0-x$' "$WORK/trench.obj" || fail "the floor's halves are not objects"
grep -q '^usemtl plate$' "$WORK/trench.obj" || fail "no usemtl plate"
grep -q '^newmtl plate$' "$WORK/trench.mtl" || fail "no newmtl plate"
awk '/^f / && NF == 5 { q++ } END { exit !(q > 0) }' "$WORK/trench.obj" || fail "no quads in the OBJ"

# Read back through tinyobjloader: every face of every piece faces outward,
# on both sides of the mirror plane.
for frame in plate trench cube; do
  "$NURNIE" run plates "$FRAMES/$frame.json" -o "$WORK/$frame.obj" -q --seed 3 || fail "run on $frame"
  if "$OBJCHECK" "$WORK/$frame.obj" >"$WORK/check" 2>&1; then pass "objcheck $frame: $(head -1 "$WORK/check")"
  else fail "objcheck $frame: $(head -5 "$WORK/check")"; fi
done
# An output that is a pipe (or a device) is written in place, and stays what it was.
mkfifo "$WORK/stats.json"
cat "$WORK/stats.json" >"$WORK/piped.json" &
reader=$!
"$NURNIE" run plates "$FRAMES/plate.json" -o "$WORK/p.obj" -q --stats-json "$WORK/stats.json" || fail "--stats-json into a FIFO"
wait "$reader"
[ -p "$WORK/stats.json" ] && pass "a FIFO output is still a FIFO" || fail "the FIFO was replaced by a file"
grep -q '"triangles"' "$WORK/piped.json" && pass "the JSON came through the FIFO" || fail "nothing came through the FIFO"
mkdir -p "$WORK/adir.json"
rm -f "$WORK/q.obj"
expect_exit 2 "directory output" -- "$NURNIE" run plates "$FRAMES/plate.json" -o "$WORK/q.obj" --stats-json "$WORK/adir.json" &&
  stderr_has "is a directory" "directory output" && pass "a directory as an output is named as such"
# Every output's folder is checked before the run, not found missing at its end.
expect_exit 2 "missing folder" -- "$NURNIE" run plates "$FRAMES/plate.json" -o "$WORK/q.obj" --stats-json "$WORK/nope/s.json" &&
  stderr_has "there is no folder $WORK/nope" "missing folder" && pass "a missing folder for an output is refused first"
[ -e "$WORK/q.obj" ] && fail "a refused run wrote $WORK/q.obj"
finish
