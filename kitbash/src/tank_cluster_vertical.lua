-- Four small domed tanks around a tall manifold column (its cap clear),
-- banded, tied by low cross beams.
local K = require "kitlib.shapes"

return {
  name = "tank_cluster_vertical",
  tags = { "tank", "valve" },
  tops = { { rect = { 0.42, 0.42, 0.58, 0.58 }, height = 0.7 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.08, 0.03)
    K.box(mesh, 0.46, 0.03, 0.54, 0.97, 0.08, 0.2)
    K.box(mesh, 0.03, 0.46, 0.97, 0.54, 0.08, 0.22)
    K.box(mesh, 0.42, 0.42, 0.58, 0.58, 0.08, 0.7)
    for _, c in ipairs({ { 0.27, 0.27 }, { 0.73, 0.27 }, { 0.27, 0.73 }, { 0.73, 0.73 } }) do
      local r = K.around(c[1], c[2], 0.2)
      mesh:cylinder(r, 0.4, { base = 0.08, segments = 20 })
      K.dome(mesh, r, 0.48, 0.1, 20, 3)
      mesh:cylinder(K.around(c[1], c[2], 0.21), 0.03, { base = 0.2, segments = 20 })
      mesh:cylinder(K.around(c[1], c[2], 0.21), 0.03, { base = 0.38, segments = 20 })
      mesh:cylinder(K.around(c[1], c[2], 0.04), 0.06, { base = 0.56, segments = 8 })
    end
  end,
}
