-- The layout and placement phases of the default pipeline (grid .. record,
-- then cuboids, wedges, fill) with its values, which are imperial's, and
-- nothing after them: what `make bench` times as "layout and placement", with
-- no mesh made or written.
local pipeline = require "nurnie.pipeline"
local P = pipeline.phases

return {
  name = "bench-place",
  description = "layout and placement only, for the benchmark",
  params = pipeline.with {},
  phases = { P.grid, P.pattern, P.subpanels, P.seams, P.record, P.cuboids, P.wedges, P.fill },
}
