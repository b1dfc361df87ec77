-- nurnie.surface: the hull itself — a bevelled plate on every sub-panel, so that
-- the panel lines of the layout show on the ship.

local surface = {}

--- Phase: a plate per sub-panel (but where a cuboid stands in its place, unless
--- pipes squeezed it) and per pattern cell, on every side of the job.
function surface.plates(ctx)
  local p = ctx.params
  local plate = { inset = p.plate_inset, depth = p.plate_depth }
  for _, side in ipairs(ctx.sides) do
    for _, panel in ipairs(side.panels) do
      local covered = panel.nurnie and panel.nurnie.kind == "cuboid" and not panel.squeezed
      if not covered then side.mesh:plate(panel.rect, plate) end
    end
    for _, cell in ipairs(ctx.cells) do
      if cell.pattern then side.mesh:plate(cell.rect, plate) end
    end
  end
end

return surface
