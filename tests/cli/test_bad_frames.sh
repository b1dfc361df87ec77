# Every malformed frame in tests/data/frames/bad gets exit 2, its one-line
# message (the .expect file beside it), and no output file.
. "$(dirname "$0")/lib.sh"

n=0
at_least 25 "bad frames" "$NN_TESTS"/data/frames/bad/*.json
for frame in "$NN_TESTS"/data/frames/bad/*.json; do
  name=$(basename "$frame" .json)
  expect="$NN_TESTS/data/frames/bad/$name.expect"
  [ -f "$expect" ] || { fail "$name: no .expect file"; continue; }
  want=$(head -n 1 "$expect")
  n=$((n + 1))
  before=$(failures)
  if expect_exit 2 "$name" -- "$NURNIE" run plates "$frame" -o "$WORK/out.obj"; then
    stderr_has "$want" "$name" && stderr_has "$(basename "$frame")" "$name names the file" || continue
    one_line "$name"
    if [ -e "$WORK/out.obj" ] || [ -e "$WORK/out.mtl" ]; then fail "$name: an output file was written"; fi
    leftovers=$(find "$WORK" -name '.out*' | wc -l)
    [ "$leftovers" -eq 0 ] || fail "$name: temporary files left behind"
    pass_since "$before" "$name"
  fi
done
[ "$n" -ge 25 ] || fail "only $n bad frames in the catalogue"
finish
