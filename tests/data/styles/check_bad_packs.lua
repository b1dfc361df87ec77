-- nurnie check: every pack entry that cannot be loaded.
local pipeline = require "nurnie.pipeline"
return {
  name = "badpacks",
  description = "lists a pack that is not there and a rule core lacks",
  packs = { "nosuchpack", "core.nosuchrule", "core.stepped" },
  params = pipeline.with {},
  phases = pipeline.default,
}
-- check: packs: pack 'nosuchpack'
-- check: packs: pack 'core' has no rule 'nosuchrule'
-- problems: 2
