-- A round grille: a drum housing with a rim and a hub, its top crossed by
-- parallel bars. The plate's corners are clear.
local K = require "kitlib.shapes"

return {
  name = "vent_round_grille",
  tags = { "vent", "fan" },
  tops = {
    { rect = { 0.02, 0.02, 0.17, 0.17 }, height = 0.08 },
    { rect = { 0.83, 0.02, 0.98, 0.17 }, height = 0.08 },
    { rect = { 0.02, 0.83, 0.17, 0.98 }, height = 0.08 },
    { rect = { 0.83, 0.83, 0.98, 0.98 }, height = 0.08 },
  },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.08, 0.02)
    mesh:cylinder({ 0.06, 0.06, 0.94, 0.94 }, 0.12, { base = 0.08, segments = 32 })
    K.annulus(mesh, 0.5, 0.5, 0.44, 0.38, 0.2, 0.27, 24)
    local R = 0.385
    for k = -5, 5 do
      local d = k * 0.066
      local L = math.sqrt(R * R - d * d) - 0.01
      if math.abs(d) > 0.07 then
        K.box(mesh, 0.5 - L, 0.5 + d - 0.012, 0.5 + L, 0.5 + d + 0.012, 0.2, 0.24)
      else
        -- bars meeting the hub
        K.box(mesh, 0.5 - L, 0.5 + d - 0.012, 0.42, 0.5 + d + 0.012, 0.2, 0.24)
        K.box(mesh, 0.58, 0.5 + d - 0.012, 0.5 + L, 0.5 + d + 0.012, 0.2, 0.24)
      end
    end
    mesh:cylinder({ 0.4, 0.4, 0.6, 0.6 }, 0.1, { base = 0.2, segments = 16 })
    K.bolt_ring(mesh, 0.5, 0.5, 0.05, 4, 0.03, 0.3, 0.015, math.pi / 4)
    K.bolt_ring(mesh, 0.5, 0.5, 0.41, 12, 0.03, 0.27, 0.015, math.pi / 12)
  end,
}
