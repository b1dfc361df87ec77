-- layout.seams on a symmetric valley (two walls on a floor of two halves, as
-- tests/data/frames/good/valley.json, written here in both orders): each side
-- of a job lists in side.yielding the seams it yields on, in the job's
-- coordinates; the two sides of a pair list the same segments (the decision
-- is mirrored), both floors yield to the walls, and a blocked panel touches
-- a segment of its side's list. The pair whose first node comes later in
-- the frame yields on both sides: the floors, unless a floor comes first.
local testing = require "nurnie.testing"
local pipeline = require "nurnie.pipeline"
local layout = require "nurnie.layout"

local P = pipeline.phases
local style = { name = "layout", params = pipeline.with {}, phases = { P.grid, P.pattern, P.subpanels, P.seams } }

local NODES = {
  wallL = [[{ "name": "wallL", "origin": [-20, 0, 0], "u": [0, 1, 0], "v": [0, 0, 1], "size": [16, 48] }]],
  floorL = [[{ "name": "floorL", "origin": [-20, 0, 0], "u": [0, 0, 1], "v": [1, 0, 0], "size": [48, 20] }]],
  floorR = [[{ "name": "floorR", "origin": [0, 0, 0], "u": [0, 0, 1], "v": [1, 0, 0], "size": [48, 20] }]],
  wallR = [[{ "name": "wallR", "origin": [20, 0, 0], "u": [0, 0, 1], "v": [0, 1, 0], "size": [48, 16] }]],
}
local function frame(order)
  local list = {}
  for i, name in ipairs(order) do list[i] = NODES[name] end
  return '{ "nurnie_frame": 1, "name": "valley", "symmetry": "x", "nodes": [' .. table.concat(list, ",") .. "] }"
end

local function same_segments(a, b)
  if #a ~= #b then return false end
  for i = 1, #a do
    for k = 1, 4 do
      if math.abs(a[i][k] - b[i][k]) > 1e-9 then return false end
    end
  end
  return true
end

for _, order in ipairs { { "wallL", "floorL", "floorR", "wallR" }, { "wallR", "floorR", "floorL", "wallL" },
                         { "floorL", "wallR", "wallL", "floorR" } } do
  for seed = 1, 6 do
    local what = table.concat(order, ",") .. " seed " .. seed
    local floors_first = order[1]:sub(1, 5) == "floor"
    local contexts = testing.run(style, frame(order), seed, { "symmetric_split=1" })
    assert(#contexts == 2, what .. ": two jobs, the walls' and the floors'")
    for _, ctx in ipairs(contexts) do
      local a, b = ctx.sides[1], ctx.sides[2]
      assert(b, what .. ": " .. ctx.node.name .. " has its partner")
      assert(type(a.yielding) == "table" and type(b.yielding) == "table", what .. ": side.yielding is a list")
      assert(same_segments(a.yielding, b.yielding), what .. ": the twin yields on the primary's seams, mirrored")
      local yielder = ctx.node.name:sub(1, 5) == "floor"
      if floors_first then yielder = not yielder end
      assert(#a.yielding == (yielder and 1 or 0), string.format("%s: %s yields on %d seams", what, ctx.node.name, #a.yielding))
      for _, side in ipairs(ctx.sides) do
        local blocked = 0
        for _, panel in ipairs(side.panels) do
          if panel.blocked then
            blocked = blocked + 1
            local touches = false
            for _, seg in ipairs(side.yielding) do touches = touches or layout.touches(panel.rect, seg) end
            assert(touches, what .. ": a blocked panel off side.yielding")
          end
        end
        assert((blocked > 0) == yielder, string.format("%s: %s blocks %d panels", what, side.node.name, blocked))
      end
    end
  end
end
print("seams: ok")
