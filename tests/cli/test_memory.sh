# Peak memory is bounded by the jobs in flight, not by the ship: eight times
# the nodes (and the output) may only add a little to the peak RSS. Measured
# with GNU time. Not registered in the sanitizer build (tests/CMakeLists.txt):
# ASan's quarantine keeps freed memory on purpose and its shadow memory grows
# with the heap, so the peak there measures the sanitizer, not the engine.
. "$(dirname "$0")/lib.sh"

[ "${NN_SANITIZED:-OFF}" = "ON" ] && skip "peak RSS means nothing under the sanitizers"
TIME=/usr/bin/time
[ -x "$TIME" ] || { fail "GNU time is missing (make deps installs it)"; finish; }

# COUNT square nodes of side 40, in mirror pairs.
frame() {
  awk -v n="$1" 'BEGIN {
    printf "{\"nurnie_frame\": 1, \"symmetry\": \"x\", \"nodes\": ["
    for (i = 0; i < n; i++) {
      x = (i % 2) ? -40.5 : 0.5; z = int(i / 2) * 42
      printf "%s{\"name\": \"n%d\", \"origin\": [%g, 0, %g], \"u\": [0, 0, 1], \"v\": [1, 0, 0], \"size\": [40, 40]}", (i ? ", " : ""), i, x, z
    }
    print "]}"
  }'
}
frame 8 > "$WORK/small.json"
frame 64 > "$WORK/large.json"

peak() { # FRAME THREADS -> KB
  $TIME -f %M -o "$WORK/rss" "$NURNIE" run imperial "$1" -o "$WORK/out.obj" --threads "$2" -q || fail "run of $1 failed"
  stat -c %s "$WORK/out.obj" > "$WORK/bytes"
  rm -f "$WORK/out.obj" "$WORK/out.mtl"
  tail -n 1 "$WORK/rss"
}
for t in 1 2; do
  small=$(peak "$WORK/small.json" "$t"); small_bytes=$(cat "$WORK/bytes")
  large=$(peak "$WORK/large.json" "$t"); large_bytes=$(cat "$WORK/bytes")
  [ "$large_bytes" -gt $((6 * small_bytes)) ] || fail "$t threads: the large frame wrote only $large_bytes bytes to $small_bytes"
  # Which jobs are in flight together varies from run to run on 2 threads
  # (and with malloc's per-thread arenas), hence the looser bound there.
  if [ "$t" -eq 1 ]; then bound=$((small * 3 / 2 + 16384)); else bound=$((small * 2 + 32768)); fi
  [ "$large" -le "$bound" ] && pass "$t threads: peak RSS $small KB -> $large KB for 8x the output (bound $bound KB)" ||
    fail "$t threads: peak RSS grew from $small KB to $large KB for 8x the nodes (bound $bound KB)"
done
finish
