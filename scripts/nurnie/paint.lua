-- nurnie.paint: the materials everything is drawn in.
--
-- A style names its materials in parameters (plate_material, nurnie_material,
-- kitbash_material, pipe_material, ...): one name, or several separated by
-- commas, of which each grid cell (or each pipe run) takes one at random — so
-- that neighbouring sub-panels agree and the ship shows patches, not noise.
-- It gives them colours in its `materials` table (docs/styles.md). The choice
-- is a decision like any other phase's, left in ctx before anything is drawn:
-- `panel.material` (and a pattern cell's `cell.material`) for the plate, `panel.nurnie.material` (and that of the
-- shapes the rules made of it) for the nurnie, `run.material` for a pipe. A
-- material already chosen (by an earlier phase of the style) is kept.

local paint = {}

--- The names in a material parameter: "brass, copper" -> { "brass", "copper" };
--- "" -> {} (each thing in its kind's name).
function paint.names(text)
  local list = {}
  for name in text:gmatch("[^,%s]+") do list[#list + 1] = name end
  return list
end

local function pick(rng, list)
  if #list == 0 then return nil end
  if #list == 1 then return list[1] end
  return list[rng:int(1, #list)]
end

-- Per cell, one choice from each list (cells are shared by both sides of a
-- pair, so a pair's materials mirror).
local function by_cell(ctx, rng, lists)
  local out = {}
  for _, cell in ipairs(ctx.cells) do
    out[cell] = {
      plate = pick(rng, lists.plate), nurnie = pick(rng, lists.nurnie), part = pick(rng, lists.part),
    }
  end
  return out
end

local function paint_nurnie(panel, name)
  local n = panel.nurnie
  n.material = n.material or name
  for _, s in ipairs(panel.shapes or {}) do s.material = s.material or n.material end
end

--- Phase: a material for every plate, nurnie, pipe and connector.
function paint.phase(ctx)
  local p, rng = ctx.params, ctx:stream("paint")
  local cells = by_cell(ctx, rng, {
    plate = paint.names(p.plate_material), nurnie = paint.names(p.nurnie_material),
    part = paint.names(p.kitbash_material),
  })
  local pipe = paint.names(p.pipe_material)
  for _, cell in ipairs(ctx.cells) do
    if cell.pattern then cell.material = cell.material or cells[cell].plate end
  end
  for _, side in ipairs(ctx.sides) do
    for _, panel in ipairs(side.panels) do
      local c = cells[panel.cell]
      panel.material = panel.material or c.plate
      local n = panel.nurnie
      if n and n.kind ~= "windows" then paint_nurnie(panel, n.kind == "kitbash" and c.part or c.nurnie) end
    end
    for _, run in ipairs(side.pipes or {}) do run.material = run.material or pick(rng, pipe) end
  end
  for _, c in ipairs(ctx.connectors or {}) do
    for _, s in ipairs(c.shapes) do s.material = p.connector_material end
  end
end

return paint
