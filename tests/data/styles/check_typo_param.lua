-- nurnie check: a misspelt override in pipeline.with is found, with the name
-- it was meant to be.
local pipeline = require "nurnie.pipeline"
return {
  name = "typo",
  description = "imperial, with a misspelt parameter",
  packs = { "core" },
  params = pipeline.with { rule_chanse = 1, cuboid_fractoin = 0.5 },
  phases = pipeline.default,
}
-- check: unknown parameter 'cuboid_fractoin' (did you mean 'cuboid_fraction'?)
-- check: unknown parameter 'rule_chanse' (did you mean 'rule_chance'?)
-- problems: 2
