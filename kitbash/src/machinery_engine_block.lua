-- An engine block: a bevelled block and head (clear), a row of exhaust stubs
-- into a collector on brackets, and an intake plenum on the far side.
local K = require "kitlib.shapes"

return {
  name = "machinery_engine_block",
  tags = { "machinery", "conduit", "engine" },
  tops = { { rect = { 0.19, 0.33, 0.81, 0.67 }, height = 0.44 } },
  build = function(mesh)
    K.box(mesh, 0, 0, 1, 1, 0, 0.04)
    K.bevel_box(mesh, { 0.06, 0.12, 0.94, 0.88 }, 0.3, 0.04, 0.04)
    K.bevel_box(mesh, { 0.16, 0.3, 0.84, 0.7 }, 0.1, 0.03, 0.34)
    for _, s in ipairs({ 0.25, 0.42, 0.58, 0.75 }) do
      K.hcyl(mesh, "t", 0.05, 0.14, s, 0.26, 0.04, 10)
    end
    K.hcyl(mesh, "s", 0.1, 0.9, 0.06, 0.24, 0.05, 12)
    K.box(mesh, 0.12, 0.02, 0.18, 0.11, 0.04, 0.22)
    K.box(mesh, 0.82, 0.02, 0.88, 0.11, 0.04, 0.22)
    K.hcyl(mesh, "s", 0.2, 0.8, 0.92, 0.2, 0.06, 12)
    for _, s in ipairs({ 0.3, 0.5, 0.7 }) do
      K.box(mesh, s - 0.03, 0.86, s + 0.03, 0.96, 0.04, 0.2)
    end
    K.bolt_row(mesh, 0.12, 0.2, 0.12, 0.8, 4, 0.03, 0.34, 0.015)
    K.bolt_row(mesh, 0.88, 0.2, 0.88, 0.8, 4, 0.03, 0.34, 0.015)
  end,
}
