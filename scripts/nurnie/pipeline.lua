-- nurnie.pipeline: the paper's phases in order, and its parameter values.
-- A style uses `pipeline.default` as it is, or a list made from it with
-- pipeline.insert and pipeline.without, or builds its own from
-- `pipeline.phases`, replacing any phase with a function of its own.

local connectors = require "nurnie.connectors"
local grammar = require "nurnie.grammar"
local layout = require "nurnie.layout"
local nurnies = require "nurnie.nurnies"
local params = require "nurnie.params"
local paint = require "nurnie.paint"
local pipes = require "nurnie.pipes"
local surface = require "nurnie.surface"
local tags = require "nurnie.tags"
local tiles = require "nurnie.tiles"

local pipeline = {}

-- Node tags steer the phases: on a `quiet` node only the plates are drawn, so
-- the phases that grow anything on it skip it (tags.busy); `engine` and
-- `bridge` nodes get phases of their own.
local busy = tags.busy

pipeline.phases = {
  grid = layout.grid,            -- §3.1: regular grid of cells
  pattern = tags.unless_all_quiet(layout.pattern), -- §3.1: n-omino pattern cells
  subpanels = layout.subpanels,  -- §3.1: T-junction splits into sub-panels
  seams = layout.seams,          -- §3.3: one side of a concave seam only
  engines = tags.engines,        -- `engine` nodes: an engine part over most cells
  windows = tags.windows,        -- `bridge` nodes: rows of windows, for a sense of scale
  record = layout.record,        -- the layout, for --layout and --dump-layout
  cuboids = busy(nurnies.cuboids), -- §3.3: cuboids on a share of the sub-panels
  wedges = busy(nurnies.wedges), -- §3.3: complementary geometry beside cuboids
  fill = busy(nurnies.fill),     -- §3.3: primitives and kitbash parts everywhere else
  rules = grammar.phase,         -- §3.4: substitution rules, recursively
  connectors = connectors.phase, -- §3.4: square pipes between kitbash parts (before the pipes, as in the paper)
  pipes = busy(pipes.phase),     -- §3.5: planar map (never along a connector's edge), spanning tree, room for the pipes
  paint = paint.phase,           -- the materials of plates, nurnies and pipes
  plates = surface.plates,       -- the hull plates (riveted, if the style says so)
  tiles = busy(tiles.pattern),   -- §3.2: the six pattern-cell models
  emit = nurnies.emit,           -- the geometry of what was placed
}

local P = pipeline.phases
pipeline.default = {
  P.grid, P.pattern, P.subpanels, P.seams, P.engines, P.windows, P.record,
  P.cuboids, P.wedges, P.fill, P.rules, P.connectors, P.pipes, P.paint, P.plates, P.tiles, P.emit,
}

---------------------------------------------------------------------------
-- Lists of phases

--- The name of a phase: its key in pipeline.phases (the name --stats times it
--- under), or nil for a function of a style's own.
function pipeline.name(phase)
  for name, fn in pairs(pipeline.phases) do
    if fn == phase then return name end
  end
end

local function names_in(list)
  local names = {}
  for _, phase in ipairs(list) do names[#names + 1] = pipeline.name(phase) end
  return names
end

-- Where `phase` (a name of pipeline.phases, or a function of the list) stands
-- in `list`. The error names the caller's line (level 3: the style's call of
-- insert or without) and, for a mistyped name, the closest one in the list.
local function position(list, phase, caller)
  local fn = phase
  if type(phase) == "string" then
    fn = pipeline.phases[phase]
    if not fn then
      local hint = params.closest(phase, names_in(list))
      error(string.format("pipeline.%s: no phase '%s'%s", caller, phase,
        hint and (" (did you mean '" .. hint .. "'?)") or ""), 3)
    end
  elseif type(phase) ~= "function" then
    error(string.format("pipeline.%s: a phase is named by its name in pipeline.phases or is the function itself, "
      .. "got %s", caller, params.describe(phase)), 3)
  end
  for i, f in ipairs(list) do
    if f == fn then return i end
  end
  error(string.format("pipeline.%s: the list has no phase %s", caller,
    type(phase) == "string" and ("'" .. phase .. "'") or "of that function"), 3)
end

--- A copy of `list` with `fn` run right after the phase `after` (its name in
--- pipeline.phases, such as "pipes", or a function of the list); `list`
--- itself (pipeline.default, usually) is left as it is.
function pipeline.insert(list, after, fn)
  local at = position(list, after, "insert")
  if type(fn) ~= "function" then
    error("pipeline.insert: the new phase must be a function, got " .. params.describe(fn), 2)
  end
  local out = table.move(list, 1, at, 1, {})
  out[at + 1] = fn
  return table.move(list, at + 1, #list, at + 2, out)
end

--- A copy of `list` without the phase `name` (its name in pipeline.phases, or
--- a function of the list).
function pipeline.without(list, name)
  local at = position(list, name, "without")
  local out = table.move(list, 1, at - 1, 1, {})
  return table.move(list, at + 1, #list, at, out)
end

--- The values the pipeline's parameters may take: shares and chances lie in
--- [0, 1], counts and sizes are not negative, a choice is one of its names. A value outside is refused
--- before anything runs, naming the parameter (job.lua checks it).
--- (The split's own parameters, split_pick among them, cell, nomino and the
--- primitives' sizes are checked where they are used, by nn_split, the grid
--- and the mesh.)
pipeline.ranges = {
  pattern_density = { 0, 1 }, cuboid_fraction = { 0, 1 }, wedge_chance = { 0, 1 }, kitbash_chance = { 0, 1 },
  rule_chance = { 0, 1 }, connector_chance = { 0, 1 }, rule_depth = { 0, 16 }, pipe_destinations = { 0, 1000 },
  pipe_bend_penalty = { 0, math.huge },
  symmetric_nurnie = { 0, 1 }, symmetric_size_bias = { 0, math.huge }, outline_split = { 0, 6 }, outline_min_cell = { 0.01, math.huge },
  split_pick = { "percentile", "top" }, pattern_touch = { "apart", "touch", "free" },
}

--- The paper's parameter values (§3.1) and the hull's.
pipeline.params = {
  cell = 8,                -- grid cell size, in frame units
  nomino = 4,              -- n of the pattern n-omino ("we use n = 4")
  pattern_density = 0.08,  -- share of cells reserved as pattern cells (expected, over every node however small)
  pattern_touch = "free",  -- how n-ominoes lie: "free" (the paper: anywhere, clipped at the border, may touch
                           -- and overlap), "touch" (whole, may touch) or "apart" (whole, never touching)
  split_scale = 0.6,       -- split points lie in the centred copy scaled by this
  split_aspect = 2.5,      -- above this aspect ratio, one line across ("2.5 times")
  split_k = 0.2,           -- the share by area split_pick leaves out, or keeps ("k = 20%")
  split_pick = "percentile", -- "percentile": split any panel but the smallest split_k share by area
                           -- ("in the kth percentile of area or higher"); "top": only the largest split_k share
  splits = 6,              -- splits per cell
  min_panel = 0.5,         -- no sub-panel side shorter than this
  symmetric_split = 0.7,   -- chance a split is mirrored on the partner
  symmetric_bias = 0,      -- > 0: larger panels more likely mirrored than small ones
  symmetric_nurnie = 0.8,  -- chance a decision on the primary (nurnie, rules, tile, pipes) is copied to its twin
  symmetric_size_bias = 1.5, -- > 0: larger things more likely mirrored (nurnie.symmetry)
  plate_inset = 0.06,      -- half the width of a panel line
  plate_depth = 0.12,      -- plate thickness
  cuboid_fraction = 0.3,   -- share of the sub-panels given a cuboid ("30%")
  cuboid_height = { 0.15, 0.9 }, -- cuboid heights
  wedge_chance = 0.5,      -- chance of a wedge beside a fully shared cuboid edge ("50%")
  kitbash_chance = 0.5,    -- share of the filled sub-panels given a kitbash part
  kitbash_tag = "",        -- only parts with this tag ("" for any)
  fill_primitives = "cylinder, pyramid, cone", -- the primitives that fill a sub-panel, picked alike
  fill_height = { 0.15, 0.5 }, -- primitive heights, in units of their footprint's shorter side
  fill_max_height = 2.5,   -- no filled nurnie taller than this
  tile_height = 2.4,       -- height of the pattern-cell models
  rule_depth = 3,          -- how many times a shape may be rewritten, recursively
  rule_chance = 0.75,      -- chance that a shape is rewritten when rules apply
  connector_chance = 0.5,  -- chance of a square pipe between neighbouring kitbash parts with room
  connector_width = 0.18,  -- the square pipes' width
  connector_clearance = 0.25, -- how far the pipes' run passes above the taller part
  pipe_destinations = 5,   -- destinations of each node's pipe network (0: no pipes)
  pipe_bend_penalty = 6,   -- added to an edge's cost where the pipe turns, so pipes run straight
  pipe_radius = 0.22,      -- the pipes' radius
  pipe_collar_spacing = 3, -- about how far apart the collars are along a pipe
  -- Not the paper's: what the styles vary beyond it.
  kitbash_exclude = "steampunk", -- parts with any of these tags (commas between) are left out
  rivet_spacing = 0,       -- rivets along the edges of every free plate, this far apart (0: none)
  rivet_size = 0.09,       -- a rivet head's width
  outline_split = 2,       -- outlined nodes: times a cell the outline crosses is split in four (0: never)
  outline_min_cell = 1.5,  -- ... while a quarter stays this wide
  engine_tag = "engine",   -- `engine` nodes: the tag of the parts they carry
  engine_chance = 0.9,     -- share of an engine node's cells given one engine part
  window_pitch = 0.7,      -- `bridge` nodes: spacing of the windows along a row
  window_rows = 1.6,       -- ... and of the rows
  -- Materials (names; several separated by commas: each grid cell, or pipe
  -- run, takes one at random). A style colours them in its `materials`.
  plate_material = "plate",
  nurnie_material = "",    -- "": each primitive in its kind's name
  kitbash_material = "kitbash",
  engine_material = "engine",
  pipe_material = "pipe",
  collar_material = "pipe",
  connector_material = "connector",
  rivet_material = "rivet",
  window_material = "window",
}

--- pipeline.params with some values replaced, for a style's own table.
function pipeline.with(overrides)
  local t = {}
  for k, v in pairs(pipeline.params) do t[k] = v end
  for k, v in pairs(overrides or {}) do t[k] = v end
  return t
end

return pipeline
