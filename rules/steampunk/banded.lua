-- banded: a boiler drum. The cylinder stays, narrowed a little, with raised
-- bands round it at even spacing and a low conical cap on top.
local shape = require "nurnie.shape"
local util = require "steampunk.util"

return {
  name = "banded",
  kind = "cylinder",
  weight = 1.2,
  condition = function(s)
    return util.eligible(s, "cylinder", 2) and shape.aspect(s.rect) < 1.5
       and shape.short_side(s.rect) >= 0.4 and s.height >= 0.2
  end,
  apply = function(s, ctx, rng)
    local r, h = s.rect, s.height
    local seg = s.segments or 20
    local body = shape.inset(r, 0.06 * shape.short_side(r))
    local m = util.trim(s, ctx)
    local n = util.clamp(math.floor(h / (0.5 * shape.short_side(r)) + 0.5), 1, 5)
    local band = math.min(0.06 * h, 0.3 * h / n)
    -- The body in slices with a band between each two: a band is a slice of
    -- its own, a little wider, so nothing shares volume.
    local out, z = {}, s.base
    for k = 1, n do
      local at = s.base + h * k / (n + 1) - band / 2
      out[#out + 1] = shape.child(s, "cylinder", body, z, at - z, { final = true, segments = seg })
      out[#out + 1] = shape.child(s, "cylinder", r, at, band, { final = true, segments = seg, material = m })
      z = at + band
    end
    out[#out + 1] = shape.child(s, "cylinder", body, z, s.base + h - z, { final = true, segments = seg })
    local cap = math.min(shape.short_side(r) * rng:range(0.12, 0.22), 0.3 * h)
    out[#out + 1] = shape.child(s, "cone", body, s.base + h, cap, { segments = seg, final = true })
    return out
  end,
}
