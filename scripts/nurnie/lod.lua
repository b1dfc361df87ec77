-- nurnie.lod: levels of detail (--lod N) — which shapes each coarser level
-- keeps. The engine counts and filters (a rank per shape, a cut per level:
-- engine/core/geom/nn_lod.h); every decision is here.
--
-- A shape's rank says how long it stays, 0 .. 255: a coarser level drops the
-- finest shapes first — the products of the rules, deepest first; then the
-- other shapes by size, smallest first; then kitbash parts smaller than
-- kitbash_keep. Larger parts stay with the hull plates (rank KEEP) until the
-- coarsest level, which holds one plate per node instead (rank ONLY_LAST).
-- Each job cuts its own levels once everything is drawn: level k keeps the
-- most ranks whose triangles stay within `ratio` of level k - 1's, so the
-- whole ship's level k is too (the sum of the nodes'), whatever the threads.
-- A level that cannot get there without dropping the plates is the merged one.

local lod = {}

lod.KEEP, lod.ONLY_LAST, lod.STANDIN = 254, 255, 256

lod.params = {
  ratio = 0.25,       -- a level has at most this share of the triangles of the level before
  kitbash_keep = 6,   -- kitbash parts at least this wide stay until the coarsest level
  smallest = 0.05,    -- sizes (frame units) from smallest to smallest * 2^12 get ranks of their own
}

-- Bands of ranks, coarsest last: rule products by depth (4 or more, 3, 2,
-- 1), then shapes, then kitbash parts, each ordered by size within its band.
local DEPTH_BAND, SHAPES, PARTS = 16, { 64, 96 }, { 160, 80 }

-- A size's place among n steps, from the smallest to 2^12 times it.
local function step(size, n)
  local x = math.log(math.max(size, 1e-9) / lod.params.smallest, 2) / 12
  return math.max(0, math.min(n - 1, math.floor(n * x)))
end

--- The rank of a shape of this size (its widest extent), rule depth (0 for
--- a nurnie as placed) and kitbash-ness.
function lod.rank_of(size, depth, part)
  if depth and depth >= 1 then
    return (4 - math.min(depth, 4)) * DEPTH_BAND + step(size, DEPTH_BAND)
  end
  if part then
    if size >= lod.params.kitbash_keep then return lod.KEEP - 1 end
    return PARTS[1] + step(size, PARTS[2])
  end
  return SHAPES[1] + step(size, SHAPES[2])
end

local function extent(r, h)
  return math.max(r[3] - r[1], r[4] - r[2], h or 0)
end

--- Sets the rank of what `mesh` draws next, when the run cuts levels (a
--- run without --lod never calls the engine).
function lod.rank(ctx, mesh, rank)
  if ctx.levels then mesh:lod_rank(rank) end
end

--- ... of a shape the rules made (or kept), or a nurnie as placed.
function lod.shape(ctx, mesh, s)
  if ctx.levels then mesh:lod_rank(lod.rank_of(extent(s.rect, s.height), s.depth, s.kind == "kitbash")) end
end

--- ... of a small thing of this size (a rivet, a pipe, a pattern tile).
function lod.detail(ctx, mesh, size)
  if ctx.levels then mesh:lod_rank(lod.rank_of(size, 0, false)) end
end

--- The rank of a panel's shapes as drawn (its nurnie, or what the rules
--- made of it): the lowest, whose going first leaves the hull bare.
function lod.panel_rank(panel)
  if panel.shapes and #panel.shapes > 0 then
    local low = lod.KEEP
    for _, s in ipairs(panel.shapes) do
      low = math.min(low, lod.rank_of(extent(s.rect, s.height), s.depth, s.kind == "kitbash"))
    end
    return low
  end
  local n = panel.nurnie
  return lod.rank_of(extent(n.rect, n.height), n.depth, n.kind == "kitbash")
end

--- Draws a plate `draw()` in place of a panel's shapes, in the levels that
--- drop them (a box stands on the hull where its plate would be).
function lod.under(ctx, mesh, panel, draw)
  if not ctx.levels then return end
  mesh:lod_rank(lod.STANDIN + lod.panel_rank(panel))
  draw()
  mesh:lod_rank(lod.KEEP)
end

-- The plates' first material: the merged plate's.
local function plate_material(p)
  return (p.plate_material:match("^%s*([^,%s]+)")) or "plate"
end

-- Triangles of the level that cuts at c: ranks from c up, the merged ones
-- left out, and what stands in for the ranks below c (c = ONLY_LAST: the
-- merged ones alone).
local function from(hist, c)
  if c == lod.ONLY_LAST then return hist[lod.ONLY_LAST + 1] end
  local n = 0
  for r = c, lod.KEEP do n = n + hist[r + 1] end
  for r = 0, c - 1 do n = n + hist[lod.STANDIN + r + 1] end
  return n
end

--- The cuts of levels 1 .. levels for a histogram of triangles by rank
--- (hist[r + 1]): each level the finest cut within `ratio` of the level
--- before; the last level, and any that must drop the plates to get there,
--- the merged plate.
function lod.cuts(hist, levels, ratio)
  local cuts, prev, c = {}, from(hist, 0), 0
  for k = 1, levels do
    local budget = math.floor(prev * ratio)
    while c < lod.KEEP and from(hist, c) > budget do c = c + 1 end
    if k == levels or from(hist, c) > budget then c = lod.ONLY_LAST end
    cuts[k] = c
    prev = from(hist, c)
  end
  return cuts
end

--- After the phases: a plate over each node of the job, for the coarsest
--- level alone, then the cuts of every level.
function lod.finish(ctx, levels)
  local p = ctx.params
  for _, side in ipairs(ctx.sides or {}) do
    local mesh = side.mesh
    mesh:lod_rank(lod.ONLY_LAST)
    -- a partner's side is drawn in the primary's coordinates: the primary's plate
    mesh:node_plate(ctx.node, { depth = p.plate_depth, material = plate_material(p) })
    mesh:lod_cuts(lod.cuts(mesh:lod_histogram(), levels, lod.params.ratio))
  end
end

return lod
