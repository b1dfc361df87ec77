-- subdivide (paper §3.4, Figure 4): the top is split into sub-panels and
-- greebled again. The block stays; its top, set in a little, is cut by the
-- paper's own T-junction split (nurnie.split) and most of the sub-panels get
-- a low cuboid standing on the block. Those cuboids are one generation deeper
-- and open to every rule, so the runner's next pass details them at a smaller
-- scale: this is what gives detail at several scales.
local nurnie = require "nurnie"
local shape = require "nurnie.shape"
local util = require "core.util"

return {
  name = "subdivide",
  kind = "cuboid",
  weight = 1,
  condition = function(s)
    return util.eligible(s, "cuboid", 2) and shape.width(s.rect) >= util.MIN_FINE
       and shape.depth_of(s.rect) >= util.MIN_FINE and s.height >= 0.1
  end,
  apply = function(s, ctx, rng)
    local r, h = s.rect, s.height
    local short = shape.short_side(r)
    local top_r = shape.inset(r, short * rng:range(0.03, 0.06))
    local params = {
      split_scale = 0.6, split_aspect = 2.5, split_k = 0.3,
      splits = rng:int(3, 5),
      min_panel = math.max(0.15, short * 0.12),
    }
    local panels = nurnie.split(top_r, params, rng)
    local gap = math.max(0.02, short * 0.03)
    local room = (util.GROWTH - 1) * h
    local out = { util.block(s) }
    for _, p in ipairs(panels) do
      local q = shape.inset(p, gap * rng:range(1, 2.5))
      local ps = shape.short_side(q)
      -- Low slabs, a few taller blocks: heights from the panel's size, capped
      -- by the room the parent leaves.
      local tall = rng:chance(0.25)
      local ch = math.min(ps * (tall and rng:range(0.5, 1.0) or rng:range(0.2, 0.45)), room * rng:range(0.35, 1.0))
      if rng:chance(0.8) or #out == 1 then
        out[#out + 1] = shape.child(s, "cuboid", q, s.base + h, ch)
      end
    end
    return out
  end,
}
