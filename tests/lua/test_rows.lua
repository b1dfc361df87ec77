-- Rows of kitbash parts (paper §3.3): a part stretched onto its panel scales by
-- (width / footprint width, depth / footprint depth); when the two factors
-- differ by more than 2 it goes in a row of copies along the direction of the
-- larger, each copy's factors roughly equal. The part's own footprint decides,
-- not the panel's shape.
local testing = require "nurnie.testing"
local nurnies = require "nurnie.nurnies"
local steampunk = require "styles.steampunk"

local function factors(r, f) return (r[3] - r[1]) / f[1], (r[4] - r[2]) / f[2] end

-- By hand. A part half as deep as wide on a panel twice and a half as wide as
-- deep: factors 2.5 and 2, one copy (the panel alone would make a row of 3).
assert(#nurnies.row({ 0, 0, 2.5, 1 }, { 1, 0.5 }) == 1)
assert(#nurnies.row({ 0, 0, 2, 1 }, { 1, 0.5 }) == 1)
-- A part four times as wide as deep on a square panel: factors 1 and 4, a row
-- of four along v, each copy 1 x 0.25 (factors 1 and 1).
local row = nurnies.row({ 0, 0, 1, 1 }, { 1, 0.25 })
assert(#row == 4, "a 1 x 0.25 part on a square panel: " .. #row .. " copies")
for i, c in ipairs(row) do
  assert(c[1] == 0 and c[3] == 1 and math.abs(c[2] - (i - 1) / 4) < 1e-12 and math.abs(c[4] - i / 4) < 1e-12)
end
-- Deeper than wide: the row runs along u.
local across = nurnies.row({ 0, 0, 1, 1 }, { 0.3, 1 })
assert(#across == 3 and across[1][4] == 1 and math.abs(across[1][3] - 1 / 3) < 1e-12)
-- Without a footprint, a square part: the panel's shape decides, as before.
assert(#nurnies.row { 0, 0, 2, 1 } == 1 and #nurnies.row { 0, 0, 2.01, 1 } == 2)

-- In the fill, over many seeds, with steampunk's parts (valves 1 x 0.6,
-- boilers, tanks: few are square): a row exactly when the factors differ by
-- more than 2; each copy's factors within 1.25 of each other then.
local FRAME = [[{ "nurnie_frame": 1, "nodes": [
  { "name": "deck", "origin": [0, 0, 0], "u": [1, 0, 0], "v": [0, 0, 1], "size": [32, 24] } ] }]]
local parts, rows, odd = 0, 0, 0
for seed = 1, 12 do
  local contexts = testing.run(steampunk, FRAME, seed, { "pipe_destinations=0", "connector_chance=0" })
  testing.each_panel(contexts, function(panel)
    local n = panel.nurnie
    if not (n and n.kind == "kitbash") then return end
    local f = n.part.footprint
    local su, sv = factors(n.rect, f)
    local want = math.max(su, sv) > 2 * math.min(su, sv)
    assert((#n.copies > 1) == want, string.format("%s (footprint %g x %g) on %g x %g: %d copies", n.part.name, f[1],
      f[2], n.rect[3] - n.rect[1], n.rect[4] - n.rect[2], #n.copies))
    parts = parts + 1
    if f[1] ~= f[2] then odd = odd + 1 end
    if want then
      rows = rows + 1
      for _, c in ipairs(n.copies) do
        local cu, cv = factors(c, f)
        assert(math.max(cu, cv) <= 1.25 * math.min(cu, cv), "a copy stretched " .. cu .. " by " .. cv)
      end
    end
  end)
end
assert(parts > 100 and odd > 50 and rows > 10, string.format("%d parts, %d not square, %d rows", parts, odd, rows))
