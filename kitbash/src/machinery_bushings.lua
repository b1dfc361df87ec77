-- A transformer-like tank: three insulator stacks on a bevelled body, a bank
-- of cooling fins along one side.
local K = require "kitlib.shapes"

return {
  name = "machinery_bushings",
  tags = { "machinery", "radiator", "greeble" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    K.bevel_box(mesh, { 0.06, 0.06, 0.94, 0.7 }, 0.3, 0.03, 0.06)
    for k = 0, 9 do
      local s = 0.08 + k * 0.087
      K.box(mesh, s, 0.7, s + 0.035, 0.93, 0.06, 0.32)
    end
    for _, s in ipairs({ 0.25, 0.5, 0.75 }) do
      mesh:cylinder(K.around(s, 0.38, 0.1), 0.03, { base = 0.36, segments = 12 })
      mesh:cylinder(K.around(s, 0.38, 0.055), 0.3, { base = 0.36, segments = 12 })
      for j = 0, 2 do
        mesh:cylinder(K.around(s, 0.38, 0.085), 0.025, { base = 0.44 + j * 0.075, segments = 12 })
      end
      mesh:cylinder(K.around(s, 0.38, 0.045), 0.05, { base = 0.66, segments = 10 })
    end
    K.bolt_row(mesh, 0.12, 0.14, 0.88, 0.14, 6, 0.03, 0.36, 0.015)
  end,
}
