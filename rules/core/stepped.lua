-- stepped (paper §3.4, Figure 4): a tiered block. The cuboid becomes 2-3
-- stacked cuboids, each inset from the one below; now and then a step sits
-- against one edge instead of in the middle. The lower tiers carry the upper
-- ones and are final; the top tier may be rewritten again.
local shape = require "nurnie.shape"
local util = require "core.util"

local MIN_TIER = 0.15   -- no tier narrower than this

return {
  name = "stepped",
  kind = "cuboid",
  weight = 1,
  condition = function(s)
    return util.eligible(s, "cuboid", 3) and shape.short_side(s.rect) >= 0.5 and s.height >= 0.1
  end,
  apply = function(s, ctx, rng)
    local short = shape.short_side(s.rect)
    local n = short >= 0.9 and rng:int(2, 3) or 2
    local total = s.height * rng:range(1.0, 1.4)
    -- The bottom tier takes about half the height, the others share the rest.
    local heights = { total * rng:range(0.45, 0.6) }
    local weights, sum = {}, 0
    for i = 2, n do weights[i] = rng:range(0.7, 1.3); sum = sum + weights[i] end
    for i = 2, n do heights[i] = (total - heights[1]) * weights[i] / sum end

    local out = { util.block(s, heights[1]) }
    local r, base = s.rect, s.base + heights[1]
    for i = 2, n do
      local d = short * rng:range(0.1, 0.17)
      local q
      if rng:chance(0.3) then
        -- Off-centre: flush with one side, twice the inset on the opposite one.
        local side = rng:pick(shape.SIDES)
        local du0, dv0, du1, dv1 = d, d, d, d
        if side == "u0" then du0, du1 = 0, 2 * d
        elseif side == "u1" then du0, du1 = 2 * d, 0
        elseif side == "v0" then dv0, dv1 = 0, 2 * d
        else dv0, dv1 = 2 * d, 0 end
        q = { r[1] + du0, r[2] + dv0, r[3] - du1, r[4] - dv1 }
      else
        q = { r[1] + d, r[2] + d, r[3] - d, r[4] - d }
      end
      if shape.short_side(q) < MIN_TIER or q[1] >= q[3] or q[2] >= q[4] then break end
      local last = i == n
      out[#out + 1] = shape.child(s, "cuboid", q, base, heights[i], { final = not last or nil })
      r, base = q, base + heights[i]
    end
    -- If the tiers ran out of room early, the one on top is open to rewriting.
    -- (The second tier always fits: the condition's 0.5 minus twice 17%.)
    out[#out].final = nil
    return out
  end,
}
