-- A main engine for engine nodes: a deep round nozzle in an armoured square
-- housing. The nozzle is a tall ring wall round a low floor, so its throat
-- shows dark, with a stepped inner ring and a cone plug in the middle;
-- cooling ribs run down two sides of the housing.
local K = require "kitlib.shapes"

return {
  name = "engine_nozzle_deep",
  tags = { "engine" },
  tops = {
    { rect = { 0.02, 0.02, 0.13, 0.13 }, height = 0.5 },
    { rect = { 0.87, 0.87, 0.98, 0.98 }, height = 0.5 },
  },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.15, 0.02)
    K.annulus(mesh, 0.5, 0.5, 0.47, 0.39, 0.15, 0.62, 32)
    K.annulus(mesh, 0.5, 0.5, 0.5, 0.46, 0.56, 0.66, 32)
    K.annulus(mesh, 0.5, 0.5, 0.39, 0.3, 0.15, 0.24, 28)
    K.frustum(mesh, K.around(0.5, 0.5, 0.14), 0.15, K.around(0.5, 0.5, 0.04), 0.44, 16)
    -- the housing's corners, up to the ring
    for _, c in ipairs({ { 0, 0, 1, 1 }, { 1, 0, -1, 1 }, { 0, 1, 1, -1 }, { 1, 1, -1, -1 } }) do
      local s, t, ds, dt = c[1], c[2], c[3], c[4]
      K.prism(mesh, { { s, t }, { s + 0.36 * ds, t }, { s, t + 0.36 * dt } }, 0.15, 0.5)
    end
    for k = 0, 6 do
      local s = 0.16 + 0.1 * k
      K.box(mesh, s, 0.0, s + 0.04, 0.03, 0.15, 0.4)
      K.box(mesh, s, 0.97, s + 0.04, 1.0, 0.15, 0.4)
    end
  end,
}
