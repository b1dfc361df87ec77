-- cap (paper §3.4, Figure 4): a cap of small cylinders or vents. The block
-- stays and a grid of small cylinders (or, now and then, small boxy vents)
-- stands on its top, set in from the edge; a few cells may stay empty.
local shape = require "nurnie.shape"
local util = require "core.util"

local MAX_CELLS = 6   -- per side

return {
  name = "cap",
  kind = "cuboid",
  weight = 1,
  condition = function(s)
    return util.eligible(s, "cuboid", 3) and shape.width(s.rect) >= util.MIN_FINE
       and shape.depth_of(s.rect) >= util.MIN_FINE and s.height >= 0.1
  end,
  apply = function(s, ctx, rng)
    local r, h = s.rect, s.height
    local short = shape.short_side(r)
    local top = s.base + h
    local area = shape.inset(r, short * rng:range(0.08, 0.14))
    local aw, ad = shape.width(area), shape.depth_of(area)
    -- Cells roughly square: k across the shorter side, as many as fit along the other.
    local k = rng:int(short < 1.2 and 1 or 2, short < 2.5 and 2 or 4)
    local cell = math.min(aw, ad) / k
    local nu = util.clamp(math.floor(aw / cell + 0.5), 1, MAX_CELLS)
    local nv = util.clamp(math.floor(ad / cell + 0.5), 1, MAX_CELLS)
    local cells = shape.grid(area, nu, nv, rng:range(0.1, 0.25))
    local vents = rng:chance(0.3)
    local room = (util.GROWTH - 1) * h
    local size = rng:range(0.3, 0.6)        -- item height over its width
    local skip = (#cells > 3) and rng:range(0, 0.2) or 0

    local out = { util.block(s) }
    for _, c in ipairs(cells) do
      if not rng:chance(skip) or #out == 1 then
        if vents then
          local q = shape.inset(c, shape.short_side(c) * 0.1)
          local vh = math.min(shape.short_side(q) * size * 0.6, room)
          out[#out + 1] = shape.child(s, "cuboid", q, top, vh)
        else
          local q = shape.square(c)
          local ch = math.min(shape.short_side(q) * size, room)
          out[#out + 1] = shape.child(s, "cylinder", q, top, ch, { segments = 12 })
        end
      end
    end
    return out
  end,
}
