-- nurnie.layout: the layout half of the paper (§3, §3.1), one phase per step.
--
-- A job lays out a node, or a mirror pair in the node's own coordinates: the
-- grid of cells, the pattern cells, the sub-panels of every other cell, and the
-- panels blocked along concave seams. Each side of the job (the node, and its
-- partner if any) gets its own sub-panels; cells and pattern cells are shared,
-- so they are symmetric by construction.
--
-- On a node with an outline (frame format 2) only the cells wholly inside it
-- are cells of the layout; a cell the outline crosses becomes a hull cell, a
-- plate clipped to the outline (ctx.hull_cells), and a cell outside is left
-- out. Every later phase sees only the cells inside, so nothing it places can
-- reach past the outline.

local nurnie = require "nurnie"
local nomino = require "nurnie.nomino"

local layout = {}

local EPS = 1e-6

local function new_side(node, mesh, record)
  return { node = node, mesh = mesh, record = record, panels = {} }
end

-- A cell the outline crosses is split in four, and each quarter it crosses
-- again, outline_split times at most, while a quarter stays outline_min_cell
-- across: quarters wholly inside are cells of the layout (edge cells,
-- detailed as any), quarters still crossed at the end are hull cells, and
-- quarters outside carry nothing. Detail then follows a slanting outline in
-- steps, rather than leaving a band of plain plates a cell wide along it.
local function split_crossing(ctx, rect, piece, depth, i, j)
  local p, node = ctx.params, ctx.node
  local w, h = rect[3] - rect[1], rect[4] - rect[2]
  if depth >= p.outline_split or math.min(w, h) / 2 < p.outline_min_cell then
    ctx.hull_cells[#ctx.hull_cells + 1] = { i = i, j = j, rect = rect, piece = piece }
    ctx.outside_rects[#ctx.outside_rects + 1] = rect
    return
  end
  local sm, tm = rect[1] + w / 2, rect[2] + h / 2
  for _, q in ipairs {
    { rect[1], rect[2], sm, tm }, { sm, rect[2], rect[3], tm }, { rect[1], tm, sm, rect[4] }, { sm, tm, rect[3], rect[4] },
  } do
    local part = nurnie.clip_rect(node, q)
    local area, full = part:area(), (q[3] - q[1]) * (q[4] - q[2])
    if area >= full * (1 - 1e-9) then
      ctx.cells[#ctx.cells + 1] = { i = i, j = j, rect = q, edge = true, pattern = false, quarter = true }
    elseif area > full * 1e-9 then
      split_crossing(ctx, q, part, depth + 1, i, j)
    else
      ctx.outside_rects[#ctx.outside_rects + 1] = q
    end
  end
end

--- Phase: the node's grid of cells, as square as the node allows; on an
--- outlined node, the cells inside it, and the hull cells it crosses.
function layout.grid(ctx)
  local node = ctx.node
  local grid = nurnie.grid(node.width, node.height, ctx.params.cell, node.outlined and node or nil)
  local nu, nv = grid:size()
  ctx.grid, ctx.cells, ctx.hull_cells = grid, {}, {}
  ctx.outside_rects = {} -- cells not wholly inside the outline, for the pipes' map
  for j = 1, nv do
    for i = 1, nu do
      local cover = node.outlined and grid:cover(i, j) or "inside"
      if cover == "inside" then
        ctx.cells[#ctx.cells + 1] = { i = i, j = j, rect = grid:cell(i, j), edge = grid:is_edge(i, j), pattern = false }
      elseif cover == "crossing" then
        split_crossing(ctx, grid:cell(i, j), grid:piece(i, j), 0, i, j)
      else
        ctx.outside_rects[#ctx.outside_rects + 1] = grid:cell(i, j)
      end
    end
  end
  ctx.sides = { new_side(ctx.node, ctx.mesh, ctx.layout) }
  if ctx.partner then ctx.sides[2] = new_side(ctx.partner, ctx.partner_mesh, ctx.partner_layout) end
end

-- The shape moved so that its k-th cell is at 0, 0: a stamp is placed by
-- putting a random cell of the shape on a random cell of the grid, so that
-- every grid cell is as likely to be covered, the border ones too.
local function centred(shape, k)
  local di, dj, out = shape[k][1], shape[k][2], {}
  for n, c in ipairs(shape) do out[n] = { c[1] - di, c[2] - dj } end
  return out
end

-- Stamps until the expected share of the node's cells that are pattern cells
-- is pattern_density, however small the node: whole stamps while they stay
-- under the target, then the stamp that would pass it with the chance that
-- makes the expected count the target (a node of 6 cells at 0.08 gets a
-- tetromino 12% of the time, not never). A stamp counts the cells it really
-- marks (fewer than n when clipped or overlapping, pattern_touch = "free").
-- Only when the tries run out (a node too cramped for the rule) does a node
-- fall short. Returns the cells marked.
local function stamp_nominoes(ctx, shape, rng)
  local p, grid = ctx.params, ctx.grid
  local rule = p.pattern_touch -- checked before the phases (pipeline.ranges)
  local nu, nv = grid:size()
  local target = p.pattern_density * #ctx.cells
  local placed, tries = 0, 20 * math.ceil(target / #shape) + 20
  local shifted = {}
  for k = 1, #shape do shifted[k] = centred(shape, k) end
  while placed < target and tries > 0 do
    tries = tries - 1
    local s, i, j = shifted[rng:int(1, #shape)], rng:int(1, nu), rng:int(1, nv)
    local m = grid:can_stamp(s, i, j, rule)
    if m then
      if placed + m > target and rng:float() >= (target - placed) / m then break end
      placed = placed + grid:stamp(s, i, j, rule)
    end
  end
  return placed
end

--- Phase: one random n-omino, stamped at random places until, in expectation,
--- the share pattern_density of the cells is reserved (pattern_touch says how
--- stamps may lie against each other); each pattern cell learns its neighbour
--- class for the tile models. On a half of a node the mirror plane cut
--- (node.cut), the neighbour across the plane is the cell's own image (the
--- pair shares its cells: grid:mirror), so that a stamp meeting the plane
--- joins its image as it would inside the uncut node, rather than ending in a
--- border there; under "apart" a stamp keeps off the plane, as it would keep
--- off its image.
function layout.pattern(ctx)
  local p = ctx.params
  if p.pattern_density <= 0 then return end
  local rng = ctx:stream("pattern")
  local cut = ctx.node.cut
  if cut then ctx.grid:mirror(1 << cut) end
  ctx.nomino = nomino.random(p.nomino, rng)
  ctx.pattern_count = stamp_nominoes(ctx, ctx.nomino, rng)
  for _, cell in ipairs(ctx.cells) do
    if ctx.grid:is_pattern(cell.i, cell.j) then
      cell.pattern = true
      cell.mask = ctx.grid:mask(cell.i, cell.j)
      cell.class, cell.rotation = ctx.grid:class(cell.i, cell.j)
    end
  end
end

local function add_panels(side, cell, rects)
  local panels = side.panels
  local n = #panels
  for k = 1, #rects do panels[n + k] = { rect = rects[k], cell = cell, blocked = false } end
end

--- Phase: every other cell split into sub-panels; a pair's cells together, each
--- split mirrored on the partner with probability symmetric_split.
function layout.subpanels(ctx)
  local p, rng, sides = ctx.params, ctx:stream("split"), ctx.sides
  -- On a pair, which panel of side 1 is the same rectangle as each of side 2's
  -- (by index; false for none), for the phases that mirror decisions
  -- (nurnies.twins); valid while both sides keep these lists.
  local of = {}
  if sides[2] then ctx.split_twins = { a = sides[1].panels, b = sides[2].panels, of = of } end
  for _, cell in ipairs(ctx.cells) do
    if not cell.pattern then
      if sides[2] then
        local a, b, twins = nurnie.split_pair(cell.rect, p, rng)
        local base, nb = #sides[1].panels, #sides[2].panels
        add_panels(sides[1], cell, a)
        add_panels(sides[2], cell, b)
        for k = 1, #b do
          local j = twins[k]
          of[nb + k] = j > 0 and base + j
        end
      else
        add_panels(sides[1], cell, nurnie.split(cell.rect, p, rng))
      end
    end
  end
end

-- A segment in the job's coordinates: a partner's seams are mirrored back.
local function job_segment(side, seg, mirrored)
  if not mirrored then return seg end
  local s0, t0 = side.node:mirror_point(seg[1], seg[2])
  local s1, t1 = side.node:mirror_point(seg[3], seg[4])
  return { s0, t0, s1, t1 }
end

-- Whether a node gives way to the other node of a concave seam. The node
-- later in the frame yields, compared by pair_order (the lower of a node's
-- order and its mirror partner's) so that the mirror image of a seam is
-- decided the same way: both walls of a symmetric valley win, or both floors.
-- Without a mirror pair pair_order is the order, as before. The two nodes of
-- one pair tie; on a seam between them (a valley on the mirror plane) no
-- choice of one side can be its own mirror image, and the twin (the later)
-- yields.
local function yields(node, seam)
  local mine, other = node.pair_order, seam.other_pair_order
  if mine ~= other then return mine > other end
  return node.order > seam.other_order
end

-- The concave seams on which this side gives way, in the job's coordinates.
local function yielding_seams(side, mirrored)
  local list = {}
  for _, seam in ipairs(side.node:seams()) do
    if seam.angle < 180 - EPS and yields(side.node, seam) then
      list[#list + 1] = job_segment(side, seam.segment, mirrored)
    end
  end
  return list
end

local function overlap(a0, a1, b0, b1)
  return math.min(math.max(a0, a1), math.max(b0, b1)) - math.max(math.min(a0, a1), math.min(b0, b1))
end

-- The distance from the rectangle to the segment (0 when they meet).
local function rect_distance(r, seg)
  local function point_rect(s, t)
    local ds = math.max(r[1] - s, 0, s - r[3])
    local dt = math.max(r[2] - t, 0, t - r[4])
    return math.sqrt(ds * ds + dt * dt)
  end
  local best, n = math.huge, 16
  for k = 0, n do
    local f = k / n
    best = math.min(best, point_rect(seg[1] + f * (seg[3] - seg[1]), seg[2] + f * (seg[4] - seg[2])))
  end
  return best
end

--- True when one of the rectangle's edges lies along the segment; for a
--- slanting segment (an outline's edge), when the rectangle comes within
--- `reach` of it (a panel of a cell beside the hull cells it runs through).
function layout.touches(r, seg, reach)
  if math.abs(seg[1] - seg[3]) < EPS then
    return (math.abs(r[1] - seg[1]) < EPS or math.abs(r[3] - seg[1]) < EPS) and overlap(r[2], r[4], seg[2], seg[4]) > EPS
  end
  if math.abs(seg[2] - seg[4]) < EPS then
    return (math.abs(r[2] - seg[2]) < EPS or math.abs(r[4] - seg[2]) < EPS) and overlap(r[1], r[3], seg[1], seg[3]) > EPS
  end
  return reach ~= nil and rect_distance(r, seg) <= reach
end

--- Phase: sub-panels along a concave seam are blocked on the side that
--- yields; side.yielding lists the segments {s0, t0, s1, t1} (job
--- coordinates) on which that side yields, for later phases to keep clear of.
function layout.seams(ctx)
  local du, dv = ctx.grid:cell_size()
  local reach = ctx.node.outlined and 1.5 * math.sqrt(du * du + dv * dv) or nil
  for k, side in ipairs(ctx.sides) do
    local seams = yielding_seams(side, k == 2)
    side.yielding = seams -- for later phases (tiles.lua): where this side gives way
    if #seams > 0 then
      for _, panel in ipairs(side.panels) do
        for _, seg in ipairs(seams) do
          if panel.cell.edge and layout.touches(panel.rect, seg, reach) then panel.blocked = true end
        end
      end
    end
  end
end

--- Phase: the layout handed to the engine, for --layout and --dump-layout.
function layout.record(ctx)
  for _, side in ipairs(ctx.sides) do
    local record, panels, next_panel = side.record, side.panels, 1
    for _, cell in ipairs(ctx.cells) do
      record:cell(cell.rect, cell.pattern, cell.edge, cell.mask or 0)
      local panel = panels[next_panel]
      while panel and panel.cell == cell do
        record:panel(panel.rect, panel.blocked)
        next_panel = next_panel + 1
        panel = panels[next_panel]
      end
    end
    for _, cell in ipairs(ctx.hull_cells or {}) do record:hull_cell(cell.rect, cell.piece) end
  end
end

return layout
