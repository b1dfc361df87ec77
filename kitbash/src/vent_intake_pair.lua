-- Twin intakes: two raised slat boxes either side of a bolted spine.
local K = require "kitlib.shapes"

return {
  name = "vent_intake_pair",
  tags = { "vent", "greeble" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    for _, tt in ipairs({ { 0.05, 0.45 }, { 0.55, 0.95 } }) do
      local t0, t1 = tt[1], tt[2]
      -- a frame with bevelled outer faces
      K.frame(mesh, { 0.06, t0, 0.94, t1 }, { 0.12, t0 + 0.06, 0.88, t1 - 0.06 }, 0.06, 0.3)
      mesh:wedge({ 0.02, t0, 0.06, t1 }, 0.18, "u1", { base = 0.06 })
      mesh:wedge({ 0.94, t0, 0.98, t1 }, 0.18, "u0", { base = 0.06 })
      for k = 0, 6 do
        local s = 0.14 + k * 0.105
        K.box(mesh, s, t0 + 0.06, s + 0.045, t1 - 0.06, 0.06, 0.24)
      end
    end
    K.box(mesh, 0.1, 0.45, 0.9, 0.55, 0.06, 0.16)
    K.bolt_row(mesh, 0.15, 0.5, 0.85, 0.5, 6, 0.035, 0.16, 0.02)
  end,
}
