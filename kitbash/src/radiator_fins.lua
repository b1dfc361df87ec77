-- A fin radiator: a row of fins between bolted end plates, crossed by a
-- header pipe with flanged ends.
local K = require "kitlib.shapes"

return {
  name = "radiator_fins",
  tags = { "radiator", "conduit" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.08, 0.02)
    K.box(mesh, 0.04, 0.04, 0.96, 0.1, 0.08, 0.5)
    K.box(mesh, 0.04, 0.9, 0.96, 0.96, 0.08, 0.5)
    local n = 11
    local pitch = 0.84 / n
    for k = 0, n - 1 do
      local s = 0.08 + k * pitch + 0.5 * (pitch - 0.035)
      K.box(mesh, s, 0.1, s + 0.035, 0.9, 0.08, 0.44)
    end
    K.hcyl(mesh, "s", 0.08, 0.92, 0.5, 0.47, 0.05, 12)
    K.hcyl(mesh, "s", 0.04, 0.09, 0.5, 0.47, 0.065, 12)
    K.hcyl(mesh, "s", 0.91, 0.96, 0.5, 0.47, 0.065, 12)
    K.box(mesh, 0.02, 0.44, 0.04, 0.56, 0.08, 0.5)
    K.box(mesh, 0.96, 0.44, 0.98, 0.56, 0.08, 0.5)
    K.bolt_row(mesh, 0.1, 0.07, 0.9, 0.07, 6, 0.03, 0.5, 0.015)
    K.bolt_row(mesh, 0.1, 0.93, 0.9, 0.93, 6, 0.03, 0.5, 0.015)
  end,
}
