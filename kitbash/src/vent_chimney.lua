-- An exhaust stack: a banded square chimney on a plinth, braced by four
-- wedge buttresses, capped with a slotted vent head. The plinth's corners
-- are clear.
local K = require "kitlib.shapes"

return {
  name = "vent_chimney",
  tags = { "vent", "machinery" },
  tops = {
    { rect = { 0.04, 0.04, 0.2, 0.2 }, height = 0.12 },
    { rect = { 0.8, 0.04, 0.96, 0.2 }, height = 0.12 },
    { rect = { 0.04, 0.8, 0.2, 0.96 }, height = 0.12 },
    { rect = { 0.8, 0.8, 0.96, 0.96 }, height = 0.12 },
  },
  build = function(mesh)
    K.bevel_box(mesh, { 0, 0, 1, 1 }, 0.12, 0.04)
    K.box(mesh, 0.26, 0.26, 0.74, 0.74, 0.12, 0.88)
    K.box(mesh, 0.24, 0.24, 0.76, 0.76, 0.38, 0.43)
    K.box(mesh, 0.24, 0.24, 0.76, 0.76, 0.62, 0.67)
    -- vent head
    K.bevel_box(mesh, { 0.2, 0.2, 0.8, 0.8 }, 0.06, 0.015, 0.86)
    for k = 0, 4 do
      local s = 0.25 + k * 0.105
      K.box(mesh, s, 0.25, s + 0.06, 0.75, 0.92, 0.98)
    end
    -- buttresses
    mesh:wedge({ 0.74, 0.38, 0.9, 0.62 }, 0.3, "u0", { base = 0.12 })
    mesh:wedge({ 0.1, 0.38, 0.26, 0.62 }, 0.3, "u1", { base = 0.12 })
    mesh:wedge({ 0.38, 0.74, 0.62, 0.9 }, 0.3, "v0", { base = 0.12 })
    mesh:wedge({ 0.38, 0.1, 0.62, 0.26 }, 0.3, "v1", { base = 0.12 })
    -- access door on the stack
    K.box(mesh, 0.4, 0.245, 0.6, 0.26, 0.48, 0.6)
  end,
}
