-- An equipment deck with three stub antennas of different heights in a row,
-- an equipment box and a raised access panel (both tops clear).
local K = require "kitlib.shapes"

return {
  name = "antenna_array_base",
  tags = { "antenna", "machinery" },
  tops = {
    { rect = { 0.1, 0.12, 0.45, 0.45 }, height = 0.34 },
    { rect = { 0.11, 0.56, 0.44, 0.87 }, height = 0.24 },
  },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.22, 0.04)
    K.box(mesh, 0.1, 0.12, 0.45, 0.45, 0.22, 0.34)
    K.bevel_box(mesh, { 0.1, 0.55, 0.45, 0.88 }, 0.02, 0.01, 0.22)
    local stubs = { { 0.2, 0.45 }, { 0.5, 0.72 }, { 0.8, 0.56 } }
    for _, st in ipairs(stubs) do
      local t, h = st[1], st[2]
      mesh:cylinder(K.around(0.73, t, 0.1), 0.04, { base = 0.22, segments = 12 })
      mesh:cylinder(K.around(0.73, t, 0.05), h - 0.22, { base = 0.22, segments = 10 })
      mesh:cylinder(K.around(0.73, t, 0.08), 0.04, { base = h, segments = 10 })
      mesh:cylinder(K.around(0.73, t, 0.065), 0.025, { base = h - 0.12, segments = 10 })
    end
    K.bolt_row(mesh, 0.55, 0.08, 0.9, 0.08, 4, 0.03, 0.22, 0.015)
  end,
}
