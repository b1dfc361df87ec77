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
local kinds = require "nurnie.kinds"
local params = require "nurnie.params"
local pipes = require "nurnie.pipes"

local nurnies = {}

-- The phases run for every sub-panel of a ship, so the loops over panels
-- count up rather than call ipairs, and rects {u0, v0, u1, v1} are measured
-- in place (r[3] - r[1] is the width).
local floor, min, sqrt = math.floor, math.min, math.sqrt

-- A panel that can still take a nurnie.
local function free(panel)
  return not panel.blocked and not panel.nurnie
end

--- Phase: cuboids on a share cuboid_fraction of the sub-panels, each as tall as
--- a draw from cuboid_height.
function nurnies.cuboids(ctx)
  local p, rng = ctx.params, ctx:stream("cuboids")
  local fraction, heights = p.cuboid_fraction, p.cuboid_height
  for _, side in ipairs(ctx.sides) do
    local panels = side.panels
    for i = 1, #panels do
      local panel = panels[i]
      if free(panel) and rng:chance(fraction) then
        panel.nurnie = { kind = "cuboid", rect = panel.rect, height = rng:range(heights) }
      end
    end
  end
end

-- The four sides of a cuboid, in the order nurnie.shared_sides answers for
-- them: the slots of the span along the side, and the high side of a wedge
-- beyond it (the one against the cuboid).
local SIDES = {
  { lo = 2, hi = 4, high = "u1" }, -- the u0 side: the wedge's u1 edge meets it
  { lo = 2, hi = 4, high = "u0" }, -- the u1 side
  { lo = 1, hi = 3, high = "v1" }, -- the v0 side
  { lo = 1, hi = 3, high = "v0" }, -- the v1 side
}

-- The strip of q that lines up with side `side` of the cuboid's rect r.
local function wedge_rect(q, r, side)
  local w = { q[1], q[2], q[3], q[4] }
  w[side.lo], w[side.hi] = r[side.lo], r[side.hi]
  return w
end

