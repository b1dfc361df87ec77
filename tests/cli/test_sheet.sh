# --seeds/--sheet: one labelled thumbnail per seed in a grid, the same bytes
# on any thread count, and the usual care with bad arguments and failures. A
# thumbnail keeps the solids as placements of their shapes, as --preview does:
# it is the picture of the ship expanded into triangles, at --preview's cost.
. "$(dirname "$0")/lib.sh"

"$NURNIE" run plates "$FRAMES/plate.json" --seeds 1-4 --sheet "$WORK/a.png" --threads 1 -q || fail "sheet of 4 seeds"
# 2 x 2 thumbnails of 320x240, 8 px margins and a 24 px label under each.
expect_image "$WORK/a.png" 664x552 "sheet of 4 seeds" && pass "4 seeds: a 2x2 grid ($(cat "$WORK/image"))"
"$NURNIE" run plates "$FRAMES/plate.json" --seeds 1,2,3-4 --sheet "$WORK/b.png" --threads 2 -q || fail "sheet, 2 threads"
cmp -s "$WORK/a.png" "$WORK/b.png" && pass "same sheet on 1 and 2 threads, and for 1-4 and 1,2,3-4" || fail "sheets differ across threads"
"$NURNIE" run plates "$FRAMES/plate.json" --seeds 5-8 --sheet "$WORK/c.png" -q || fail "sheet of seeds 5-8"
cmp -s "$WORK/a.png" "$WORK/c.png" && fail "seeds 5-8 gave the sheet of 1-4" || pass "other seeds, another sheet"
"$NURNIE" run plates "$FRAMES/plate.json" --seeds 9 --sheet "$WORK/one.png" -q || fail "sheet of one seed"
expect_image "$WORK/one.png" 336x280 "sheet of one seed" && pass "1 seed: one thumbnail ($(cat "$WORK/image"))"
ls "$WORK"/*.obj 2>/dev/null && fail "--sheet wrote a mesh"

# A thumbnail is nurnie render of the same ship written out (a ply: float
# positions, every solid its faces) at the thumbnail's size and samples, but
# for the rounding of the placements: a solid dropped, misplaced or in
# another material's colour shows. cube.json (coarse cells, for speed) has a
# mirror pair and solids of several materials.
"$NURNIE" run imperial "$FRAMES/cube.json" --set cell=24 --seeds 3-4 --sheet "$WORK/cube.png" --threads 1 -q ||
  fail "sheet of cube"
"$NURNIE" run imperial "$FRAMES/cube.json" --set cell=24 --seeds 3-4 --sheet "$WORK/cube2.png" --threads 2 -q ||
  fail "sheet of cube, 2 threads"
cmp -s "$WORK/cube.png" "$WORK/cube2.png" && pass "placements: the same sheet on 1 and 2 threads" ||
  fail "sheets with placements differ across threads"
"$NURNIE" run imperial "$FRAMES/cube.json" --set cell=24 --seed 3 -o "$WORK/cube.ply" -q || fail "cube.ply"
"$NURNIE" render "$WORK/cube.ply" -o "$WORK/cube-render.png" --size 320x240 --samples 8 -q || fail "render of cube.ply"
if command -v python3 >/dev/null 2>&1; then
  like_image "$WORK/cube.png" "$WORK/cube-render.png" 8 8 > "$WORK/like" &&
    pass "the thumbnail is nurnie render of the expanded ship ($(cat "$WORK/like"))" ||
    fail "the thumbnail differs from nurnie render of the expanded ship ($(cat "$WORK/like"))"
fi
# Its memory is --preview's of the same ship (both keep placements), not the
# whole ship's triangles: one seed of the destroyer peaked at 212 MB when the
# sheet expanded its solids, against 43 MB for --preview. Peak RSS means
# nothing under the sanitizers.
if [ "${NN_SANITIZED:-OFF}" != "ON" ] && [ -x /usr/bin/time ]; then
  /usr/bin/time -f %M -o "$WORK/rss-sheet" "$NURNIE" run imperial "$FRAMES/destroyer.json" --seeds 1 --threads 1 \
    --sheet "$WORK/d.png" -q || fail "sheet of the destroyer"
  /usr/bin/time -f %M -o "$WORK/rss-preview" "$NURNIE" run imperial "$FRAMES/destroyer.json" --seed 1 --threads 1 \
    -o "$WORK/d.glb" --instances --preview "$WORK/dp.png" -q || fail "--preview of the destroyer"
  sheet_kb=$(tail -n 1 "$WORK/rss-sheet") preview_kb=$(tail -n 1 "$WORK/rss-preview")
  [ "$sheet_kb" -le $((2 * preview_kb)) ] &&
    pass "a seed's sheet peaks at $sheet_kb KB, --preview at $preview_kb KB" ||
    fail "a seed's sheet peaks at $sheet_kb KB, over twice --preview's $preview_kb KB: are its solids expanded?"
fi

expect_exit 2 "bad --seeds" -- "$NURNIE" run plates "$FRAMES/plate.json" --seeds 4-1 --sheet "$WORK/x.png" &&
  stderr_has "--seeds: '4-1' is not a list of seeds" "bad --seeds" && pass "a backwards range is refused"
expect_exit 2 "too many seeds" -- "$NURNIE" run plates "$FRAMES/plate.json" --seeds 1-100000 --sheet "$WORK/x.png" &&
  stderr_has "more than 256 seeds" "too many seeds" && pass "too many seeds"
expect_exit 2 "--seeds alone" -- "$NURNIE" run plates "$FRAMES/plate.json" --seeds 1-3 &&
  stderr_has "--seeds needs --sheet" "--seeds alone" && pass "--seeds needs --sheet"
expect_exit 2 "--sheet with -o" -- "$NURNIE" run plates "$FRAMES/plate.json" --sheet "$WORK/x.png" -o "$WORK/x.obj" &&
  stderr_has "--sheet writes only the contact sheet" "--sheet with -o" && pass "--sheet with -o refused"
expect_exit 2 "--sheet not png" -- "$NURNIE" run plates "$FRAMES/plate.json" --sheet "$WORK/x.jpg" &&
  stderr_has "must be a .png file" "--sheet extension" && pass "--sheet must be a PNG"

# A style that fails on seed 3 only: the seed is named, no sheet is written.
cat > "$WORK/seed3.lua" <<'LUA'
local function plates(ctx)
  if ctx.seed == 3 then error("no ship for seed 3") end
  ctx.mesh:plate({ 0, 0, ctx.node.size[1], ctx.node.size[2] }, { inset = 0.1, depth = 0.2 })
end
return { name = "seed3", params = {}, phases = { plates } }
LUA
cp "$WORK/a.png" "$WORK/keep.png"
expect_exit 2 "failing seed" -- "$NURNIE" run "$WORK/seed3.lua" "$FRAMES/plate.json" --seeds 1-5 --sheet "$WORK/keep.png" &&
  stderr_has "no ship for seed 3" "failing seed" && stderr_has "(seed 3)" "failing seed named" && pass "the failing seed is named"
cmp -s "$WORK/a.png" "$WORK/keep.png" && pass "the earlier sheet is untouched" || fail "a failed sheet clobbered the file"
finish
