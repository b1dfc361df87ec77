-- A commander's cupola: an octagonal collar with four periscope blocks
-- around a drum, a chamfered lid with a hinge, and a short sensor stub.
local K = require "kitlib.shapes"

return {
  name = "cupola_hatch",
  tags = { "hatch", "turret", "sensor" },
  tops = { { rect = { 0.38, 0.38, 0.62, 0.62 }, height = 0.39 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    K.oct_box(mesh, { 0.08, 0.08, 0.92, 0.92 }, 0.14, 0.25, 0.03, 0.06)
    mesh:cylinder({ 0.22, 0.22, 0.78, 0.78 }, 0.14, { base = 0.2, segments = 24 })
    K.frustum(mesh, { 0.28, 0.28, 0.72, 0.72 }, 0.34, { 0.32, 0.32, 0.68, 0.68 }, 0.39, 24)
    -- hinge
    K.box(mesh, 0.4, 0.66, 0.6, 0.76, 0.34, 0.41)
    K.hcyl(mesh, "s", 0.38, 0.62, 0.74, 0.41, 0.025, 8)
    -- periscopes: a block and a sloped glass on each side
    K.box(mesh, 0.42, 0.14, 0.58, 0.24, 0.2, 0.28)
    mesh:wedge({ 0.42, 0.24, 0.58, 0.3 }, 0.08, "v1", { base = 0.2 })
    K.box(mesh, 0.42, 0.76, 0.58, 0.86, 0.2, 0.28)
    mesh:wedge({ 0.42, 0.7, 0.58, 0.76 }, 0.08, "v0", { base = 0.2 })
    K.box(mesh, 0.14, 0.42, 0.24, 0.58, 0.2, 0.28)
    mesh:wedge({ 0.24, 0.42, 0.3, 0.58 }, 0.08, "u1", { base = 0.2 })
    -- sensor stub
    mesh:cylinder({ 0.8, 0.45, 0.88, 0.53 }, 0.14, { base = 0.2, segments = 8 })
    mesh:cylinder({ 0.79, 0.44, 0.89, 0.54 }, 0.03, { base = 0.34, segments = 8 })
    K.bolt_row(mesh, 0.2, 0.2, 0.2, 0.8, 2, 0.035, 0.2, 0.015)
  end,
}
