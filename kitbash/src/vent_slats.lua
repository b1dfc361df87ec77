-- A louvred vent: a bolted frame around two banks of sawtooth slats split by
-- a divider bar.
local K = require "kitlib.shapes"

return {
  name = "vent_slats",
  tags = { "vent", "greeble" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.08, 0.02)
    K.frame(mesh, { 0.04, 0.04, 0.96, 0.96 }, { 0.14, 0.14, 0.86, 0.86 }, 0.08, 0.26)
    local n, w = 9, 0.72 / 9
    for k = 0, n - 1 do
      local s = 0.14 + k * w
      mesh:wedge({ s + 0.005, 0.14, s + w - 0.005, 0.47 }, 0.14, "u1", { base = 0.08 })
      mesh:wedge({ s + 0.005, 0.53, s + w - 0.005, 0.86 }, 0.14, "u1", { base = 0.08 })
    end
    K.box(mesh, 0.14, 0.47, 0.86, 0.53, 0.08, 0.24)
    K.bolt_row(mesh, 0.2, 0.09, 0.8, 0.09, 5, 0.03, 0.26, 0.015)
    K.bolt_row(mesh, 0.2, 0.91, 0.8, 0.91, 5, 0.03, 0.26, 0.015)
    for _, c in ipairs({ { 0.09, 0.09 }, { 0.91, 0.09 }, { 0.09, 0.91 }, { 0.91, 0.91 } }) do
      K.bolt(mesh, c[1], c[2], 0.04, 0.26, 0.02)
    end
  end,
}
