-- An intake hood: a sloped face of raised louvre slats between cheek plates,
-- rising to a flat crown (clear) at the back.
local K = require "kitlib.shapes"

local function along(u) -- a point on the slope, u in [0, 1]
  return 0.08 + 0.62 * u, 0.26 + 0.24 * u
end

return {
  name = "vent_louvre_hood",
  tags = { "vent", "armour" },
  tops = { { rect = { 0.12, 0.72, 0.88, 0.91 }, height = 0.5 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.08, 0.02)
    K.extrude(mesh, "s", 0.1, 0.9, {
      { 0.06, 0.08 }, { 0.92, 0.08 }, { 0.92, 0.5 }, { 0.7, 0.5 }, { 0.08, 0.26 }, { 0.06, 0.24 },
    })
    -- cheek plates, a little proud of the hood
    for _, s in ipairs({ { 0.06, 0.1 }, { 0.9, 0.94 } }) do
      K.extrude(mesh, "s", s[1], s[2], {
        { 0.04, 0.08 }, { 0.94, 0.08 }, { 0.94, 0.54 }, { 0.7, 0.54 }, { 0.06, 0.3 }, { 0.04, 0.28 },
      })
    end
    -- louvres: each a slat standing proud of the slope, its upper edge lifted
    local n = 7
    for k = 0, n - 1 do
      local u0, u1 = (k + 0.15) / n, (k + 0.85) / n
      local t0, h0 = along(u0)
      local t1, h1 = along(u1)
      K.extrude(mesh, "s", 0.14, 0.86, {
        { t0, h0 - 0.01 }, { t1, h1 - 0.01 }, { t1, h1 + 0.045 }, { t0, h0 + 0.02 },
      })
    end
    K.box(mesh, 0.12, 0.02, 0.3, 0.07, 0.08, 0.14)
    K.box(mesh, 0.7, 0.02, 0.88, 0.07, 0.08, 0.14)
  end,
}
