-- A ribbed belt between two drums, with guide bars and a bolted cover
-- block over the middle.
local K = require "kitlib.shapes"

return {
  name = "greeble_track_ribs",
  tags = { "greeble", "machinery" },
  tops = { { rect = { 0.38, 0.3, 0.62, 0.7 }, height = 0.34 } },
  build = function(mesh)
    K.box(mesh, 0, 0.08, 1, 0.92, 0, 0.1)
    K.hcyl(mesh, "t", 0.04, 0.96, 0.13, 0.18, 0.13, 18)
    K.hcyl(mesh, "t", 0.04, 0.96, 0.87, 0.18, 0.13, 18)
    K.hcyl(mesh, "t", 0.0, 1.0, 0.13, 0.18, 0.05, 10)
    K.hcyl(mesh, "t", 0.0, 1.0, 0.87, 0.18, 0.05, 10)
    for k = 0, 7 do
      local s = 0.26 + k * 0.065
      K.box(mesh, s, 0.1, s + 0.035, 0.9, 0.1, 0.2)
    end
    K.box(mesh, 0.2, 0.05, 0.8, 0.1, 0.0, 0.24)
    K.box(mesh, 0.2, 0.9, 0.8, 0.95, 0.0, 0.24)
    K.bevel_box(mesh, { 0.36, 0.28, 0.64, 0.72 }, 0.14, 0.02, 0.2)
    K.bolt_row(mesh, 0.25, 0.075, 0.75, 0.075, 5, 0.03, 0.24, 0.015)
    K.bolt_row(mesh, 0.25, 0.925, 0.75, 0.925, 5, 0.03, 0.24, 0.015)
  end,
}
