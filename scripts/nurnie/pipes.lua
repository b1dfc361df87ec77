-- nurnie.pipes: pipes along the edges between sub-panels (paper §3.5). For
-- each side of a job: the planar map of its sub-panels (and pattern cells), one
-- source edge and pipe_destinations destination edges at random, the spanning
-- tree of the modified Dijkstra with a bend penalty, and the traced paths as
-- tubes with collars. Nurnies beside a pipe are squeezed away from it.

local nurnie = require "nurnie"
local connectors = require "nurnie.connectors"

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
  exclude_pattern_joins(map, #side.panels + 1, cells)
  return map
end

local function random_edges(map, rng, count)
  local _, nedges = map:counts()
  local list, tries = {}, 0
  while #list < count and tries < 20 * count do
    local e = rng:int(1, nedges)
    if not map:is_excluded(e) then list[#list + 1] = e end
    tries = tries + 1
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

--- Phase: a pipe network per side, from one source to pipe_destinations
--- destinations, with room made for it.
function pipes.phase(ctx)
  local p = ctx.params
  ctx.pipe_stats = { count = 0, length = 0 }
  if p.pipe_destinations < 1 then return end
  local rng = ctx:stream("pipes")
  for _, side in ipairs(ctx.sides) do
    local map = build_map(ctx, side)
    local ends = random_edges(map, rng, 1 + p.pipe_destinations)
    if #ends >= 2 then
      local source = table.remove(ends, 1)
      local list = {}
      for _, run in ipairs(runs(map:pipe_tree(source, ends, p.pipe_bend_penalty))) do
        for _, piece in ipairs(splittable(simplify(run), p.pipe_radius)) do
          piece = trim(piece, p.pipe_radius)
          if #piece > 2 or seg_len(piece[1], piece[2]) > 2 * p.pipe_radius then list[#list + 1] = piece end
        end
      end
      side.pipes = list
      make_room(ctx, side, segments(list))
      for _, run in ipairs(list) do
        ctx.pipe_stats.count = ctx.pipe_stats.count + 1
        ctx.pipe_stats.length = ctx.pipe_stats.length + length(run)
      end
    end
  end
end

local function collars(ctx, mesh, run, rng, height)
  local p = ctx.params
  for i = 2, #run do
    local a, b = run[i - 1], run[i]
    local l = math.abs(b[1] - a[1]) + math.abs(b[2] - a[2])
    local ds, dt = (b[1] - a[1]) / l, (b[2] - a[2]) / l
    local x = p.pipe_collar_spacing * rng:range(0.5, 1)
    while x < l - 2 * p.pipe_radius do
      if rng:chance(0.6) then
        mesh:collar(a[1] + ds * x, a[2] + dt * x, ds, dt, p.pipe_radius * 1.3, p.pipe_radius * 0.8,
          { height = height, material = p.collar_material })
      end
      x = x + p.pipe_collar_spacing * rng:range(0.6, 1.4)
    end
  end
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
      collars(ctx, side.mesh, run, rng, height)
      if side.record.pipe then side.record:pipe(run) end
    end
  end
end

return pipes
