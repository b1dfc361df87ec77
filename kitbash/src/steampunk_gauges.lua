-- A gauge board: a riveted cabinet with three pressure gauges on its top,
-- the pipes that feed them and a brass plate for the name.
local K = require "kitlib.shapes"
local S = require "kitlib.steam"

return {
  name = "steampunk_gauges",
  tags = { "steampunk", "gauge", "brass" },
  tops = { { rect = { 0.1, 0.06, 0.9, 0.2 }, height = 0.36 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0.02, 0.02, 0.98, 0.98 }, 0.34, 0.03)
    K.box(mesh, 0.08, 0.04, 0.92, 0.22, 0.34, 0.36)
    S.gauge(mesh, 0.25, 0.62, 0.16, 0.42, 0.6)
    S.gauge(mesh, 0.62, 0.66, 0.2, 0.42, 2.1)
    S.gauge(mesh, 0.84, 0.36, 0.1, 0.4, 4.0)
    K.hcyl(mesh, "t", 0.22, 0.98, 0.25, 0.42, 0.02, 8)
    K.hcyl(mesh, "t", 0.22, 0.98, 0.62, 0.42, 0.025, 8)
    S.rivets(mesh, 0.06, 0.06, 0.94, 0.06, 9, 0.34)
    S.rivets(mesh, 0.06, 0.94, 0.94, 0.94, 9, 0.34)
  end,
}
