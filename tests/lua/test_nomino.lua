-- nurnie.nomino: random n-ominoes are connected, of size n, normalised, and
-- reproducible; over many seeds they vary.
local nurnie = require "nurnie"
local nomino = require "nurnie.nomino"

local function shape_key(cells)
  local parts = {}
  for i, c in ipairs(cells) do parts[i] = c[1] .. ":" .. c[2] end
  return table.concat(parts, " ")
end

for n = 1, 8 do
  local shapes = {}
  for seed = 1, 200 do
    local cells = nomino.random(n, nurnie.rng(seed, "hull", "pattern"))
    assert(#cells == n, "size " .. #cells .. " for n = " .. n)
    assert(nomino.connected(cells), "disconnected: " .. shape_key(cells))
    local mi, mj, seen = math.huge, math.huge, {}
    for _, c in ipairs(cells) do
      mi, mj = math.min(mi, c[1]), math.min(mj, c[2])
      local k = c[1] .. ":" .. c[2]
      assert(not seen[k], "a cell twice: " .. shape_key(cells))
      seen[k] = true
    end
    assert(mi == 0 and mj == 0, "not normalised: " .. shape_key(cells))
    local again = nomino.random(n, nurnie.rng(seed, "hull", "pattern"))
    assert(shape_key(cells) == shape_key(again), "not reproducible")
    shapes[shape_key(cells)] = true
  end
  local variety = 0
  for _ in pairs(shapes) do variety = variety + 1 end
  if n >= 3 then assert(variety >= 2, "only one shape of " .. n .. " cells over 200 seeds") end
  if n == 4 then assert(variety >= 10, "only " .. variety .. " tetromino placements") end
end

assert(not nomino.connected { { 0, 0 }, { 2, 0 } })
assert(nomino.connected { { 0, 0 }, { 1, 0 }, { 1, 1 } })
assert(not pcall(nomino.random, 0, nurnie.rng(1)), "n = 0 accepted")

-- The stamp rules through grid:stamp (nn_grid): the count of cells marked,
-- "apart" by default, a bad rule refused.
local g = nurnie.grid(6, 4, 1)
local domino = { { 0, 0 }, { 1, 0 } }
assert(g:stamp(domino, 1, 1) == 2, "a whole domino marks 2")
assert(g:stamp(domino, 3, 1) == false, "apart by default: beside the first")
assert(g:stamp(domino, 3, 1, "touch") == 2, "touch: beside the first")
assert(g:can_stamp(domino, 6, 4, "touch") == false, "touch: off the grid")
assert(g:stamp(domino, 6, 4, "free") == 1, "free: clipped at the border")
assert(g:stamp(domino, 6, 4, "free") == false, "free: nothing new")
assert(g:is_pattern(6, 4) and g:class(6, 4) == "none", "a lone clipped cell is class none")
local ok, err = pcall(g.stamp, g, domino, 1, 3, "near")
assert(not ok and err:find("stamp rule must be", 1, true), tostring(err))
print("nomino: ok")
