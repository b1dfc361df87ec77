-- nurnie.tags: how the tags of frame nodes steer the pipeline.
--
--   quiet   only the plates: nothing grows on the node (no nurnies, pipes or
--           pattern models), for the calm stretches that make the busy ones read
--   engine  most cells carry one engine part each, the same part in every
--           cell of the node, in rows: an engine block
--   bridge  the cells of its upright faces are rows of windows, which give a
--           ship its sense of scale
--   hardpoint  a socket at the node's middle, on its plates, facing out: where
--           a game mounts a turret (nurnies.emit declares it)
--
-- Engines and window rows carry sockets too (a socket per engine, facing out
-- of the node; one per window panel): a glb writes each as an empty node with
-- its kind, size and direction (docs/formats.md), --stats-json lists them.
--
-- A job's sides are the node and its mirror partner; each side follows its own
-- node's tags (a frame tags both halves of a pair alike), and what the two
-- share (the cells) follows both.

local nurnie = require "nurnie"
local nurnies = require "nurnie.nurnies"

local tags = {}

-- A hull node (frame format 2, "hull": true) is as quiet: only its plates.
local function quiet(side) return side.node:has_tag("quiet") or side.node.hull end

--- The phase, run only on the sides that are not quiet.
function tags.busy(phase)
  return function(ctx)
    local all, some = ctx.sides, {}
    for _, side in ipairs(all) do
      if not quiet(side) then some[#some + 1] = side end
    end
    if #some == 0 then return end
    ctx.sides = some
    phase(ctx)
    ctx.sides = all
  end
end

--- The phase, unless every side of the job is quiet (for the shared cells).
function tags.unless_all_quiet(phase)
  return function(ctx)
    for _, side in ipairs(ctx.sides) do
      if not quiet(side) then return phase(ctx) end
    end
  end
end

-- The sides with this tag, or nil when none has it.
local function tagged(ctx, tag)
  local list = {}
  for _, side in ipairs(ctx.sides) do
    if side.node:has_tag(tag) and not quiet(side) then list[#list + 1] = side end
  end
  return #list > 0 and list or nil
end

-- The cells whose sub-panels, on every listed side, are all free to take one
-- thing over the whole cell: not a pattern cell, nothing blocked.
local function whole_cells(ctx, sides)
  local ok = {}
  for _, cell in ipairs(ctx.cells) do ok[cell] = not cell.pattern end
  for _, side in ipairs(sides) do
    for _, panel in ipairs(side.panels) do
      if panel.blocked then ok[panel.cell] = false end
    end
  end
  return ok
end

-- Replaces the sub-panels of the chosen cells with one panel each (made by
-- make(cell)), keeping the panels in cell order, as the layout record reads them.
local function merge_cells(side, chosen, make)
  local out, done = {}, {}
  for _, panel in ipairs(side.panels) do
    local cell = panel.cell
    if chosen[cell] then
      if not done[cell] then
        done[cell] = true
        out[#out + 1] = make(cell)
      end
    else
      out[#out + 1] = panel
    end
  end
  side.panels = out
end

local function inset(r, d) return { r[1] + d, r[2] + d, r[3] - d, r[4] - d } end

-- The parts an engine node may carry: those the style fills with that also
-- carry engine_tag (even when the style keeps engines out of its fill).
local function engine_parts(p)
  local list = {}
  for _, name in ipairs(nurnies.parts(p, p.engine_tag)) do
    if nurnies.has_tag(nurnie.part(name), p.engine_tag) then list[#list + 1] = name end
  end
  return list
end

--- Phase: on `engine` nodes a share engine_chance of the cells becomes one
--- panel carrying an engine part (one part for the whole node, as tall as its
--- proportions make it); the other cells keep their sub-panels.
function tags.engines(ctx)
  local sides = tagged(ctx, "engine")
  if not sides then return end
  local p, rng = ctx.params, ctx:stream("engines")
  local parts = engine_parts(p)
  if #parts == 0 then return end
  local part = nurnie.part(rng:pick(parts))
  local ok, chosen = whole_cells(ctx, sides), {}
  for _, cell in ipairs(ctx.cells) do
    if rng:chance(p.engine_chance) and ok[cell] then chosen[cell] = true end
  end
  for _, side in ipairs(sides) do
    merge_cells(side, chosen, function(cell)
      local r = cell.rect
      local rect = inset(r, p.plate_inset + 0.04 * math.min(r[3] - r[1], r[4] - r[2]))
      local copies = nurnies.row(rect)
      local unit = math.sqrt((copies[1][3] - copies[1][1]) * (copies[1][4] - copies[1][2]))
      return { rect = r, cell = cell, blocked = false,
               nurnie = { kind = "kitbash", rect = rect, height = part.aspect * unit, part = part, copies = copies,
                          material = p.engine_material, socket = "engine" } }
    end)
  end
end

-- The node's axis that runs most nearly level (y is up): 1 for u, 2 for v;
-- nil when the node itself lies level (a deck has no window rows).
local function level_axis(node)
  if math.abs(node.normal[2]) > 0.7 then return nil end
  return math.abs(node.u[2]) <= math.abs(node.v[2]) and 1 or 2
end

--- Phase: on `bridge` nodes that stand upright, every whole cell becomes one
--- panel of window rows (kind "windows").
function tags.windows(ctx)
  local sides = tagged(ctx, "bridge")
  if not sides then return end
  -- Both sides are in the node's coordinates (the partner's come out mirrored).
  local axis = level_axis(ctx.node)
  if not axis then return end
  local p = ctx.params
  local ok = whole_cells(ctx, sides)
  for _, side in ipairs(sides) do
    merge_cells(side, ok, function(cell)
      return { rect = cell.rect, cell = cell, blocked = false,
               nurnie = { kind = "windows", rect = inset(cell.rect, p.plate_inset), height = 0.3, axis = axis } }
    end)
  end
end

return tags
