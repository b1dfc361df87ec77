-- A screw propeller pointing away from the hull, for engine nodes: a shaft
-- housing with a thrust collar, a hub and four broad raked blades.
local K = require "kitlib.shapes"

return {
  name = "steampunk_propeller",
  tags = { "steampunk", "engine", "brass" },
  tops = {},
  build = function(mesh)
    K.oct_box(mesh, { 0.02, 0.02, 0.98, 0.98 }, 0.1, 0.24, 0.03)
    K.frustum(mesh, K.around(0.5, 0.5, 0.2), 0.1, K.around(0.5, 0.5, 0.12), 0.34, 16)
    mesh:cylinder(K.around(0.5, 0.5, 0.15), 0.05, { base = 0.22, segments = 16 })
    mesh:cylinder(K.around(0.5, 0.5, 0.1), 0.18, { base = 0.34, segments = 16 })
    mesh:cone(K.around(0.5, 0.5, 0.1), 0.12, { base = 0.52, segments = 16 })
    for k = 0, 3 do
      K.blade(mesh, 0.5, 0.5, math.pi / 2 * k + 0.3, 0.08, 0.46, 0.22, 0.43, 0.12, 0.02)
    end
  end,
}
