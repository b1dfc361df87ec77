-- A low hull with a long sloped glacis and a flat deck: an octagonal turret
-- with an offset hatch and a mantlet, engine-deck slats on one side of it, side
-- skirts and headlamp boxes. The deck on the other side of the turret is clear.
local K = require "kitlib.shapes"

return {
  name = "turret_glacis",
  tags = { "turret", "armour", "vent" },
  tops = { { rect = { 0.07, 0.46, 0.28, 0.9 }, height = 0.34 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    K.extrude(mesh, "s", 0.05, 0.95, {
      { 0.04, 0.06 }, { 0.96, 0.06 }, { 0.96, 0.34 }, { 0.42, 0.34 }, { 0.04, 0.14 },
    })
    -- side skirts
    K.box(mesh, 0.02, 0.2, 0.05, 0.94, 0.06, 0.24)
    K.box(mesh, 0.95, 0.2, 0.98, 0.94, 0.06, 0.24)
    -- turret
    K.oct_box(mesh, { 0.3, 0.44, 0.7, 0.84 }, 0.14, 0.1, 0.03, 0.34)
    mesh:cylinder({ 0.36, 0.6, 0.5, 0.74 }, 0.03, { base = 0.48, segments = 16 })
    K.box(mesh, 0.55, 0.56, 0.64, 0.65, 0.48, 0.54)
    K.bevel_box(mesh, { 0.4, 0.36, 0.6, 0.48 }, 0.1, 0.02, 0.34)
    K.hcyl(mesh, "t", 0.3, 0.38, 0.5, 0.4, 0.035, 10)
    -- engine-deck slats on the right of the turret
    for k = 0, 4 do
      local s = 0.75 + k * 0.037
      K.box(mesh, s, 0.5, s + 0.02, 0.9, 0.34, 0.37)
    end
    -- headlamp boxes on the glacis
    K.box(mesh, 0.12, 0.06, 0.2, 0.13, 0.06, 0.2)
    K.box(mesh, 0.8, 0.06, 0.88, 0.13, 0.06, 0.2)
    -- glacis plate bolts
    mesh:wedge({ 0.3, 0.14, 0.7, 0.3 }, 0.14, "v1", { base = 0.14 })
  end,
}
