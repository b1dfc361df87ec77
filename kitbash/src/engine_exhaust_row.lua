-- Three rectangular exhaust ports between walls, each with a row of raked
-- vanes and a centre baffle; two raised straps across the inner walls.
local K = require "kitlib.shapes"

return {
  name = "engine_exhaust_row",
  tags = { "engine", "vent" },
  tops = {},
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.12, 0.03)
    local walls = { { 0.03, 0.09 }, { 0.33, 0.39 }, { 0.61, 0.67 }, { 0.91, 0.97 } }
    for _, w in ipairs(walls) do K.box(mesh, 0.04, w[1], 0.96, w[2], 0.12, 0.34) end
    K.box(mesh, 0.04, 0.09, 0.1, 0.91, 0.12, 0.34)
    K.box(mesh, 0.9, 0.09, 0.96, 0.91, 0.12, 0.34)
    for k = 1, 3 do
      local t0, t1 = walls[k][2], walls[k + 1][1]
      for j = 0, 7 do
        local s = 0.12 + j * 0.098
        mesh:wedge({ s, t0, s + 0.07, t1 }, 0.14, "u0", { base = 0.12 })
      end
      local tm = 0.5 * (t0 + t1)
      K.box(mesh, 0.1, tm - 0.015, 0.9, tm + 0.015, 0.12, 0.28)
    end
    K.box(mesh, 0.04, 0.34, 0.96, 0.38, 0.34, 0.4)
    K.box(mesh, 0.04, 0.62, 0.96, 0.66, 0.34, 0.4)
    
    K.bolt_row(mesh, 0.1, 0.06, 0.9, 0.06, 7, 0.03, 0.34, 0.015)
    K.bolt_row(mesh, 0.1, 0.94, 0.9, 0.94, 7, 0.03, 0.34, 0.015)
  end,
}
