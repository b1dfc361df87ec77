-- A spherical tank with a girth band on four legs with bolted feet, a top
-- fitting and a drain below.
local K = require "kitlib.shapes"

return {
  name = "tank_spherical",
  tags = { "tank" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    K.sphere(mesh, { 0.12, 0.12, 0.88, 0.88 }, 0.5, 0.38, 24, 6)
    mesh:cylinder({ 0.1, 0.1, 0.9, 0.9 }, 0.04, { base = 0.48, segments = 28 })
    for _, c in ipairs({ { 0.2, 0.2 }, { 0.8, 0.2 }, { 0.2, 0.8 }, { 0.8, 0.8 } }) do
      K.box(mesh, c[1] - 0.04, c[2] - 0.04, c[1] + 0.04, c[2] + 0.04, 0.06, 0.5)
      K.bevel_box(mesh, K.around(c[1], c[2], 0.08), 0.04, 0.015, 0.06)
    end
    mesh:cylinder({ 0.44, 0.44, 0.56, 0.56 }, 0.08, { base = 0.84, segments = 12 })
    mesh:cylinder({ 0.42, 0.42, 0.58, 0.58 }, 0.02, { base = 0.9, segments = 12 })
    mesh:cylinder({ 0.45, 0.45, 0.55, 0.55 }, 0.1, { base = 0.06, segments = 10 })
  end,
}
