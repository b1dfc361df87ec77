-- The placement phases (paper §3.3) over many seeds on a trench and a cube:
-- shares, wedges, rows, footprints, blocked panels; and the pattern tiles'
-- choice on hand-made grids (§3.2).
local nurnie = require "nurnie"
local testing = require "nurnie.testing"
local nurnies = require "nurnie.nurnies"
local tiles = require "nurnie.tiles"
local imperial = require "styles.imperial"

local TRENCH = [[{ "nurnie_frame": 1, "symmetry": "x", "nodes": [
  { "name": "floor", "origin": [-20, 0, -60], "u": [0, 0, 1], "v": [1, 0, 0], "size": [120, 40] },
  { "name": "wall-l", "origin": [-20, 0, -60], "u": [0, 1, 0], "v": [0, 0, 1], "size": [30, 120] },
  { "name": "wall-r", "origin": [20, 0, -60], "u": [0, 0, 1], "v": [0, 1, 0], "size": [120, 30] } ] }]]
local CUBE = [[{ "nurnie_frame": 1, "nodes": [
  { "name": "top", "origin": [-20, 20, -20], "u": [0, 0, 1], "v": [1, 0, 0], "size": [40, 40] },
  { "name": "east", "origin": [20, -20, -20], "u": [0, 1, 0], "v": [0, 0, 1], "size": [40, 40] } ] }]]

local EPS = 1e-9
local function inside(r, outer)
  return r[1] >= outer[1] - EPS and r[2] >= outer[2] - EPS and r[3] <= outer[3] + EPS and r[4] <= outer[4] + EPS
end

local function near(a, b) return math.abs(a - b) < 1e-6 end

-- The wedge's high side lies on the cuboid's edge, over the cuboid's whole edge.
local function touches_cuboid(w, c)
  local r, q = w.rect, c.rect
  local span_u = near(r[1], q[1]) and near(r[3], q[3])
  local span_v = near(r[2], q[2]) and near(r[4], q[4])
  if w.high == "u0" then return near(r[1], q[3]) and span_v end
  if w.high == "u1" then return near(r[3], q[1]) and span_v end
  if w.high == "v0" then return near(r[2], q[4]) and span_u end
  return near(r[4], q[2]) and span_u
end

