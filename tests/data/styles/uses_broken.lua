local pipeline = require "nurnie.pipeline"
return { packs = { "broken" }, params = pipeline.with { rule_chance = 1 }, phases = pipeline.default }
