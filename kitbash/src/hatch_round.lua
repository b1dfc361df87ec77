-- A round hatch in a square collar: a stepped rim ringed with bolts, a
-- chamfered lid with a grip, a hinge block and pin, anchor bolts on the plate.
local K = require "kitlib.shapes"

return {
  name = "hatch_round",
  tags = { "hatch", "armour" },
  tops = { { rect = { 0.37, 0.38, 0.63, 0.63 }, height = 0.28 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.08, 0.025)
    K.bevel_box(mesh, { 0.12, 0.12, 0.88, 0.88 }, 0.08, 0.03, 0.08)
    mesh:cylinder({ 0.2, 0.2, 0.8, 0.8 }, 0.06, { base = 0.16, segments = 24 })
    K.frustum(mesh, { 0.25, 0.25, 0.75, 0.75 }, 0.22, { 0.3, 0.3, 0.7, 0.7 }, 0.28, 24)
    K.bolt_ring(mesh, 0.5, 0.5, 0.275, 12, 0.03, 0.22, 0.015)
    -- grip
    K.box(mesh, 0.45, 0.33, 0.55, 0.36, 0.28, 0.31)
    -- hinge
    K.box(mesh, 0.38, 0.72, 0.62, 0.86, 0.16, 0.27)
    K.hcyl(mesh, "s", 0.35, 0.65, 0.8, 0.27, 0.035, 10)
    -- anchor bolts
    for _, c in ipairs({ { 0.06, 0.06 }, { 0.94, 0.06 }, { 0.06, 0.94 }, { 0.94, 0.94 } }) do
      K.bolt(mesh, c[1], c[2], 0.04, 0.08, 0.02)
    end
  end,
}
