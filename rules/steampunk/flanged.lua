-- flanged: a standpipe with a valve. The cylinder becomes a narrow pipe
-- between two bolted flanges (a ring of bolt heads on the lower one), with a
-- valve bonnet and a handwheel on top.
local shape = require "nurnie.shape"
local util = require "steampunk.util"

return {
  name = "flanged",
  kind = "cylinder",
  weight = 0.6,
  condition = function(s)
    return util.eligible(s, "cylinder", 2) and shape.aspect(s.rect) < 1.5
       and shape.short_side(s.rect) >= 0.3 and s.height >= 0.12
  end,
  apply = function(s, ctx, rng)
    local r, h = s.rect, s.height
    local short = shape.short_side(r)
    local cu, cv = shape.centre(r)
    local m = util.trim(s, ctx)
    local pipe = short * rng:range(0.28, 0.38)
    local fl = math.min(0.08 * h + 0.02 * short, 0.12 * h)
    local bolt = 0.09 * short
    local out = { util.disc(s, cu, cv, short * 0.7, s.base, fl, m, 16) }
    -- bolt heads on the lower flange, clear of the pipe
    local ring = 0.5 * (0.7 * short + pipe) / 2
    for k = 0, 5 do
      local a = 2 * math.pi * k / 6
      out[#out + 1] = util.disc(s, cu + ring * math.cos(a), cv + ring * math.sin(a), bolt, s.base + fl,
        math.min(0.5 * bolt, 0.1 * h), m, 6)
    end
    local z = s.base + fl
    local pipe_top = s.base + h * rng:range(0.7, 0.85)
    out[#out + 1] = util.disc(s, cu, cv, pipe, z, pipe_top - z, s.material, 10)
    out[#out + 1] = util.disc(s, cu, cv, short * 0.5, pipe_top, fl, m, 14)
    local bonnet = math.min(0.2 * h, (util.GROWTH - 1) * h * 0.5)
    out[#out + 1] = util.disc(s, cu, cv, pipe * 0.9, pipe_top + fl, bonnet, s.material, 10)
    out[#out + 1] = util.disc(s, cu, cv, short * 0.55, pipe_top + fl + bonnet, math.min(0.05 * h, 0.04 * short), m, 14)
    return out
  end,
}
