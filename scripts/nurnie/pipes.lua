-- nurnie.pipes: pipes along the edges between sub-panels (paper §3.5). For
-- each side of a job: the planar map of its sub-panels (and pattern cells), one
-- source edge and pipe_destinations destination edges at random, the spanning
-- tree of the modified Dijkstra with a bend penalty, and the traced paths as
-- tubes with collars. Nurnies beside a pipe are squeezed away from it, and
-- the connectors (§3.4, placed before) stood again on what was squeezed.
--
-- The source and destinations are distinct edges. On a mirror pair the whole
-- network is one large decision (nurnie.symmetry, share 1): mirrored, the
-- twin takes the primary's edges, found in its own map by their end points
-- (each one it lacks, or may not use, is a draw of its own), and so, on the
-- same panels, the same tree: then it shares the primary's very runs, which
-- the paint phase and the collars treat once.

local nurnie = require "nurnie"
local connectors = require "nurnie.connectors"
local symmetry = require "nurnie.symmetry"

local pipes = {}

local EPS = 1e-7

local function key(p) return string.format("%.6f,%.6f", p[1], p[2]) end

-- Pattern cells side by side carry one continuous model across their shared
-- edge: no pipe may run there.
local function exclude_pattern_joins(map, first, cells)
  for a = 1, #cells do
    for b = a + 1, #cells do
      if connectors.adjacent(cells[a].rect, cells[b].rect) then map:exclude_between(first + a - 1, first + b - 1) end
    end
  end
end

