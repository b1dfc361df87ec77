-- Four small ducted fans in a bolted housing, a boss between them.
local K = require "kitlib.shapes"

return {
  name = "fan_quad",
  tags = { "fan", "vent" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.18, 0.03)
    for _, c in ipairs({ { 0.27, 0.27 }, { 0.73, 0.27 }, { 0.27, 0.73 }, { 0.73, 0.73 } }) do
      K.annulus(mesh, c[1], c[2], 0.21, 0.17, 0.18, 0.3, 20)
      mesh:cylinder(K.around(c[1], c[2], 0.045), 0.08, { base = 0.18, segments = 10 })
      for k = 0, 4 do
        K.blade(mesh, c[1], c[2], 2 * math.pi * k / 5 + 0.3, 0.03, 0.16, 0.06, 0.23, 0.03, 0.014)
      end
    end
    mesh:cylinder(K.around(0.5, 0.5, 0.08), 0.05, { base = 0.18, segments = 12 })
    K.bolt(mesh, 0.5, 0.5, 0.04, 0.23, 0.02)
    K.bolt_row(mesh, 0.05, 0.5, 0.05, 0.5, 1, 0.03, 0.18, 0.015)
    K.bolt_row(mesh, 0.95, 0.5, 0.95, 0.5, 1, 0.03, 0.18, 0.015)
    K.bolt_row(mesh, 0.5, 0.05, 0.5, 0.05, 1, 0.03, 0.18, 0.015)
    K.bolt_row(mesh, 0.5, 0.95, 0.5, 0.95, 1, 0.03, 0.18, 0.015)
  end,
}
