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
local PRIMITIVES = { cylinder = true, pyramid = true, cone = true }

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

local function fill_primitive(ctx, panel, rect, rng, kinds)
  local unit = math.min(width(rect), depth(rect))
  local height = math.min(unit * rng:range(ctx.params.fill_height), ctx.params.fill_max_height)
  place(panel, rng:pick(kinds), rect, height)
end

--- The primitives of fill_primitives ("cylinder, pyramid, cone"; a name may
--- repeat, to make it likelier).
function nurnies.primitives(p)
  local kinds = {}
  for k in p.fill_primitives:gmatch("[^,%s]+") do
    if not PRIMITIVES[k] then
      error(string.format("fill_primitives: '%s' is not one of cylinder, pyramid, cone", k), 0)
    end
    kinds[#kinds + 1] = k
  end
  if #kinds == 0 then error("fill_primitives: names no primitive (cylinder, pyramid, cone)", 0) end
  return kinds
end

--- Whether a part carries the tag.
function nurnies.has_tag(part, tag)
  for _, t in ipairs(part.tags) do
    if t == tag then return true end
  end
  return false
end

--- The names of the parts a style fills with: those with kitbash_tag (any
--- when ""), but none with a tag of kitbash_exclude (tags separated by commas).
--- With `keep`, a tag of kitbash_exclude that is `keep` is not excluded.
function nurnies.parts(p, keep)
  local excluded = {}
  for tag in p.kitbash_exclude:gmatch("[^,%s]+") do
    if tag ~= keep then excluded[#excluded + 1] = tag end
  end
  local list = {}
  for _, name in ipairs(nurnie.parts(p.kitbash_tag ~= "" and p.kitbash_tag or nil)) do
    local part, ok = nurnie.part(name), true
    for _, tag in ipairs(excluded) do ok = ok and not nurnies.has_tag(part, tag) end
    if ok then list[#list + 1] = name end
  end
  return list
end

--- The room a filled nurnie takes on its plate: the plate's flat top, less a
--- margin for the rivets when the plates are riveted.
function nurnies.footprint(p, r)
  local margin = p.rivet_spacing > 0 and 2.5 * p.rivet_size or 0
  return inset(r, p.plate_inset + margin)
end

--- Phase: every remaining unblocked sub-panel gets a primitive (one of
--- fill_primitives: cylinder, pyramid, cone) or, with probability
--- kitbash_chance, a kitbash part; parts on panels more than twice as long as
--- wide go in a row of copies.
function nurnies.fill(ctx)
  local p, rng = ctx.params, ctx:stream("fill")
  local parts = p.kitbash_chance > 0 and nurnies.parts(p) or {}
  local kinds = nurnies.primitives(p)
  for _, side in ipairs(ctx.sides) do
    for _, panel in ipairs(side.panels) do
      if free(panel) then
        local rect = nurnies.footprint(p, panel.rect)
        if #parts > 0 and rng:chance(p.kitbash_chance) then fill_part(ctx, panel, rect, rng, parts)
        else fill_primitive(ctx, panel, rect, rng, kinds) end
      end
    end
  end
end

-- Rows of windows across a panel, running along its level axis: each row a
-- sill with mullions standing on it; the dark gaps between them are the
-- windows, their glass in window_material.
local function windows(mesh, n, base, frame, p)
  local a = n.axis                       -- 1: rows run along u, 2: along v
  local r = n.rect
  local l0, l1, c0, c1 = r[a], r[a + 2], r[3 - a], r[5 - a]
  local nrows = math.max(1, math.floor((c1 - c0) / p.window_rows))
  local count = math.max(1, math.floor((l1 - l0) / p.window_pitch))
  local mull = 0.3 * (l1 - l0) / count
  local function box(la, lb, ca, cb, h0, h, mat)
    local q = a == 1 and { la, ca, lb, cb } or { ca, la, cb, lb }
    mesh:cuboid(q, h, { base = h0, material = mat })
  end
  for k = 0, nrows - 1 do
    local pitch = (c1 - c0) / nrows
    local ca, cb = c0 + (k + 0.3) * pitch, c0 + (k + 0.7) * pitch
    box(l0, l1, ca, cb, base, 0.06, frame)
    box(l0, l1, ca + 0.02 * pitch, cb - 0.02 * pitch, base + 0.06, 0.02, p.window_material)
    for j = 0, count do
      local x = l0 + j * ((l1 - l0 - mull) / count)
      box(x, x + mull, ca, cb, base + 0.06, n.height, frame)
    end
  end
end

local function emit(mesh, n, base, panel, p)
  local m = n.material
  if n.kind == "cuboid" then mesh:cuboid(n.rect, n.height, { material = m })
  elseif n.kind == "wedge" then mesh:wedge(n.rect, n.height - base, n.high, { base = base, material = m })
  elseif n.kind == "kitbash" then
    for _, r in ipairs(n.copies) do mesh:part(n.part, r, n.height, { base = base, material = m }) end
  elseif n.kind == "windows" then windows(mesh, n, base, panel.material, p)
  else mesh[n.kind](mesh, n.rect, n.height, { base = base, material = m }) end
end

--- Phase: the geometry of every nurnie — the shapes the rules made of it, if
--- any — and of the connectors and pipes. A cuboid stands on the hull in place of its
--- plate; a wedge rises from its plate to the cuboid's top; the rest stand on
--- their plates.
function nurnies.emit(ctx)
  local p = ctx.params
  for _, side in ipairs(ctx.sides) do
    for _, panel in ipairs(side.panels) do
      if panel.shapes then
        for _, s in ipairs(panel.shapes) do shape.emit(side.mesh, s) end
      elseif panel.nurnie then
        emit(side.mesh, panel.nurnie, p.plate_depth, panel, p)
      end
    end
  end
  connectors.emit(ctx)
  pipes.emit(ctx)
end

return nurnies