-- The map's input: every sub-panel, then every pattern cell (pipes may run
-- along them too), and the exclusions between cuboids and the wedges that
-- lean against them (`against`).
local function build_map(ctx, side)
  local rects, index, cells = {}, {}, {}
  for _, panel in ipairs(side.panels) do
    rects[#rects + 1] = panel.rect
    index[panel] = #rects
  end
  for _, cell in ipairs(ctx.cells) do
    if cell.pattern then cells[#cells + 1] = cell end
  end
  for _, cell in ipairs(cells) do rects[#rects + 1] = cell.rect end
  -- No pipe runs along the node's border (the map's outer face): half of it
  -- would hang outside the node, into whatever stands beyond a valley. On an
  -- outlined node the cells not wholly inside fill the map out to its
  -- rectangle, and no pipe runs along them either.
  local first_outside = #rects + 1
  for _, r in ipairs(ctx.outside_rects or {}) do rects[#rects + 1] = r end
  local map = nurnie.planar_map(rects)
  map:exclude_face(0)
  for k = first_outside, #rects do map:exclude_face(k) end
  -- Nor along the quarters of cells an outline crosses: they come close to
  -- its corners, where a pipe's bend would reach past it.
  for _, panel in ipairs(side.panels) do
    if panel.cell.quarter then map:exclude_face(index[panel]) end
  end
  for _, panel in ipairs(side.panels) do
    local n = panel.nurnie
    if n and n.against then map:exclude_between(index[panel], index[n.against]) end
  end
  -- Nor along the edge two parts a connector joins share: its run crosses it.
  for _, c in ipairs(ctx.connectors or {}) do
    if c.side == side then map:exclude_between(index[c.a], index[c.b]) end
  end
  exclude_pattern_joins(map, #side.panels + 1, cells)
  return map
end

-- Up to `count` more edges drawn at random, none excluded and none in
-- `taken` (which they join), appended to list.
local function random_edges(map, rng, count, list, taken)
  local _, nedges = map:counts()
  local want, tries = #list + count, 0
  while #list < want and tries < 20 * count do
    local e = rng:int(1, nedges)
    if not map:is_excluded(e) and not taken[e] then
      list[#list + 1], taken[e] = e, true
    end
    tries = tries + 1
  end
  return list
end

local function edge_key(map, e)
  local x0, y0, x1, y1 = map:edge(e)
  return string.format("%.6f,%.6f,%.6f,%.6f", x0, y0, x1, y1)
end

-- The twin's edges for the primary's `ends` (source first): the edge of the
-- twin's map with the same end points, where it has one it may use; else one
-- of its own, at random.
local function twin_edges(from, ends, map, rng)
  local _, nedges = map:counts()
  local by_ends = {}
  for e = 1, nedges do by_ends[edge_key(map, e)] = e end
  local list, taken = {}, {}
  for _, e in ipairs(ends) do
    local t = by_ends[edge_key(from, e)]
    if t and not map:is_excluded(t) and not taken[t] then
      list[#list + 1], taken[t] = t, true
    else
      random_edges(map, rng, 1, list, taken)
    end
  end
  return list
end

-- The tree's paths as runs of segments not drawn yet: a trunk is drawn once,
-- and each branch starts where it leaves what is already there.
local function runs(paths)
  local drawn, out = {}, {}
  for _, path in ipairs(paths) do
    local run
    for i = 2, #path do
      local a, b = path[i - 1], path[i]
      local k = key(a) < key(b) and key(a) .. "|" .. key(b) or key(b) .. "|" .. key(a)
      if drawn[k] then
        if run then out[#out + 1] = run end
        run = nil
      else
        drawn[k] = true
        run = run or { a }
        run[#run + 1] = b
      end
    end
    if run then out[#out + 1] = run end
  end
  return out
end

-- Points where the run does not turn are dropped: a tube needs only its bends.
local function simplify(run)
  local out = { run[1] }
  for i = 2, #run - 1 do
    local a, b, c = out[#out], run[i], run[i + 1]
    local cross = (b[1] - a[1]) * (c[2] - b[2]) - (b[2] - a[2]) * (c[1] - b[1])
    if math.abs(cross) > EPS then out[#out + 1] = b end
  end
  out[#out + 1] = run[#run]
  return out
end

local function seg_len(a, b) return math.abs(b[1] - a[1]) + math.abs(b[2] - a[2]) end

-- A bend's mitre needs a radius of straight pipe on each side: a stub shorter
-- than that at either end of a run is dropped.
local function trim(run, r)
  while #run > 2 and seg_len(run[1], run[2]) < 1.2 * r do table.remove(run, 1) end
  while #run > 2 and seg_len(run[#run - 1], run[#run]) < 1.2 * r do table.remove(run) end
  return run
end

-- A tube cannot fold back within less than its own width: where a run turns
-- twice within 2.5 radii, it is drawn as two tubes with a short gap between.
local function splittable(run, r)
  local out, cur = {}, { run[1] }
  for i = 2, #run do
    local a, b = run[i - 1], run[i]
    local short = math.abs(b[1] - a[1]) + math.abs(b[2] - a[2]) < 2.5 * r
    if short and i > 2 and i < #run then
      if #cur >= 2 then out[#out + 1] = cur end
      cur = { b }
    else
      cur[#cur + 1] = b
    end
  end
  if #cur >= 2 then out[#out + 1] = cur end
  return out
end

local function length(run)
  local l = 0
  for i = 2, #run do l = l + math.abs(run[i][1] - run[i - 1][1]) + math.abs(run[i][2] - run[i - 1][2]) end
  return l
end

-- Segments of every run, for finding the nurnies beside them.
local function segments(list)
  local out = {}
  for _, run in ipairs(list) do
    for i = 2, #run do out[#out + 1] = { run[i - 1], run[i] } end
  end
  return out
end

local function remap(r, from, to)
  local fw, fd = from[3] - from[1], from[4] - from[2]
  local function s(x) return to[1] + (x - from[1]) / fw * (to[3] - to[1]) end
  local function t(y) return to[2] + (y - from[2]) / fd * (to[4] - to[2]) end
  return { s(r[1]), t(r[2]), s(r[3]), t(r[4]) }
end

local function overlaps(p, q)
  return math.min(p[3], q[3]) - math.max(p[1], q[1]) > EPS and math.min(p[4], q[4]) - math.max(p[2], q[2]) > EPS
end

-- The largest part of r left when it is pulled back from one side so that it
-- clears corridor c.
local function clear(r, c)
  local best, area
  for _, o in ipairs {
    { c[3], r[2], r[3], r[4] }, { r[1], r[2], c[1], r[4] }, { r[1], c[4], r[3], r[4] }, { r[1], r[2], r[3], c[2] },
  } do
    local a = (o[3] - o[1]) * (o[4] - o[2])
    if o[3] - o[1] > EPS and o[4] - o[2] > EPS and (not area or a > area) then best, area = o, a end
  end
  return best
end

-- The room a panel's nurnie may take: the panel, pulled back from every pipe
-- corridor (segment +- half_width) it overlaps; nil when nothing is left.
local function room(r, corridors)
  local out = { r[1], r[2], r[3], r[4] }
  for _, c in ipairs(corridors) do
    if overlaps(out, c) then
      out = clear(out, c)
      if not out then return nil end
    end
  end
  return out
end

local function corridors(segs, half)
  local out = {}
  for _, seg in ipairs(segs) do
    local a, b = seg[1], seg[2]
    out[#out + 1] = { math.min(a[1], b[1]) - half, math.min(a[2], b[2]) - half,
                      math.max(a[1], b[1]) + half, math.max(a[2], b[2]) + half }
  end
  return out
end

-- Scales the nurnie of a panel, and whatever the rules made of it, non-uniformly
-- into the room left beside the pipes.
local function squeeze(panel, to)
  local from, n = panel.rect, panel.nurnie
  n.rect = remap(n.rect, from, to)
  if n.copies then
    for i, c in ipairs(n.copies) do n.copies[i] = remap(c, from, to) end
  end
  for _, s in ipairs(panel.shapes or {}) do s.rect = remap(s.rect, from, to) end
  panel.squeezed = true
end

local function same_runs(a, b)
  if #a ~= #b then return false end
  for i = 1, #a do
    if #a[i] ~= #b[i] then return false end
    for k = 1, #a[i] do
      if a[i][k][1] ~= b[i][k][1] or a[i][k][2] ~= b[i][k][2] then return false end
    end
  end
  return true
end

-- A test for the connectors' bars (connectors.refit): clear of every pipe and
-- its collars, in plan or above them.
local function clear_of(ctx, segs)
  local p = ctx.params
  local list, top = corridors(segs, 1.3 * p.pipe_radius), p.plate_depth + 2.3 * p.pipe_radius
  return function(s)
    if s.base >= top then return true end
    for _, c in ipairs(list) do
      if overlaps(s.rect, c) then return false end
    end
    return true
  end
end

local function make_room(ctx, side, segs)
  local list = corridors(segs, 1.15 * ctx.params.pipe_radius)
  for _, panel in ipairs(side.panels) do
    if panel.nurnie then
      local to = room(panel.rect, list)
      if not to then
        panel.nurnie, panel.shapes = nil, nil -- no room at all: the pipe takes the panel
      elseif to[1] ~= panel.rect[1] or to[2] ~= panel.rect[2] or to[3] ~= panel.rect[3] or to[4] ~= panel.rect[4] then
        squeeze(panel, to)
      end
    end
  end
end

-- The tubes of the tree from source ends[1] to the rest.
local function network(map, ends, p)
  local list = {}
  local dests = table.move(ends, 2, #ends, 1, {})
  for _, run in ipairs(runs(map:pipe_tree(ends[1], dests, p.pipe_bend_penalty))) do
    for _, piece in ipairs(splittable(simplify(run), p.pipe_radius)) do
      piece = trim(piece, p.pipe_radius)
      if #piece > 2 or seg_len(piece[1], piece[2]) > 2 * p.pipe_radius then list[#list + 1] = piece end
    end
  end
  return list
end

--- Phase: a pipe network per side, from one source to pipe_destinations
--- destinations (distinct edges), with room made for it; on a mirror pair,
--- the twin's network the primary's mirror image with chance symmetric_nurnie.
function pipes.phase(ctx)
  local p = ctx.params
  ctx.pipe_stats = { count = 0, length = 0 }
  if p.pipe_destinations < 1 then return end
  local rng = ctx:stream("pipes")
  local first -- the primary side's map, edges and runs
  for i, side in ipairs(ctx.sides) do
    local map, ends = build_map(ctx, side)
    local mirrored = i > 1 and symmetry.mirrored(p, rng, 1)
    if mirrored and first then
      ends = twin_edges(first.map, first.ends, map, rng)
    else
      ends = random_edges(map, rng, 1 + p.pipe_destinations, {}, {})
    end
    side.pipe_ends = ends
    local list
    if #ends >= 2 then
      list = network(map, ends, p)
      -- The same tubes as the primary's: its runs themselves.
      if mirrored and first and first.list and same_runs(list, first.list) then list = first.list end
    end
    first = first or { map = map, ends = ends, list = list }
    if list then
      side.pipes = list
      local segs = segments(list)
      make_room(ctx, side, segs)
      connectors.refit(ctx, side, clear_of(ctx, segs))
      for _, run in ipairs(list) do
        ctx.pipe_stats.count = ctx.pipe_stats.count + 1
        ctx.pipe_stats.length = ctx.pipe_stats.length + length(run)
      end
    end
  end
end

-- Where the collars of a run stand, {s, t, ds, dt} each: drawn once per run,
-- so a twin sharing the primary's runs gets the same collars.
local function collars(ctx, run, rng)
  local p, list = ctx.params, {}
  for i = 2, #run do
    local a, b = run[i - 1], run[i]
    local l = math.abs(b[1] - a[1]) + math.abs(b[2] - a[2])
    local ds, dt = (b[1] - a[1]) / l, (b[2] - a[2]) / l
    local x = p.pipe_collar_spacing * rng:range(0.5, 1)
    while x < l - 2 * p.pipe_radius do
      if rng:chance(0.6) then list[#list + 1] = { a[1] + ds * x, a[2] + dt * x, ds, dt } end
      x = x + p.pipe_collar_spacing * rng:range(0.6, 1.4)
    end
  end
  return list
end

--- Draws the pipes (called by the emit phase): tubes laid just above the
--- plates, with collars at random suggesting segments bolted together.
function pipes.emit(ctx)
  local p = ctx.params
  local rng = ctx:stream("collars")
  local height = p.plate_depth + p.pipe_radius
  for _, side in ipairs(ctx.sides) do
    for _, run in ipairs(side.pipes or {}) do
      side.mesh:tube(run, p.pipe_radius, { height = height, material = run.material })
      run.collars = run.collars or collars(ctx, run, rng)
      for _, c in ipairs(run.collars) do
        side.mesh:collar(c[1], c[2], c[3], c[4], p.pipe_radius * 1.3, p.pipe_radius * 0.8,
          { height = height, material = p.collar_material })
      end
      if side.record.pipe then side.record:pipe(run) end
    end
  end
end

return pipes
