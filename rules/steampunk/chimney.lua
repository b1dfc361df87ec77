-- chimney: a stack. The cylinder becomes a square plinth with a tall narrow
-- stack on it, banded once or twice, and a wider crown at the top. A stack
-- may rise to three times the cylinder's height (but no more than twice its
-- width): chimneys are what the steampunk skyline is made of.
local shape = require "nurnie.shape"
local util = require "steampunk.util"

local RISE = 3.0   -- the tallest top, in units of the parent's height

return {
  name = "chimney",
  kind = "cylinder",
  weight = 0.7,
  condition = function(s)
    return util.eligible(s, "cylinder", 1) and shape.aspect(s.rect) < 1.5
       and shape.short_side(s.rect) >= 0.4 and s.height >= 0.1
  end,
  apply = function(s, ctx, rng)
    local r, h = s.rect, s.height
    local short = shape.short_side(r)
    local cu, cv = shape.centre(r)
    local m = util.trim(s, ctx)
    local plinth = math.min(0.25 * h, 0.2 * short)
    local total = math.min(RISE * h, 2 * short) * rng:range(0.8, 1.0)
    total = math.max(total, 1.2 * plinth + 0.05)
    local stack_d = short * rng:range(0.35, 0.5)
    local crown = math.min(0.08 * total, 0.15 * short)
    local out = { shape.child(s, "cuboid", util.around(cu, cv, short * 0.8), s.base, plinth, { final = true }) }
    local z, top = s.base + plinth, s.base + total - crown
    local bands = rng:int(1, 2)
    local band = 0.04 * (top - z)
    for k = 1, bands do
      local at = z + (top - z) * k / (bands + 1)
      out[#out + 1] = util.disc(s, cu, cv, stack_d, z, at - z, s.material, 14)
      out[#out + 1] = util.disc(s, cu, cv, stack_d * 1.12, at, band, m, 14)
      z = at + band
    end
    out[#out + 1] = util.disc(s, cu, cv, stack_d, z, top - z, s.material, 14)
    out[#out + 1] = util.disc(s, cu, cv, stack_d * 1.35, top, crown, m, 14)
    return out
  end,
}
