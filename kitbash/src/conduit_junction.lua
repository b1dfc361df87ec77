-- A bolted junction box (its lid clear) where four conduits meet, each with
-- a coupling and an end support.
local K = require "kitlib.shapes"

return {
  name = "conduit_junction",
  tags = { "conduit", "machinery" },
  tops = { { rect = { 0.34, 0.34, 0.66, 0.66 }, height = 0.44 } },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.05, 0.015)
    K.bevel_box(mesh, { 0.28, 0.28, 0.72, 0.72 }, 0.36, 0.04, 0.05)
    K.box(mesh, 0.34, 0.34, 0.66, 0.66, 0.41, 0.44)
    for _, c in ipairs({ { 0.33, 0.33 }, { 0.67, 0.33 }, { 0.33, 0.67 }, { 0.67, 0.67 } }) do
      K.bolt(mesh, c[1], c[2], 0.02, 0.41, 0.015)
    end
    -- along s, heavy
    K.hcyl(mesh, "s", 0.0, 0.3, 0.5, 0.2, 0.09, 14)
    K.hcyl(mesh, "s", 0.7, 1.0, 0.5, 0.2, 0.09, 14)
    K.hcyl(mesh, "s", 0.2, 0.29, 0.5, 0.2, 0.11, 14)
    K.hcyl(mesh, "s", 0.71, 0.8, 0.5, 0.2, 0.11, 14)
    K.box(mesh, 0.04, 0.4, 0.12, 0.6, 0.05, 0.14)
    K.box(mesh, 0.88, 0.4, 0.96, 0.6, 0.05, 0.14)
    -- along t, light
    K.hcyl(mesh, "t", 0.0, 0.3, 0.5, 0.16, 0.07, 12)
    K.hcyl(mesh, "t", 0.7, 1.0, 0.5, 0.16, 0.07, 12)
    K.hcyl(mesh, "t", 0.21, 0.29, 0.5, 0.16, 0.09, 12)
    K.hcyl(mesh, "t", 0.71, 0.79, 0.5, 0.16, 0.09, 12)
    K.box(mesh, 0.42, 0.04, 0.58, 0.12, 0.05, 0.1)
    K.box(mesh, 0.42, 0.88, 0.58, 0.96, 0.05, 0.1)
    -- a pair of small feeds in the corners
    K.hcyl(mesh, "s", 0.06, 0.3, 0.2, 0.095, 0.045, 10)
    K.hcyl(mesh, "s", 0.7, 0.94, 0.8, 0.095, 0.045, 10)
  end,
}
