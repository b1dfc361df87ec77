-- nurnie check, and runs: a pack that needs a newer engine says so.
-- check: needs nurnie 99.1 or newer (engine = "99.1"); this is nurnie
return {
  name = "newengine",
  version = "2.0.0",
  description = "needs a nurnie from the future",
  engine = "99.1",
  rules = {},
}
-- problems: 1
