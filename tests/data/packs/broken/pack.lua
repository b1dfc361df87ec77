-- A pack whose rule fails: the run must name the pack and the rule.
local function boom(s)
  return s.nothing.here
end
return {
  name = "broken",
  version = "0.1.0",
  description = "a rule that raises an error",
  rules = { { name = "boom", kind = "cuboid", apply = function(s) return boom(s) end } },
}
-- check: rule 'boom': fails on a test cuboid
-- check: broken/pack.lua:3: attempt to index a nil value
-- problems: 1
