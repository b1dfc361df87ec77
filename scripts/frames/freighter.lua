-- description: a freighter: a long spine carrying container pods, tanks or a bulk hold, a command module forward, a drive aft (the bridge on it, on some)
-- proportions: x/z 0.09-0.30 y/z 0.08-0.28
--
-- The long axis is z, the nose towards +z (see destroyer.lua).
local hull = require "nurnie.hull"

-- The spine: a long girder of square section.
local function spine(ship, rng, d)
  local s = ship:box { name = "spine", size = { d.spine, d.spine, d.length }, at = { 0, 0, 0 } }
  s:face("bottom"):tag("quiet")
  return s
end

-- Cargo, in one of three kinds: rings of container pods along the spine
-- (beside it, often above and below); tanks, each a box crossed with a
-- taller, narrower one, a rounded section in steps; or one bulk hold around
-- the spine. The containers' flanks are quiet.
local function cargo(ship, rng, d, s)
  local kind = rng:pick { "pods", "pods", "tanks", "bulk" }
  local span = d.length * rng:range(0.5, 0.7)
  local centre = d.length * rng:range(-0.12, 0.05)
  if kind == "bulk" then
    local hold = ship:box { name = "hold", size = { d.spine * rng:range(3, 4.5), d.spine * rng:range(2.2, 3.5), span },
                            at = { 0, 0, centre } }
    hold:face("right"):tag("quiet")
    local ribs = rng:int(3, 6)
    hold:face("top"):array(ribs, function(slot)
      return slot:extrude(1.5, { name = "rib" })
    end, { along = "z", gap = span / ribs * 0.7 })
    return
  end
  local rings = rng:int(3, 7)
  local gap_share = rng:range(0.1, 0.3)
  local pod_l = span / (rings + gap_share * (rings - 1))
  local gap = pod_l * gap_share
  local z0 = centre - span / 2 + pod_l / 2
  local above, below = rng:chance(0.6), rng:chance(0.35)
  local pod_w, pod_h = d.spine * rng:range(1.2, 2.2), d.spine * rng:range(1.0, 2.0)
  for r = 1, rings do
    local z = z0 + (r - 1) * (pod_l + gap)
    if kind == "tanks" then
      local t = d.spine * rng:range(1.6, 2.4)
      local wide = s:face("right"):stack { name = "tank", size = { t, t * 0.6, pod_l }, at = { 0, z } }
      local c = wide:centre()
      ship:box { name = "tank", size = { t * 0.6, t, pod_l }, at = c }
      wide:face("right"):tag("quiet")
    else
      local side = s:face("right"):stack { name = "pod", size = { pod_w, pod_h, pod_l }, at = { 0, z } }
      side:face("right"):tag("quiet")
      if rng:chance(0.5) then
        side:face("right"):stack { name = "clamp", size = { 2, pod_h * 0.5, pod_l * 0.5 }, at = { 0, 0 } }
      end
      if above then
        s:face("top"):stack { name = "podtop", size = { d.spine * 0.9, pod_h * 0.8, pod_l }, at = { 0, z } }:tag("quiet")
      end
      if below then
        s:face("bottom"):stack { name = "podlow", size = { d.spine * 0.9, pod_h * 0.6, pod_l }, at = { 0, z } }
      end
    end
  end
end

-- The command module: a block on the nose, a bridge deck on top of it.
local function command(ship, rng, d, s, bridge_aft)
  local cl = d.length * rng:range(0.1, 0.18)
  local cw, ch = d.spine * rng:range(2, 3.2), d.spine * rng:range(1.5, 2.4)
  local c = s:face("front"):stack { name = "command", size = { cw, ch, cl }, at = { 0, (ch - d.spine) / 2 } }
  c:face("front"):tag("bridge")
  if bridge_aft then return end
  local b = c:face("top"):stack { name = "bridge", size = { cw * rng:range(0.5, 0.8), ch * rng:range(0.3, 0.5), cl * rng:range(0.4, 0.7) },
                                  at = { 0, cl * 0.1 } }
  for _, f in ipairs { "front", "right", "left" } do b:face(f):tag("bridge") end
end

-- The drive section: a wide block on the stern and a row of nozzles; on
-- some ships the bridge stands on it, as on a tanker.
local function drive(ship, rng, d, s, bridge_aft)
  local ew, eh = d.spine * rng:range(2.5, 4), d.spine * rng:range(1.5, 2.5)
  local e = s:face("back"):stack { name = "drive", size = { ew, eh, d.length * rng:range(0.08, 0.14) }, at = { 0, 0 } }
  local n = rng:pick { 2, 3, 4 }
  e:face("back"):inset { 1.5, 1.5 }:array(n, function(slot)
    local nz = slot:extrude(rng:range(5, 10), { name = "nozzle", inset = 1 })
    nz:face("back"):tag("engine")
    return nz
  end, { along = "x", gap = 2 })
  if bridge_aft then
    local tower = e:face("top"):stack { name = "tower", size = { ew * 0.4, eh * rng:range(0.6, 1.0), d.length * 0.05 }, at = { 0, 0 } }
    local b = tower:face("top"):stack { name = "bridge", size = { ew * rng:range(0.7, 0.95), eh * 0.35, d.length * 0.06 }, at = { 0, 0 } }
    for _, f in ipairs { "front", "right", "left" } do b:face(f):tag("bridge") end
  elseif rng:chance(0.6) then
    e:face("top"):stack { name = "radiator", size = { 2, eh * rng:range(0.6, 1.2), d.length * 0.06 }, at = { ew * 0.3, 0 } }
  end
end

return function(seed, rng)
  local ship = hull.new()
  local length = rng:range(220, 340)
  local d = { length = length, spine = length * rng:range(0.04, 0.06) }
  local s = spine(ship, rng, d)
  cargo(ship, rng, d, s)
  local aft = rng:chance(0.3)
  command(ship, rng, d, s, aft)
  drive(ship, rng, d, s, aft)
  return ship:frame()
end
