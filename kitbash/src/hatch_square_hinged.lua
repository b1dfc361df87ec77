-- A square armoured hatch: a raised rim frame around a recessed lid with two
-- stiffening ribs, twin hinge knuckles on one side and a latch on the other.
local K = require "kitlib.shapes"

return {
  name = "hatch_square_hinged",
  tags = { "hatch", "armour" },
  tops = { { rect = { 0.26, 0.41, 0.74, 0.59 }, height = 0.13 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.07, 0.02)
    K.frame(mesh, { 0.1, 0.1, 0.9, 0.9 }, { 0.2, 0.2, 0.8, 0.8 }, 0.07, 0.19)
    K.bevel_box(mesh, { 0.2, 0.2, 0.8, 0.8 }, 0.06, 0.02, 0.07)
    K.box(mesh, 0.26, 0.34, 0.74, 0.4, 0.13, 0.18)
    K.box(mesh, 0.26, 0.6, 0.74, 0.66, 0.13, 0.18)
    -- hinges on v1
    for _, s in ipairs({ 0.25, 0.6 }) do
      K.box(mesh, s, 0.82, s + 0.15, 0.92, 0.07, 0.22)
      K.hcyl(mesh, "s", s - 0.02, s + 0.17, 0.86, 0.23, 0.045, 10)
      K.box(mesh, s + 0.02, 0.68, s + 0.13, 0.84, 0.13, 0.21)
    end
    -- latch on v0
    K.box(mesh, 0.42, 0.04, 0.58, 0.14, 0.07, 0.2)
    mesh:wedge({ 0.42, 0.14, 0.58, 0.26 }, 0.06, "v0", { base = 0.13 })
    -- rim bolts
    for _, c in ipairs({ { 0.15, 0.15 }, { 0.85, 0.15 }, { 0.15, 0.85 }, { 0.85, 0.85 } }) do
      K.bolt(mesh, c[1], c[2], 0.04, 0.19, 0.02)
    end
    K.bolt_row(mesh, 0.15, 0.3, 0.15, 0.7, 4, 0.03, 0.19, 0.015)
    K.bolt_row(mesh, 0.85, 0.3, 0.85, 0.7, 4, 0.03, 0.19, 0.015)
  end,
}
