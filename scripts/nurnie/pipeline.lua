-- nurnie.pipeline: the paper's phases in order, and its parameter values.
-- A style uses `pipeline.default` as it is, or builds its own list from
-- `pipeline.phases`, replacing any phase with a function of its own.

local layout = require "nurnie.layout"
local surface = require "nurnie.surface"

local pipeline = {}

pipeline.phases = {
  grid = layout.grid,            -- §3.1: regular grid of cells
  pattern = layout.pattern,      -- §3.1: n-omino pattern cells
  subpanels = layout.subpanels,  -- §3.1: T-junction splits into sub-panels
  seams = layout.seams,          -- §3.3: one side of a concave seam only
  record = layout.record,        -- the layout, for --layout and --dump-layout
  plates = surface.plates,       -- the hull plates
}

local P = pipeline.phases
pipeline.default = { P.grid, P.pattern, P.subpanels, P.seams, P.record, P.plates }

--- The paper's parameter values (§3.1) and the hull's.
pipeline.params = {
  cell = 8,                -- grid cell size, in frame units
  nomino = 4,              -- n of the pattern n-omino ("we use n = 4")
  pattern_density = 0.08,  -- share of cells reserved as pattern cells
  split_scale = 0.6,       -- split points lie in the centred copy scaled by this
  split_aspect = 2.5,      -- above this aspect ratio, one line across ("2.5 times")
  split_k = 0.2,           -- split a panel among the top 20% by area
  splits = 6,              -- splits per cell
  min_panel = 0.5,         -- no sub-panel side shorter than this
  symmetric_split = 0.7,   -- chance a split is mirrored on the partner
  symmetric_bias = 0,      -- > 0: larger panels more likely mirrored than small ones
  plate_inset = 0.06,      -- half the width of a panel line
  plate_depth = 0.12,      -- plate thickness
}

--- pipeline.params with some values replaced, for a style's own table.
function pipeline.with(overrides)
  local t = {}
  for k, v in pairs(pipeline.params) do t[k] = v end
  for k, v in pairs(overrides or {}) do t[k] = v end
  return t
end

return pipeline
