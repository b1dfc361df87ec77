-- A cable tray on cross ties: side walls, four heavy cables and two light
-- ones, bridged by bolted clamp bars.
local K = require "kitlib.shapes"

return {
  name = "conduit_tray",
  tags = { "conduit" },
  tops = {},
  build = function(mesh)
    for _, s in ipairs({ 0.1, 0.5, 0.9 }) do
      K.box(mesh, s - 0.05, 0.0, s + 0.05, 1.0, 0.0, 0.05)
      K.bolt(mesh, s, 0.04, 0.03, 0.05, 0.015)
      K.bolt(mesh, s, 0.96, 0.03, 0.05, 0.015)
    end
    K.box(mesh, 0.0, 0.1, 1.0, 0.9, 0.0, 0.08)
    K.box(mesh, 0.0, 0.1, 1.0, 0.16, 0.08, 0.3)
    K.box(mesh, 0.0, 0.84, 1.0, 0.9, 0.08, 0.3)
    for _, t in ipairs({ 0.245, 0.4, 0.56, 0.715 }) do
      K.hcyl(mesh, "s", 0.0, 1.0, t, 0.15, 0.07, 12)
    end
    K.hcyl(mesh, "s", 0.0, 1.0, 0.3225, 0.235, 0.045, 10)
    K.hcyl(mesh, "s", 0.0, 1.0, 0.6375, 0.235, 0.045, 10)
    for _, s in ipairs({ 0.22, 0.72 }) do
      K.box(mesh, s, 0.1, s + 0.07, 0.9, 0.3, 0.34)
      K.bolt(mesh, s + 0.035, 0.13, 0.03, 0.34, 0.015)
      K.bolt(mesh, s + 0.035, 0.87, 0.03, 0.34, 0.015)
    end
  end,
}
