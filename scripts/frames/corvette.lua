-- description: a corvette: a slim hull (needle, brick or hammerhead), a raised bridge, sponsons on pylons or fins, and a stern of engines
-- proportions: x/z 0.12-0.60 y/z 0.10-0.45
--
-- The long axis is z, the nose towards +z (see destroyer.lua).
local hull = require "nurnie.hull"

-- The hull, in one of three forms: a needle stepping down to a fine nose; a
-- brick, barely tapered; or a hammerhead, a narrow neck carrying a broad
-- forward block. Returns the steps from the stern forward.
local function body(ship, rng, d)
  local kind = rng:pick { "needle", "brick", "hammer" }
  local parts
  if kind == "hammer" then
    local neck = d.length * rng:range(0.62, 0.75)
    parts = ship:taper { name = "hull", size = { d.width * 0.7, d.height * 0.8, neck }, at = { 0, d.height * 0.4, -(d.length - neck) / 2 },
                         scale = { rng:range(0.5, 0.7), rng:range(0.7, 0.9) }, steps = rng:int(2, 4) }
    local head = parts[#parts]:face("front"):stack { name = "head", size = { d.width * rng:range(0.9, 1.2), d.height * rng:range(0.8, 1.1),
                                                                             d.length - neck }, at = { 0, 0 } }
    head:face("bottom"):tag("quiet")
    parts[#parts + 1] = head
  else
    local needle = kind == "needle"
    parts = ship:taper { name = "hull", size = { d.width, d.height, d.length }, at = { 0, d.height / 2, 0 },
                         scale = needle and { rng:range(0.2, 0.35), rng:range(0.3, 0.5) } or { rng:range(0.7, 0.9), rng:range(0.75, 0.95) },
                         steps = needle and rng:int(5, 8) or rng:int(2, 3), anchor = rng:pick { "bottom", "centre" } }
  end
  for _, p in ipairs(parts) do p:face("bottom"):tag("quiet") end
  return parts
end

-- A spine along the top, and the bridge on it, forward of the middle, with
-- a mast sometimes.
local function bridge(ship, rng, d, parts)
  local spine = parts[1]:face("top"):stack { name = "spine", size = { d.width * rng:range(0.3, 0.45), d.height * rng:range(0.25, 0.45),
                                                                     d.length * rng:range(0.3, 0.5) },
                                             at = { 0, -d.length * rng:range(0.0, 0.08) } }
  spine:face("right"):tag("quiet")
  local at = parts[math.max(1, (#parts + 1) // 2)]
  local bw = d.width * rng:range(0.35, 0.55)
  local b = at:face("top"):stack { name = "bridge", size = { bw, d.height * rng:range(0.35, 0.6), d.length * rng:range(0.08, 0.14) },
                                   at = { 0, 0 } }
  for _, f in ipairs { "front", "right", "left" } do b:face(f):tag("bridge") end
  if rng:chance(0.5) then
    b:face("top"):stack { name = "mast", size = { 3, d.height * rng:range(0.4, 0.8), 3 }, at = { 0, 0 } }
  end
end

-- Sponsons: long blocks held off the flanks on pylons, each with a nozzle;
-- or, instead, a pair of fins.
local function sponsons(ship, rng, d, parts)
  local side = parts[1]:face("right")
  local _, seg = side:extent()
  if rng:chance(0.3) then
    local fin = side:stack { name = "fin", size = { d.width * rng:range(0.4, 0.7), 2, seg * rng:range(0.6, 0.9) }, at = { 0, 0 } }
    fin:face("top"):tag("quiet")
    return
  end
  local gap = d.width * rng:range(0.1, 0.25)
  local pylon = side:stack { name = "pylon", size = { gap, d.height * 0.2, seg * 0.4 }, at = { 0, 0 } }
  local sl = d.length * rng:range(0.3, 0.5)
  local sh, sw = d.height * rng:range(0.5, 0.8), d.width * rng:range(0.25, 0.4)
  local sp = pylon:face("right"):stack { name = "sponson", size = { sw, sh, sl }, at = { 0, (sl - seg) / 2 * rng:range(0, 1) } }
  sp:face("right"):tag("quiet")
  local nozzle = sp:face("back"):extrude(rng:range(3, 6), { name = "nozzle", inset = 1.5 })
  nozzle:face("back"):tag("engine")
end

-- A keel fin under the hull, sometimes.
local function keel(ship, rng, d, parts)
  local k = parts[1]:face("bottom"):stack { name = "keel", size = { 3, d.height * rng:range(0.4, 0.8), d.length * rng:range(0.2, 0.35) },
                                            at = { 0, 0 } }
  k:tag("quiet")
end

-- The stern: a cluster of nozzles, in a row or two.
local function stern(ship, rng, d, parts)
  local back = parts[1]:face("back")
  local rows = rng:int(1, 2)
  local n = rng:pick { 2, 3, 3, 4 }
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
  local d = { length = length, width = length * rng:range(0.16, 0.28), height = length * rng:range(0.09, 0.15) }
  local parts = body(ship, rng, d)
  bridge(ship, rng, d, parts)
  if rng:chance(0.8) then sponsons(ship, rng, d, parts) end
  if rng:chance(0.4) then keel(ship, rng, d, parts) end
  stern(ship, rng, d, parts)
  return ship:frame()
end
