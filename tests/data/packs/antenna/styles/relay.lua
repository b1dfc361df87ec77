-- relay: a relay station — the paper's pipeline with antennas among the
-- primitives that fill the sub-panels, and on some of the cuboids.
local pipeline = require "nurnie.pipeline"

return {
  name = "relay",
  description = "A relay station: antennas among the primitives and on the cuboids",
  packs = { "core", "antenna" },
  params = pipeline.with {
    fill_primitives = "antenna, antenna, cylinder",  -- a kind of the pack, as the built-in ones are named
    fill_height = { 0.8, 1.6 },                      -- masts stand taller than the paper's primitives
    fill_max_height = 4,
    kitbash_chance = 0.2,
  },
  materials = { antenna = { 0.86, 0.87, 0.9 } },
  phases = pipeline.default,
}
