-- A valve manifold: a flanged header along the panel, three valve bonnets
-- rising from it, each with its handwheel, on two cradles.
local K = require "kitlib.shapes"
local S = require "kitlib.steam"

return {
  name = "steampunk_valves",
  tags = { "steampunk", "valve", "brass" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0.2, 1, 0.8 }, 0.05, 0.015)
    for _, s in ipairs({ 0.08, 0.86 }) do K.box(mesh, s, 0.34, s + 0.06, 0.66, 0.05, 0.16) end
    K.hcyl(mesh, "s", 0.0, 1.0, 0.5, 0.22, 0.09, 16)
    for _, s in ipairs({ 0.04, 0.96 }) do S.flange(mesh, "s", s, 0.5, 0.22, 0.09, 16) end
    for k, s in ipairs({ 0.24, 0.5, 0.76 }) do
      mesh:cylinder(K.around(s, 0.5, 0.08), 0.16, { base = 0.22, segments = 12 })
      mesh:cylinder(K.around(s, 0.5, 0.1), 0.03, { base = 0.36, segments = 12 })
      S.handwheel(mesh, s, 0.5, k == 2 and 0.13 or 0.1, 0.52 + 0.04 * (k % 2), 0.39)
    end
  end,
}
