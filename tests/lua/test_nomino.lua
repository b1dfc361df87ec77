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
print("nomino: ok")
