-- A compressor: a body with a louvred chamfer (its crown clear), a domed
-- receiver, a pump housing and the pipes between them.
local K = require "kitlib.shapes"

return {
  name = "machinery_compressor",
  tags = { "machinery", "pump", "tank" },
  tops = { { rect = { 0.07, 0.1, 0.38, 0.9 }, height = 0.55 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    K.extrude(mesh, "t", 0.06, 0.94, {
      { 0.05, 0.06 }, { 0.6, 0.06 }, { 0.6, 0.43 }, { 0.4, 0.55 }, { 0.05, 0.55 },
    })
    -- louvres on the chamfer
    for k = 0, 2 do
      local u0, u1 = (k + 0.2) / 3, (k + 0.8) / 3
      local s0, h0 = 0.4 + 0.2 * u0, 0.55 - 0.12 * u0
      local s1, h1 = 0.4 + 0.2 * u1, 0.55 - 0.12 * u1
      K.extrude(mesh, "t", 0.1, 0.9, { { s0, h0 - 0.01 }, { s1, h1 - 0.01 }, { s1, h1 + 0.02 }, { s0, h0 + 0.035 } })
    end
    for k = 0, 3 do
      local t = 0.16 + k * 0.2
      K.box(mesh, 0.6, t, 0.63, t + 0.1, 0.12, 0.36)
    end
    mesh:cylinder(K.around(0.8, 0.26, 0.15), 0.5, { base = 0.06, segments = 18 })
    K.dome(mesh, K.around(0.8, 0.26, 0.15), 0.56, 0.08, 18, 3)
    mesh:cylinder(K.around(0.8, 0.26, 0.16), 0.03, { base = 0.2, segments = 18 })
    K.box(mesh, 0.66, 0.56, 0.94, 0.94, 0.06, 0.3)
    K.hcyl(mesh, "t", 0.3, 0.7, 0.8, 0.34, 0.04, 10)
    K.hcyl(mesh, "s", 0.55, 0.7, 0.26, 0.3, 0.05, 10)
    K.bolt_row(mesh, 0.7, 0.6, 0.9, 0.6, 3, 0.03, 0.3, 0.015)
  end,
}
