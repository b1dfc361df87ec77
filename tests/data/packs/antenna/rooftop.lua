-- rooftop: a cuboid becomes a lower block with an antenna on it — a rule
-- that makes a kind the pack itself registers.
local shape = require "nurnie.shape"

return {
  name = "rooftop",
  kind = "cuboid",
  weight = 2,
  condition = function(s) return not s.final and s.depth == 0 and shape.short_side(s.rect) >= 0.6 end,
  apply = function(s, ctx, rng)
    local low = s.height * rng:range(0.4, 0.7)
    local spot = shape.square(shape.inset(s.rect, 0.1))
    return {
      shape.child(s, "cuboid", s.rect, s.base, low, { final = true }),
      shape.child(s, "antenna", spot, s.base + low, shape.short_side(spot) * rng:range(1.2, 2)),
    }
  end,
}
