-- A fan in an octagonal housing behind a guard: crossed bars and a ring
-- resting on the duct rim; service boxes on two flanks.
local K = require "kitlib.shapes"

return {
  name = "fan_guarded",
  tags = { "fan", "machinery" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    K.oct_box(mesh, { 0.03, 0.03, 0.97, 0.97 }, 0.22, 0.26, 0.04, 0.06)
    K.annulus(mesh, 0.5, 0.5, 0.4, 0.35, 0.28, 0.38, 28)
    mesh:cylinder({ 0.44, 0.44, 0.56, 0.56 }, 0.08, { base = 0.28, segments = 12 })
    for k = 0, 5 do
      K.blade(mesh, 0.5, 0.5, 2 * math.pi * k / 6, 0.05, 0.335, 0.08, 0.32, 0.035, 0.014)
    end
    K.box(mesh, 0.12, 0.48, 0.88, 0.52, 0.38, 0.41)
    K.box(mesh, 0.48, 0.12, 0.52, 0.88, 0.38, 0.41)
    K.annulus(mesh, 0.5, 0.5, 0.22, 0.19, 0.38, 0.41, 16)
    K.bolt(mesh, 0.5, 0.5, 0.05, 0.41, 0.02)
    K.bevel_box(mesh, { 0.02, 0.02, 0.22, 0.2 }, 0.3, 0.02, 0.06)
    K.bevel_box(mesh, { 0.78, 0.8, 0.98, 0.98 }, 0.26, 0.02, 0.06)
  end,
}
