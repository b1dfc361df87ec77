-- nurnie check: a phase that fails on the test frame.
local pipeline = require "nurnie.pipeline"
local phases = {}
for i, p in ipairs(pipeline.default) do phases[i] = p end
table.insert(phases, 3, function(ctx)
  for _, cell in ipairs(ctx.cells) do
    if cell.pattern then error("pattern cells are not welcome here") end
  end
end)
return {
  name = "phasefails",
  description = "a phase that raises an error",
  packs = { "core" },
  params = pipeline.with { pattern_density = 0.5 },
  phases = phases,
}
-- check: fails on the test frame (seed 1)
-- check: pattern cells are not welcome here
-- problems: 1
