-- nurnie check: every missing rule file is reported, not only the first.
-- check: require "missingrule.fins": no file missingrule/fins.lua
-- check: require "missingrule.domes": no file missingrule/domes.lua
return {
  name = "missingrule",
  version = "0.1.0",
  description = "two of its three rules have no file",
  rules = { require "missingrule.fins", require "missingrule.here", require "missingrule.domes" },
}
-- problems: 2
