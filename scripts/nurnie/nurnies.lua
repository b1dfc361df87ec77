-- nurnie.nurnies: the placement half of the paper (§3.3), one phase per step.
--
-- Cuboids go first, on a share of the sub-panels; wedges extend some of them
-- into a neighbouring sub-panel; every sub-panel still empty is filled with a
-- primitive or a kitbash part. Blocked sub-panels get nothing. What each panel
-- received is kept in `panel.nurnie` (its kind, footprint and height), so that
-- later phases (rules, connectors, pipes) and tests can see it.
--
-- On a mirror pair (paper §2.1.3) a panel of the partner's side that is the
-- same rectangle as a panel of the node's side in the same cell is its twin
-- (nurnies.twins); for a share of the twins, larger ones likelier
-- (nurnie.symmetry), every phase copies the primary's decision onto the twin
-- instead of drawing its own. The other panels draw as they would alone.

local nurnie = require "nurnie"
local shape = require "nurnie.shape"
local connectors = require "nurnie.connectors"
local kinds = require "nurnie.kinds"
local lod = require "nurnie.lod"
local params = require "nurnie.params"
local pipes = require "nurnie.pipes"
local symmetry = require "nurnie.symmetry"

local nurnies = {}

-- The phases run for every sub-panel of a ship, so the loops over panels
-- count up rather than call ipairs, and rects {u0, v0, u1, v1} are measured
-- in place (r[3] - r[1] is the width).
local floor, min, sqrt = math.floor, math.min, math.sqrt

-- A panel that can still take a nurnie is free: not blocked and without a
-- nurnie (tested in place in the loops, "-- free(panel)": a call per panel
-- cost more than the test).

--- The twins of a mirror pair's panels, or nil for a job of one side (or a
--- phase that sees only one: tags.busy leaves a quiet side out). Side 2's
--- panel i that is the same rectangle as side 1's panel j in the same cell
--- (a mirrored split hands both sides the very same numbers) is its twin:
--- rev[j] = i. The pair's decisions are copied when
--- symmetry.mirrored says so, with share = the panel's area over its cell's,
--- one draw per twin in side 2's order from a stream of its own
--- ("symmetry.panels"), so that no phase's draws shift: then index[i] = j
--- (false otherwise). All by index (arrays: the phases look them up for
--- every panel). Kept in ctx.twins while the sides keep their lists of panels.
function nurnies.twins(ctx)
  local sides = ctx.sides
  if not (ctx.partner and #sides == 2) then return nil end
  local a, b = sides[1].panels, sides[2].panels
  local t = ctx.twins
  if t and t.a == a and t.b == b then return t end
  local index, rev = {}, {}
  t = { a = a, b = b, index = index, rev = rev }
  local p, rng, mirrored = ctx.params, ctx:stream("symmetry.panels"), symmetry.mirrored
  -- The split's own twins (layout.subpanels), while the sides keep its lists.
  local split = ctx.split_twins
  if split and split.a == a and split.b == b then
    -- symmetry.mirrored, inlined (a call per panel was most of this loop):
    -- the same chance, and a draw only when it lies strictly between 0 and 1.
    local of, s, bias = split.of, p.symmetric_nurnie, p.symmetric_size_bias
    local always, never, float = s >= 1, s <= 0, rng.float
    local cell, cell_area
    for i = 1, #b do
      local k = of[i]
      index[i] = false
      if k then
        rev[k] = i
        if always then
          index[i] = k
        elseif not never then
          local q = b[i]
          if q.cell ~= cell then
            cell = q.cell
            local c = cell.rect
            cell_area = (c[3] - c[1]) * (c[4] - c[2])
          end
          local r = q.rect
          if float(rng) < s ^ (1 + bias * (1 - (r[3] - r[1]) * (r[4] - r[2]) / cell_area)) then index[i] = k end
        end
      end
    end
    ctx.twins = t
    return t
  end
  -- Otherwise (a phase replaced a list: tags.engines, tags.windows) side 1's
  -- panels by a number made of their rect's: a rect tells its cell (cells do
  -- not overlap), and no two panels of a side share one. Two rects may make
  -- the same number, most unlikely: that number then sends every look-up to a
  -- search of the whole side.
  local at = {}
  for k = 1, #a do
    local r = a[k].rect
    local key = r[1] + 3.1 * r[2] + 7.3 * r[3] + 13.7 * r[4]
    at[key] = at[key] and 0 or k
  end
  for i = 1, #b do
    local q = b[i]
    local r = q.rect
    index[i] = false
    local k = at[r[1] + 3.1 * r[2] + 7.3 * r[3] + 13.7 * r[4]]
    if k == 0 then
      k = nil
      for j = 1, #a do
        local s = a[j].rect
        if s[1] == r[1] and s[2] == r[2] and s[3] == r[3] and s[4] == r[4] then k = j end
      end
    end
    local m = k and a[k]
    local s = m and m.rect
    if m and m.cell == q.cell and s[1] == r[1] and s[2] == r[2] and s[3] == r[3] and s[4] == r[4] then
      rev[k] = i
      local c = q.cell.rect
      if mirrored(p, rng, (r[3] - r[1]) * (r[4] - r[2]) / ((c[3] - c[1]) * (c[4] - c[2]))) then index[i] = k end
    end
  end
  ctx.twins = t
  return t
