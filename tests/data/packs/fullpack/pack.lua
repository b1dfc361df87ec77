-- A complete pack for the tests: a rule, kitbash parts and a style.
return {
  name = "fullpack",
  version = "1.2.0",
  description = "fins on cuboids, a tower part and a finned style, for the tests",
  engine = "0.1",
  rules = { require "fullpack.fins" },
  parts = "parts",
  styles = { "finned" },
}
