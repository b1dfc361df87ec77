# A node too large for one job is detailed in tiles (NODE.I.J), each its own
# job: the same bytes on any thread count, every piece outward, mirror pairs
# kept; --tile 0 keeps the node whole; a cut into too many tiles is refused.
. "$(dirname "$0")/lib.sh"
: "${OBJCHECK:?}"

cat > "$WORK/deck.json" <<'JSON'
{ "nurnie_frame": 1, "symmetry": "x", "nodes": [
  { "name": "deck", "origin": [-200, 0, 0], "u": [1, 0, 0], "v": [0, 0, -1], "size": [400, 300] } ] }
JSON
"$NURNIE" run plates "$WORK/deck.json" -o "$WORK/a.obj" --threads 1 -q || fail "tiled run"
mkdir -p "$WORK/two"
"$NURNIE" run plates "$WORK/deck.json" -o "$WORK/two/a.obj" --threads 2 -q || fail "tiled run, 2 threads"
cmp -s "$WORK/a.obj" "$WORK/two/a.obj" && pass "tiles: same bytes on 1 and 2 threads" || fail "tiled output differs across threads"
names=$(grep '^o ' "$WORK/a.obj" | sed 's/^o //' | sort | tr '\n' ' ')
want="deck.0.0 deck.0.1 deck.0.2 deck.1.0 deck.1.1 deck.1.2 deck.2.0 deck.2.1 deck.2.2 deck.3.0 deck.3.1 deck.3.2 "
[ "$names" = "$want" ] && pass "400 x 300 cut into 4 x 3 tiles of 100" || fail "tiles: got $names"
"$OBJCHECK" "$WORK/a.obj" > "$WORK/check" 2>&1 && pass "tiles read back, faces outward" || fail "objcheck: $(head -c 300 "$WORK/check")"
"$NURNIE" run plates "$WORK/deck.json" -o "$WORK/c.obj" --tile 0 -q || fail "--tile 0"
[ "$(grep -c '^o ' "$WORK/c.obj")" -eq 2 ] && pass "--tile 0: the node stays whole (two mirror halves)" || fail "--tile 0 cut the node"
"$NURNIE" run plates "$WORK/deck.json" -o "$WORK/d.obj" --tile 400 -q || fail "--tile 400"
[ "$(grep -c '^o ' "$WORK/d.obj")" -eq 2 ] && pass "--tile 400: no cut" || fail "--tile 400 cut the node"

# A node is cut when a side is longer than --tile, whatever its area: a strip
# of 400 x 40 (area 16000, under the default's 128 x 128) becomes 4 x 1 tiles
# of 100 x 40 at the default as at --tile 100, and 2 x 1 at --tile 200.
cat > "$WORK/strip.json" <<'JSON'
{ "nurnie_frame": 1, "nodes": [
  { "name": "strip", "origin": [0, 0, 0], "u": [1, 0, 0], "v": [0, 0, -1], "size": [400, 40] } ] }
JSON
before=$(failures)
for case in "default strip.0.0 strip.1.0 strip.2.0 strip.3.0" "100 strip.0.0 strip.1.0 strip.2.0 strip.3.0" \
  "200 strip.0.0 strip.1.0" "400 strip"; do
  tile=${case%% *}; want="${case#* } "
  if [ "$tile" = default ]; then set --; else set -- --tile "$tile"; fi
  "$NURNIE" run plates "$WORK/strip.json" -o "$WORK/s.obj" -q --dump-layout "$WORK/s.json" "$@" ||
    { fail "strip, --tile $tile: run failed"; continue; }
  names=$(grep '^o ' "$WORK/s.obj" | sed 's/^o //' | tr '\n' ' ')
  [ "$names" = "$want" ] || fail "strip, --tile $tile: got $names, wanted $want"
done
sizes=$(grep -o '"size": \[[^]]*\]' "$WORK/s.json" | sort -u)
[ "$sizes" = '"size": [400, 40]' ] || fail "strip, --tile 400: sizes $sizes"
pass_since "$before" "400 x 40 is cut along its length: 4 x 1 tiles at the default and 100, 2 x 1 at 200, whole at 400"

echo "earlier" > "$WORK/keep.obj"
expect_exit 2 "too many tiles" -- "$NURNIE" run plates "$WORK/deck.json" -o "$WORK/keep.obj" --tile 1 &&
  stderr_has "node 0 'deck': cut into tiles of 1, the frame has more than 100000 nodes (raise --tile)" "too many tiles" &&
  pass "a cut into too many tiles is refused"
[ "$(cat "$WORK/keep.obj")" = "earlier" ] || fail "the refused run touched the output"
finish
