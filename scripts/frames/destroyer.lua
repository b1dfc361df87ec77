-- description: a destroyer: a stepped wedge with a superstructure, a bridge tower and an engine block
-- proportions: x/z 0.25-0.70 y/z 0.15-0.38
--
-- The long axis is z, the nose towards +z; "proportions" bound the bounding
-- box's width (x) and height (y) as fractions of its length (z), for every
-- seed (tests/core/check_framescript.c reads them).
local hull = require "nurnie.hull"

-- The hull, in one of three silhouettes: a wedge narrowing to the nose; a
-- blunt wedge; or a dagger, a broad wedge with a long narrow prow.
local function hull_body(ship, rng, d)
  local kind = rng:pick { "wedge", "wedge", "blunt", "dagger" }
  local body
  if kind == "dagger" then
    local main = d.length * rng:range(0.55, 0.7)
    body = ship:wedge { name = "hull", size = { d.width, d.height, main }, at = { 0, d.height / 2, -(d.length - main) / 2 },
                        scale = { rng:range(0.3, 0.45), 1 }, steps = d.steps }
    local prow = body[#body]:face("front"):stack { name = "prow", size = { d.width * rng:range(0.1, 0.16),
                                                                          d.height * rng:range(0.6, 0.9), d.length - main },
                                                   at = { 0, 0 } }
    prow:face("bottom"):tag("quiet")
  else
    body = ship:wedge { name = "hull", size = { d.width, d.height, d.length }, at = { 0, d.height / 2, 0 },
                        scale = { kind == "blunt" and rng:range(0.3, 0.5) or rng:range(0.1, 0.18), 1 }, steps = d.steps }
  end
  -- calm flanks on some ships, so that the busy decks above them read
  local calm = rng:chance(0.5)
  for _, seg in ipairs(body) do
    seg:face("bottom"):tag("quiet")
    if calm then seg:face("right"):tag("quiet") end
  end
  return body
end

-- On top of the hull: a shorter wedge deck on its rear, or a ridge down the
-- centre stepping down to the nose, or both.
local function upper_deck(ship, rng, d, body)
  local kind = rng:pick { "deck", "deck", "ridge", "both" }
  local deck
  if kind ~= "ridge" then
    local deck_len = d.length * rng:range(0.45, 0.65)
    local h = d.height * rng:range(0.5, 0.8)
    deck = ship:wedge { name = "deck", size = { d.width * rng:range(0.55, 0.7), h, deck_len },
                        at = { 0, d.height + h / 2, -d.length / 2 + deck_len / 2 },
                        scale = { rng:range(0.2, 0.35), 1 }, steps = math.max(2, d.steps - rng:int(1, 3)) }
  end
  if kind ~= "deck" then
    local rl = d.length * rng:range(0.6, 0.85)
    local ridge = ship:taper { name = "ridge", size = { d.width * rng:range(0.1, 0.16), d.height * rng:range(0.5, 0.9), rl },
                               at = { 0, d.height + d.height * 0.35, -d.length / 2 + rl / 2 },
                               scale = { 0.6, 0.3 }, steps = rng:int(3, 5) }
    ridge[1]:face("right"):tag("quiet")
    deck = deck or ridge
  end
  return deck
end

-- Flanges: a pair of thin fins out from the stern's flanks.
local function flanges(ship, rng, d, body)
  local side = body[1]:face("right")
  local _, len = side:extent()
  local fin = side:stack { name = "flange", size = { d.width * rng:range(0.12, 0.25), d.height * 0.25, len * rng:range(0.6, 0.9) },
                           at = { 0, 0 } }
  fin:face("top"):tag("quiet")
end

