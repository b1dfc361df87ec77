-- A radiator whose fins rise in an arch, between rails carrying two coolant
-- lines on clamps.
local K = require "kitlib.shapes"

return {
  name = "radiator_stepped",
  tags = { "radiator", "conduit" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.1, 0.03)
    K.box(mesh, 0.03, 0.05, 0.97, 0.12, 0.1, 0.3)
    K.box(mesh, 0.03, 0.88, 0.97, 0.95, 0.1, 0.3)
    local n = 9
    for k = 0, n - 1 do
      local s = 0.07 + k * 0.1
      local h = 0.32 + 0.34 * math.sin(math.pi * (k + 0.5) / n)
      K.box(mesh, s, 0.12, s + 0.055, 0.88, 0.1, h)
    end
    for _, t in ipairs({ 0.085, 0.915 }) do
      K.hcyl(mesh, "s", 0.0, 1.0, t, 0.335, 0.035, 10)
      for _, s in ipairs({ 0.15, 0.5, 0.85 }) do
        K.box(mesh, s - 0.03, t - 0.045, s + 0.03, t + 0.045, 0.3, 0.38)
      end
    end
  end,
}
