-- plates: the smallest complete style. Each node is laid into a grid of cells,
-- every cell gets a bevelled hull plate (the panel lines show between them), and
-- a share of the cells carry a primitive. Mirror partners get the mirror image.

local nurnie = require "nurnie"
local kinds = require "nurnie.kinds"
local shape = require "nurnie.shape"

-- On a node with an outline the engine's grid says which cells lie wholly
-- inside it (they are cells as usual) and which it crosses (a plate over the
-- part inside, and nothing on it).
local function outlined_cells(ctx)
  local node = ctx.node
  local grid = nurnie.grid(node.width, node.height, ctx.params.cell, node)
  local nu, nv = grid:size()
  ctx.cells, ctx.pieces = {}, {}
  for j = 1, nv do
    for i = 1, nu do
      local cover = grid:cover(i, j)
      if cover == "inside" then ctx.cells[#ctx.cells + 1] = grid:cell(i, j)
      elseif cover == "crossing" then ctx.pieces[#ctx.pieces + 1] = grid:piece(i, j) end
    end
  end
end

-- Cells as square as the node allows, fitting it exactly.
local function cells(ctx)
  local p, node = ctx.params, ctx.node
  if node.outlined then return outlined_cells(ctx) end
  local nu = math.max(1, math.floor(node.width / p.cell + 0.5))
  local nv = math.max(1, math.floor(node.height / p.cell + 0.5))
  local du, dv = node.width / nu, node.height / nv
  ctx.cells = {}
  for j = 0, nv - 1 do
    for i = 0, nu - 1 do
      ctx.cells[#ctx.cells + 1] = { i * du, j * dv, (i + 1) * du, (j + 1) * dv }
    end
  end
end

-- Both sides of a mirror pair get the same shape; the partner's comes out mirrored.
local function each_mesh(ctx, fn)
  fn(ctx.mesh)
  if ctx.partner_mesh then fn(ctx.partner_mesh) end
end

local function plates(ctx)
  local opts = { inset = ctx.params.inset, depth = ctx.params.depth }
  for _, r in ipairs(ctx.cells) do
    each_mesh(ctx, function(mesh) mesh:plate(r, opts) end)
  end
  for _, piece in ipairs(ctx.pieces or {}) do
    each_mesh(ctx, function(mesh) mesh:poly_plate(piece, opts) end)
  end
end

local function shrink(r, f)
  local mu, mv = (r[3] - r[1]) * f, (r[4] - r[2]) * f
  return { r[1] + mu, r[2] + mv, r[3] - mu, r[4] - mv }
end

-- A primitive of any kind of shape, with what its kind needs drawn at random
-- too (a wedge's high side).
local function primitives(ctx)
  local p, rng = ctx.params, ctx.rng
  if ctx.node.hull then return end
  for _, cell in ipairs(ctx.cells) do
    if rng:chance(p.primitive_chance) then
      local kind = rng:pick(shape.KINDS)
      local r = shrink(cell, rng:range(0.1, 0.25))
      local h = rng:range(p.height)
      local s = shape.new(kind, r, p.depth, h, kinds.random_fields(kind, rng))
      each_mesh(ctx, function(mesh) shape.emit(mesh, s) end)
    end
  end
end

return {
  name = "plates",
  description = "Hull plates on a grid with a scattering of primitives: the smallest complete style",
  params = {
    cell = 8,                 -- target cell size, in frame units
    inset = 0.15,             -- half the width of a panel line
    depth = 0.2,              -- plate thickness
    primitive_chance = 0.3,   -- share of cells that carry a primitive
    height = { 0.5, 3.0 },    -- primitive heights
  },
  phases = { cells, plates, primitives },
}
