-- nurnie.params: merging, kinds, suggestions.
local params = require "nurnie.params"

local defaults = { cell = 8, nomino = 4, height = { 0.2, 1.6 }, symmetric = true, look = "grey" }

local function fails(fn, pattern)
  local ok, msg = pcall(fn)
  assert(not ok, "expected an error matching " .. pattern)
  assert(msg:find(pattern, 1, true), "message '" .. msg .. "' lacks '" .. pattern .. "'")
end

-- closest names
assert(params.closest("cel", { "cell", "nomino" }) == "cell")
assert(params.closest("nomnio", { "cell", "nomino" }) == "nomino")
assert(params.closest("zzzzzz", { "cell", "nomino" }) == nil)

-- merge: overrides win, defaults are copied, not shared
local m = params.merge(defaults, { cell = 6 }, "f")
assert(m.cell == 6 and m.nomino == 4 and m.height[2] == 1.6)
m.height[1] = 99
assert(defaults.height[1] == 0.2, "merge shared a default table")

fails(function() params.merge(defaults, { cel = 6 }, "where") end, "where: unknown parameter 'cel' (did you mean 'cell'?)")
fails(function() params.merge(defaults, { cell = "x" }, "w") end, "params.cell: must be a number, got a string")
fails(function() params.merge(defaults, { height = { 1 } }, "w") end, "must be a list of 2 numbers, got 1")
fails(function() params.merge(defaults, { height = 3 }, "w") end, "must be a list of numbers")
fails(function() params.merge(defaults, { cell = 1 / 0 }, "w") end, "finite")

-- --set: read as the default's kind
local s = params.apply_sets(params.merge(defaults, {}, "f"), defaults,
  { "cell=5.5", "height=1,2", "symmetric=no", "look=brass" }, "test")
assert(s.cell == 5.5 and s.height[1] == 1 and s.height[2] == 2 and s.symmetric == false and s.look == "brass")
fails(function() params.apply_sets({}, defaults, { "cell=big" }, "t") end, "'big' is not a number")
fails(function() params.apply_sets({}, defaults, { "symmetric=maybe" }, "t") end, "is not a boolean")
fails(function() params.apply_sets({}, defaults, { "nomnio=3" }, "t") end, "did you mean 'nomino'?")
fails(function() params.apply_sets({}, defaults, { "height=1,x" }, "t") end, "comma-separated list")

-- defaults themselves are checked
fails(function() params.check_defaults({ ["bad name"] = 1 }, "s") end, "is not a parameter name")
fails(function() params.check_defaults({ f = function() end }, "s") end, "a default must be")
print("params: ok")
