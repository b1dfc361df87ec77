-- A centrifugal pump set: a bolted volute drum with a flanged top inlet and
-- a side outlet, coupled to a motor on feet.
local K = require "kitlib.shapes"

return {
  name = "pump_inline",
  tags = { "pump", "machinery", "conduit" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    mesh:cylinder(K.around(0.34, 0.52, 0.28), 0.28, { base = 0.06, segments = 24 })
    mesh:cylinder(K.around(0.34, 0.52, 0.22), 0.04, { base = 0.34, segments = 24 })
    K.bolt_ring(mesh, 0.34, 0.52, 0.25, 12, 0.025, 0.34, 0.012)
    mesh:cylinder(K.around(0.34, 0.52, 0.1), 0.14, { base = 0.38, segments = 14 })
    mesh:cylinder(K.around(0.34, 0.52, 0.13), 0.04, { base = 0.48, segments = 14 })
    K.hcyl(mesh, "t", 0.02, 0.4, 0.34, 0.2, 0.09, 14)
    K.hcyl(mesh, "t", 0.02, 0.07, 0.34, 0.2, 0.12, 14)
    K.box(mesh, 0.28, 0.08, 0.4, 0.16, 0.06, 0.12)
    -- coupling and motor
    K.hcyl(mesh, "s", 0.56, 0.66, 0.52, 0.24, 0.06, 10)
    K.hcyl(mesh, "s", 0.64, 0.96, 0.52, 0.24, 0.16, 18)
    K.hfrustum(mesh, "s", 0.96, 0.16, 0.99, 0.12, 0.52, 0.24, 18)
    K.hcyl(mesh, "s", 0.72, 0.75, 0.52, 0.24, 0.175, 18)
    K.hcyl(mesh, "s", 0.85, 0.88, 0.52, 0.24, 0.175, 18)
    K.box(mesh, 0.68, 0.38, 0.92, 0.66, 0.06, 0.12)
    K.box(mesh, 0.74, 0.46, 0.86, 0.58, 0.38, 0.46)
  end,
}
