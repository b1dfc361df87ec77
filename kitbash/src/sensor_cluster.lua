-- A sensor deck: two radomes of different sizes on collars, a lens housing
-- with a sloped face and a window, and a short stub; the deck between them
-- stays clear.
local K = require "kitlib.shapes"

return {
  name = "sensor_cluster",
  tags = { "sensor", "antenna", "greeble" },
  tops = { { rect = { 0.06, 0.62, 0.4, 0.94 }, height = 0.1 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.1, 0.03)
    mesh:cylinder(K.around(0.3, 0.3, 0.22), 0.06, { base = 0.1, segments = 24 })
    K.dome(mesh, K.around(0.3, 0.3, 0.2), 0.16, 0.2, 24, 4)
    mesh:cylinder(K.around(0.76, 0.24, 0.15), 0.1, { base = 0.1, segments = 18 })
    K.dome(mesh, K.around(0.76, 0.24, 0.13), 0.2, 0.14, 18, 3)
    -- lens housing
    K.box(mesh, 0.5, 0.52, 0.92, 0.94, 0.1, 0.36)
    mesh:wedge({ 0.5, 0.44, 0.92, 0.52 }, 0.2, "v1", { base = 0.1 })
    K.bevel_box(mesh, { 0.56, 0.6, 0.86, 0.88 }, 0.03, 0.01, 0.36)
    mesh:cylinder(K.around(0.71, 0.74, 0.09), 0.06, { base = 0.39, segments = 16 })
    -- stub
    mesh:cylinder(K.around(0.5, 0.3, 0.04), 0.3, { base = 0.1, segments = 8 })
    mesh:cylinder(K.around(0.5, 0.3, 0.06), 0.03, { base = 0.4, segments = 8 })
    K.bolt_row(mesh, 0.46, 0.06, 0.94, 0.06, 5, 0.03, 0.1, 0.015)
  end,
}
