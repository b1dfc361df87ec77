-- nurnie.connectors: square pipes between neighbouring kitbash nurnies (paper
-- §3.4, Figure 6). Where two neighbouring parts both have a flat top large
-- enough, a vertical square pipe rises from each above both parts' heights,
-- and a horizontal run joins them.
--
-- They run before the pipes (§3.5, as in the paper): the pipes' map leaves out
-- the edge two connected parts share, and once the pipes have squeezed the
-- nurnies beside them, connectors.refit stands each connector again on its
-- parts as they now are (or drops it where no L clears the pipes). On a
-- mirror pair, the twin copies the primary's choice for the same two panels
-- with the chance nurnie.symmetry gives a pair of that size.

local shape = require "nurnie.shape"
local symmetry = require "nurnie.symmetry"

local connectors = {}

local EPS = 1e-7

-- A kitbash nurnie's flat top big enough for a pipe of width w, in node
-- coordinates: its centre and height. The copy nearest to `toward` is used.
local function find_top(n, w, base, toward)
  local best, best_d
  for _, copy in ipairs(n.copies) do
    for _, top in ipairs(n.part.tops) do
      local r = shape.sub(copy, top.rect[1], top.rect[2], top.rect[3], top.rect[4])
      if shape.width(r) >= 1.5 * w and shape.depth_of(r) >= 1.5 * w then
        local c = { (r[1] + r[3]) / 2, (r[2] + r[4]) / 2, base + top.height * n.height }
        local d = (c[1] - toward[1]) ^ 2 + (c[2] - toward[2]) ^ 2
        if not best_d or d < best_d then best, best_d = c, d end
      end
    end
  end
  return best
end

local function centre(r) return { (r[1] + r[3]) / 2, (r[2] + r[4]) / 2 } end

local function overlap(a0, a1, b0, b1) return math.min(a1, b1) - math.max(a0, b0) end

--- True when two rectangles share a stretch of edge.
function connectors.adjacent(a, b)
  if math.abs(a[3] - b[1]) < EPS or math.abs(b[3] - a[1]) < EPS then return overlap(a[2], a[4], b[2], b[4]) > EPS end
  if math.abs(a[4] - b[2]) < EPS or math.abs(b[4] - a[2]) < EPS then return overlap(a[1], a[3], b[1], b[3]) > EPS end
  return false
end

local function inside(p, r) return p[1] >= r[1] - EPS and p[1] <= r[3] + EPS and p[2] >= r[2] - EPS and p[2] <= r[4] + EPS end

-- A square bar of width w from point a to point b (axis-aligned), from h0 to h1.
local function bar(a, b, w, h0, h1)
  local r = { math.min(a[1], b[1]) - w / 2, math.min(a[2], b[2]) - w / 2,
              math.max(a[1], b[1]) + w / 2, math.max(a[2], b[2]) + w / 2 }
  return shape.cuboid(r, h0, h1 - h0, { material = "connector" })
end

--- True when the rectangle lies over panels a and b only (its corners and
--- centre are all over one of them).
function connectors.within(r, a, b)
  for _, p in ipairs { { r[1], r[2] }, { r[3], r[2] }, { r[1], r[4] }, { r[3], r[4] }, { (r[1] + r[3]) / 2, (r[2] + r[4]) / 2 } } do
    if not (inside(p, a) or inside(p, b)) then return false end
  end
  return true
end

-- The pipe between tops ta and tb of panels pa and pb: two risers and an L
-- lying wholly over the two panels, so the run crosses nothing else (and,
-- given `clear`, every bar of it clear(shape) — clear of the pipes).
local function pipe(pa, pb, ta, tb, w, top, clear)
  for _, corner in ipairs { { tb[1], ta[2] }, { ta[1], tb[2] } } do
    local shapes = {
      bar(ta, ta, w, ta[3], top), bar(tb, tb, w, tb[3], top),
      bar(ta, corner, w, top - w, top), bar(corner, tb, w, top - w, top),
    }
    local ok = true
    for _, s in ipairs(shapes) do ok = ok and connectors.within(s.rect, pa.rect, pb.rect) and (not clear or clear(s)) end
    if ok then return shapes end
  end
end

local function kitbash_with_tops(panel)
  local n = panel.nurnie
  return n and n.kind == "kitbash" and #n.part.tops > 0
end

