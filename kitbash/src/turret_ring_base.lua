-- A turret ring: an octagonal plinth carrying a bolted race, a sloped
-- frustum body with flank sponsons and a flat cupola drum on top.
local K = require "kitlib.shapes"

return {
  name = "turret_ring_base",
  tags = { "turret", "machinery" },
  tops = { { rect = { 0.35, 0.35, 0.65, 0.65 }, height = 0.44 } },
  build = function(mesh)
    K.oct_box(mesh, { 0, 0, 1, 1 }, 0.12, 0.1, 0.03)
    mesh:cylinder({ 0.06, 0.06, 0.94, 0.94 }, 0.06, { base = 0.12, segments = 32 })
    K.bolt_ring(mesh, 0.5, 0.5, 0.41, 16, 0.03, 0.18, 0.015)
    K.frustum(mesh, { 0.13, 0.13, 0.87, 0.87 }, 0.18, { 0.22, 0.22, 0.78, 0.78 }, 0.38, 32)
    mesh:cylinder({ 0.28, 0.28, 0.72, 0.72 }, 0.06, { base = 0.38, segments = 24 })
    K.bolt_ring(mesh, 0.5, 0.5, 0.19, 4, 0.025, 0.44, 0.015)
    -- sponsons
    K.bevel_box(mesh, { 0.12, 0.36, 0.26, 0.64 }, 0.16, 0.03, 0.18)
    K.bevel_box(mesh, { 0.74, 0.36, 0.88, 0.64 }, 0.16, 0.03, 0.18)
    -- vision blocks on the slope
    mesh:wedge({ 0.42, 0.2, 0.58, 0.3 }, 0.12, "v1", { base = 0.26 })
    mesh:wedge({ 0.42, 0.7, 0.58, 0.8 }, 0.12, "v0", { base = 0.26 })
  end,
}
