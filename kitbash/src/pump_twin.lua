-- Two vertical pumps with banded casings, tapered covers and motor drums
-- (their tops clear), fed by two headers along the front and back.
local K = require "kitlib.shapes"

return {
  name = "pump_twin",
  tags = { "pump", "conduit" },
  tops = {
    { rect = { 0.2, 0.42, 0.36, 0.58 }, height = 0.68 },
    { rect = { 0.64, 0.42, 0.8, 0.58 }, height = 0.68 },
  },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    for _, s in ipairs({ 0.28, 0.72 }) do
      mesh:cylinder(K.around(s, 0.5, 0.2), 0.34, { base = 0.06, segments = 20 })
      mesh:cylinder(K.around(s, 0.5, 0.215), 0.04, { base = 0.18, segments = 20 })
      K.frustum(mesh, K.around(s, 0.5, 0.2), 0.4, K.around(s, 0.5, 0.14), 0.46, 20)
      mesh:cylinder(K.around(s, 0.5, 0.12), 0.22, { base = 0.46, segments = 16 })
      for j = 0, 2 do
        mesh:cylinder(K.around(s, 0.5, 0.13), 0.02, { base = 0.5 + j * 0.05, segments = 16 })
      end
      K.hcyl(mesh, "t", 0.12, 0.32, s, 0.14, 0.045, 10)
      K.hcyl(mesh, "t", 0.68, 0.88, s, 0.14, 0.045, 10)
    end
    K.hcyl(mesh, "s", 0.02, 0.98, 0.12, 0.12, 0.06, 12)
    K.hcyl(mesh, "s", 0.02, 0.98, 0.88, 0.12, 0.06, 12)
    K.bolt_row(mesh, 0.5, 0.3, 0.5, 0.7, 3, 0.035, 0.06, 0.015)
  end,
}