--- Phase: for every cuboid edge shared in its entirety with a neighbouring
--- sub-panel, with probability wedge_chance a wedge in that neighbour that
--- starts at the cuboid's height and drops to the surface, lined up with it.
function nurnies.wedges(ctx)
  local rng, chance = ctx:stream("wedges"), ctx.params.wedge_chance
  for _, side in ipairs(ctx.sides) do
    local panels, rects, cuboids = side.panels, {}, {}
    for i = 1, #panels do
      local panel = panels[i]
      rects[i] = panel.rect
      if panel.nurnie and panel.nurnie.kind == "cuboid" then cuboids[#cuboids + 1] = i end
    end
    -- The panel that shares each whole side of each cuboid, found by the
    -- engine for all of them at once: searching an index of edges in Lua, side
    -- by side, took most of the phase.
    local shared = nurnie.shared_sides(rects, cuboids)
    for c, i in ipairs(cuboids) do
      local panel = panels[i]
      for k = 1, 4 do
        local j = shared[k][c]
        local q = j and panels[j]
        if q and free(q) and rng:chance(chance) then
          local s = SIDES[k]
          q.nurnie = { kind = "wedge", rect = wedge_rect(q.rect, panel.rect, s), height = panel.nurnie.height,
                       high = s.high, against = panel }
        end
      end
    end
  end
end

local function inset(r, d)
  d = min(d, 0.45 * (r[3] - r[1]), 0.45 * (r[4] - r[2]))
  return { r[1] + d, r[2] + d, r[3] - d, r[4] - d }
end

-- Copies along the long side when the footprint is more than twice as long as
-- it is wide, each roughly square.
function nurnies.row(r)
  local w, d = r[3] - r[1], r[4] - r[2]
  local long, short = w, d
  if d > w then long, short = d, w end
  if long <= 2 * short then return { r } end
  local n = floor(long / short + 0.5)
  local rects = {}
  for i = 0, n - 1 do
    if w > d then
      rects[i + 1] = { r[1] + w * i / n, r[2], r[1] + w * (i + 1) / n, r[4] }
    else
      rects[i + 1] = { r[1], r[2] + d * i / n, r[3], r[2] + d * (i + 1) / n }
    end
  end
  return rects
end

local function fill_part(p, panel, rect, rng, parts)
  local part = rng:pick(parts)
  local copies = nurnies.row(rect)
  local c = copies[1]
  local unit = sqrt((c[3] - c[1]) * (c[4] - c[2]))
  local height = min(part.aspect * unit * rng:range(0.8, 1.2), p.fill_max_height)
  panel.nurnie = { kind = "kitbash", rect = rect, height = height, part = part, copies = copies }
end

local function fill_primitive(p, panel, rect, rng, kinds)
  local unit = min(rect[3] - rect[1], rect[4] - rect[2])
  local height = min(unit * rng:range(p.fill_height), p.fill_max_height)
  panel.nurnie = { kind = rng:pick(kinds), rect = rect, height = height }
end

--- The primitives of fill_primitives ("cylinder, pyramid, cone"; a name may
--- repeat, to make it likelier): kinds whose row says `fill`.
function nurnies.primitives(p)
  local list, fill = {}, kinds.names("fill")
  for k in p.fill_primitives:gmatch("[^,%s]+") do
    local kind = kinds.get(k)
    if not (kind and kind.fill) then
      local hint = params.closest(k, fill)
      error(string.format("fill_primitives: '%s' is not one of %s%s (a pack's kinds join when the style lists "
        .. "the pack)", k, table.concat(fill, ", "), hint and (": did you mean '" .. hint .. "'?") or ""), 0)
    end
    list[#list + 1] = k
  end
  if #list == 0 then error("fill_primitives: names no primitive (" .. table.concat(fill, ", ") .. ")", 0) end
  return list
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
  -- Every job asks, so the engine lists the parts with each tag (reading
  -- every part's own tags here was most of the cost).
  local excluded = {}
  for tag in p.kitbash_exclude:gmatch("[^,%s]+") do
    if tag ~= keep then
      for _, name in ipairs(nurnie.parts(tag)) do excluded[name] = true end
    end
  end
  local list = {}
  for _, name in ipairs(nurnie.parts(p.kitbash_tag ~= "" and p.kitbash_tag or nil)) do
    if not excluded[name] then list[#list + 1] = name end
  end
  return list
end

-- How far a filled nurnie keeps from its plate's edges: the panel line, and a
-- margin for the rivets when the plates are riveted.
local function clearance(p)
  local margin = p.rivet_spacing > 0 and 2.5 * p.rivet_size or 0
  return p.plate_inset + margin
end

--- The room a filled nurnie takes on its plate: the plate's flat top, less a
--- margin for the rivets when the plates are riveted.
function nurnies.footprint(p, r)
  return inset(r, clearance(p))
end

--- Phase: every remaining unblocked sub-panel gets a primitive (one of
--- fill_primitives: cylinder, pyramid, cone, or a kind of a pack) or, with probability
--- kitbash_chance, a kitbash part; parts on panels more than twice as long as
--- wide go in a row of copies.
function nurnies.fill(ctx)
  local p, rng = ctx.params, ctx:stream("fill")
  -- The parts themselves, looked up once for the job, not for every panel.
  local parts = {}
  if p.kitbash_chance > 0 then
    for i, name in ipairs(nurnies.parts(p)) do parts[i] = nurnie.part(name) end
  end
  local primitives, room, kitbash = nurnies.primitives(p), clearance(p), #parts > 0
  for _, side in ipairs(ctx.sides) do
    local panels = side.panels
    for i = 1, #panels do
      local panel = panels[i]
      if free(panel) then
        local rect = inset(panel.rect, room) -- its footprint (nurnies.footprint)
        if kitbash and rng:chance(p.kitbash_chance) then fill_part(p, panel, rect, rng, parts)
        else fill_primitive(p, panel, rect, rng, primitives) end
      end
    end
  end
end

--- Phase: the geometry of every nurnie — the shapes the rules made of it, if
--- any — and of the connectors and pipes. Each stands where its kind says
--- (nurnie.kinds): a cuboid on the hull in place of its plate, a wedge rising
--- from its plate to the cuboid's top, the rest on their plates.
function nurnies.emit(ctx)
  local plate = ctx.params.plate_depth
  for _, side in ipairs(ctx.sides) do
    local mesh = side.mesh
    for _, panel in ipairs(side.panels) do
      if panel.shapes then
        for _, s in ipairs(panel.shapes) do shape.emit(mesh, s, ctx) end
      elseif panel.nurnie then
        kinds.draw(mesh, panel.nurnie, plate, ctx)
      end
    end
  end
  connectors.emit(ctx)
  pipes.emit(ctx)
end

return nurnies
