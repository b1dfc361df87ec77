-- A large ribbed conduit on two cradles, flanked by two small clamped lines.
local K = require "kitlib.shapes"

return {
  name = "conduit_ribbed",
  tags = { "conduit" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.05, 0.015)
    K.hcyl(mesh, "s", 0.0, 1.0, 0.5, 0.3, 0.22, 20)
    for k = 0, 9 do
      local s = 0.035 + k * 0.1
      K.hcyl(mesh, "s", s, s + 0.03, 0.5, 0.3, 0.25, 20)
    end
    for _, s in ipairs({ 0.2, 0.8 }) do
      K.box(mesh, s - 0.06, 0.22, s + 0.06, 0.78, 0.05, 0.2)
    end
    for _, t in ipairs({ 0.12, 0.88 }) do
      K.hcyl(mesh, "s", 0.0, 1.0, t, 0.11, 0.05, 10)
      for _, s in ipairs({ 0.35, 0.65 }) do
        K.box(mesh, s - 0.03, t - 0.065, s + 0.03, t + 0.065, 0.05, 0.18)
      end
    end
  end,
}
