-- nurnie check: rules whose output the runner cannot use — not a list, a bad
-- check: rule 'number': returns a number, not a list of shapes
-- check: rule 'flat': returns a bad shape 1: cuboid: height must be > 0
-- check: rule 'same': returns shape 1 at depth
-- check: rule 'picky': condition fails on a test cuboid
-- shape, a shape no deeper than its parent (it would be rewritten for ever) —
-- and a condition that fails.
local shape = require "nurnie.shape"
return {
  name = "badoutput",
  version = "0.1.0",
  description = "rules that return the wrong things",
  rules = {
    { name = "number", kind = "cuboid", apply = function() return 42 end },
    { name = "flat", kind = "cuboid",
      apply = function(s) return { shape.child(s, "cuboid", s.rect, s.base, 0) } end },
    { name = "same", kind = "cylinder",
      apply = function(s) return { shape.copy(s) } end },
    { name = "picky", kind = "cuboid", condition = function(s) return s.nothing.here end,
      apply = function(s) return {} end },
  },
}
-- problems: 4
