-- A ship's funnel pointing away from the hull, for engine nodes: an oval
-- banded stack on a riveted base, flared at the mouth, with a whistle beside it.
local K = require "kitlib.shapes"
local S = require "kitlib.steam"

return {
  name = "steampunk_funnel",
  tags = { "steampunk", "engine", "iron" },
  tops = { { rect = { 0.03, 0.03, 0.16, 0.16 }, height = 0.12 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.12, 0.03)
    S.rivets(mesh, 0.05, 0.05, 0.95, 0.05, 10, 0.12)
    S.rivets(mesh, 0.05, 0.95, 0.95, 0.95, 10, 0.12)
    K.frustum(mesh, { 0.14, 0.2, 0.86, 0.8 }, 0.12, { 0.18, 0.24, 0.82, 0.76 }, 0.4, 24)
    mesh:cylinder({ 0.18, 0.24, 0.82, 0.76 }, 0.7, { base = 0.4, segments = 24 })
    for _, h in ipairs({ 0.55, 0.8 }) do mesh:cylinder({ 0.16, 0.22, 0.84, 0.78 }, 0.05, { base = h, segments = 24 }) end
    K.frustum(mesh, { 0.18, 0.24, 0.82, 0.76 }, 1.1, { 0.1, 0.16, 0.9, 0.84 }, 1.22, 24)
    K.annulus(mesh, 0.5, 0.5, 0.4, 0.33, 1.22, 1.27, 24)
    mesh:cylinder(K.around(0.9, 0.9, 0.03), 0.3, { base = 0.12, segments = 8 })
    mesh:cone(K.around(0.9, 0.9, 0.045), 0.06, { base = 0.42, segments = 8 })
  end,
}
