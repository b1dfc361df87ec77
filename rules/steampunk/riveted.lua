-- riveted: a boiler-plate box. The block stays; rows of rivet heads run
-- round the edge of its top, and often a cover plate lies in the middle,
-- open to the next pass.
local shape = require "nurnie.shape"
local util = require "steampunk.util"

local MAX_RIVETS = 14   -- per side

return {
  name = "riveted",
  kind = "cuboid",
  weight = 1.5,
  condition = function(s)
    return util.eligible(s, "cuboid", 3) and shape.short_side(s.rect) >= 0.5 and s.height >= 0.08
  end,
  apply = function(s, ctx, rng)
    local r, h = s.rect, s.height
    local short = shape.short_side(r)
    local top = s.base + h
    local d = util.clamp(short * rng:range(0.05, 0.07), 0.04, 0.12)   -- rivet head
    local rh = math.min(0.5 * d, 0.5 * h)
    local line = shape.inset(r, 1.2 * d)
    local out = { util.block(s) }
    local m = util.trim(s, ctx)
    local function row(u0, v0, u1, v1, skip_ends)
      local len = math.max(u1 - u0, v1 - v0)
      local n = util.clamp(math.floor(len / (3 * d) + 0.5), 1, MAX_RIVETS)
      for k = skip_ends and 1 or 0, skip_ends and n - 1 or n do
        local u, v = u0 + (u1 - u0) * k / n, v0 + (v1 - v0) * k / n
        out[#out + 1] = util.disc(s, u, v, d, top, rh, m, 6)
      end
    end
    row(line[1], line[2], line[3], line[2])
    row(line[1], line[4], line[3], line[4])
    row(line[1], line[2], line[1], line[4], true)
    row(line[3], line[2], line[3], line[4], true)
    if rng:chance(0.6) and short >= 0.9 then
      local cover = shape.inset(r, 2.4 * d + short * rng:range(0.04, 0.1))
      out[#out + 1] = shape.child(s, "cuboid", cover, top, math.min(h * rng:range(0.15, 0.35), 0.5 * (util.GROWTH - 1) * h))
    end
    return out
  end,
}
