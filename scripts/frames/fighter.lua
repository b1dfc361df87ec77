-- description: a fighter: a tapered fuselage with a cockpit, wings (straight, swept or flat panels) and twin engines
-- proportions: x/z 0.45-1.60 y/z 0.09-0.55
--
-- The long axis is z, the nose towards +z (see destroyer.lua).
local hull = require "nurnie.hull"

local function fuselage(ship, rng, d)
  local parts = ship:taper { name = "body", size = { d.width, d.height, d.length }, at = { 0, 0, 0 },
                             scale = { rng:range(0.3, 0.5), rng:range(0.4, 0.7) }, steps = rng:int(3, 5), anchor = "centre" }
  parts[1]:face("bottom"):tag("quiet")
  return parts
end

local function cockpit(ship, rng, d, parts)
  local seg = parts[math.min(#parts, 2 + (#parts > 3 and 1 or 0))]
  local w = seg:face("top"):extent()
  local c = seg:face("top"):stack { name = "cockpit", size = { w * rng:range(0.45, 0.7), d.height * rng:range(0.25, 0.4),
                                                               d.length / #parts * rng:range(0.7, 1.0) }, at = { 0, 0 } }
  for _, f in ipairs { "front", "right", "left" } do c:face(f):tag("bridge") end
end

-- Wings: straight, swept back in steps, or tall flat panels.
local function wings(ship, rng, d, parts)
  local kind = rng:pick { "straight", "swept", "swept", "panels" }
  local root = parts[1]:face("right")
  local span = d.length * rng:range(0.35, 0.7)
  local chord = d.length / #parts * rng:range(0.8, 1.3)
  local thick = math.max(1.5, d.height * rng:range(0.12, 0.2))
  if kind == "panels" then
    local arm = root:stack { name = "pylon", size = { span * 0.4, thick * 1.5, thick * 1.5 }, at = { 0, 0 } }
    local panel = arm:face("right"):stack { name = "panel", size = { thick, span * rng:range(0.7, 1.0), chord * 1.6 },
                                            at = { 0, 0 } }
    panel:face("right"):tag("quiet")
    return
  end
  local steps = kind == "swept" and rng:int(3, 5) or 1
  local face = root
  for k = 1, steps do
    local back = kind == "swept" and -chord * 0.25 or 0
    local w = face:stack { name = "wing", size = { span / steps, thick, chord }, at = { 0, back } }
    w:face("bottom"):tag("quiet")
    face = w:face("right")
    chord = chord * (kind == "swept" and 0.8 or 1)
  end
  if rng:chance(0.6) then
    local _, h = face:extent()
    face:stack { name = "cannon", size = { 2.5, 2.5, chord * rng:range(1.4, 2.2) }, at = { 0, chord * 0.3 } }
  end
end

-- Twin engines side by side on the stern.
local function engines(ship, rng, d, parts)
  local back = parts[1]:face("back")
  local n = rng:pick { 2, 2, 3 }
  back:inset(1):array(n, function(slot)
    local e = slot:extrude(rng:range(4, 8), { name = "engine", inset = 0.75 })
    e:face("back"):tag("engine")
    return e
  end, { along = "x", gap = 1.5 })
end

return function(seed, rng)
  local ship = hull.new()
  local length = rng:range(60, 100)
  local d = { length = length, width = length * rng:range(0.18, 0.28), height = length * rng:range(0.1, 0.16) }
  local parts = fuselage(ship, rng, d)
  cockpit(ship, rng, d, parts)
  wings(ship, rng, d, parts)
  engines(ship, rng, d, parts)
  return ship:frame()
end
