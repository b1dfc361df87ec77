-- core.util: what the rules of the core pack share. Not a rule.
local shape = require "nurnie.shape"

local util = {}

--- How far above its base anything a rule makes may reach, in units of the
--- parent's height: the tallest child top is base + GROWTH * height.
util.GROWTH = 1.6

--- The smallest side a rule with fine parts (grille, cap, subdivide) works on.
util.MIN_FINE = 0.6

--- Whether `s` may be rewritten at all: the right kind, not a block that
--- other shapes of a rule stand on (final), not deeper than max_depth.
function util.eligible(s, kind, max_depth)
  return s.kind == kind and not s.final and (s.depth or 0) <= max_depth
end

--- The highest top a child of `s` may have.
function util.ceiling(s) return s.base + util.GROWTH * s.height end

function util.clamp(x, lo, hi) return math.max(lo, math.min(hi, x)) end

--- The block of `s` itself as a child of `s` (optionally lower), marked
--- final: others stand on it, so no rule rewrites it from under them.
function util.block(s, height)
  return shape.child(s, s.kind, s.rect, s.base, height or s.height, { final = true, segments = s.segments })
end

--- Four walls of thickness t along the edges of r, from base up by height:
--- the two along the longer side run its full length, the two across it fit
--- between them, so nothing overlaps. Marked final (too thin to rewrite).
function util.walls(s, r, t, base, height)
  local w, d = shape.width(r), shape.depth_of(r)
  t = math.min(t, 0.3 * w, 0.3 * d)
  local out, rects = {}, nil
  if w >= d then
    rects = { { r[1], r[2], r[3], r[2] + t }, { r[1], r[4] - t, r[3], r[4] },
              { r[1], r[2] + t, r[1] + t, r[4] - t }, { r[3] - t, r[2] + t, r[3], r[4] - t } }
  else
    rects = { { r[1], r[2], r[1] + t, r[4] }, { r[3] - t, r[2], r[3], r[4] },
              { r[1] + t, r[2], r[3] - t, r[2] + t }, { r[1] + t, r[4] - t, r[3] - t, r[4] } }
  end
  for i, q in ipairs(rects) do out[i] = shape.child(s, "cuboid", q, base, height, { final = true }) end
  return out
end

return util
