-- row (paper §3.4, Figure 4): the cuboid is replaced by a row of smaller,
-- related blocks along its longer side, with small gaps between them, their
-- heights varied around the parent's (sometimes in a mirrored profile, which
-- reads as designed). Each block may be rewritten again.
local shape = require "nurnie.shape"
local util = require "core.util"

local MIN_PITCH = 0.25   -- no block narrower than about this along the row
local MAX_BLOCKS = 7

return {
  name = "row",
  kind = "cuboid",
  weight = 1,
  condition = function(s)
    return util.eligible(s, "cuboid", 2) and shape.long_side(s.rect) >= 0.9
       and shape.short_side(s.rect) >= 0.25 and s.height >= 0.1
  end,
  apply = function(s, ctx, rng)
    local r, h = s.rect, s.height
    local long, short = shape.long_side(r), shape.short_side(r)
    local n = math.floor(long / short * rng:range(2.0, 3.0) + 0.5)
    n = util.clamp(n, 2, math.min(MAX_BLOCKS, math.floor(long / MIN_PITCH)))
    local rects = shape.row(r, n, rng:range(0.08, 0.18))
    local heights = {}
    for i = 1, n do heights[i] = h * rng:range(0.65, 1.35) end
    if rng:chance(0.4) then
      for i = 1, n // 2 do heights[n + 1 - i] = heights[i] end
    end
    local across = shape.width(r) >= shape.depth_of(r)  -- the row runs along u
    local out = {}
    for i, q in ipairs(rects) do
      -- A little give across the row, so the blocks do not merge into one slab.
      local d = short * rng:range(0, 0.08)
      if across then q = { q[1], q[2] + d, q[3], q[4] - d } else q = { q[1] + d, q[2], q[3] - d, q[4] } end
      out[i] = shape.child(s, "cuboid", q, s.base, heights[i])
    end
    return out
  end,
}
