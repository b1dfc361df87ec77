-- A horizontal riveted boiler on two saddles: a banded drum with dished
-- ends, a steam dome and a safety valve on top, a firebox with its door at
-- one end and a feed pipe along the flank.
local K = require "kitlib.shapes"
local S = require "kitlib.steam"

return {
  name = "steampunk_boiler",
  tags = { "steampunk", "boiler", "copper" },
  tops = { { rect = { 0.02, 0.2, 0.16, 0.8 }, height = 0.42 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0.08, 1, 0.92 }, 0.05, 0.015)
    for _, s in ipairs({ 0.26, 0.7 }) do
      K.extrude(mesh, "s", s, s + 0.07, { { 0.14, 0.05 }, { 0.86, 0.05 }, { 0.78, 0.2 }, { 0.22, 0.2 } })
    end
    S.banded_drum(mesh, "s", 0.2, 0.9, 0.5, 0.42, 0.3, 4, 24)
    K.hfrustum(mesh, "s", 0.9, 0.3, 0.96, 0.22, 0.5, 0.42, 24)
    K.bevel_box(mesh, { 0.02, 0.18, 0.2, 0.82 }, 0.42, 0.02, 0.05)
    K.box(mesh, 0.005, 0.36, 0.02, 0.64, 0.14, 0.34)
    K.bolt_row(mesh, 0.1, 0.2, 0.1, 0.8, 6, 0.025, 0.47, 0.012)
    mesh:cylinder(K.around(0.62, 0.5, 0.12), 0.14, { base = 0.68, segments = 16 })
    K.dome(mesh, K.around(0.62, 0.5, 0.12), 0.82, 0.06, 16, 3)
    mesh:cylinder(K.around(0.42, 0.5, 0.035), 0.16, { base = 0.68, segments = 8 })
    mesh:cylinder(K.around(0.42, 0.5, 0.06), 0.02, { base = 0.8, segments = 10 })
    K.hcyl(mesh, "s", 0.2, 0.88, 0.88, 0.26, 0.025, 8)
    S.flange(mesh, "s", 0.55, 0.88, 0.26, 0.025, 8)
  end,
}
