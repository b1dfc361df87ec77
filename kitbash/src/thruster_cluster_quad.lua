-- Four small thruster bells on a plate, fed from a central manifold block
-- through low arms.
local K = require "kitlib.shapes"

return {
  name = "thruster_cluster_quad",
  tags = { "engine" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.1, 0.03)
    K.bevel_box(mesh, { 0.4, 0.4, 0.6, 0.6 }, 0.18, 0.03, 0.1)
    K.box(mesh, 0.27, 0.47, 0.73, 0.53, 0.1, 0.18)
    K.box(mesh, 0.47, 0.27, 0.53, 0.73, 0.1, 0.18)
    for _, c in ipairs({ { 0.27, 0.27 }, { 0.73, 0.27 }, { 0.27, 0.73 }, { 0.73, 0.73 } }) do
      mesh:cylinder(K.around(c[1], c[2], 0.1), 0.08, { base = 0.1, segments = 16 })
      K.frustum(mesh, K.around(c[1], c[2], 0.09), 0.18, K.around(c[1], c[2], 0.15), 0.32, 18)
      K.frustum(mesh, K.around(c[1], c[2], 0.15), 0.32, K.around(c[1], c[2], 0.195), 0.44, 18)
      K.annulus(mesh, c[1], c[2], 0.21, 0.18, 0.42, 0.48, 18)
      mesh:cone(K.around(c[1], c[2], 0.06), 0.05, { base = 0.44, segments = 10 })
    end
    K.bolt(mesh, 0.5, 0.5, 0.05, 0.28, 0.02)
  end,
}
