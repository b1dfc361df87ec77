-- A flywheel engine: a spoked wheel standing upright between two bearing
-- pedestals, a steam cylinder on a bed and the rod that drives the crank.
local K = require "kitlib.shapes"
local S = require "kitlib.steam"

return {
  name = "steampunk_flywheel",
  tags = { "steampunk", "machinery", "iron" },
  tops = { { rect = { 0.62, 0.3, 0.96, 0.7 }, height = 0.3 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0.06, 1, 0.94 }, 0.08, 0.02)
    S.upright_ring(mesh, 0.34, 0.45, 0.32, 0.27, 0.44, 0.56, 20)
    S.upright_spokes(mesh, 0.34, 0.45, 0.05, 0.28, 0.035, 0.47, 0.53, 6)
    K.hcyl(mesh, "t", 0.3, 0.7, 0.34, 0.45, 0.05, 12)
    for _, t in ipairs({ 0.22, 0.68 }) do
      K.extrude(mesh, "s", 0.24, 0.44, { { t, 0.08 }, { t + 0.1, 0.08 }, { t + 0.08, 0.42 }, { t + 0.02, 0.42 } })
    end
    K.bevel_box(mesh, { 0.62, 0.3, 0.96, 0.7 }, 0.22, 0.02, 0.08)
    S.banded_drum(mesh, "s", 0.64, 0.94, 0.5, 0.42, 0.12, 2, 16)
    K.box(mesh, 0.7, 0.44, 0.88, 0.56, 0.54, 0.6)
    K.hcyl(mesh, "s", 0.36, 0.64, 0.5, 0.42, 0.018, 8)
  end,
}
