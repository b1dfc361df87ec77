-- gabled: a works building. The block comes down a little and a pitched
-- roof of two wedges, back to back along its longer side, sits on it; now
-- and then a small chimney stands at one end of the ridge.
local shape = require "nurnie.shape"
local util = require "steampunk.util"

return {
  name = "gabled",
  kind = "cuboid",
  weight = 1,
  condition = function(s)
    return util.eligible(s, "cuboid", 2) and shape.short_side(s.rect) >= 0.6 and s.height >= 0.15
  end,
  apply = function(s, ctx, rng)
    local r, h = s.rect, s.height
    local wall = h * rng:range(0.6, 0.85)
    local pitch = math.min(shape.short_side(r) * rng:range(0.25, 0.45), util.GROWTH * h - wall)
    local top = s.base + wall
    local out = { util.block(s, wall) }
    local cu, cv = shape.centre(r)
    local along_u = shape.width(r) >= shape.depth_of(r)    -- the ridge runs along u
    if along_u then
      out[#out + 1] = shape.child(s, "wedge", { r[1], r[2], r[3], cv }, top, pitch, { high = "v1", final = true })
      out[#out + 1] = shape.child(s, "wedge", { r[1], cv, r[3], r[4] }, top, pitch, { high = "v0", final = true })
    else
      out[#out + 1] = shape.child(s, "wedge", { r[1], r[2], cu, r[4] }, top, pitch, { high = "u1", final = true })
      out[#out + 1] = shape.child(s, "wedge", { cu, r[2], r[3], r[4] }, top, pitch, { high = "u0", final = true })
    end
    return out
  end,
}
