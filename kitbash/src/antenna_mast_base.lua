-- A mast base: an octagonal housing on a plinth, a three-stage tapering mast
-- with collars, a clamped equipment pod and a cap, an equipment box on one flank.
-- The plinth's corners are clear.
local K = require "kitlib.shapes"

return {
  name = "antenna_mast_base",
  tags = { "antenna", "sensor" },
  tops = {
    { rect = { 0.03, 0.03, 0.18, 0.18 }, height = 0.1 },
    { rect = { 0.82, 0.03, 0.97, 0.18 }, height = 0.1 },
    { rect = { 0.03, 0.82, 0.18, 0.97 }, height = 0.1 },
    { rect = { 0.82, 0.82, 0.97, 0.97 }, height = 0.1 },
  },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.1, 0.03)
    K.oct_box(mesh, { 0.2, 0.2, 0.8, 0.8 }, 0.2, 0.15, 0.04, 0.1)
    mesh:cylinder(K.around(0.5, 0.5, 0.1), 0.04, { base = 0.3, segments = 14 })
    mesh:cylinder(K.around(0.5, 0.5, 0.075), 0.4, { base = 0.3, segments = 12 })
    mesh:cylinder(K.around(0.5, 0.5, 0.09), 0.04, { base = 0.66, segments = 12 })
    mesh:cylinder(K.around(0.5, 0.5, 0.055), 0.4, { base = 0.7, segments = 10 })
    mesh:cylinder(K.around(0.5, 0.5, 0.07), 0.03, { base = 1.04, segments = 10 })
    mesh:cylinder(K.around(0.5, 0.5, 0.04), 0.26, { base = 1.07, segments = 8 })
    -- an equipment pod clamped to the mast
    K.bevel_box(mesh, { 0.54, 0.42, 0.68, 0.58 }, 0.16, 0.02, 0.82)
    K.box(mesh, 0.5, 0.46, 0.56, 0.54, 0.86, 0.94)
    K.dome(mesh, K.around(0.5, 0.5, 0.06), 1.33, 0.06, 10, 2)
    K.bevel_box(mesh, { 0.06, 0.38, 0.2, 0.62 }, 0.16, 0.02, 0.1)
    K.bolt_row(mesh, 0.3, 0.25, 0.7, 0.25, 2, 0.03, 0.3, 0.015)
    K.bolt_row(mesh, 0.3, 0.75, 0.7, 0.75, 2, 0.03, 0.3, 0.015)
  end,
}
