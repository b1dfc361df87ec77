-- A vertical boiler: a banded drum on an octagonal plinth, a domed crown
-- with a flue rising from it, a round gauge on a bracket and a firebox door.
local K = require "kitlib.shapes"
local S = require "kitlib.steam"

return {
  name = "steampunk_boiler_vertical",
  tags = { "steampunk", "boiler", "iron" },
  tops = {
    { rect = { 0.03, 0.03, 0.18, 0.18 }, height = 0.1 },
    { rect = { 0.82, 0.82, 0.97, 0.97 }, height = 0.1 },
  },
  build = function(mesh)
    K.oct_box(mesh, { 0, 0, 1, 1 }, 0.1, 0.22, 0.03)
    mesh:cylinder({ 0.16, 0.16, 0.84, 0.84 }, 0.78, { base = 0.1, segments = 28 })
    for _, h in ipairs({ 0.26, 0.5, 0.74 }) do
      mesh:cylinder({ 0.14, 0.14, 0.86, 0.86 }, 0.035, { base = h, segments = 28 })
    end
    K.dome(mesh, { 0.16, 0.16, 0.84, 0.84 }, 0.88, 0.14, 28, 4)
    mesh:cylinder(K.around(0.5, 0.5, 0.08), 0.42, { base = 0.96, segments = 12 })
    mesh:cylinder(K.around(0.5, 0.5, 0.1), 0.04, { base = 1.34, segments = 12 })
    K.box(mesh, 0.4, 0.12, 0.6, 0.17, 0.14, 0.32)
    K.box(mesh, 0.82, 0.44, 0.92, 0.56, 0.5, 0.56)
    S.gauge(mesh, 0.88, 0.5, 0.07, 0.6, 0.8)
    K.bolt_ring(mesh, 0.5, 0.5, 0.4, 10, 0.035, 0.1, 0.02)
  end,
}
