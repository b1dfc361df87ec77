-- Two horizontal tanks on three cross cradles, strapped, joined over the
-- middle cradle by a valve block and a crossover pipe.
local K = require "kitlib.shapes"

return {
  name = "tank_twin_horizontal",
  tags = { "tank", "valve" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    for _, t in ipairs({ 0.28, 0.72 }) do
      K.capsule(mesh, "s", 0.05, 0.95, t, 0.3, 0.2, 16, 0.07, 3)
    end
    for _, s in ipairs({ 0.18, 0.5, 0.82 }) do
      K.box(mesh, s - 0.035, 0.04, s + 0.035, 0.96, 0.06, 0.2)
      if s ~= 0.5 then
        K.hcyl(mesh, "s", s - 0.025, s + 0.025, 0.28, 0.3, 0.215, 16)
        K.hcyl(mesh, "s", s - 0.025, s + 0.025, 0.72, 0.3, 0.215, 16)
      end
    end
    K.bevel_box(mesh, { 0.43, 0.42, 0.57, 0.58 }, 0.36, 0.02, 0.2)
    K.hcyl(mesh, "t", 0.26, 0.74, 0.5, 0.5, 0.035, 10)
    mesh:cylinder({ 0.46, 0.46, 0.54, 0.54 }, 0.06, { base = 0.56, segments = 10 })
  end,
}
