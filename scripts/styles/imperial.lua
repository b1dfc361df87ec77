-- imperial: the paper's look — the Star Destroyer and the Death Star trench.
-- Grey, dense and orderly: a regular grid broken into irregular sub-panels, with
-- pattern cells for the large-scale structures.

local pipeline = require "nurnie.pipeline"

return {
  name = "imperial",
  description = "Star Destroyer and trench: grey, dense, orderly (the paper's parameters)",
  packs = { "core" },
  params = pipeline.with {},
  phases = pipeline.default,
}
