-- A bundle of five pipes of different bores running through three clamp
-- blocks, the caps bolted between the pipes.
local K = require "kitlib.shapes"

return {
  name = "conduit_bundle",
  tags = { "conduit" },
  tops = {},
  build = function(mesh)
    local pipes = { { 0.12, 0.08 }, { 0.31, 0.1 }, { 0.5, 0.06 }, { 0.66, 0.09 }, { 0.86, 0.1 } }
    for _, p in ipairs(pipes) do
      K.hcyl(mesh, "t", 0.0, 1.0, p[1], 0.18, p[2], 14)
    end
    for _, t in ipairs({ 0.06, 0.45, 0.84 }) do
      K.box(mesh, 0.0, t, 1.0, t + 0.1, 0.0, 0.16)
      K.box(mesh, 0.01, t + 0.01, 0.99, t + 0.09, 0.16, 0.24)
      for _, s in ipairs({ 0.215, 0.405, 0.58, 0.76 }) do
        K.bolt(mesh, s, t + 0.05, 0.035, 0.24, 0.02)
      end
    end
  end,
}
