-- A reaction-control block: a bevelled housing with four flared side
-- nozzles on collars, corner bolts and a raised access plate (clear).
local K = require "kitlib.shapes"

return {
  name = "thruster_rcs_block",
  tags = { "engine", "machinery" },
  tops = { { rect = { 0.34, 0.34, 0.66, 0.66 }, height = 0.4 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.08, 0.025)
    K.bevel_box(mesh, { 0.22, 0.22, 0.78, 0.78 }, 0.3, 0.04, 0.08)
    K.bevel_box(mesh, { 0.32, 0.32, 0.68, 0.68 }, 0.02, 0.01, 0.38)
    for _, c in ipairs({ { 0.29, 0.29 }, { 0.71, 0.29 }, { 0.29, 0.71 }, { 0.71, 0.71 } }) do
      K.bolt(mesh, c[1], c[2], 0.03, 0.38, 0.015)
    end
    local hc = 0.24
    K.hfrustum(mesh, "s", 0.24, 0.05, 0.05, 0.11, 0.5, hc, 14)
    K.hfrustum(mesh, "s", 0.76, 0.05, 0.95, 0.11, 0.5, hc, 14)
    K.hfrustum(mesh, "t", 0.24, 0.05, 0.05, 0.11, 0.5, hc, 14)
    K.hfrustum(mesh, "t", 0.76, 0.05, 0.95, 0.11, 0.5, hc, 14)
    K.hcyl(mesh, "s", 0.19, 0.24, 0.5, hc, 0.07, 14)
    K.hcyl(mesh, "s", 0.76, 0.81, 0.5, hc, 0.07, 14)
    K.hcyl(mesh, "t", 0.19, 0.24, 0.5, hc, 0.07, 14)
    K.hcyl(mesh, "t", 0.76, 0.81, 0.5, hc, 0.07, 14)
  end,
}
