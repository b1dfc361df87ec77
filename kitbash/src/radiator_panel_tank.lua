-- A fin bank tied by cross bars, beside a small coolant tank and a pump
-- housing (its lid clear), joined by a pipe.
local K = require "kitlib.shapes"

return {
  name = "radiator_panel_tank",
  tags = { "radiator", "tank", "pump" },
  tops = { { rect = { 0.68, 0.44, 0.94, 0.9 }, height = 0.3 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    for k = 0, 9 do
      local t = 0.07 + k * 0.088
      K.box(mesh, 0.04, t, 0.62, t + 0.04, 0.06, 0.36)
    end
    K.box(mesh, 0.1, 0.05, 0.14, 0.95, 0.34, 0.39)
    K.box(mesh, 0.52, 0.05, 0.56, 0.95, 0.34, 0.39)
    -- coolant tank
    mesh:cylinder({ 0.66, 0.08, 0.94, 0.36 }, 0.38, { base = 0.06, segments = 20 })
    K.dome(mesh, { 0.66, 0.08, 0.94, 0.36 }, 0.44, 0.08, 20, 3)
    mesh:cylinder({ 0.655, 0.075, 0.945, 0.365 }, 0.03, { base = 0.3, segments = 20 })
    -- pump housing
    K.box(mesh, 0.68, 0.44, 0.94, 0.9, 0.06, 0.3)
    K.box(mesh, 0.64, 0.5, 0.68, 0.84, 0.1, 0.26)
    -- pipe into the fins
    K.hcyl(mesh, "s", 0.56, 0.7, 0.22, 0.28, 0.035, 10)
  end,
}
