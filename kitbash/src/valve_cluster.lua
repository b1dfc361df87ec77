-- Three flanged risers with valve caps, branching into a header on saddles;
-- the outer valves carry actuators, the middle cap is clear.
local K = require "kitlib.shapes"

return {
  name = "valve_cluster",
  tags = { "valve", "conduit", "pump" },
  tops = { { rect = { 0.41, 0.33, 0.59, 0.51 }, height = 0.5 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    K.hcyl(mesh, "s", 0.02, 0.98, 0.78, 0.16, 0.08, 14)
    K.box(mesh, 0.06, 0.68, 0.14, 0.88, 0.06, 0.13)
    K.box(mesh, 0.86, 0.68, 0.94, 0.88, 0.06, 0.13)
    for _, s in ipairs({ 0.2, 0.5, 0.8 }) do
      mesh:cylinder(K.around(s, 0.42, 0.08), 0.36, { base = 0.06, segments = 12 })
      mesh:cylinder(K.around(s, 0.42, 0.11), 0.04, { base = 0.2, segments = 12 })
      mesh:cuboid(K.around(s, 0.42, 0.09), 0.08, { base = 0.42 })
      K.hcyl(mesh, "t", 0.42, 0.78, s, 0.16, 0.05, 10)
      if s ~= 0.5 then
        mesh:cylinder(K.around(s, 0.42, 0.05), 0.1, { base = 0.5, segments = 10 })
        K.box(mesh, s - 0.07, 0.4, s + 0.07, 0.44, 0.56, 0.59)
      end
    end
    K.bolt_row(mesh, 0.1, 0.06, 0.9, 0.06, 7, 0.03, 0.06, 0.015)
  end,
}
