-- nurnie check: kinds the registry refuses, one line each.
-- check: two kinds are named 'mast'
-- check: kind 'cuboid': the name is taken by a built-in kind
-- check: kind 'horn': emit: must be a function(mesh, s, base, height, ctx)
-- check: kind 'dish': round: must be true or false, got a string
-- check: kind 'dish': unknown key 'colour'
-- check: kind 'flag': fill: only a kind of shape (shape = true) may have it
-- check: kinds[7]: must be a table, got a string
-- check: kinds[8]: name: must be a word of letters, digits and _
local function draw(mesh, s, base, height) mesh:cuboid(s.rect, height, { base = base }) end
return {
  name = "badkinds",
  version = "0.1.0",
  description = "nurnie kinds with bad fields",
  kinds = {
    { name = "mast", emit = draw, shape = true },
    { name = "mast", emit = draw },
    { name = "cuboid", emit = draw, shape = true },
    { name = "horn", shape = true },
    { name = "dish", emit = draw, round = "yes", colour = "red" },
    { name = "flag", emit = draw, fill = true },
    "antenna",
    { name = "two words", emit = draw },
  },
}
-- problems: 8
