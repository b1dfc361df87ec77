-- fins: a cuboid becomes a lower block carrying a row of thin fins.
local shape = require "nurnie.shape"
return {
  name = "fins",
  kind = "cuboid",
  weight = 2,
  condition = function(s) return not s.final and shape.long_side(s.rect) >= 1 and shape.short_side(s.rect) >= 0.4 end,
  apply = function(s, ctx, rng)
    local low = s.height * rng:range(0.4, 0.6)
    local out = { shape.child(s, "cuboid", s.rect, s.base, low, { final = true }) }
    local n = math.max(2, math.floor(shape.long_side(s.rect) / 0.35))
    for _, r in ipairs(shape.row(shape.inset(s.rect, 0.08), n, 0.5)) do
      out[#out + 1] = shape.child(s, "cuboid", r, s.base + low, s.height * rng:range(0.3, 0.6), { final = true })
    end
    return out
  end,
}
