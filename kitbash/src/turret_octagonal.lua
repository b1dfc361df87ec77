-- An octagonal turret base: a bevelled plinth, a sloped octagonal body, a
-- round hatch ringed with bolts, a stubby mantlet with twin stubs at the front
-- and stowage boxes on the flanks. The plinth's four corners stay free.
local K = require "kitlib.shapes"

return {
  name = "turret_octagonal",
  tags = { "turret", "hatch", "armour" },
  tops = {
    { rect = { 0.03, 0.03, 0.18, 0.18 }, height = 0.1 },
    { rect = { 0.82, 0.03, 0.97, 0.18 }, height = 0.1 },
    { rect = { 0.03, 0.82, 0.18, 0.97 }, height = 0.1 },
    { rect = { 0.82, 0.82, 0.97, 0.97 }, height = 0.1 },
  },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.1, 0.03)
    -- the body: an octagon sloping in, more steeply near the top
    K.solid(mesh, {
      K.at(K.octagon({ 0.08, 0.08, 0.92, 0.92 }, 0.24), 0.1),
      K.at(K.octagon({ 0.12, 0.12, 0.88, 0.88 }, 0.21), 0.32),
      K.at(K.octagon({ 0.2, 0.2, 0.8, 0.8 }, 0.16), 0.42),
    })
    -- hatch: ring, lid, hinge block, bolts
    mesh:cylinder({ 0.35, 0.35, 0.65, 0.65 }, 0.04, { base = 0.42, segments = 20 })
    mesh:cylinder({ 0.38, 0.38, 0.62, 0.62 }, 0.03, { base = 0.46, segments = 20 })
    K.box(mesh, 0.45, 0.6, 0.55, 0.68, 0.42, 0.5)
    K.bolt_ring(mesh, 0.5, 0.5, 0.17, 8, 0.025, 0.42, 0.015, math.pi / 8)
    -- periscope block
    K.box(mesh, 0.62, 0.3, 0.7, 0.38, 0.42, 0.49)
    -- mantlet and stubs at the front (v0)
    K.bevel_box(mesh, { 0.36, 0.1, 0.64, 0.24 }, 0.16, 0.03, 0.16)
    K.hcyl(mesh, "t", 0.03, 0.12, 0.44, 0.24, 0.03, 10)
    K.hcyl(mesh, "t", 0.03, 0.12, 0.56, 0.24, 0.03, 10)
    -- stowage boxes on the flanks
    K.bevel_box(mesh, { 0.05, 0.38, 0.15, 0.62 }, 0.12, 0.02, 0.1)
    K.bevel_box(mesh, { 0.85, 0.38, 0.95, 0.62 }, 0.12, 0.02, 0.1)
    -- rear bustle
    K.box(mesh, 0.32, 0.8, 0.68, 0.9, 0.1, 0.26)
  end,
}
