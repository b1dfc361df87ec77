-- tiered (paper §3.4, Figure 5): a cylinder becomes a stack of 3-5 discs of
-- alternating radii, wide and narrow, the wide ones tapering a little as the
-- stack rises; together they are exactly as tall as the cylinder was. The
-- discs are final: a stack of stacks reads as noise.
local shape = require "nurnie.shape"
local util = require "core.util"

local MIN_DISC = 0.06   -- no disc thinner than this

return {
  name = "tiered",
  kind = "cylinder",
  weight = 1,
  condition = function(s)
    return util.eligible(s, "cylinder", 3) and shape.short_side(s.rect) >= 0.4 and s.height >= 3 * MIN_DISC
  end,
  apply = function(s, ctx, rng)
    local h = s.height
    local n = math.max(3, math.min(rng:int(3, 5), math.floor(h / MIN_DISC + 1e-9)))
    local narrow = rng:range(0.55, 0.78)
    local taper = rng:range(0, 0.06)
    local wide_first = rng:chance(0.75)
    -- Narrow discs are the taller ones (a collar between flanges).
    local weights, sum = {}, 0
    for i = 1, n do
      local wide = (i % 2 == 1) == wide_first
      weights[i] = wide and rng:range(0.5, 1.0) or rng:range(1.0, 1.8)
      sum = sum + weights[i]
    end
    local cu, cv = shape.centre(s.rect)
    local hw, hd = 0.5 * shape.width(s.rect), 0.5 * shape.depth_of(s.rect)
    local out, base = {}, s.base
    for i = 1, n do
      local wide = (i % 2 == 1) == wide_first
      local f = wide and (1 - taper * (i - 1)) or narrow * (1 - 0.5 * taper * (i - 1))
      local q = { cu - f * hw, cv - f * hd, cu + f * hw, cv + f * hd }
      local dh = (i == n) and (s.base + h - base) or h * weights[i] / sum
      out[i] = shape.child(s, "cylinder", q, base, dh, { segments = s.segments, final = true })
      base = base + dh
    end
    return out
  end,
}
