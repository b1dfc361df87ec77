-- A sensor pod in a yoke: a stepped turntable, two uprights carrying a
-- trunnion axle through an octagonal pod with a lens, top rails and a
-- rear box.
local K = require "kitlib.shapes"

return {
  name = "sensor_mount_pod",
  tags = { "sensor", "antenna", "turret" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.08, 0.025)
    mesh:cylinder({ 0.12, 0.12, 0.88, 0.88 }, 0.08, { base = 0.08, segments = 28 })
    mesh:cylinder({ 0.22, 0.22, 0.78, 0.78 }, 0.06, { base = 0.16, segments = 24 })
    K.bevel_box(mesh, { 0.2, 0.4, 0.3, 0.6 }, 0.42, 0.02, 0.16)
    K.bevel_box(mesh, { 0.7, 0.4, 0.8, 0.6 }, 0.42, 0.02, 0.16)
    K.hcyl(mesh, "s", 0.18, 0.82, 0.5, 0.48, 0.05, 10)
    K.extrude(mesh, "t", 0.24, 0.8, {
      { 0.34, 0.34 }, { 0.66, 0.34 }, { 0.7, 0.4 }, { 0.7, 0.56 }, { 0.66, 0.62 }, { 0.34, 0.62 }, { 0.3, 0.56 }, { 0.3, 0.4 },
    })
    K.hfrustum(mesh, "t", 0.25, 0.12, 0.16, 0.1, 0.5, 0.48, 16)
    K.hcyl(mesh, "t", 0.12, 0.17, 0.5, 0.48, 0.075, 16)
    K.box(mesh, 0.36, 0.3, 0.64, 0.36, 0.62, 0.66)
    K.bevel_box(mesh, { 0.4, 0.8, 0.6, 0.92 }, 0.16, 0.02, 0.4)
    K.box(mesh, 0.42, 0.5, 0.58, 0.7, 0.62, 0.66)
    K.bolt_ring(mesh, 0.5, 0.5, 0.35, 8, 0.03, 0.16, 0.015, math.pi / 8)
  end,
}
