-- Two flanged risers turning through elbow blocks into pipes that run on
-- posts to a tall header box (its top clear).
local K = require "kitlib.shapes"

return {
  name = "manifold_elbow",
  tags = { "valve", "conduit" },
  tops = { { rect = { 0.73, 0.13, 0.92, 0.87 }, height = 0.62 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    K.bevel_box(mesh, { 0.7, 0.1, 0.95, 0.9 }, 0.56, 0.03, 0.06)
    for _, t in ipairs({ 0.27, 0.73 }) do
      mesh:cylinder(K.around(0.22, t, 0.1), 0.4, { base = 0.06, segments = 14 })
      mesh:cylinder(K.around(0.22, t, 0.13), 0.04, { base = 0.18, segments = 14 })
      K.bolt_ring(mesh, 0.22, t, 0.115, 6, 0.018, 0.22, 0.012)
      K.bevel_box(mesh, K.around(0.22, t, 0.12), 0.2, 0.025, 0.42)
      K.hcyl(mesh, "s", 0.3, 0.72, t, 0.52, 0.08, 14)
      K.hcyl(mesh, "s", 0.45, 0.49, t, 0.52, 0.1, 14)
      K.box(mesh, 0.55, t - 0.05, 0.61, t + 0.05, 0.06, 0.46)
    end
    K.bolt_row(mesh, 0.05, 0.1, 0.05, 0.9, 5, 0.03, 0.06, 0.015)
  end,
}
