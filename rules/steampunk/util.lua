-- steampunk.util: what the rules of the steampunk pack share. Not a rule.
local shape = require "nurnie.shape"

local util = {}

--- How far above its base a rule's children may reach, in units of the
--- parent's height (a chimney may rise further: see steampunk.chimney).
util.GROWTH = 1.6

--- Whether `s` may be rewritten at all: the right kind, not final, not deeper
--- than max_depth.
function util.eligible(s, kind, max_depth)
  return s.kind == kind and not s.final and (s.depth or 0) <= max_depth
end

function util.clamp(x, lo, hi) return math.max(lo, math.min(hi, x)) end

--- The material of the brass trim (bands, flanges, rims, rivets): the style's
--- trim_material if it has one, else the parent's own.
function util.trim(s, ctx)
  local p = ctx and ctx.params
  local m = p and p.trim_material
  if m and m ~= "" then return m end
  return s.material
end

--- The block of `s` itself (optionally lower) as a final child.
function util.block(s, height)
  return shape.child(s, s.kind, s.rect, s.base, height or s.height, { final = true, segments = s.segments })
end

--- The square of side d centred on (u, v).
function util.around(u, v, d)
  return { u - d / 2, v - d / 2, u + d / 2, v + d / 2 }
end

--- A disc (a short cylinder) of diameter d on (u, v) from base up by height,
--- final, in material m.
function util.disc(s, u, v, d, base, height, m, segments)
  return shape.child(s, "cylinder", util.around(u, v, d), base, height,
    { final = true, material = m, segments = segments or 12 })
end

return util
