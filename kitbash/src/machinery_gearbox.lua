-- A gearbox: a bevelled housing (its top clear) with round gear covers and
-- bosses on two faces, driven by a ribbed motor on feet.
local K = require "kitlib.shapes"

return {
  name = "machinery_gearbox",
  tags = { "machinery" },
  tops = { { rect = { 0.11, 0.25, 0.65, 0.75 }, height = 0.44 } },
  build = function(mesh)
    K.box(mesh, 0, 0, 1, 1, 0, 0.04)
    K.bevel_box(mesh, { 0.06, 0.2, 0.7, 0.8 }, 0.4, 0.05, 0.04)
    K.hcyl(mesh, "t", 0.1, 0.22, 0.38, 0.25, 0.17, 20)
    K.hcyl(mesh, "t", 0.04, 0.1, 0.38, 0.25, 0.08, 14)
    K.bolt_row(mesh, 0.38, 0.07, 0.38, 0.07, 1, 0.04, 0.33, 0.015)
    K.hcyl(mesh, "t", 0.78, 0.88, 0.26, 0.22, 0.13, 18)
    K.hcyl(mesh, "t", 0.88, 0.94, 0.26, 0.22, 0.06, 12)
    -- motor
    K.hcyl(mesh, "s", 0.68, 0.97, 0.5, 0.22, 0.15, 18)
    for k = 0, 3 do
      local s = 0.73 + k * 0.06
      K.hcyl(mesh, "s", s, s + 0.02, 0.5, 0.22, 0.175, 18)
    end
    K.box(mesh, 0.72, 0.34, 0.94, 0.66, 0.04, 0.1)
    K.box(mesh, 0.78, 0.62, 0.9, 0.74, 0.3, 0.38)
  end,
}
