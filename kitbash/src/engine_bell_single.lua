-- A single engine bell pointing away from the hull: a collar on a mount
-- block, a two-stage flaring bell with a rim, an inner ledge and injector
-- cone, and gimbal actuators. The mount's corners are clear.
local K = require "kitlib.shapes"

return {
  name = "engine_bell_single",
  tags = { "engine" },
  tops = {
    { rect = { 0.04, 0.04, 0.19, 0.19 }, height = 0.16 },
    { rect = { 0.81, 0.04, 0.96, 0.19 }, height = 0.16 },
    { rect = { 0.04, 0.81, 0.19, 0.96 }, height = 0.16 },
    { rect = { 0.81, 0.81, 0.96, 0.96 }, height = 0.16 },
  },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.16, 0.04)
    mesh:cylinder({ 0.2, 0.2, 0.8, 0.8 }, 0.1, { base = 0.16, segments = 24 })
    K.bolt_ring(mesh, 0.5, 0.5, 0.35, 12, 0.03, 0.16, 0.015)
    K.frustum(mesh, K.around(0.5, 0.5, 0.2), 0.26, K.around(0.5, 0.5, 0.29), 0.5, 28)
    K.frustum(mesh, K.around(0.5, 0.5, 0.29), 0.5, K.around(0.5, 0.5, 0.4), 0.72, 28)
    K.annulus(mesh, 0.5, 0.5, 0.42, 0.385, 0.69, 0.78, 28)
    K.annulus(mesh, 0.5, 0.5, 0.39, 0.28, 0.72, 0.74, 20)
    mesh:cone(K.around(0.5, 0.5, 0.12), 0.08, { base = 0.72, segments = 16 })
    for _, d in ipairs({ { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 } }) do
      local s, t = 0.5 + 0.37 * d[1], 0.5 + 0.37 * d[2]
      mesh:cylinder(K.around(s, t, 0.035), 0.32, { base = 0.16, segments = 8 })
      local s1, t1 = 0.5 + 0.27 * d[1], 0.5 + 0.27 * d[2]
      K.box(mesh, math.min(s, s1) - 0.03, math.min(t, t1) - 0.03, math.max(s, s1) + 0.03, math.max(t, t1) + 0.03, 0.44, 0.5)
    end
  end,
}
