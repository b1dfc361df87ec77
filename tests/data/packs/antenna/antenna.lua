-- antenna: a mast on a round foot, carrying a dish with its feed, drawn from
-- the engine's primitives. A kind of shape: fill places it where a style's
-- fill_primitives names it, and rules may make it (antenna.rooftop does).
local shape = require "nurnie.shape"

-- Everything in the nurnie's material; with none chosen (nurnie_material ""),
-- in the kind's own name, as the engine's primitives are in theirs.
local function emit(mesh, s, base, height)
  local r, m = s.rect, s.material or "antenna"
  local d = shape.short_side(r)
  local top = base + 0.8 * height
  mesh:cylinder(shape.centred(r, 0.6 * d, 0.6 * d), 0.08 * height, { base = base, segments = 10, material = m })
  mesh:cylinder(shape.centred(r, 0.12 * d, 0.12 * d), 0.8 * height, { base = base, segments = 6, material = m })
  mesh:cylinder(shape.centred(r, 0.95 * d, 0.95 * d), 0.06 * height, { base = top, segments = 16, material = m })
  mesh:cone(shape.centred(r, 0.2 * d, 0.2 * d), 0.14 * height, { base = top + 0.06 * height, segments = 8, material = m })
end

return {
  name = "antenna",
  emit = emit,
  shape = true,                  -- drawn from its rect, base, height and material alone
  fill = true,                   -- fill_primitives = "antenna"
  material = "nurnie_material",  -- painted as the other primitives are
}
