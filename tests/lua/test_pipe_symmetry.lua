-- Approximate symmetry (§2.1.3) of the pipes and connectors on a mirror pair.
-- With every split mirrored (symmetric_split=1) both sides have the same
-- panels, and with symmetric_nurnie=1 the twin's pipe network is exactly the
-- primary's (in the job's coordinates): same edges, same tree, same tubes —
-- the very runs, so the same material and collars. With symmetric_nurnie=0
-- the two networks are drawn apart. (Wedges and connectors, which the map
-- leaves out, are turned off here: their nurnies are drawn per side.)
local testing = require "nurnie.testing"
local imperial = require "styles.imperial"

local FRAME = [[{ "nurnie_frame": 1, "symmetry": "x", "nodes": [
  { "name": "deck", "origin": [-30, 0, -20], "u": [0, 0, 1], "v": [1, 0, 0], "size": [40, 60] },
  { "name": "wall", "origin": [-24, 0, -20], "u": [0, 1, 0], "v": [0, 0, 1], "size": [12, 40] },
  { "name": "wall-r", "origin": [24, 0, -20], "u": [0, 0, 1], "v": [0, 1, 0], "size": [40, 12] } ] }]]

local function same(a, b)
  if #a ~= #b then return false end
  for i = 1, #a do
    if #a[i] ~= #b[i] then return false end
    for k = 1, #a[i] do
      if a[i][k][1] ~= b[i][k][1] or a[i][k][2] ~= b[i][k][2] then return false end
    end
  end
  return true
end

local function pairs_of(seed, share)
  local out = {}
  local sets = { "symmetric_split=1", "symmetric_nurnie=" .. share, "wedge_chance=0", "connector_chance=0",
                 "pipe_destinations=8" }
  for _, ctx in ipairs(testing.run(imperial, FRAME, seed, sets)) do
    if ctx.sides[2] and ctx.sides[1].pipes then out[#out + 1] = ctx end
  end
  return out
end

local mirrored, differ, total = 0, 0, 0
for seed = 1, 20 do
  for _, ctx in ipairs(pairs_of(seed, 1)) do
    local one, two = ctx.sides[1], ctx.sides[2]
    assert(#one.pipes > 0, "no pipes on the primary")
    assert(same(one.pipes, two.pipes or {}), "seed " .. seed .. ", " .. one.node.name .. ": the twin's pipes differ")
    for i, run in ipairs(one.pipes) do
      assert(two.pipes[i] == run, "the twin does not share the primary's runs (material, collars)")
    end
    mirrored = mirrored + 1
  end
  for _, ctx in ipairs(pairs_of(seed, 0)) do
    total = total + 1
    if not same(ctx.sides[1].pipes, ctx.sides[2].pipes or {}) then differ = differ + 1 end
  end
end
assert(mirrored >= 20, "only " .. mirrored .. " mirror pairs with pipes")
assert(differ > total / 2, "with symmetric_nurnie=0 only " .. differ .. " of " .. total .. " networks differ")

-- Connectors on a pair: with symmetric_nurnie=1, where both sides carry the
-- same part on the same panels, the twin makes the primary's choice (no
-- pipes here, which could take a connector on one side only).
local function part_key(panel)
  local n = panel.nurnie
  return n and n.kind == "kitbash" and n.part.name .. string.format("@%.6f,%.6f,%.6f,%.6f", table.unpack(n.rect))
end
local agreed = 0
for seed = 1, 40 do
  local sets = { "symmetric_split=1", "symmetric_nurnie=1", "kitbash_chance=1", "kitbash_tag=hatch",
                 "connector_chance=0.5", "pipe_destinations=0" }
  for _, ctx in ipairs(testing.run(imperial, FRAME, seed, sets)) do
    if ctx.sides[2] then
      local joined = { {}, {} }
      for _, c in ipairs(ctx.connectors) do
        local s = c.side == ctx.sides[1] and 1 or 2
        joined[s][part_key(c.a) .. "|" .. part_key(c.b)] = true
      end
      -- Pairs of identical parts on both sides: joined on both or neither.
      local has = { {}, {} }
      for s = 1, 2 do
        for _, panel in ipairs(ctx.sides[s].panels) do
          if part_key(panel) then has[s][part_key(panel)] = true end
        end
      end
      for _, c in ipairs(ctx.connectors) do
        local s = c.side == ctx.sides[1] and 1 or 2
        local o = 3 - s
        if has[o][part_key(c.a)] and has[o][part_key(c.b)] then
          assert(joined[o][part_key(c.a) .. "|" .. part_key(c.b)], "seed " .. seed .. ": a connector on side " .. s
            .. " only, between the same parts on both sides")
          agreed = agreed + 1
        end
      end
    end
  end
end
assert(agreed > 10, "only " .. agreed .. " connectors on identical parts of both sides")
print("pipe symmetry: ok (" .. mirrored .. " mirrored networks, " .. differ .. "/" .. total .. " apart, "
  .. agreed .. " connectors mirrored)")
