-- A riveted pressure vessel: a sphere on four legs with a girdle band, a
-- manhole on top and a pipe running down to a valve at its foot.
local K = require "kitlib.shapes"
local S = require "kitlib.steam"

return {
  name = "steampunk_tank",
  tags = { "steampunk", "tank", "copper" },
  tops = {},
  build = function(mesh)
    K.oct_box(mesh, { 0.02, 0.02, 0.98, 0.98 }, 0.05, 0.24, 0.015)
    for _, d in ipairs({ { 0.2, 0.2 }, { 0.8, 0.2 }, { 0.2, 0.8 }, { 0.8, 0.8 } }) do
      mesh:cylinder(K.around(d[1], d[2], 0.04), 0.35, { base = 0.05, segments = 8 })
    end
    K.sphere(mesh, { 0.1, 0.1, 0.9, 0.9 }, 0.5, 0.38, 24, 6)
    mesh:cylinder({ 0.085, 0.085, 0.915, 0.915 }, 0.05, { base = 0.475, segments = 24 })
    mesh:cylinder(K.around(0.5, 0.5, 0.1), 0.05, { base = 0.86, segments = 12 })
    K.bolt_ring(mesh, 0.5, 0.5, 0.08, 8, 0.018, 0.91, 0.01)
    mesh:cylinder(K.around(0.9, 0.5, 0.025), 0.42, { base = 0.05, segments = 8 })
    S.handwheel(mesh, 0.9, 0.5, 0.06, 0.2, 0.14)
  end,
}