local function connect(ctx, pa, pb, clear)
  if not (kitbash_with_tops(pa) and kitbash_with_tops(pb)) then return nil end
  local p, base = ctx.params, ctx.params.plate_depth
  local w = p.connector_width
  local ta = find_top(pa.nurnie, w, base, centre(pb.rect))
  local tb = ta and find_top(pb.nurnie, w, base, centre(pa.rect))
  if not tb then return nil end
  local top = base + math.max(pa.nurnie.height, pb.nurnie.height) + p.connector_clearance
  return pipe(pa, pb, ta, tb, w, top, clear)
end

local FACING = { 3, 4, 1, 2 } -- the slot of the edge that meets edge k of a neighbour

-- The panels of by_edge that share a stretch of edge with a, in a fixed order.
function connectors.neighbours(a, by_edge)
  local list = {}
  for k = 1, 4 do
    local key = FACING[k] .. ":" .. string.format("%.6f", a.rect[k])
    for _, b in ipairs(by_edge[key] or {}) do
      if b ~= a and connectors.adjacent(a.rect, b.rect) then list[#list + 1] = b end
    end
  end
  return list
end

local function rect_key(r) return string.format("%.6f,%.6f,%.6f,%.6f", r[1], r[2], r[3], r[4]) end
local function pair_key(a, b) return rect_key(a.rect) .. "|" .. rect_key(b.rect) end
local function area(r) return (r[3] - r[1]) * (r[4] - r[2]) end

-- Whether the pair a, b of the side is joined: on a twin, the primary's choice
-- for the same two panels (both sides' panels are in the primary's
-- coordinates, so the same rectangles) is copied with the chance of a pair
-- that large against its cell; otherwise, or when the primary has no such
-- pair, a draw of its own.
local function chosen(ctx, rng, a, b, primary)
  local p = ctx.params
  local was
  if primary then was = primary[pair_key(a, b)] end
  if was ~= nil and symmetry.mirrored(p, rng, (area(a.rect) + area(b.rect)) / area(a.cell.rect)) then return was end
  return rng:chance(p.connector_chance)
end

--- Phase: with probability connector_chance, a square pipe between each pair
--- of neighbouring kitbash nurnies whose parts have room on top; on a mirror
--- pair's twin, the primary's choice for the same pair, often.
function connectors.phase(ctx)
  local rng = ctx:stream("connectors")
  ctx.connectors = {}
  local primary -- the first side's choices, by pair of rectangles
  for i, side in ipairs(ctx.sides) do
    local choices = {}
    local parts, by_edge = {}, {}
    for _, panel in ipairs(side.panels) do
      if kitbash_with_tops(panel) then
        parts[#parts + 1] = panel
        panel.order = #parts
        for k = 1, 4 do
          local key = k .. ":" .. string.format("%.6f", panel.rect[k])
          by_edge[key] = by_edge[key] or {}
          table.insert(by_edge[key], panel)
        end
      end
    end
    for _, a in ipairs(parts) do
      for _, b in ipairs(connectors.neighbours(a, by_edge)) do
        if a.order < b.order then
          local yes = chosen(ctx, rng, a, b, primary)
          choices[pair_key(a, b)] = yes
          local shapes = yes and connect(ctx, a, b)
          if shapes then ctx.connectors[#ctx.connectors + 1] = { side = side, a = a, b = b, shapes = shapes } end
        end
      end
    end
    primary = primary or choices
  end
end

--- After the pipes of `side` made room beside them: each connector of the
--- side whose part was squeezed (or taken by a pipe), or whose bars meet a
--- pipe (clear(shape) false), is stood again on its parts as they now are,
--- with an L clear of the pipes; one that cannot be is dropped.
function connectors.refit(ctx, side, clear)
  local kept = {}
  for _, c in ipairs(ctx.connectors or {}) do
    if c.side == side then
      local ok = not (c.a.squeezed or c.b.squeezed) and c.a.nurnie and c.b.nurnie
      for _, s in ipairs(c.shapes) do ok = ok and clear(s) end
      if not ok then c.shapes = connect(ctx, c.a, c.b, clear) end
    end
    if c.shapes then kept[#kept + 1] = c end
  end
  ctx.connectors = kept
end

--- Draws the connectors (called by the emit phase).
function connectors.emit(ctx)
  for _, c in ipairs(ctx.connectors or {}) do
    for _, s in ipairs(c.shapes) do shape.emit(c.side.mesh, s) end
  end
end

return connectors
