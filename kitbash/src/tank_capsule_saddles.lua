-- A horizontal capsule tank lying on two saddles, strapped over them, with a
-- flanged valve on top and anchor bolts at the saddle feet.
local K = require "kitlib.shapes"

return {
  name = "tank_capsule_saddles",
  tags = { "tank" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    K.capsule(mesh, "s", 0.03, 0.97, 0.5, 0.36, 0.27, 20, 0.12, 4)
    for _, s in ipairs({ 0.2, 0.7 }) do
      K.box(mesh, s, 0.18, s + 0.1, 0.82, 0.06, 0.2)
      K.box(mesh, s - 0.02, 0.14, s + 0.12, 0.86, 0.06, 0.1)
      K.hcyl(mesh, "s", s + 0.02, s + 0.08, 0.5, 0.36, 0.285, 20)
      K.bolt(mesh, s - 0.0, 0.16, 0.03, 0.1, 0.015)
      K.bolt(mesh, s + 0.1, 0.16, 0.03, 0.1, 0.015)
      K.bolt(mesh, s - 0.0, 0.84, 0.03, 0.1, 0.015)
      K.bolt(mesh, s + 0.1, 0.84, 0.03, 0.1, 0.015)
    end
    mesh:cylinder({ 0.43, 0.43, 0.57, 0.57 }, 0.04, { base = 0.6, segments = 12 })
    mesh:cylinder({ 0.46, 0.46, 0.54, 0.54 }, 0.1, { base = 0.6, segments = 10 })
    K.box(mesh, 0.44, 0.48, 0.56, 0.52, 0.7, 0.73)
  end,
}
