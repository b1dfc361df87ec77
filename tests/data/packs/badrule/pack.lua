-- nurnie check: rules the runner could not use.
-- check: rule 'blob': kind: 'blob' is not a kind of shape
-- check: rule 'noapply': apply: must be a function
-- check: rule 'heavy': weight: must be a positive number
-- check: rules[4]: name: must be a word
-- check: two rules are named 'twice'
return {
  name = "badrule",
  version = "0.1.0",
  description = "rules with bad fields",
  rules = {
    { name = "blob", kind = "blob", apply = function(s) return {} end },
    { name = "noapply", kind = "cuboid" },
    { name = "heavy", kind = "cuboid", weight = -1, apply = function(s) return {} end },
    { name = "bad name", kind = "cuboid", apply = function(s) return {} end },
    { name = "twice", kind = "cuboid", apply = function(s) return {} end },
    { name = "twice", kind = "cylinder", apply = function(s) return {} end },
  },
}
-- problems: 5
