-- nurnie.surface: the hull itself — a bevelled plate on every sub-panel, so that
-- the panel lines of the layout show on the ship.

local surface = {}

--- Phase: a plate per sub-panel and per pattern cell, on every side of the job.
function surface.plates(ctx)
  local p = ctx.params
  local plate = { inset = p.plate_inset, depth = p.plate_depth }
  local pattern = { inset = p.plate_inset, depth = p.plate_depth, material = "pattern" }
  for _, side in ipairs(ctx.sides) do
    for _, panel in ipairs(side.panels) do side.mesh:plate(panel.rect, plate) end
    for _, cell in ipairs(ctx.cells) do
      if cell.pattern then side.mesh:plate(cell.rect, pattern) end
    end
  end
end

return surface
