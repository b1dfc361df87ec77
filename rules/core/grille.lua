-- grille (paper §3.4, Figure 4): an inset top with a grille. The block comes
-- down a little, a frame around its edge keeps the old top, so the middle is
-- a recessed well; thin slats run across the well, their tops a little below
-- the frame's.
local shape = require "nurnie.shape"
local util = require "core.util"

local SLAT_PITCH = { 0.12, 0.22 }   -- slat spacing, in frame units
local MAX_SLATS = 16

return {
  name = "grille",
  kind = "cuboid",
  weight = 1,
  condition = function(s)
    return util.eligible(s, "cuboid", 3) and shape.width(s.rect) >= util.MIN_FINE
       and shape.depth_of(s.rect) >= util.MIN_FINE and s.height >= 0.15
  end,
  apply = function(s, ctx, rng)
    local r, h = s.rect, s.height
    local short = shape.short_side(r)
    local recess = util.clamp(short * rng:range(0.12, 0.2), 0.25 * h, 0.5 * h)
    local low = h - recess
    local frame = short * rng:range(0.08, 0.13)
    local top = s.base + low

    local out = { util.block(s, low) }
    for _, w in ipairs(util.walls(s, r, frame, top, recess)) do out[#out + 1] = w end

    -- The well, and slats across it: spaced along its longer side (or, on a
    -- squarish well, along either side), spanning the other.
    local well = shape.inset(r, frame)
    local ww, wd = shape.width(well), shape.depth_of(well)
    local along_u = ww >= wd
    if math.max(ww, wd) < 1.3 * math.min(ww, wd) then along_u = rng:chance(0.5) end
    local len = along_u and ww or wd
    local n = util.clamp(math.floor(len / rng:range(SLAT_PITCH[1], SLAT_PITCH[2]) + 0.5), 3, MAX_SLATS)
    local pitch = len / n
    local slat = pitch * rng:range(0.35, 0.5)
    local slat_h = recess * rng:range(0.6, 0.85)
    -- Slats are centred in their pitch, so the end gaps are half the inner ones.
    for i = 0, n - 1 do
      local c = (i + 0.5) * pitch
      local q
      if along_u then q = { well[1] + c - slat / 2, well[2], well[1] + c + slat / 2, well[4] }
      else q = { well[1], well[2] + c - slat / 2, well[3], well[2] + c + slat / 2 } end
      out[#out + 1] = shape.child(s, "cuboid", q, top, slat_h, { final = true })
    end
    return out
  end,
}
