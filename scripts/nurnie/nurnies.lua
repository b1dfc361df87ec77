-- nurnie.nurnies: the placement half of the paper (§3.3), one phase per step.
--
-- Cuboids go first, on a share of the sub-panels; wedges extend some of them
-- into a neighbouring sub-panel; every sub-panel still empty is filled with a
-- primitive or a kitbash part. Blocked sub-panels get nothing. What each panel
-- received is kept in `panel.nurnie` (its kind, footprint and height), so that
-- later phases (rules, connectors, pipes) and tests can see it.

local nurnie = require "nurnie"
local shape = require "nurnie.shape"
local connectors = require "nurnie.connectors"
local pipes = require "nurnie.pipes"

local nurnies = {}

local EPS = 1e-7
local PRIMITIVES = { "cylinder", "pyramid", "cone" }

local function width(r) return r[3] - r[1] end
local function depth(r) return r[4] - r[2] end

local function place(panel, kind, rect, height, extra)
  panel.nurnie = { kind = kind, rect = rect, height = height }
  for k, v in pairs(extra or {}) do panel.nurnie[k] = v end
end

local function free(panel)
  return not panel.blocked and not panel.nurnie
end

--- Phase: cuboids on a share cuboid_fraction of the sub-panels, each as tall as
--- a draw from cuboid_height.
function nurnies.cuboids(ctx)
  local p, rng = ctx.params, ctx:stream("cuboids")
  for _, side in ipairs(ctx.sides) do
    for _, panel in ipairs(side.panels) do
      if free(panel) and rng:chance(p.cuboid_fraction) then
        place(panel, "cuboid", panel.rect, rng:range(p.cuboid_height))
      end
    end
  end
end

