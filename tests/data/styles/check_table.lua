-- nurnie check: a style table the engine would refuse, every field reported.
local pipeline = require "nurnie.pipeline"
return {
  name = 3,
  description = "a table with several mistakes",
  node = "not a function",
  phasse = {},
  params = { cell = 8, ["bad name"] = 1, height = function() end },
  phases = { pipeline.phases.grid, "plates", 42 },
}
-- check: name: must be a string, got a number
-- check: node: must be a function(ctx), got a string
-- check: unknown key 'phasse' in the style table (did you mean 'phases'?)
-- check: phases[2]: must be a function, got a string
-- check: phases[3]: must be a function, got a number
-- check: params: 'bad name' is not a parameter name
-- check: params.height: a default must be a number
-- problems: 7
