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
