-- Layered armour: three offset bevelled plates, the top one clear, with
-- rivet rows along the edges of the lower two.
local K = require "kitlib.shapes"

return {
  name = "armour_plate_rivets",
  tags = { "armour" },
  tops = { { rect = { 0.23, 0.28, 0.77, 0.67 }, height = 0.26 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.1, 0.03)
    K.bevel_box(mesh, { 0.08, 0.1, 0.9, 0.9 }, 0.08, 0.02, 0.1)
    K.bevel_box(mesh, { 0.2, 0.25, 0.8, 0.7 }, 0.08, 0.03, 0.18)
    K.bolt_row(mesh, 0.14, 0.15, 0.84, 0.15, 9, 0.03, 0.18, 0.015)
    K.bolt_row(mesh, 0.14, 0.85, 0.84, 0.85, 9, 0.03, 0.18, 0.015)
    K.bolt_row(mesh, 0.13, 0.24, 0.13, 0.76, 6, 0.03, 0.18, 0.015)
    K.bolt_row(mesh, 0.85, 0.24, 0.85, 0.76, 6, 0.03, 0.18, 0.015)
    K.bolt_row(mesh, 0.1, 0.06, 0.9, 0.06, 9, 0.03, 0.1, 0.015)
    K.bolt_row(mesh, 0.94, 0.15, 0.94, 0.85, 6, 0.03, 0.1, 0.015)
  end,
}
