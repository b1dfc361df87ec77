-- A horizontal motor with cooling ribs on two feet: a fan cowl at one end, an
-- end bell, shaft and coupling at the other, a terminal box on top (clear).
local K = require "kitlib.shapes"

return {
  name = "machinery_motor",
  tags = { "machinery", "pump" },
  tops = { { rect = { 0.38, 0.41, 0.56, 0.59 }, height = 0.6 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.05, 0.015)
    K.hcyl(mesh, "s", 0.12, 0.8, 0.5, 0.3, 0.22, 20)
    for k = 0, 6 do
      local s = 0.16 + k * 0.09
      K.hcyl(mesh, "s", s, s + 0.03, 0.5, 0.3, 0.25, 20)
    end
    K.hfrustum(mesh, "s", 0.12, 0.23, 0.03, 0.17, 0.5, 0.3, 20)
    K.hfrustum(mesh, "s", 0.8, 0.2, 0.88, 0.13, 0.5, 0.3, 16)
    K.hcyl(mesh, "s", 0.87, 0.95, 0.5, 0.3, 0.045, 10)
    K.hcyl(mesh, "s", 0.93, 0.99, 0.5, 0.3, 0.08, 12)
    for _, s in ipairs({ 0.22, 0.62 }) do
      K.box(mesh, s, 0.2, s + 0.1, 0.8, 0.05, 0.14)
      K.bolt(mesh, s + 0.05, 0.24, 0.03, 0.14, 0.015)
      K.bolt(mesh, s + 0.05, 0.76, 0.03, 0.14, 0.015)
    end
    K.box(mesh, 0.38, 0.41, 0.56, 0.59, 0.48, 0.6)
    K.hcyl(mesh, "t", 0.3, 0.41, 0.47, 0.54, 0.03, 8)
  end,
}
