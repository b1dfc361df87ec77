-- Two banks of raked fins falling away from a capped central spine, fed by
-- manifolds along both ends.
local K = require "kitlib.shapes"

return {
  name = "radiator_double_bank",
  tags = { "radiator", "machinery" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.08, 0.02)
    K.bevel_box(mesh, { 0.41, 0.03, 0.59, 0.97 }, 0.42, 0.03, 0.08)
    local n = 10
    for k = 0, n - 1 do
      local t = 0.1 + k * 0.08
      mesh:wedge({ 0.06, t, 0.42, t + 0.04 }, 0.34, "u1", { base = 0.08 })
      mesh:wedge({ 0.58, t, 0.94, t + 0.04 }, 0.34, "u0", { base = 0.08 })
    end
    for k = 0, 5 do
      local t = 0.1 + k * 0.14
      mesh:cylinder({ 0.455, t, 0.545, t + 0.09 }, 0.05, { base = 0.5, segments = 10 })
    end
    K.hcyl(mesh, "s", 0.04, 0.96, 0.055, 0.125, 0.04, 10)
    K.hcyl(mesh, "s", 0.04, 0.96, 0.945, 0.125, 0.04, 10)
  end,
}
