-- A gate valve on a flanged line: a pipe on two sleepers through a bevelled
-- valve body, a bonnet and stem, and a spoked handwheel.
local K = require "kitlib.shapes"

return {
  name = "valve_wheel",
  tags = { "valve", "conduit" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    K.hcyl(mesh, "s", 0.0, 1.0, 0.5, 0.2, 0.1, 16)
    for _, s in ipairs({ 0.08, 0.84 }) do
      K.box(mesh, s, 0.36, s + 0.08, 0.64, 0.06, 0.16)
    end
    K.hcyl(mesh, "s", 0.26, 0.32, 0.5, 0.2, 0.13, 16)
    K.hcyl(mesh, "s", 0.68, 0.74, 0.5, 0.2, 0.13, 16)
    K.bevel_box(mesh, { 0.32, 0.3, 0.68, 0.7 }, 0.3, 0.03, 0.06)
    mesh:cylinder(K.around(0.5, 0.5, 0.1), 0.14, { base = 0.36, segments = 12 })
    mesh:cylinder(K.around(0.5, 0.5, 0.12), 0.03, { base = 0.44, segments = 12 })
    mesh:cylinder(K.around(0.5, 0.5, 0.03), 0.12, { base = 0.5, segments = 8 })
    K.annulus(mesh, 0.5, 0.5, 0.2, 0.16, 0.6, 0.64, 16)
    K.box(mesh, 0.33, 0.485, 0.67, 0.515, 0.605, 0.635)
    K.box(mesh, 0.485, 0.33, 0.515, 0.67, 0.605, 0.635)
    mesh:cylinder(K.around(0.5, 0.5, 0.045), 0.08, { base = 0.58, segments = 8 })
    K.bolt_row(mesh, 0.35, 0.33, 0.65, 0.33, 2, 0.03, 0.36, 0.015)
    K.bolt_row(mesh, 0.35, 0.67, 0.65, 0.67, 2, 0.03, 0.36, 0.015)
  end,
}
