-- A cluster of boxes and drums of varied heights on a plate, some stepped,
-- some capped; two of the boxes are clear on top.
local K = require "kitlib.shapes"

return {
  name = "greeble_cluster",
  tags = { "greeble", "machinery" },
  tops = {
    { rect = { 0.06, 0.06, 0.4, 0.46 }, height = 0.28 },
    { rect = { 0.34, 0.74, 0.6, 0.94 }, height = 0.48 },
  },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    K.box(mesh, 0.06, 0.06, 0.4, 0.46, 0.06, 0.28)
    K.bevel_box(mesh, { 0.44, 0.06, 0.62, 0.3 }, 0.3, 0.03, 0.06)
    K.box(mesh, 0.66, 0.06, 0.94, 0.34, 0.06, 0.2)
    mesh:cylinder(K.around(0.8, 0.2, 0.09), 0.14, { base = 0.2, segments = 14 })
    mesh:cylinder(K.around(0.8, 0.2, 0.1), 0.02, { base = 0.34, segments = 14 })
    K.box(mesh, 0.06, 0.52, 0.3, 0.94, 0.06, 0.36)
    K.box(mesh, 0.1, 0.58, 0.26, 0.88, 0.36, 0.4)
    K.box(mesh, 0.34, 0.52, 0.6, 0.7, 0.06, 0.18)
    K.hcyl(mesh, "s", 0.3, 0.64, 0.61, 0.24, 0.05, 10)
    K.box(mesh, 0.34, 0.74, 0.6, 0.94, 0.06, 0.48)
    K.box(mesh, 0.64, 0.4, 0.94, 0.94, 0.06, 0.24)
    K.bevel_box(mesh, { 0.7, 0.5, 0.9, 0.8 }, 0.12, 0.02, 0.24)
    mesh:cylinder(K.around(0.8, 0.88, 0.04), 0.08, { base = 0.24, segments = 8 })
    mesh:cylinder(K.around(0.5, 0.38, 0.05), 0.16, { base = 0.06, segments = 10 })
    K.bolt_row(mesh, 0.47, 0.1, 0.59, 0.1, 2, 0.025, 0.36, 0.012)
    K.bolt_row(mesh, 0.68, 0.44, 0.9, 0.44, 3, 0.025, 0.24, 0.012)
  end,
}
