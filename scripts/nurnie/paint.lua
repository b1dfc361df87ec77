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
-- material already chosen (by an earlier phase of the style) is kept. Which
-- parameter a nurnie is painted from is its kind's (nurnie.kinds: `material`).

local kinds = require "nurnie.kinds"
local params = require "nurnie.params"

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

-- The parameters things are painted from: the plates' first, then each
-- kind's, in the order the kinds were registered. A pack's kind painted from
-- a parameter of its own shifts the draws only when that parameter names
-- more than one material (pick draws nothing for one).
local function material_keys()
  local keys, seen = { "plate_material" }, { plate_material = true }
  for _, kind in ipairs(kinds.list) do
    local key = kind.material
    if key and not seen[key] then
      seen[key] = true
      keys[#keys + 1] = key
    end
  end
  return keys
end

-- The names of each material parameter; one a pack's kind reads that the
-- style lacks names none (each thing in its kind's name).
local function material_lists(p, keys)
  local lists = {}
  for i, key in ipairs(keys) do
    local text = p[key] or ""
    if type(text) ~= "string" then
      error(string.format("paint: params.%s must be material names, got %s", key, params.describe(text)), 0)
    end
    lists[i] = paint.names(text)
  end
  return lists
end

-- Per cell, one choice from each list, in the order of the keys (cells are
-- shared by both sides of a pair, so a pair's materials mirror).
local function by_cell(ctx, rng, keys, lists)
  local out = {}
  for _, cell in ipairs(ctx.cells) do
    local c = {}
    for i, key in ipairs(keys) do c[key] = pick(rng, lists[i]) end
    out[cell] = c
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
  local keys = material_keys()
  local cells = by_cell(ctx, rng, keys, material_lists(p, keys))
  local pipe = paint.names(p.pipe_material)
  for _, cell in ipairs(ctx.cells) do
    if cell.pattern then cell.material = cell.material or cells[cell].plate_material end
  end
  for _, side in ipairs(ctx.sides) do
    for _, panel in ipairs(side.panels) do
      local c = cells[panel.cell]
      panel.material = panel.material or c.plate_material
      local n = panel.nurnie
      local key = n and kinds.of(n).material
      -- A kind painted like its plate (window rows' frames) takes the plate's
      -- own material, which an earlier phase may have chosen.
      if key then paint_nurnie(panel, key == "plate_material" and panel.material or c[key]) end
    end
    for _, run in ipairs(side.pipes or {}) do run.material = run.material or pick(rng, pipe) end
  end
  for _, c in ipairs(ctx.connectors or {}) do
    for _, s in ipairs(c.shapes) do s.material = p.connector_material end
  end
  -- Hull cells of an outlined node, last, so that the draws before stay as
  -- they are for a node without an outline.
  local plates = paint.names(p.plate_material)
  for _, cell in ipairs(ctx.hull_cells or {}) do cell.material = cell.material or pick(rng, plates) end
end

return paint
