-- A ducted fan: a square housing with a bolted duct ring, a cross stator,
-- seven pitched blades on a hub with a spinner. The housing's corners are clear.
local K = require "kitlib.shapes"

return {
  name = "fan_ducted",
  tags = { "fan", "vent" },
  tops = {
    { rect = { 0.03, 0.03, 0.18, 0.18 }, height = 0.14 },
    { rect = { 0.82, 0.03, 0.97, 0.18 }, height = 0.14 },
    { rect = { 0.03, 0.82, 0.18, 0.97 }, height = 0.14 },
    { rect = { 0.82, 0.82, 0.97, 0.97 }, height = 0.14 },
  },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.14, 0.03)
    K.annulus(mesh, 0.5, 0.5, 0.44, 0.39, 0.14, 0.32, 32)
    K.bolt_ring(mesh, 0.5, 0.5, 0.415, 12, 0.025, 0.32, 0.015)
    K.box(mesh, 0.1, 0.485, 0.9, 0.515, 0.14, 0.17)
    K.box(mesh, 0.485, 0.1, 0.515, 0.9, 0.14, 0.17)
    mesh:cylinder({ 0.42, 0.42, 0.58, 0.58 }, 0.12, { base = 0.14, segments = 16 })
    K.dome(mesh, { 0.44, 0.44, 0.56, 0.56 }, 0.26, 0.04, 12, 2)
    for k = 0, 6 do
      K.blade(mesh, 0.5, 0.5, 2 * math.pi * k / 7 + 0.2, 0.06, 0.375, 0.09, 0.22, 0.05, 0.016)
    end
  end,
}