-- Panels by the coordinate of each of their four edges, to find neighbours.
local function edge_index(panels)
  local index = { {}, {}, {}, {} }
  for _, panel in ipairs(panels) do
    for k = 1, 4 do
      local key = string.format("%.6f", panel.rect[k])
      local list = index[k][key] or {}
      list[#list + 1] = panel
      index[k][key] = list
    end
  end
  return index
end

-- The four sides of a rectangle: the edge coordinate's slot, the opposite slot
-- a neighbour has there, the span's slots, and the wedge's high side there.
local SIDES = {
  { at = 1, facing = 3, span = { 2, 4 }, high = "u1" }, -- the u0 side: a neighbour ends at u0
  { at = 3, facing = 1, span = { 2, 4 }, high = "u0" }, -- the u1 side
  { at = 2, facing = 4, span = { 1, 3 }, high = "v1" }, -- the v0 side
  { at = 4, facing = 2, span = { 1, 3 }, high = "v0" }, -- the v1 side
}

-- The neighbour that shares this whole side of r, if there is one.
function nurnies.neighbour(index, r, side)
  local key = string.format("%.6f", r[side.at])
  local a, b = side.span[1], side.span[2]
  for _, q in ipairs(index[side.facing][key] or {}) do
    if q.rect[a] <= r[a] + EPS and q.rect[b] >= r[b] - EPS then return q end
  end
end

-- The strip of q that lines up with side `side` of the cuboid's rect r.
local function wedge_rect(q, r, side)
  local w = { q.rect[1], q.rect[2], q.rect[3], q.rect[4] }
  w[side.span[1]], w[side.span[2]] = r[side.span[1]], r[side.span[2]]
  return w
end

--- Phase: for every cuboid edge shared in its entirety with a neighbouring
--- sub-panel, with probability wedge_chance a wedge in that neighbour that
--- starts at the cuboid's height and drops to the surface, lined up with it.
function nurnies.wedges(ctx)
  local p, rng = ctx.params, ctx:stream("wedges")
  for _, side in ipairs(ctx.sides) do
    local index = edge_index(side.panels)
    for _, panel in ipairs(side.panels) do
      local n = panel.nurnie
      if n and n.kind == "cuboid" then
        for _, s in ipairs(SIDES) do
          local q = nurnies.neighbour(index, panel.rect, s)
          if q and free(q) and rng:chance(p.wedge_chance) then
            place(q, "wedge", wedge_rect(q, panel.rect, s), n.height, { high = s.high, against = panel })
          end
        end
      end
    end
  end
end

local function inset(r, d)
  d = math.min(d, 0.45 * width(r), 0.45 * depth(r))
  return { r[1] + d, r[2] + d, r[3] - d, r[4] - d }
end

-- Copies along the long side when the footprint is more than twice as long as
-- it is wide, each roughly square.
function nurnies.row(r)
  local w, d = width(r), depth(r)
  if math.max(w, d) <= 2 * math.min(w, d) then return { r } end
  local n = math.floor(math.max(w, d) / math.min(w, d) + 0.5)
  local rects = {}
  for i = 0, n - 1 do
    if w > d then
      rects[#rects + 1] = { r[1] + w * i / n, r[2], r[1] + w * (i + 1) / n, r[4] }
    else
      rects[#rects + 1] = { r[1], r[2] + d * i / n, r[3], r[2] + d * (i + 1) / n }
    end
  end
  return rects
end

local function fill_part(ctx, panel, rect, rng, parts)
  local part = nurnie.part(rng:pick(parts))
  local copies = nurnies.row(rect)
  local unit = math.sqrt(width(copies[1]) * depth(copies[1]))
  local height = math.min(part.aspect * unit * rng:range(0.8, 1.2), ctx.params.fill_max_height)
  place(panel, "kitbash", rect, height, { part = part, copies = copies })
end

local function fill_primitive(ctx, panel, rect, rng)
  local unit = math.min(width(rect), depth(rect))
  local height = math.min(unit * rng:range(ctx.params.fill_height), ctx.params.fill_max_height)
  place(panel, rng:pick(PRIMITIVES), rect, height)
end

--- Phase: every remaining unblocked sub-panel gets a primitive (cylinder,
--- pyramid, cone) or, with probability kitbash_chance, a kitbash part; parts
--- on panels more than twice as long as wide go in a row of copies.
function nurnies.fill(ctx)
  local p, rng = ctx.params, ctx:stream("fill")
  local parts = p.kitbash_chance > 0 and nurnie.parts(p.kitbash_tag ~= "" and p.kitbash_tag or nil) or {}
  for _, side in ipairs(ctx.sides) do
    for _, panel in ipairs(side.panels) do
      if free(panel) then
        local rect = inset(panel.rect, p.plate_inset)
        if #parts > 0 and rng:chance(p.kitbash_chance) then fill_part(ctx, panel, rect, rng, parts)
        else fill_primitive(ctx, panel, rect, rng) end
      end
    end
  end
end

local function emit(mesh, n, base)
  if n.kind == "cuboid" then mesh:cuboid(n.rect, n.height)
  elseif n.kind == "wedge" then mesh:wedge(n.rect, n.height - base, n.high, { base = base })
  elseif n.kind == "kitbash" then
    for _, r in ipairs(n.copies) do mesh:part(n.part, r, n.height, { base = base }) end
  else mesh[n.kind](mesh, n.rect, n.height, { base = base }) end
end

--- Phase: the geometry of every nurnie — the shapes the rules made of it, if
--- any — and of the connectors and pipes. A cuboid stands on the hull in place of its
--- plate; a wedge rises from its plate to the cuboid's top; the rest stand on
--- their plates.
function nurnies.emit(ctx)
  for _, side in ipairs(ctx.sides) do
    for _, panel in ipairs(side.panels) do
      if panel.shapes then
        for _, s in ipairs(panel.shapes) do shape.emit(side.mesh, s) end
      elseif panel.nurnie then
        emit(side.mesh, panel.nurnie, ctx.params.plate_depth)
      end
    end
  end
  connectors.emit(ctx)
  pipes.emit(ctx)
end

return nurnies
