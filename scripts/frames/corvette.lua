-- description: a corvette: a slim hull stepping down to the nose, a raised bridge forward, side sponsons and a stern of engines
-- proportions: x/z 0.12-0.48 y/z 0.10-0.42
--
-- The long axis is z, the nose towards +z (see destroyer.lua).
local hull = require "nurnie.hull"

-- The hull: a box tapering in width and height towards the nose.
local function body(ship, rng, d)
  local parts = ship:taper { name = "hull", size = { d.width, d.height, d.length }, at = { 0, d.height / 2, 0 },
                             scale = { rng:range(0.35, 0.6), rng:range(0.45, 0.75) }, steps = rng:int(3, 6),
                             anchor = rng:pick { "bottom", "centre" } }
  for _, p in ipairs(parts) do p:face("bottom"):tag("quiet") end
  return parts
end

-- A spine along the top, and the bridge on it, forward of the middle.
local function bridge(ship, rng, d, parts)
  local mid = parts[math.max(1, #parts // 2)]
  local spine = parts[1]:face("top"):stack { name = "spine", size = { d.width * rng:range(0.3, 0.45), d.height * rng:range(0.25, 0.45),
                                                                     d.length * rng:range(0.3, 0.5) },
                                             at = { 0, -d.length * rng:range(0.0, 0.08) } }
  spine:face("right"):tag("quiet")
  local top = mid:face("top")
  local bw = d.width * rng:range(0.35, 0.55)
  local b = top:stack { name = "bridge", size = { bw, d.height * rng:range(0.35, 0.6), d.length * rng:range(0.08, 0.14) },
                        at = { 0, 0 } }
  for _, f in ipairs { "front", "right", "left" } do b:face(f):tag("bridge") end
  if rng:chance(0.5) then
    b:face("top"):stack { name = "mast", size = { 3, d.height * rng:range(0.3, 0.6), 3 }, at = { 0, 0 } }
  end
end

-- Sponsons: a pair of long blocks on the flanks, each with its own engine.
local function sponsons(ship, rng, d, parts)
  local side = parts[1]:face("right")
  local sl = d.length * rng:range(0.3, 0.55)
  local sh, sw = d.height * rng:range(0.45, 0.8), d.width * rng:range(0.2, 0.35)
  local _, h = side:extent()
  local sp = side:stack { name = "sponson", size = { sw, sh, sl }, at = { (sh - h) / 2, (sl - d.length / #parts) / 2 } }
  sp:face("right"):tag("quiet")
  local nozzle = sp:face("back"):extrude(rng:range(3, 6), { name = "nozzle", inset = 1.5 })
  nozzle:face("back"):tag("engine")
end

-- The stern: a cluster of nozzles, in a row or two.
local function stern(ship, rng, d, parts)
  local back = parts[1]:face("back")
  local rows = rng:int(1, 2)
  local n = rng:pick { 2, 3, 3, 4 }
  local w, h = back:extent()
  back:inset { 1.5, 1.5 }:array(rows, function(row)
    row:array(n, function(slot)
      local nz = slot:extrude(rng:range(4, 9), { name = "nozzle", inset = 1 })
      nz:face("back"):tag("engine")
      return nz
    end, { along = "x", gap = 1.5 })
  end, { along = "y", gap = 1.5 })
end

return function(seed, rng)
  local ship = hull.new()
  local length = rng:range(110, 170)
  local d = { length = length, width = length * rng:range(0.18, 0.3), height = length * rng:range(0.1, 0.16) }
  local parts = body(ship, rng, d)
  bridge(ship, rng, d, parts)
  if rng:chance(0.75) then sponsons(ship, rng, d, parts) end
  stern(ship, rng, d, parts)
  return ship:frame()
end
