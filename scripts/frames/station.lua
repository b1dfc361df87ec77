-- description: a station: a hub and tower inside a stepped ring on spokes, or a great cube with docking arms
-- proportions: x/z 0.95-1.80 y/z 0.20-0.80
--
-- z is the axis the station's docks face (+z); "proportions" as in destroyer.lua.
local hull = require "nurnie.hull"

-- Station-keeping thrusters under a part, their faces tagged engine.
local function thrusters(part, rng, n)
  part:face("bottom"):inset(2):array(n, function(slot)
    local t = slot:extrude(rng:range(3, 5), { name = "thruster", inset = 1 })
    t:face("bottom"):tag("engine")
    return t
  end, { along = "x", gap = 3 })
end

-- The control deck: a wide block on top of the tower, windows all round.
local function control(part, rng, size)
  local c = part:face("top"):stack { name = "control", size = { size, size * rng:range(0.25, 0.4), size }, at = { 0, 0 } }
  for _, f in ipairs { "front", "back", "right", "left" } do c:face(f):tag("bridge") end
  return c
end

-- A ring of boxes around a circle in the x-z plane, each overlapping the
-- next; angles mirrored in pairs across x = 0.
local function ring(ship, rng, r, h)
  -- as many boxes as a ring this thick needs for neighbours to overlap by a
  -- quarter of the chord; an even count, so that two sit on the plane
  local width = r * rng:range(0.1, 0.2)
  local n = math.ceil(math.pi / math.asin(width / (2.5 * r)))
  n = math.min(72, n + n % 2)
  for k = 0, n - 1 do
    local a = 2 * math.pi * k / n
    local x, z = r * math.sin(a), r * math.cos(a)
    if k == 0 or 2 * k == n then x = 0 end
    local part = ship:box { name = "ring", size = { width, h, width }, at = { x, 0, z } }
    part:face("bottom"):tag("quiet")
  end
end

local function ring_station(ship, rng)
  local r = rng:range(90, 140)
  local h = rng:range(14, 24)
  ring(ship, rng, r, h)
  local hub_s = r * rng:range(0.3, 0.45)
  local hub = ship:box { name = "hub", size = { hub_s, h * rng:range(1.6, 2.6), hub_s }, at = { 0, 0, 0 } }
  hub:face("right"):tag("quiet")
  -- four spokes: along z, centred; along x, a mirrored pair
  local sw = rng:range(7, 12)
  local reach = r - hub_s / 2
  ship:box { name = "spoke", size = { sw, sw, reach }, at = { 0, 0, hub_s / 2 + reach / 2 - 2 } }
  ship:box { name = "spoke", size = { sw, sw, reach }, at = { 0, 0, -hub_s / 2 - reach / 2 + 2 } }
  ship:box { name = "spoke", size = { reach, sw, sw }, at = { hub_s / 2 + reach / 2 - 2, 0, 0 } }
  -- modules where the spokes meet the ring, and sometimes an inner ring above
  if rng:chance(0.6) then
    local m = r * rng:range(0.18, 0.28)
    local mh = h * rng:range(1.3, 2)
    for _, at in ipairs { { 0, 0, r }, { 0, 0, -r }, { r, 0, 0 } } do
      ship:box { name = "module", size = { m, mh, m }, at = at }
    end
  end
  if rng:chance(0.35) then
    local inner = ship:box { name = "collar", size = { hub_s * 1.6, h * 0.6, hub_s * 1.6 }, at = { 0, h * 0.5, 0 } }
    inner:face("top"):tag("quiet")
  end
  local tower = hub:face("top"):stack { name = "tower", size = { hub_s * 0.45, r * rng:range(0.25, 0.6), hub_s * 0.45 },
                                        at = { 0, 0 } }
  control(tower, rng, hub_s * rng:range(0.7, 1.0))
  thrusters(hub, rng, rng:int(2, 3))
end

-- A cube with a docking arm on each side face and a tower on top.
local function cube_station(ship, rng)
  local s = rng:range(90, 150)
  local core = ship:box { name = "core", size = { s, s * rng:range(0.8, 1.1), s }, at = { 0, 0, 0 } }
  core:face("bottom"):tag("quiet")
  -- a belt of plating around the middle
  if rng:chance(0.6) then
    ship:box { name = "belt", size = { s + 8, s * 0.12, s + 8 }, at = { 0, 0, 0 } }
  end
  local arm_l, arm_w = s * rng:range(0.25, 0.45), s * rng:range(0.12, 0.22)
  for _, f in ipairs { "front", "back", "right" } do
    local size = f == "right" and { arm_l, arm_w, arm_w } or { arm_w, arm_w, arm_l }
    local arm = core:face(f):stack { name = "arm", size = size, at = { 0, 0 } }
    local dock = arm:face(f):stack { name = "dock", size = { arm_w * 1.8, arm_w * 1.8, arm_w * 1.8 }, at = { 0, 0 } }
    dock:face(f):tag("hangar")
    if f == "right" and rng:chance(0.6) then
      -- a solar wing beyond the dock: long, thin and quiet
      local panel = dock:face("right"):stack { name = "solar", size = { s * rng:range(0.5, 0.8), 2, arm_w * rng:range(3, 5) },
                                               at = { 0, 0 } }
      panel:tag("quiet")
    end
  end
  local tower = core:face("top"):stack { name = "tower", size = { s * 0.2, s * rng:range(0.2, 0.4), s * 0.2 },
                                         at = { 0, 0 } }
  control(tower, rng, s * rng:range(0.35, 0.5))
  for _, c in ipairs { { 1, 1 }, { 1, -1 } } do
    core:face("top"):stack { name = "block", size = { s * 0.2, s * rng:range(0.06, 0.15), s * 0.2 },
                             at = { c[1] * s * 0.3, c[2] * s * 0.3 } }
  end
  thrusters(core, rng, rng:int(3, 4))
end

return function(seed, rng)
  local ship = hull.new()
  if rng:chance(0.5) then ring_station(ship, rng) else cube_station(ship, rng) end
  return ship:frame()
end
