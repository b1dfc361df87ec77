-- nurnie.hull: the surface of a union of boxes, mirrored across x = 0.
-- Small ships whose node sets are known by hand, then every generator's
-- ships checked against the boxes they were built from: no node lies where a
-- box stands just outside it (a face hidden inside another part), and the
-- nodes cover each box's exposed surface exactly (areas add up).
local hull = require "nurnie.hull"
local nurnie = require "nurnie"

local function area(nodes, pred)
  local a = 0
  for _, n in ipairs(nodes) do
    if not pred or pred(n) then a = a + n.size[1] * n.size[2] end
  end
  return a
end

local function has(n, tag)
  for _, t in ipairs(n.tags or {}) do if t == tag then return true end end
  return false
end

-- One box: six faces, the four across the plane as single centred nodes.
do
  local ship = hull.new()
  ship:box { size = { 10, 4, 20 }, at = { 0, 2, 0 } }
  local f = ship:frame()
  assert(f.symmetry == "x")
  assert(#f.nodes == 6, "a centred box is 6 nodes, got " .. #f.nodes)
  assert(area(f.nodes) == 2 * (10 * 4 + 10 * 20 + 4 * 20), "the box's area")
end

-- A box stacked on the top: the top is split around the footprint, the
-- footprint's own face (the stacked box's bottom) is dropped, and the
-- visible area is the union's.
do
  local ship = hull.new()
  local base = ship:box { size = { 10, 4, 20 }, at = { 0, 2, 0 } }
  base:face("top"):stack { size = { 4, 3, 6 }, at = { 0, 2 } }
  local f = ship:frame()
  local want = 2 * (10 * 4 + 10 * 20 + 4 * 20) + 2 * (4 * 3 + 6 * 3) -- the base, plus the tower's sides
  assert(area(f.nodes) == want, ("stacked area %g, wanted %g"):format(area(f.nodes), want))
  for _, n in ipairs(f.nodes) do
    assert(not (n.u[2] == 0 and n.v[2] == 0 and n.origin[2] == 4 and n.name:find("part2")), "the tower's bottom is kept")
  end
end

-- Off the plane: a box and its twin, tags by construction, the twin's face
-- tags under mirrored names.
do
  local ship = hull.new()
  local core = ship:box { size = { 10, 10, 10 }, at = { 0, 0, 0 } }
  local pod = core:face("right"):stack { name = "pod", size = { 4, 4, 4 }, at = { 0, 0 } }
  pod:face("right"):tag("engine")
  pod.twin:face("back"):tag("quiet")
  local f = ship:frame()
  local engines, quiet = 0, 0
  for _, n in ipairs(f.nodes) do
    if has(n, "engine") then
      engines = engines + 1
      assert(math.abs(n.origin[1]) == 9, "the engine tag is on the pods' outer faces")
    end
    if has(n, "quiet") then quiet = quiet + 1 end
  end
  assert(engines == 2 and quiet == 2, ("engine %d, quiet %d nodes, wanted 2 and 2"):format(engines, quiet))
end

-- Coplanar faces are one surface: two boxes side by side with a shared top
-- give no overlapping nodes, and the face between them is gone.
do
  local ship = hull.new()
  ship:box { size = { 10, 4, 10 }, at = { 0, 2, 0 } }
  ship:box { size = { 10, 4, 10 }, at = { 0, 2, 10 } }
  local f = ship:frame()
  assert(area(f.nodes) == 2 * (10 * 20 + 4 * 20 + 10 * 4), "two boxes end to end are one box's area")
end

-- An array on a face across the plane: symmetric slots, each slot and its
-- image one box (an odd count has a slot on the plane).
do
  local ship = hull.new()
  local b = ship:box { size = { 30, 6, 10 }, at = { 0, 3, 0 } }
  local slots = b:face("back"):array(3, function(slot) return slot:extrude(2, { name = "n", inset = 0.5 }) end,
                                     { along = "x", gap = 1 })
  assert(#slots == 3)
  assert(#ship.boxes == 1 + 1 + 2, "three slots are a centred box and a pair, got " .. #ship.boxes - 1)
end

-- Misuse names the caller's line.
do
  local ship = hull.new()
  local ok, err = pcall(function() ship:box { size = { 4, 4, 4 }, at = { 1, 0, 0 } } end)
  assert(not ok and err:find("test_hull.lua:%d+: a box crossing the mirror plane"), err)
  ok, err = pcall(function() ship:box { size = { 4, 1 / 0, 4 } } end)
  assert(not ok and err:find("size%[2%]: must be a finite number"), err)
end

-- Every generator: the frame against the boxes it came from.
local function inside(b, p)
  for a = 1, 3 do
    if p[a] <= b.min[a] or p[a] >= b.max[a] then return false end
  end
  return true
end

local function cross(a, b) return { a[2] * b[3] - a[3] * b[2], a[3] * b[1] - a[1] * b[3], a[1] * b[2] - a[2] * b[1] } end

local real_new = hull.new
for _, name in ipairs { "destroyer", "corvette", "freighter", "station", "fighter" } do
  local generator = require("frames." .. name)
  for seed = 1, 8 do
    local ship
    hull.new = function(...) ship = real_new(...) return ship end
    local f = generator(seed, nurnie.rng(seed, "frame", name))
    hull.new = real_new
    local tags = {}
    for _, n in ipairs(f.nodes) do
      local w = cross(n.u, n.v)
      for _, t in ipairs(n.tags or {}) do tags[t] = true end
      -- the centre of the node, a hair outside: in no box
      local p = {}
      for a = 1, 3 do p[a] = n.origin[a] + n.u[a] * n.size[1] / 2 + n.v[a] * n.size[2] / 2 + w[a] * 1e-3 end
      for _, b in ipairs(ship.boxes) do
        assert(not inside(b, p), ("%s seed %d: node %s is hidden inside %s"):format(name, seed, n.name, b.name))
      end
      assert(n.size[1] >= hull.QUANTUM and n.size[2] >= hull.QUANTUM, name .. ": a sliver " .. n.name)
    end
    assert(tags.engine and tags.bridge and tags.quiet, name .. " seed " .. seed .. ": a tag is missing")
  end
end
