-- A manifold block (its top clear) taking three flanged pipes from one side
-- and two larger ones from the other, each line on a sleeper.
local K = require "kitlib.shapes"

return {
  name = "manifold_pipes",
  tags = { "valve", "conduit" },
  tops = { { rect = { 0.39, 0.1, 0.61, 0.9 }, height = 0.4 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    K.bevel_box(mesh, { 0.36, 0.06, 0.64, 0.94 }, 0.34, 0.03, 0.06)
    K.box(mesh, 0.1, 0.08, 0.16, 0.92, 0.06, 0.14)
    for _, t in ipairs({ 0.22, 0.5, 0.78 }) do
      K.hcyl(mesh, "s", 0.0, 0.37, t, 0.18, 0.07, 12)
      K.hcyl(mesh, "s", 0.28, 0.36, t, 0.18, 0.09, 12)
    end
    K.box(mesh, 0.84, 0.12, 0.9, 0.88, 0.06, 0.14)
    for _, t in ipairs({ 0.3, 0.7 }) do
      K.hcyl(mesh, "s", 0.63, 1.0, t, 0.21, 0.09, 14)
      K.hcyl(mesh, "s", 0.64, 0.71, t, 0.21, 0.115, 14)
    end
    K.bolt_row(mesh, 0.05, 0.1, 0.05, 0.9, 5, 0.03, 0.06, 0.015)
  end,
}
