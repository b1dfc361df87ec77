-- A tall stack: a square plinth, a round chimney with bands and a ladder of
-- rungs, a flared crown and a spark-arrester cap.
local K = require "kitlib.shapes"

return {
  name = "steampunk_chimney",
  tags = { "steampunk", "chimney", "iron" },
  tops = {
    { rect = { 0.03, 0.03, 0.2, 0.2 }, height = 0.3 },
    { rect = { 0.8, 0.8, 0.97, 0.97 }, height = 0.3 },
  },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.3, 0.04)
    K.bevel_box(mesh, { 0.16, 0.16, 0.84, 0.84 }, 0.14, 0.03, 0.3)
    mesh:cylinder({ 0.26, 0.26, 0.74, 0.74 }, 1.9, { base = 0.44, segments = 20 })
    for k = 1, 5 do
      mesh:cylinder({ 0.24, 0.24, 0.76, 0.76 }, 0.04, { base = 0.44 + 0.34 * k, segments = 20 })
    end
    K.frustum(mesh, { 0.26, 0.26, 0.74, 0.74 }, 2.34, { 0.16, 0.16, 0.84, 0.84 }, 2.5, 20)
    K.annulus(mesh, 0.5, 0.5, 0.34, 0.25, 2.5, 2.56, 20)
    mesh:cone({ 0.3, 0.3, 0.7, 0.7 }, 0.12, { base = 2.62, segments = 12 })
    for _, d in ipairs({ { 0.3, 0.3 }, { 0.7, 0.3 }, { 0.3, 0.7 }, { 0.7, 0.7 } }) do
      K.box(mesh, d[1] - 0.015, d[2] - 0.015, d[1] + 0.015, d[2] + 0.015, 2.5, 2.64)
    end
    for k = 0, 10 do
      K.box(mesh, 0.44, 0.735, 0.56, 0.755, 0.55 + 0.17 * k, 0.57 + 0.17 * k)
    end
  end,
}
