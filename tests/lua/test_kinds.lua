-- nurnie.kinds: the registry the phases read instead of testing kinds' names —
-- the built-in rows, a kind registered at run time (drawn, checked, filled
-- with, rewritten, painted), and the problems a row may have.
local nurnie = require "nurnie"
local kinds = require "nurnie.kinds"
local nurnies = require "nurnie.nurnies"
local pipeline = require "nurnie.pipeline"
local shape = require "nurnie.shape"
local testing = require "nurnie.testing"

local function fails(fn, text)
  local ok, msg = pcall(fn)
  assert(not ok, "expected an error with " .. text)
  assert(tostring(msg):find(text, 1, true), "message '" .. tostring(msg) .. "' lacks '" .. text .. "'")
end

local function list(t) return table.concat(t, ",") end

-- The built-in kinds, and what the phases ask of them.
assert(list(kinds.names()) == "cuboid,cylinder,cone,pyramid,wedge,kitbash,windows", list(kinds.names()))
assert(list(shape.KINDS) == "cuboid,cylinder,cone,pyramid,wedge", "shape.KINDS: " .. list(shape.KINDS))
assert(list(kinds.names("fill")) == "cylinder,cone,pyramid")
assert(list(kinds.names("rewritten")) == "cuboid,cylinder")
assert(list(kinds.names("round")) == "cylinder,cone")
assert(list(kinds.names("covers_edges")) == "cuboid,wedge,windows")
assert(list(kinds.names("hull")) == "cuboid")
assert(kinds.get("kitbash").material == "kitbash_material" and kinds.get("windows").material == "plate_material")
assert(list(shape.SIDES) == "u0,u1,v0,v1")

-- Where placed nurnies stand, on a plate 0.12 thick.
local r = { 0, 0, 2, 1 }
local function stand(n) return table.concat({ kinds.stand(n, 0.12) }, " ") end
assert(stand { kind = "cuboid", rect = r, height = 1 } == "0 1", "a cuboid stands on the hull")
assert(stand { kind = "cylinder", rect = r, height = 1 } == "0.12 1", "a cylinder stands on its plate")
assert(stand { kind = "wedge", rect = r, height = 1, high = "u0" } == "0.12 0.88", "a wedge rises to its cuboid's top")
fails(function() kinds.stand({ kind = "blob", rect = r, height = 1 }, 0.12) end,
  "unknown kind 'blob' (the kinds: cuboid, cylinder, cone, pyramid, wedge, kitbash, windows)")

-- Problems of a row, each named; registering raises the first.
local function draw(mesh, s, base, height) mesh:pyramid(s.rect, height, { base = base, material = s.material }) end
local function problems(row) return table.concat(kinds.problems(row, 1), "\n") end
assert(problems { name = "ok", emit = draw } == "")
assert(problems(7) == "kinds[1]: must be a table, got a number")
assert(problems { name = "x y", emit = draw } == "kinds[1]: name: must be a word of letters, digits and _")
assert(problems { name = "mast" } == "kind 'mast': emit: must be a function(mesh, s, base, height, ctx)")
assert(problems { name = "mast", emit = draw, shap = true } == "kind 'mast': unknown key 'shap' (did you mean 'shape'?)")
assert(problems { name = "mast", emit = draw, round = 1 } == "kind 'mast': round: must be true or false, got a number")
assert(problems { name = "mast", emit = draw, material = "a b" }:find("material: must name the parameter", 1, true))
assert(problems { name = "mast", emit = draw, fill = true }
  == "kind 'mast': fill: only a kind of shape (shape = true) may have it")
assert(problems { name = "mast", emit = draw, shape = true, fill = true, fields = { side = { "a" } } }
  == "kind 'mast': fill: fill places a kind without fields; this one needs side")
