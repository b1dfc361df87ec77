-- rim (paper §3.4, Figure 4): a raised rim around a recessed top. The block
-- stays as it is and four thin walls rise along the edges of its top, so the
-- top reads as a tray; the walls stand clear above the old top (unlike the
-- grille's frame, which is flush with it). Often a low floor plate lies in
-- the tray, and it is open to rewriting: the next pass may fit it out.
local shape = require "nurnie.shape"
local util = require "core.util"

return {
  name = "rim",
  kind = "cuboid",
  weight = 1,
  condition = function(s)
    return util.eligible(s, "cuboid", 3) and shape.short_side(s.rect) >= 0.5 and s.height >= 0.1
  end,
  apply = function(s, ctx, rng)
    local r, h = s.rect, s.height
    local short = shape.short_side(r)
    local t = math.max(short * rng:range(0.05, 0.08), 0.03)
    local wall = math.min(short * rng:range(0.1, 0.2), (util.GROWTH - 1) * h)
    local top = s.base + h
    local out = { util.block(s) }
    -- Sometimes the rim is set in from the block's edge, leaving a ledge.
    local rr = r
    if rng:chance(0.35) then rr = shape.inset(r, short * rng:range(0.06, 0.1)) end
    for _, w in ipairs(util.walls(s, rr, t, top, wall)) do out[#out + 1] = w end
    if rng:chance(0.6) then
      local floor = shape.inset(rr, t + short * rng:range(0.04, 0.08))
      out[#out + 1] = shape.child(s, "cuboid", floor, top, wall * rng:range(0.2, 0.35))
    end
    return out
  end,
}