end

-- The twin's copy of a nurnie these phases made (their fields, no others).
-- Its rects are shared, as a cuboid shares its panel's: no phase changes a
-- rect in place (the pipes' squeeze gives a nurnie new ones), but the list of
-- copies is its own (the squeeze replaces its entries). A wedge leans
-- `against` the twin's own panel.
local function copy_nurnie(n, against)
  -- One constructor per shape of table (no nil fields: they would size the
  -- table all the same; a quarter of the fill's time went in copies).
  if against then return { kind = n.kind, rect = n.rect, height = n.height, high = n.high, against = against } end
  local copies = n.copies
  if copies then
    return { kind = n.kind, rect = n.rect, height = n.height, part = n.part,
             copies = table.move(copies, 1, #copies, 1, {}) }
  end
  return { kind = n.kind, rect = n.rect, height = n.height }
end

-- The twin's side of a pair (ctx.sides[2]) in a phase that gives a free panel
-- one nurnie: with twins t, a free panel whose primary is a mirrored twin that
-- was free when the phase began (`decided`, by side 1's index) copies what
-- the primary was given, or stays free as it did; any other free panel calls
-- draw(panel). Side 1 runs the phase's own loop, marking `decided` as it goes,
-- so that a lone node's loop, and a pair's primary's, is what it was.
local function twin_side(ctx, t, decided, draw)
  local twin = ctx.sides[2]
  if not twin then return end
  local panels, index, a = twin.panels, t and t.index, t and t.a
  for i = 1, #panels do
    local panel = panels[i]
    if not panel.blocked and not panel.nurnie then -- free(panel)
      local j = index and index[i]
      if j and decided[j] then
        local n = a[j].nurnie
        if n then panel.nurnie = copy_nurnie(n) end
      else
        draw(panel)
      end
    end
  end
end

--- Phase: cuboids on a share cuboid_fraction of the sub-panels, each as tall as
--- a draw from cuboid_height.
function nurnies.cuboids(ctx)
  local p, rng = ctx.params, ctx:stream("cuboids")
  local fraction, heights = p.cuboid_fraction, p.cuboid_height
  local chance, range = rng.chance, rng.range -- the methods, looked up once
  local t = nurnies.twins(ctx)
  local decided = t and {}
  local function draw(panel)
    if chance(rng, fraction) then panel.nurnie = { kind = "cuboid", rect = panel.rect, height = range(rng, heights) } end
  end
  local panels = ctx.sides[1].panels
  for i = 1, #panels do
    local panel = panels[i]
    if not panel.blocked and not panel.nurnie then -- free(panel)
      if decided then decided[i] = true end
      if chance(rng, fraction) then
        panel.nurnie = { kind = "cuboid", rect = panel.rect, height = range(rng, heights) }
      end
    end
  end
  twin_side(ctx, t, decided, draw)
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

-- The same cuboid: kind, rect and height.
local function same_cuboid(a, b)
  local r, q = a and a.rect, b and b.rect
  return a and b and a.kind == "cuboid" and b.kind == "cuboid" and a.height == b.height
    and r[1] == q[1] and r[2] == q[2] and r[3] == q[3] and r[4] == q[4]
end

-- Side 2's mirrored twins of side 1's panels `decided` (by index): a twin
-- copies the wedge its primary was given, leaning on the twin of the
-- primary's cuboid (side 1's `from[j]`) when that holds the same cuboid
-- (otherwise it draws for itself), or, when the primary was given none, is
-- marked `none` so that it stays free too.
local function copy_wedges(t, panels, decided, from, none)
  local a, index, rev = t.a, t.index, t.rev
  for i = 1, #panels do
    local j = index[i]
    local q = panels[i]
    if j and decided[j] and not q.blocked and not q.nurnie then -- free(q)
      local n = a[j].nurnie
      if not n then
        none[i] = true
      else
        local ci = rev[from[j]]
        local c = ci and panels[ci]
        if c and same_cuboid(c.nurnie, n.against.nurnie) then q.nurnie = copy_nurnie(n, c) end
      end
    end
  end
end

--- Phase: for every cuboid edge shared in its entirety with a neighbouring
--- sub-panel, with probability wedge_chance a wedge in that neighbour that
--- starts at the cuboid's height and drops to the surface, lined up with it.
--- A mirrored twin copies its primary's wedge (nurnies.twins).
function nurnies.wedges(ctx)
  local rng, chance = ctx:stream("wedges"), ctx.params.wedge_chance
  local draw = rng.chance
  local t = nurnies.twins(ctx)
  -- By side 1's index: free when the phase began, and the cuboid a wedge
  -- leans on; by side 2's: the twins that stay free as their primary did.
  local decided, from, none = {}, {}, {}
  for s, side in ipairs(ctx.sides) do
    local panels, rects, cuboids = side.panels, {}, {}
    local primary = t and s == 1
    local n = 0
    for i = 1, #panels do
      local panel = panels[i]
      rects[i] = panel.rect
      local nurnie = panel.nurnie
      if nurnie then
        if nurnie.kind == "cuboid" then
          n = n + 1
          cuboids[n] = i
        end
      elseif primary and not panel.blocked then
        decided[i] = true
      end
    end
    if t and s == 2 then copy_wedges(t, panels, decided, from, none) end
    -- The panel that shares each whole side of each cuboid, found by the
    -- engine for all of them at once: searching an index of edges in Lua, side
    -- by side, took most of the phase.
    local shared = nurnie.shared_sides(rects, cuboids)
    for c = 1, n do
      local i = cuboids[c]
      local panel = panels[i]
      for k = 1, 4 do
        local j = shared[k][c]
        local q = j and panels[j]
        if q and not q.blocked and not q.nurnie and not none[j] and draw(rng, chance) then
          local s = SIDES[k]
          q.nurnie = { kind = "wedge", rect = wedge_rect(q.rect, panel.rect, s), height = panel.nurnie.height,
                       high = s.high, against = panel }
          if primary then from[j] = i end
        end
      end
    end
  end
end

local function inset(r, d)
  d = min(d, 0.45 * (r[3] - r[1]), 0.45 * (r[4] - r[2]))
  return { r[1] + d, r[2] + d, r[3] - d, r[4] - d }
end

--- The copies of a part placed on footprint r (paper §3.3). Stretched onto r,
--- a part of footprint {fw, fd} (part.footprint: its original width and
--- depth; nil: square) scales by r's width / fw along u and r's depth / fd
--- along v; when one factor is more than twice the other, the part goes in a
--- row of copies along the direction of the larger, as many as bring each
--- copy's two factors closest together.
function nurnies.row(r, footprint)
  local w, d = r[3] - r[1], r[4] - r[2]
  local fw, fd = 1, 1
  if footprint and footprint[1] > 0 and footprint[2] > 0 then fw, fd = footprint[1], footprint[2] end
  local su, sv = w / fw, d / fd
  local long, short = su, sv
  if sv > su then long, short = sv, su end
  if long <= 2 * short then return { r } end
  local n = floor(long / short + 0.5)
  local rects = {}
  for i = 0, n - 1 do
    if su > sv then
      rects[i + 1] = { r[1] + w * i / n, r[2], r[1] + w * (i + 1) / n, r[4] }
    else
      rects[i + 1] = { r[1], r[2] + d * i / n, r[3], r[2] + d * (i + 1) / n }
    end
  end
  return rects
end

-- parts[i] and its footprint, footprints[i] (read once a job: the engine
-- makes a new table at every reading).
local function fill_part(p, panel, rect, rng, parts, footprints)
  local i = rng:int(1, #parts)
  local part = parts[i]
  local copies = nurnies.row(rect, footprints[i])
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
--- kitbash_chance, a kitbash part; a part stretched more than twice as much
--- one way as the other goes in a row of copies (nurnies.row). A mirrored
--- twin copies its primary's (nurnies.twins).
function nurnies.fill(ctx)
  local p, rng = ctx.params, ctx:stream("fill")
  -- The parts themselves, looked up once for the job, not for every panel.
  local parts, footprints = {}, {}
  if p.kitbash_chance > 0 then
    for i, name in ipairs(nurnies.parts(p)) do
      parts[i] = nurnie.part(name)
      footprints[i] = parts[i].footprint
    end
  end
  local primitives, room, kitbash = nurnies.primitives(p), clearance(p), #parts > 0
  local function draw(panel)
    local rect = inset(panel.rect, room) -- its footprint (nurnies.footprint)
    if kitbash and rng:chance(p.kitbash_chance) then fill_part(p, panel, rect, rng, parts, footprints)
    else fill_primitive(p, panel, rect, rng, primitives) end
  end
  local t = nurnies.twins(ctx)
  local decided = t and {}
  local panels = ctx.sides[1].panels
  local chance, kitbash_chance = rng.chance, p.kitbash_chance
  for i = 1, #panels do
    local panel = panels[i]
    if not panel.blocked and not panel.nurnie then -- free(panel)
      if decided then decided[i] = true end
      local rect = inset(panel.rect, room)
      if kitbash and chance(rng, kitbash_chance) then fill_part(p, panel, rect, rng, parts, footprints)
      else fill_primitive(p, panel, rect, rng, primitives) end
    end
  end
  twin_side(ctx, t, decided, draw)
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
        for _, s in ipairs(panel.shapes) do
          lod.shape(ctx, mesh, s)
          shape.emit(mesh, s, ctx)
        end
      elseif panel.nurnie then
        lod.shape(ctx, mesh, panel.nurnie)
        kinds.draw(mesh, panel.nurnie, plate, ctx)
      end
    end
  end
  for _, side in ipairs(ctx.sides) do lod.detail(ctx, side.mesh, 4 * ctx.params.connector_width) end
  connectors.emit(ctx)
  for _, side in ipairs(ctx.sides) do lod.detail(ctx, side.mesh, 4 * ctx.params.pipe_radius) end
  pipes.emit(ctx)
  -- A `hardpoint` node (nurnie.tags) gets a socket at its middle, on its
  -- plates, facing out, a quarter of its shorter side wide (a tile of a cut
  -- node has its own).
  for _, side in ipairs(ctx.sides) do
    local node = side.node
    if node:has_tag("hardpoint") then
      side.mesh:socket("hardpoint", node.width / 2, node.height / 2, plate,
        { size = math.min(node.width, node.height) / 4 })
    end
  end
end

return nurnies
