-- nurnie.tiles: the six pattern-cell models (paper §3.2, Figure 2). Each is
-- drawn in a unit cell in its class's canonical arrangement (neighbours at +u,
-- then +v, then -u) and turned to the cell's rotation. Arms meet the cell's
-- sides at the same place and height, so neighbouring pattern cells join into
-- one structure, like Wang tiles — and, as in the paper, without randomness.

local layout = require "nurnie.layout"
local lod = require "nurnie.lod"

local tiles = {}

-- Proportions of the models, in units of the tile's height `H`.
local SLAB, ARM, HUB = 0.3, 0.6, 1.0

-- Canonical models: lists of { kind, unit rect, height, base [, high side] }.
local function hub(rect, h, base) return { "cylinder", rect, h, base } end
local function box(rect, h, base) return { "cuboid", rect, h, base } end

local ARMS = {
  [0] = { 0.5, 0.35, 1.0, 0.65 }, -- towards +u
  [1] = { 0.35, 0.5, 0.65, 1.0 }, -- towards +v
  [2] = { 0.0, 0.35, 0.5, 0.65 }, -- towards -u
  [3] = { 0.35, 0.0, 0.65, 0.5 }, -- towards -v
}

-- The slab reaches the cell's side wherever a neighbour continues it.
local function slab(mask)
  local r = { 0.12, 0.12, 0.88, 0.88 }
  if mask & 1 ~= 0 then r[3] = 1 end
  if mask & 2 ~= 0 then r[4] = 1 end
  if mask & 4 ~= 0 then r[1] = 0 end
  if mask & 8 ~= 0 then r[2] = 0 end
  return r
end

local CANONICAL_MASK = { none = 0x0, one = 0x1, opposite = 0x5, adjacent = 0x3, three = 0x7, four = 0xf }

--- The model for a class, in canonical orientation, as a list of shapes.
function tiles.model(class)
  local mask = CANONICAL_MASK[class]
  assert(mask, "no pattern tile for class '" .. tostring(class) .. "'")
  local shapes = { box(slab(mask), SLAB, 0) }
  for d = 0, 3 do
    if mask & (1 << d) ~= 0 then shapes[#shapes + 1] = box(ARMS[d], ARM - SLAB, SLAB) end
  end
  if class == "none" then
    shapes[#shapes + 1] = box({ 0.25, 0.25, 0.75, 0.75 }, ARM - SLAB, SLAB)
    shapes[#shapes + 1] = hub({ 0.32, 0.32, 0.68, 0.68 }, HUB - ARM, ARM)
  elseif class == "one" then
    shapes[#shapes + 1] = box({ 0.22, 0.25, 0.62, 0.75 }, HUB - SLAB, SLAB)
  elseif class == "opposite" then
    shapes[#shapes + 1] = box({ 0.0, 0.44, 1.0, 0.56 }, 0.12, ARM)
  elseif class == "adjacent" then
    shapes[#shapes + 1] = hub({ 0.3, 0.3, 0.7, 0.7 }, HUB - SLAB, SLAB)
  elseif class == "three" then
    shapes[#shapes + 1] = box({ 0.3, 0.3, 0.7, 0.7 }, ARM + 0.15 - SLAB, SLAB)
    shapes[#shapes + 1] = { "pyramid", { 0.3, 0.3, 0.7, 0.7 }, 0.25, ARM + 0.15 }
  else -- four
    shapes[#shapes + 1] = hub({ 0.28, 0.28, 0.72, 0.72 }, HUB + 0.2 - SLAB, SLAB)
  end
  return shapes
end

-- A unit rect turned r quarter turns counter-clockwise about the cell's centre.
function tiles.turn(rect, r)
  local u0, v0, u1, v1 = rect[1], rect[2], rect[3], rect[4]
  for _ = 1, r % 4 do u0, v0, u1, v1 = 1 - v1, u0, 1 - v0, u1 end
  return { u0, v0, u1, v1 }
end

local function into(cell, r)
  local w, d = cell[3] - cell[1], cell[4] - cell[2]
  return { cell[1] + r[1] * w, cell[2] + r[2] * d, cell[1] + r[3] * w, cell[2] + r[4] * d }
end

-- True when the cell lies along a concave seam on which this side gives way
-- (layout.seams: side.yielding, in job coordinates; the reach for an
-- outline's slanting edges as there). A model up to tile_height there would
-- run into the other node, so, as with the sub-panels blocked there (§3.3:
-- geometry on one side of the seam only), the cell keeps only its plate.
local function yields(ctx, side, cell)
  local segs = side.yielding
  if not segs or #segs == 0 or not cell.edge then return false end
  local reach
  if ctx.node.outlined then
    local du, dv = ctx.grid:cell_size()
    reach = 1.5 * math.sqrt(du * du + dv * dv)
  end
  for _, seg in ipairs(segs) do
    if layout.touches(cell.rect, seg, reach) then return true end
  end
  return false
end

--- Phase: every pattern cell gets the model of its neighbour class, turned to
--- its rotation, scaled to the cell and to tile_height, standing on its plate;
--- a cell along a seam where its side yields keeps its plate alone. The
--- models draw nothing at random (§3.2: "we do not incorporate any
--- randomness"), so the two sides of a pair get the same model in the job's
--- coordinates, which the engine mirrors: a pair's tiles are mirror images
--- wherever both sides yield alike, whatever symmetric_nurnie says.
function tiles.pattern(ctx)
  local H, floor = ctx.params.tile_height, ctx.params.plate_depth
  local models = {}
  for _, cell in ipairs(ctx.cells) do
    if cell.pattern then
      models[cell.class] = models[cell.class] or tiles.model(cell.class)
      for _, side in ipairs(ctx.sides) do
        if not yields(ctx, side, cell) then
          for _, s in ipairs(models[cell.class]) do
            local rect = into(cell.rect, tiles.turn(s[2], cell.rotation))
            lod.detail(ctx, side.mesh, math.max(rect[3] - rect[1], rect[4] - rect[2], s[3] * H))
            side.mesh[s[1]](side.mesh, rect, s[3] * H, { base = floor + s[4] * H, material = "pattern" })
          end
        end
      end
    end
  end
end

return tiles