local totals = { free = 0, cuboids = 0, wedges = 0, rows = 0, parts = 0 }
for _, frame in ipairs { TRENCH, CUBE } do
  for seed = 1, 12 do
    local contexts = testing.run(imperial, frame, seed, { "pipe_destinations=0" }) -- pipes squeeze rows; see test_pipes
    testing.each_panel(contexts, function(panel)
      local n = panel.nurnie
      if panel.blocked then
        assert(n == nil, "something placed on a blocked panel")
        return
      end
      assert(n, "an unblocked sub-panel was left empty")
      assert(inside(n.rect, panel.rect), n.kind .. " outside its sub-panel")
      if n.kind == "cuboid" then totals.cuboids = totals.cuboids + 1 end
      if n.kind == "wedge" then
        totals.wedges = totals.wedges + 1
        assert(n.against.nurnie.kind == "cuboid", "a wedge beside something else than a cuboid")
        assert(touches_cuboid(n, n.against), "a wedge does not line up with its cuboid's face")
        assert(near(n.height, n.against.nurnie.height), "a wedge does not start at its cuboid's height")
      end
      if n.kind == "kitbash" then
        totals.parts = totals.parts + 1
        -- A row when the part's scale factors differ by more than 2 (test_rows).
        local f = n.part.footprint
        local su, sv = (n.rect[3] - n.rect[1]) / f[1], (n.rect[4] - n.rect[2]) / f[2]
        local long = math.max(su, sv) > 2 * math.min(su, sv)
        assert((#n.copies > 1) == long, "a row where the scale factors are " .. su .. " and " .. sv)
        if long then totals.rows = totals.rows + 1 end
        for _, c in ipairs(n.copies) do assert(inside(c, n.rect), "a copy outside its row") end
      end
      totals.free = totals.free + 1
    end)
  end
end
local share = totals.cuboids / totals.free
assert(math.abs(share - 0.3) < 0.03, "cuboid share " .. share .. ", wanted 0.3")
assert(totals.wedges > 0.05 * totals.free, "hardly any wedges: " .. totals.wedges)
assert(totals.parts > 0, "no kitbash parts placed")
assert(totals.rows > 0, "no rows of parts placed")

-- The shares follow their parameters.
local none = testing.run(imperial, CUBE, 3, { "cuboid_fraction=0", "kitbash_chance=0" })
testing.each_panel(none, function(panel)
  assert(panel.nurnie.kind ~= "cuboid" and panel.nurnie.kind ~= "wedge" and panel.nurnie.kind ~= "kitbash")
end)

-- The neighbours that share a whole side (nurnie.shared_sides, which the wedges
-- use): on hand-made rects, then against a search of every panel on layouts.
local U0, U1, V0, V1 = 1, 2, 3, 4
do
  -- a | b under c, which spans both; d beside b, half as tall.
  local a, b, c, d = { 0, 0, 1, 1 }, { 1, 0, 2, 1 }, { 0, 1, 2, 2 }, { 2, 0, 3, 0.5 }
  local s = nurnie.shared_sides { a, b, c, d }
  assert(s[U1][1] == 2 and s[U0][2] == 1, "a and b share a side")
  assert(s[V1][1] == 3 and s[V1][2] == 3, "c spans the tops of a and of b")
  assert(s[V0][3] == false, "neither a nor b spans the bottom of c")
  assert(s[U1][4] == false and s[U0][4] == 2, "b spans d's side, d does not span b's")
  assert(s[U1][2] == false, "d is shorter than b's side")
  assert(s[U0][1] == false and s[V0][1] == false, "nothing beyond the edge")
  -- Edges meet to a millionth; spans count to 1e-7.
  s = nurnie.shared_sides { a, { 1 + 4e-7, 5e-8, 2, 1 - 5e-8 }, { 1 + 2e-6, 0, 2, 1 } }
  assert(s[U1][1] == 2, "edges a fraction of a millionth apart meet")
  assert(s[U0][3] == false, "edges two millionths apart do not")
  -- `which` picks the rects asked about; the answers index all of them.
  s = nurnie.shared_sides({ a, b, c, d }, { 4, 1 })
  assert(#s[U0] == 2 and s[U0][1] == 2 and s[U1][2] == 2 and s[V1][2] == 3)
  assert(#nurnie.shared_sides({})[1] == 0, "no rects, no answers")
  assert(not pcall(nurnie.shared_sides, { a, { 1, 1, 0, 2 } }), "an inverted rect accepted")
  assert(not pcall(nurnie.shared_sides, { a, "b" }), "a string accepted as a rect")
  assert(not pcall(nurnie.shared_sides, { a }, { 2 }), "an index beyond the rects accepted")
end

-- The same as the wedges first found them, in Lua: edges indexed by their
-- coordinate printed to six decimals, and the first panel there, in order,
-- whose span covers the side to 1e-7.
local AT, FACING, LO, HI = { 1, 3, 2, 4 }, { 3, 1, 4, 2 }, { 2, 2, 1, 1 }, { 4, 4, 3, 3 }
local function edge_index(rects)
  local index = { {}, {}, {}, {} }
  for j, q in ipairs(rects) do
    for k = 1, 4 do
      local key = string.format("%.6f", q[k])
      index[k][key] = index[k][key] or {}
      table.insert(index[k][key], j)
    end
  end
  return index
end
local function shared_in_lua(index, rects, i, s)
  local r = rects[i]
  for _, j in ipairs(index[FACING[s]][string.format("%.6f", r[AT[s]])] or {}) do
    local q = rects[j]
    if q[LO[s]] <= r[LO[s]] + 1e-7 and q[HI[s]] >= r[HI[s]] - 1e-7 then return j end
  end
  return false
end
local compared, found = 0, 0
for seed = 1, 3 do
  for _, ctx in ipairs(testing.run(imperial, TRENCH, seed, { "pipe_destinations=0" })) do
    for _, side in ipairs(ctx.sides) do
      local rects = {}
      for i, panel in ipairs(side.panels) do rects[i] = panel.rect end
      local shared, index = nurnie.shared_sides(rects), edge_index(rects)
      for i = 1, #rects do
        for s = 1, 4 do
          local want = shared_in_lua(index, rects, i, s)
          assert(shared[s][i] == want, string.format("panel %d side %d: %s, in Lua %s", i, s,
            tostring(shared[s][i]), tostring(want)))
          compared = compared + 1
          if want then found = found + 1 end
        end
      end
    end
  end
end
assert(found > 0.3 * compared, "hardly any shared sides: " .. found .. " of " .. compared)

-- Rows: exactly when one side is more than twice the other (a square part, or none given).
assert(#nurnies.row { 0, 0, 2, 1 } == 1)
assert(#nurnies.row { 0, 0, 2.01, 1 } == 2)
assert(#nurnies.row { 0, 0, 1, 7.2 } == 7)

-- Pattern tiles: on hand-made grids, each cell's model reaches exactly the
-- sides where a pattern neighbour is, and no other.
local function reaches(shapes, rotation)
  local mask = 0
  for _, s in ipairs(shapes) do
    if s[1] == "cuboid" and s[4] > 0 then -- arms stand on the slab
      local r = tiles.turn(s[2], rotation)
      if r[3] >= 1 - EPS then mask = mask | 1 end
      if r[4] >= 1 - EPS then mask = mask | 2 end
      if r[1] <= EPS then mask = mask | 4 end
      if r[2] <= EPS then mask = mask | 8 end
    end
  end
  return mask
end
local shapes = {
  { { 0, 0 } }, { { 0, 0 }, { 1, 0 } }, { { 0, 0 }, { 1, 0 }, { 2, 0 } }, { { 0, 0 }, { 1, 0 }, { 1, 1 } },
  { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 1, 1 } }, { { 1, 0 }, { 0, 1 }, { 1, 1 }, { 2, 1 }, { 1, 2 } },
  { { 0, 0 }, { 0, 1 }, { 0, 2 } }, { { 1, 0 }, { 1, 1 }, { 0, 1 } },
}
local classes_seen = {}
for _, shape in ipairs(shapes) do
  local grid = nurnie.grid(40, 40, 8)
  assert(grid:stamp(shape, 2, 2))
  for _, c in ipairs(shape) do
    local i, j = 2 + c[1], 2 + c[2]
    local class, rotation = grid:class(i, j)
    classes_seen[class] = true
    assert(reaches(tiles.model(class), rotation) == grid:mask(i, j),
      string.format("cell %d,%d: %s turned %d reaches %d, neighbours %d", i, j, class, rotation,
        reaches(tiles.model(class), rotation), grid:mask(i, j)))
  end
end
for _, class in ipairs { "none", "one", "opposite", "adjacent", "three", "four" } do
  assert(classes_seen[class], "no hand-made grid has a '" .. class .. "' cell")
end
print(string.format("nurnies: ok (%d panels, %d cuboids, %d wedges, %d parts, %d rows; %d sides compared)",
  totals.free, totals.cuboids, totals.wedges, totals.parts, totals.rows, compared))
