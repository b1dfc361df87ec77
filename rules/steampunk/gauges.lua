-- gauges: an instrument housing. The block stays and one to three round
-- pressure gauges stand on its top in a row: a bezel, the dial set on it and
-- a needle across the dial.
local shape = require "nurnie.shape"
local util = require "steampunk.util"

return {
  name = "gauges",
  kind = "cuboid",
  weight = 0.8,
  condition = function(s)
    return util.eligible(s, "cuboid", 2) and shape.short_side(s.rect) >= 0.4 and s.height >= 0.1
  end,
  apply = function(s, ctx, rng)
    local r, h = s.rect, s.height
    local short, long = shape.short_side(r), shape.long_side(r)
    local top = s.base + h
    local n = util.clamp(math.floor(long / short + 0.5), 1, 3)
    local room = (util.GROWTH - 1) * h
    local out = { util.block(s) }
    local m = util.trim(s, ctx)
    for _, cell in ipairs(shape.row(shape.inset(r, short * 0.1), n, 0.15)) do
      local cu, cv = shape.centre(cell)
      local d = shape.short_side(cell) * rng:range(0.7, 0.9)
      local bh = math.min(d * 0.12, 0.5 * room)
      out[#out + 1] = util.disc(s, cu, cv, d, top, bh, m, 16)
      out[#out + 1] = util.disc(s, cu, cv, 0.8 * d, top + bh, math.min(d * 0.03, 0.25 * room), s.material, 16)
      local needle = { cu - 0.04 * d, cv - 0.32 * d, cu + 0.04 * d, cv + 0.02 * d }
      if rng:chance(0.5) then needle = { cu - 0.32 * d, cv - 0.04 * d, cu + 0.02 * d, cv + 0.04 * d } end
      out[#out + 1] = shape.child(s, "cuboid", needle, top + bh + math.min(d * 0.03, 0.25 * room),
        math.min(d * 0.02, 0.2 * room), { final = true })
    end
    return out
  end,
}
