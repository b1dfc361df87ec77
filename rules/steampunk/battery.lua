-- battery: a row of boilers. A cylinder stretched along a long footprint
-- (an elliptic drum) becomes a row of round drums of about its height, side
-- by side on a common bed; each drum is open to the next pass (bands, a
-- chimney, a standpipe), so a row reads as a plant, not a blob.
local shape = require "nurnie.shape"
local util = require "steampunk.util"

local MAX_DRUMS = 6

return {
  name = "battery",
  kind = "cylinder",
  weight = 3,
  condition = function(s)
    return util.eligible(s, "cylinder", 2) and shape.aspect(s.rect) >= 1.5 and shape.short_side(s.rect) >= 0.3
       and s.height >= 0.12
  end,
  apply = function(s, ctx, rng)
    local r, h = s.rect, s.height
    local short, long = shape.short_side(r), shape.long_side(r)
    local n = util.clamp(math.floor(long / short + 0.5), 2, MAX_DRUMS)
    local bed = math.min(0.12 * h, 0.08 * short)
    local out = { shape.child(s, "cuboid", r, s.base, bed, { final = true }) }
    local drum_h = (h - bed) * rng:range(0.85, 1.0)
    for _, cell in ipairs(shape.row(r, n, rng:range(0.08, 0.2))) do
      local q = shape.square(cell)
      q = shape.inset(q, 0.04 * shape.short_side(q))
      out[#out + 1] = shape.child(s, "cylinder", q, s.base + bed, drum_h, { segments = s.segments })
    end
    return out
  end,
}
