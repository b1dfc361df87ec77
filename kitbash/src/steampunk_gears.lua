-- A gear train lying level: a large spur gear meshed with a smaller one,
-- their axles in a riveted frame, a bevel pinion on the small one.
local K = require "kitlib.shapes"
local S = require "kitlib.steam"

local TAU = 2 * math.pi

local function gear(mesh, cs, ct, r, base, h, teeth)
  mesh:cylinder(K.around(cs, ct, r), h, { base = base, segments = 2 * teeth })
  for k = 0, teeth - 1 do
    local a = TAU * (k + 0.5) / teeth
    local c, s = math.cos(a), math.sin(a)
    local w = 0.4 * TAU * r / teeth
    local function p(radial, side) return { cs + radial * c - side * s, ct + radial * s + side * c } end
    K.prism(mesh, { p(r * 0.96, -w / 2), p(r * 1.12, -w / 3), p(r * 1.12, w / 3), p(r * 0.96, w / 2) }, base, base + h)
  end
  K.annulus(mesh, cs, ct, 0.7 * r, 0.5 * r, base + h, base + h + 0.02, 2 * teeth)
  mesh:cylinder(K.around(cs, ct, 0.16 * r), 0.08, { base = base + h, segments = 10 })
end

return {
  name = "steampunk_gears",
  tags = { "steampunk", "gear", "brass" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.06, 0.02)
    K.frame(mesh, { 0.02, 0.02, 0.98, 0.98 }, { 0.06, 0.06, 0.94, 0.94 }, 0.06, 0.14)
    S.rivets(mesh, 0.04, 0.04, 0.96, 0.04, 10, 0.14, 0.02)
    S.rivets(mesh, 0.04, 0.96, 0.96, 0.96, 10, 0.14, 0.02)
    gear(mesh, 0.4, 0.44, 0.3, 0.1, 0.07, 18)
    gear(mesh, 0.78, 0.72, 0.14, 0.12, 0.09, 10)
    mesh:cylinder(K.around(0.78, 0.72, 0.06), 0.12, { base = 0.21, segments = 10 })
    mesh:cone(K.around(0.78, 0.72, 0.09), 0.06, { base = 0.33, segments = 12 })
  end,
}
