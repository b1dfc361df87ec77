-- nurnie.symmetry: approximate symmetry (paper §2.1.3). On a mirror pair the
-- cells are shared and a share of the splits is mirrored (nn_split); every
-- later decision (a panel's nurnie, its rules, a pattern cell's model, a pipe
-- network, a connector) is copied from the primary side onto its twin with a
-- chance that grows with the size of what is decided, so that large
-- structures read as paired landmarks while small ones still vary.
--
--   chance = symmetric_nurnie ^ (1 + symmetric_size_bias * (1 - share))
--
-- where share (0..1) is the size of the thing against the largest it could
-- be (a panel's area over its cell's; 1 for a whole network). With
-- symmetric_nurnie at 1 every decision is mirrored, whatever the bias; at 0
-- none is; with the bias at 0 the size plays no part.

local symmetry = {}

--- The chance that a decision of this share (0..1) is mirrored.
function symmetry.chance(p, share)
  local s = p.symmetric_nurnie
  if s >= 1 then return 1 end
  if s <= 0 then return 0 end
  share = math.max(0, math.min(1, share or 1))
  return s ^ (1 + p.symmetric_size_bias * (1 - share))
end

--- Whether a decision of this share is mirrored, drawn from rng (the
--- caller's stream: one draw per decision on a pair, none without a partner).
function symmetry.mirrored(p, rng, share)
  local c = symmetry.chance(p, share)
  if c >= 1 then return true end
  if c <= 0 then return false end
  return rng:float() < c
end

return symmetry
