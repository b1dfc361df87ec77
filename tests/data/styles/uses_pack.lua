-- The imperial pipeline with the test pack's one rule, always applied, and no
-- wedges (cuboids holding a wedge are never rewritten), so counts are exact.
local pipeline = require "nurnie.pipeline"
return {
  name = "uses-pack",
  packs = { "testpack" },
  params = pipeline.with { rule_chance = 1, rule_depth = 3, kitbash_chance = 0, wedge_chance = 0 },
  phases = pipeline.default,
}
