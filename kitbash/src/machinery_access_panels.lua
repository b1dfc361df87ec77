-- A bevelled equipment box with four raised access panels on top (two with
-- handles, two clear between their corner bolts) and louvre bars on a flank.
local K = require "kitlib.shapes"

return {
  name = "machinery_access_panels",
  tags = { "machinery", "vent" },
  tops = {
    { rect = { 0.18, 0.18, 0.43, 0.43 }, height = 0.425 },
    { rect = { 0.57, 0.57, 0.82, 0.82 }, height = 0.425 },
  },
  build = function(mesh)
    K.box(mesh, 0, 0, 1, 1, 0, 0.05)
    K.bevel_box(mesh, { 0.05, 0.05, 0.95, 0.95 }, 0.35, 0.04, 0.05)
    local panels = { { 0.13, 0.13, 0.48, 0.48 }, { 0.52, 0.13, 0.87, 0.48 }, { 0.13, 0.52, 0.48, 0.87 }, { 0.52, 0.52, 0.87, 0.87 } }
    for k, r in ipairs(panels) do
      K.bevel_box(mesh, r, 0.025, 0.01, 0.4)
      for _, c in ipairs({ { r[1] + 0.03, r[2] + 0.03 }, { r[3] - 0.03, r[2] + 0.03 }, { r[1] + 0.03, r[4] - 0.03 }, { r[3] - 0.03, r[4] - 0.03 } }) do
        K.bolt(mesh, c[1], c[2], 0.025, 0.425, 0.012)
      end
      if k == 2 or k == 3 then
        local cs, ct = 0.5 * (r[1] + r[3]), 0.5 * (r[2] + r[4])
        K.box(mesh, cs - 0.08, ct - 0.015, cs - 0.06, ct + 0.015, 0.425, 0.46)
        K.box(mesh, cs + 0.06, ct - 0.015, cs + 0.08, ct + 0.015, 0.425, 0.46)
        K.box(mesh, cs - 0.08, ct - 0.015, cs + 0.08, ct + 0.015, 0.46, 0.48)
      end
    end
    for k = 0, 3 do
      local h = 0.12 + k * 0.055
      K.box(mesh, 0.02, 0.3, 0.06, 0.7, h, h + 0.025)
    end
    K.bolt_row(mesh, 0.1, 0.025, 0.9, 0.025, 7, 0.025, 0.05, 0.012)
  end,
}
