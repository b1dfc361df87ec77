-- A stepped housing: three tiers, the top one clear, a side drum with a cap,
-- a ramp wedge, a bolt row and a thin access panel.
local K = require "kitlib.shapes"

return {
  name = "machinery_stepped",
  tags = { "machinery" },
  tops = {
    { rect = { 0.18, 0.16, 0.5, 0.56 }, height = 0.56 },
    { rect = { 0.74, 0.62, 0.96, 0.86 }, height = 0.18 },
  },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.18, 0.03)
    K.bevel_box(mesh, { 0.1, 0.08, 0.72, 0.8 }, 0.18, 0.03, 0.18)
    K.box(mesh, 0.18, 0.16, 0.5, 0.56, 0.36, 0.56)
    mesh:cylinder(K.around(0.85, 0.25, 0.09), 0.24, { base = 0.18, segments = 14 })
    mesh:cylinder(K.around(0.85, 0.25, 0.1), 0.03, { base = 0.42, segments = 14 })
    mesh:wedge({ 0.72, 0.36, 0.9, 0.58 }, 0.18, "u0", { base = 0.18 })
    K.bevel_box(mesh, { 0.54, 0.5, 0.68, 0.74 }, 0.015, 0.005, 0.36)
    K.bolt_row(mesh, 0.55, 0.13, 0.67, 0.13, 3, 0.025, 0.36, 0.012)
    K.bolt_row(mesh, 0.12, 0.9, 0.88, 0.9, 7, 0.03, 0.18, 0.015)
    K.box(mesh, 0.24, 0.6, 0.44, 0.74, 0.36, 0.42)
  end,
}