-- Tiers of superstructure on the deck's rear, each narrower, then the bridge
-- tower and its bar across the top, windows all round.
local function superstructure(ship, rng, d, deck)
  local base = deck[1]
  local top = base:face("top")
  local w, l = top:extent()
  local tiers = rng:int(1, 3)
  local part, tw, tl = base, w * rng:range(0.45, 0.6), l * rng:range(0.6, 0.9)
  for t = 1, tiers do
    local th = d.height * rng:range(0.35, 0.6)
    part = part:face("top"):stack { name = "tier", size = { tw, th, tl }, at = { 0, 0 } }
    part:face("right"):tag("quiet")
    tw, tl = tw * rng:range(0.65, 0.8), tl * rng:range(0.6, 0.8)
  end
  local tower_h = d.height * rng:range(0.8, 1.5)
  local tower_w = math.max(6, tw * rng:range(0.35, 0.55))
  -- one tower on the centre line, or (when there is room) a pair
  local twin = tw > tower_w * 3 and rng:chance(0.3)
  local tower = part:face("top"):stack { name = "tower", size = { tower_w, tower_h, math.max(6, tl * 0.45) },
                                          at = { twin and tw / 2 - tower_w or 0, -tl * 0.1 } }
  local bar_w = tower_w * rng:range(2.2, 3.5)
  if twin then bar_w = math.min(bar_w, 2 * (tw / 2 - tower_w) - 1) end -- each bar on its own side
  local bar = tower:face("top"):stack { name = "bridge", size = { bar_w, rng:range(5, 8), math.max(6, tl * 0.4) },
                                        at = { 0, 0 } }
  for _, f in ipairs { "front", "right", "left", "back" } do bar:face(f):tag("bridge") end
  tower:face("front"):tag("bridge")
  -- sensor domes: a pair of small blocks either side of the bar
  if not twin and rng:chance(0.7) then
    bar:face("top"):stack { name = "dome", size = { 5, 4, 5 }, at = { bar_w / 2 - 4, 0 } }
  end
end

-- The engine block across the stern, with a row of nozzles (their backs
-- tagged engine) and often a second, smaller row.
local function engines(ship, rng, d, body)
  local stern = body[1]:face("back")
  local bw, bh = d.width * rng:range(0.55, 0.8), d.height * rng:range(1.1, 1.6)
  local block = stern:stack { name = "engines", size = { bw, bh, d.length * rng:range(0.08, 0.14) },
                              at = { 0, bh / 2 - d.height / 2 } }
  block:face("right"):tag("quiet")
  local n = rng:pick { 3, 3, 4, 5, 5, 7 }
  block:face("back"):inset { 2, 2 }:array(n, function(slot)
    local nozzle = slot:extrude(rng:range(4, 8), { name = "nozzle", inset = 1 })
    nozzle:face("back"):tag("engine")
    return nozzle
  end, { along = "x", gap = 2 })
end

-- Turrets: pairs of small blocks along the hull's exposed steps, each with a
-- barrel block pointing forward.
local function turrets(ship, rng, d, body)
  local size = d.height * rng:range(0.35, 0.55)
  for k = 2, #body - 1, rng:int(1, 2) do
    local top = body[k]:face("top")
    local w = top:extent()
    local off = w / 2 - size * rng:range(0.8, 1.4)
    if off > size then
      local t = top:stack { name = "turret", size = { size, size * 0.6, size }, at = { off, 0 } }
      t:face("front"):stack { name = "barrel", size = { size * 0.3, size * 0.25, size * 0.8 }, at = { 0, 0 } }
    end
  end
end

-- A hangar bay under the hull: a recessed-looking block across the belly.
local function hangar(ship, rng, d, body)
  local seg = body[math.min(#body, 2)]
  local w = seg:face("bottom"):extent()
  local h = seg:face("bottom"):stack { name = "hangar", size = { w * rng:range(0.4, 0.6), d.height * 0.3,
                                                                  d.length / d.steps * 0.8 }, at = { 0, 0 } }
  h:face("bottom"):tag("hangar")
  h:face("front"):tag("quiet")
end

-- A keel under the hull: quiet plating the busy decks stand out against.
local function keel(ship, rng, d)
  local kl = d.length * rng:range(0.4, 0.7)
  local kh = d.height * rng:range(0.25, 0.5)
  ship:box { name = "keel", size = { d.width * rng:range(0.15, 0.3), kh, kl },
             at = { 0, -kh / 2, -d.length / 2 + kl / 2 + d.length * 0.05 }, tags = { "quiet" } }
end

return function(seed, rng)
  local ship = hull.new()
  local length = rng:range(220, 320)
  local d = { length = length, width = length * rng:range(0.34, 0.5), height = length * rng:range(0.05, 0.08),
              steps = rng:int(5, 9) }
  local body = hull_body(ship, rng, d)
  local deck = upper_deck(ship, rng, d, body)
  if rng:chance(0.35) then flanges(ship, rng, d, body) end
  superstructure(ship, rng, d, deck)
  engines(ship, rng, d, body)
  if rng:chance(0.7) then turrets(ship, rng, d, body) end
  if rng:chance(0.6) then keel(ship, rng, d) elseif rng:chance(0.7) then hangar(ship, rng, d, body) end
  return ship:frame()
end
