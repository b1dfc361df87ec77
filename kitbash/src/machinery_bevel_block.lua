-- A chamfered block with raised side panels, a round hatch with a hinge and
-- lifting eyes on top; the rest of the top is clear.
local K = require "kitlib.shapes"

return {
  name = "machinery_bevel_block",
  tags = { "machinery", "hatch", "armour" },
  tops = { { rect = { 0.54, 0.2, 0.86, 0.8 }, height = 0.44 } },
  build = function(mesh)
    K.box(mesh, 0, 0, 1, 1, 0, 0.04)
    K.oct_box(mesh, { 0.04, 0.04, 0.96, 0.96 }, 0.4, 0.14, 0.06, 0.04)
    K.box(mesh, 0.02, 0.3, 0.05, 0.7, 0.1, 0.32)
    K.box(mesh, 0.95, 0.3, 0.98, 0.7, 0.1, 0.32)
    K.box(mesh, 0.3, 0.02, 0.7, 0.05, 0.1, 0.32)
    K.box(mesh, 0.3, 0.95, 0.7, 0.98, 0.1, 0.32)
    mesh:cylinder(K.around(0.32, 0.5, 0.14), 0.03, { base = 0.44, segments = 18 })
    mesh:cylinder(K.around(0.32, 0.5, 0.11), 0.02, { base = 0.47, segments = 18 })
    K.box(mesh, 0.14, 0.44, 0.2, 0.56, 0.44, 0.5)
    for _, c in ipairs({ { 0.2, 0.2 }, { 0.2, 0.8 } }) do
      K.box(mesh, c[1] - 0.035, c[2] - 0.035, c[1] + 0.035, c[2] + 0.035, 0.44, 0.5)
    end
  end,
}
