-- A dish on a pedestal: a terraced bowl on a flared back, a feed post with
-- a head, a bolted pedestal collar and a cable box.
local K = require "kitlib.shapes"

return {
  name = "sensor_dish",
  tags = { "dish", "sensor", "antenna" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.08, 0.025)
    mesh:cylinder({ 0.3, 0.3, 0.7, 0.7 }, 0.1, { base = 0.08, segments = 20 })
    K.bolt_ring(mesh, 0.5, 0.5, 0.17, 8, 0.025, 0.18, 0.012)
    mesh:cylinder(K.around(0.5, 0.5, 0.08), 0.16, { base = 0.18, segments = 14 })
    K.frustum(mesh, K.around(0.5, 0.5, 0.1), 0.32, K.around(0.5, 0.5, 0.3), 0.42, 28)
    K.frustum(mesh, K.around(0.5, 0.5, 0.3), 0.42, K.around(0.5, 0.5, 0.46), 0.47, 32)
    K.annulus(mesh, 0.5, 0.5, 0.46, 0.38, 0.46, 0.53, 32)
    K.annulus(mesh, 0.5, 0.5, 0.385, 0.26, 0.46, 0.495, 24)
    mesh:cylinder(K.around(0.5, 0.5, 0.04), 0.16, { base = 0.47, segments = 10 })
    mesh:cylinder(K.around(0.5, 0.5, 0.07), 0.06, { base = 0.62, segments = 12 })
    K.dome(mesh, K.around(0.5, 0.5, 0.06), 0.68, 0.03, 12, 2)
    K.bevel_box(mesh, { 0.74, 0.06, 0.94, 0.22 }, 0.12, 0.02, 0.08)
  end,
}
