-- imperial: the paper's look — the Star Destroyer and the Death Star trench.
-- Grey, dense and orderly: a regular grid broken into irregular sub-panels, with
-- pattern cells for the large-scale structures. Its parameters are the
-- paper's (pipeline.params).

local pipeline = require "nurnie.pipeline"

return {
  name = "imperial",
  description = "Star Destroyer and trench: grey, dense, orderly (the paper's parameters)",
  packs = { "core" },
  params = pipeline.with {},
  materials = {
    engine = { 0.62, 0.65, 0.70 },  -- the engine block's nozzles, a cooler grey
    window = { 0.10, 0.12, 0.16 },  -- dark glass
  },
  phases = pipeline.default,
}
