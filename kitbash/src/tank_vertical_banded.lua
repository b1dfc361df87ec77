-- A vertical tank on a skirt and an octagonal plinth: two bands, a domed top
-- with a fitting, a riser pipe elbowing in, and anchor bolts round the skirt.
local K = require "kitlib.shapes"

return {
  name = "tank_vertical_banded",
  tags = { "tank", "conduit" },
  tops = {},
  build = function(mesh)
    K.oct_box(mesh, { 0, 0, 1, 1 }, 0.1, 0.2, 0.03)
    mesh:cylinder({ 0.1, 0.1, 0.9, 0.9 }, 0.08, { base = 0.1, segments = 28 })
    mesh:cylinder({ 0.14, 0.14, 0.86, 0.86 }, 0.5, { base = 0.18, segments = 28 })
    K.dome(mesh, { 0.14, 0.14, 0.86, 0.86 }, 0.68, 0.16, 28, 4)
    mesh:cylinder({ 0.44, 0.44, 0.56, 0.56 }, 0.07, { base = 0.8, segments = 12 })
    mesh:cylinder({ 0.125, 0.125, 0.875, 0.875 }, 0.04, { base = 0.3, segments = 28 })
    mesh:cylinder({ 0.125, 0.125, 0.875, 0.875 }, 0.04, { base = 0.54, segments = 28 })
    mesh:cylinder({ 0.845, 0.46, 0.925, 0.54 }, 0.5, { base = 0.1, segments = 10 })
    K.hcyl(mesh, "s", 0.8, 0.925, 0.5, 0.6, 0.04, 10)
    K.bolt_ring(mesh, 0.5, 0.5, 0.44, 8, 0.035, 0.1, 0.02, math.pi / 8)
  end,
}
