-- Sloped armour: a ridge block (its crown clear between rivet rows) with
-- glacis plates falling to either side, each carrying two raised appliqué
-- panels.
local K = require "kitlib.shapes"

return {
  name = "armour_slope",
  tags = { "armour" },
  tops = { { rect = { 0.1, 0.48, 0.9, 0.72 }, height = 0.38 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.08, 0.02)
    mesh:wedge({ 0.04, 0.06, 0.96, 0.42 }, 0.3, "v1", { base = 0.08 })
    mesh:wedge({ 0.04, 0.78, 0.96, 0.94 }, 0.3, "v0", { base = 0.08 })
    K.box(mesh, 0.04, 0.42, 0.96, 0.78, 0.08, 0.38)
    for _, s in ipairs({ { 0.1, 0.46 }, { 0.54, 0.9 } }) do
      mesh:wedge({ s[1], 0.06, s[2], 0.42 }, 0.33, "v1", { base = 0.08 })
      mesh:wedge({ s[1], 0.78, s[2], 0.94 }, 0.33, "v0", { base = 0.08 })
    end
    K.bolt_row(mesh, 0.1, 0.45, 0.9, 0.45, 8, 0.03, 0.38, 0.015)
    K.bolt_row(mesh, 0.1, 0.75, 0.9, 0.75, 8, 0.03, 0.38, 0.015)
  end,
}
