-- Outlined nodes (frame format 2) through the whole pipeline: the cells of
-- the layout lie wholly inside the outline and, with the pieces of the cells
-- it crosses, cover it exactly; a concave seam along a slanting outline edge
-- blocks panels beside it on the side that yields; a hull node grows nothing.
local nurnie = require "nurnie"
local testing = require "nurnie.testing"
local imperial = require "styles.imperial"

local R2 = math.sqrt(2)
-- A wall stands on the diagonal of a square whose lower triangle is the
-- floor: a valley of 90 degrees along a slanting edge; the floor comes later
-- in the frame, so it yields.
local FRAME = string.format([=[{ "nurnie_frame": 2, "nodes": [
  { "name": "wall", "origin": [0, 0, 0], "u": [%.17g, %.17g, 0], "v": [0, 0, 1], "size": [%.17g, 10] },
  { "name": "floor", "origin": [0, 0, 0], "u": [1, 0, 0], "v": [0, 1, 0], "size": [20, 20],
    "outline": [[0, 0], [20, 0], [20, 20]], "holes": [[[12, 3], [16, 3], [16, 6]]] },
  { "name": "fin", "origin": [30, 0, 0], "u": [1, 0, 0], "v": [0, 1, 0], "size": [8, 8], "hull": true,
    "outline": [[0, 0], [8, 0], [0, 8]] } ] }]=], 1 / R2, 1 / R2, 20 * R2)
local EPS = 1e-6

local function area(r) return (r[3] - r[1]) * (r[4] - r[2]) end

-- The distance from point (s, t) to the diagonal s = t.
local function to_diagonal(s, t) return math.abs(s - t) / R2 end

local ring_area = function(xy)
  local a = 0
  for k = 1, #xy, 2 do
    local n = k + 2 <= #xy and k + 2 or 1
    a = a + xy[k] * xy[n + 1] - xy[n] * xy[k + 1]
  end
  return a / 2
end

for seed = 1, 6 do
  local contexts = testing.run(imperial, FRAME, seed)
  local floor, fin
  for _, ctx in ipairs(contexts) do
    if ctx.node.name == "floor" then floor = ctx end
    if ctx.node.name == "fin" then fin = ctx end
  end
  assert(floor and fin and floor.node.outlined and fin.node.hull, "the outlined nodes are jobs")

  -- Cells inside, pieces of the crossed ones: together the outline less its hole.
  local outline = floor.node:outline()
  local want = ring_area(outline[1]) + ring_area(outline[2])
  local got = 0
  for _, cell in ipairs(floor.cells) do
    local r = cell.rect
    got = got + area(r)
    for _, c in ipairs({ { r[1], r[2] }, { r[3], r[2] }, { r[3], r[4] }, { r[1], r[4] } }) do
      assert(c[2] <= c[1] + EPS, string.format("seed %d: cell corner (%g, %g) above the diagonal", seed, c[1], c[2]))
      assert(not (c[1] > 12 + EPS and c[1] < 16 - EPS and c[2] > 3 + EPS and c[2] < 6 - EPS and
        (c[2] - 3) * 4 < (c[1] - 12) * 3 - EPS), "a cell corner in the hole")
    end
  end
  assert(#floor.hull_cells > 0, "the diagonal crosses cells")
  for _, cell in ipairs(floor.hull_cells) do got = got + cell.piece:area() end
  assert(math.abs(got - want) < 1e-6 * want, string.format("seed %d: covered %.9g of %.9g", seed, got, want))

  -- The valley: panels of the floor beside the diagonal are blocked, and only
  -- those near it (within the reach layout.seams gives a slanting seam).
  local du, dv = floor.grid:cell_size()
  local reach = 1.5 * math.sqrt(du * du + dv * dv)
  local blocked = 0
  for _, panel in ipairs(floor.sides[1].panels) do
    if panel.blocked then
      blocked = blocked + 1
      local r = panel.rect
      local near = math.min(to_diagonal(r[1], r[4]), to_diagonal(r[3], r[4]), to_diagonal(r[1], r[2]))
      assert(near <= reach + EPS, string.format("seed %d: a blocked panel %g from the seam", seed, near))
    end
  end
  assert(blocked > 0, "seed " .. seed .. ": no panel blocked along the slanting valley")

  -- The hull node: plates only, nothing grown.
  for _, panel in ipairs(fin.sides[1].panels) do assert(not panel.nurnie, "a nurnie on a hull node") end
  for _, cell in ipairs(fin.cells) do assert(not cell.pattern, "a pattern cell on a hull node") end
end

-- The engine's pieces and clip_rect agree, and a plain node's grid is all inside.
local frame = assert(nurnie.frame(FRAME, "test.json"))
local nodes = frame:nodes()
local wall = nodes[1]
assert(not wall.outlined and wall:outline() == nil)
local g = nurnie.grid(wall.width, wall.height, 4, wall)
assert(g:cover(1, 1) == "inside" and g:piece(1, 1) == nil)
local tri = nodes[2]
local clipped = nurnie.clip_rect(tri, { 0, 0, 20, 20 })
assert(math.abs(clipped:area() - (200 - 6)) < 1e-9, "clip_rect: the outline less its hole")
print("outlines: ok")
