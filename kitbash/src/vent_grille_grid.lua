-- A recessed grid grille in a raised frame, beside a junction box fed by a
-- clamped conduit. The junction box's lid is clear.
local K = require "kitlib.shapes"

return {
  name = "vent_grille_grid",
  tags = { "vent", "conduit" },
  tops = { { rect = { 0.08, 0.74, 0.45, 0.94 }, height = 0.32 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.1, 0.03)
    K.frame(mesh, { 0.06, 0.06, 0.94, 0.7 }, { 0.14, 0.14, 0.86, 0.62 }, 0.1, 0.24)
    for k = 1, 3 do
      local t = 0.14 + k * 0.12
      K.box(mesh, 0.14, t - 0.015, 0.86, t + 0.015, 0.1, 0.2)
    end
    for k = 1, 6 do
      local s = 0.14 + k * (0.72 / 7)
      K.box(mesh, s - 0.012, 0.14, s + 0.012, 0.62, 0.1, 0.17)
    end
    K.box(mesh, 0.08, 0.74, 0.45, 0.94, 0.1, 0.32)
    K.hcyl(mesh, "s", 0.44, 1.0, 0.84, 0.16, 0.06, 12)
    K.hcyl(mesh, "s", 0.58, 0.63, 0.84, 0.16, 0.075, 12)
    K.box(mesh, 0.8, 0.76, 0.86, 0.92, 0.1, 0.2)
    K.bolt_row(mesh, 0.12, 0.66, 0.88, 0.66, 6, 0.03, 0.24, 0.015)
  end,
}