assert(problems { name = "mast", emit = draw, shape = true, fields = { side = "a" } }:find("fields: must map", 1, true))
fails(function() kinds.register { name = "mast" } end, "kind 'mast': emit: must be a function")
fails(function() kinds.register { name = "cuboid", emit = draw } end, "kind 'cuboid': the name is taken by a built-in kind")

-- A kind registered at run time: a "spire", a shape that fill may place.
local spire = { name = "spire", emit = draw, shape = true, fill = true, material = "spire_material" }
assert(kinds.register(spire, "test_kinds") == spire and kinds.register(spire) == spire, "registering again")
fails(function() kinds.register { name = "spire", emit = draw } end, "kind 'spire': the name is taken by test_kinds")
assert(list(shape.KINDS) == "cuboid,cylinder,cone,pyramid,wedge,spire", "a new kind of shape joins shape.KINDS")
assert(list(kinds.names("fill")) == "cylinder,cone,pyramid,spire")

-- ... is a shape like the others: checked, and drawn by shape.emit.
local s = shape.new("spire", r, 0.5, 2, { material = "stone" })
assert(shape.check(s), "a spire is no shape")
assert(not shape.check(shape.new("kitbash", r, 0, 1)), "kitbash passed as a shape")
local ok, why = shape.check(shape.new("spire", r, 0, 1, { segments = 8 }))
assert(not ok and why == "spire: segments: only a round kind (cylinder or cone) takes them", why)
ok, why = shape.check(shape.new("wedge", r, 0, 1, { high = "up" }))
assert(not ok and why == "wedge: high must be u0, u1, v0 or v1", why)
local mesh = nurnie.mesh("spires")
shape.emit(mesh, s)
local _, faces = mesh:counts()
assert(faces > 0, "shape.emit drew no spire")
fails(function() shape.emit(mesh, shape.new("windows", r, 0, 1)) end, "'windows' is not a kind of shape")

-- ... and in a run: fill places spires, paint paints them from the kind's
-- parameter, emit draws them.
local frame = [[{ "nurnie_frame": 1, "nodes": [
  { "name": "deck", "origin": [0, 0, 0], "u": [1, 0, 0], "v": [0, 0, -1], "size": [24, 16] } ] }]]
local style = {
  name = "spires",
  params = pipeline.with { fill_primitives = "spire", kitbash_chance = 0, spire_material = "stone" },
  phases = pipeline.default,
}
local spires, painted = 0, 0
testing.each_panel(testing.run(style, frame, 1), function(panel)
  local n = panel.nurnie
  if n and n.kind == "spire" then
    spires = spires + 1
    if n.material == "stone" then painted = painted + 1 end
  end
end)
assert(spires > 10 and painted == spires, string.format("%d spires, %d painted stone", spires, painted))
assert(list(nurnies.primitives { fill_primitives = "spire, cone" }) == "spire,cone")
fails(function() nurnies.primitives { fill_primitives = "spier" } end,
  "fill_primitives: 'spier' is not one of cylinder, cone, pyramid, spire: did you mean 'spire'?")

-- A kind of shape the rules phase rewrites, from where it stands.
kinds.register({ name = "dome", emit = draw, shape = true, rewritten = true, fill = true }, "test_kinds")
local seen = {}
local rules = { { pack = "test", id = "test.flatten", rule = { name = "flatten", kind = "dome",
  apply = function(d) seen[#seen + 1] = d; return { shape.child(d, "cuboid", d.rect, d.base, d.height / 2) } end } } }
local ctx = setmetatable({ params = pipeline.with {}, rules = rules, sides = { { panels = {
  { rect = r, nurnie = { kind = "dome", rect = r, height = 1 } } } } } },
  { __index = { stream = function() return nurnie.rng(1, "test", "rules") end } })
ctx.params.rule_chance = 1
require("nurnie.grammar").phase(ctx)
assert(#seen == 1 and seen[1].base == ctx.params.plate_depth and seen[1].height == 1, "the dome was not rewritten")
assert(ctx.sides[1].panels[1].shapes[1].kind == "cuboid")

print("kinds: ok")
