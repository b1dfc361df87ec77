-- The layout phases of the default pipeline alone (grid, pattern cells,
-- sub-panels, seams, record): what `make bench` times as "layout".
local pipeline = require "nurnie.pipeline"
local P = pipeline.phases

return {
  name = "bench-layout",
  description = "layout only, for the benchmark",
  params = pipeline.with {},
  phases = { P.grid, P.pattern, P.subpanels, P.seams, P.record },
}
