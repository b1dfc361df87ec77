-- nurnie.pipeline: lists of phases made from pipeline.default with
-- pipeline.insert and pipeline.without, phases known by name or by function,
-- and the errors for a phase the list does not have.
local pipeline = require "nurnie.pipeline"

local P, default = pipeline.phases, pipeline.default

local function fails(fn, text)
  local ok, msg = pcall(fn)
  assert(not ok, "expected an error with " .. text)
  assert(msg:find(text, 1, true), "message '" .. msg .. "' lacks '" .. text .. "'")
  return msg
end

local function same(a, b)
  if #a ~= #b then return false end
  for i = 1, #a do if a[i] ~= b[i] then return false end end
  return true
end

-- Names: every phase of pipeline.phases by its key; a style's own has none.
for name, fn in pairs(P) do assert(pipeline.name(fn) == name, name) end
local mine = function() end
assert(pipeline.name(mine) == nil)
local before = table.move(default, 1, #default, 1, {})

-- insert: right after the phase named, the rest shifted along.
local list = pipeline.insert(default, "pipes", mine)
assert(#list == #default + 1)
local at
for i, fn in ipairs(list) do if fn == mine then at = i end end
assert(list[at - 1] == P.pipes and list[at + 1] == P.paint, "not right after pipes")
assert(same(pipeline.without(list, mine), default), "without(insert(...)) is not the list again")
-- ... after the last phase, and after a function of the style's own
assert(pipeline.insert(default, "emit", mine)[#default + 1] == mine)
local other = function() end
local two = pipeline.insert(list, mine, other)
assert(two[at] == mine and two[at + 1] == other and two[at + 2] == P.paint, "insert after a function")

-- without: the phase gone, the order of the rest kept.
local no_rules = pipeline.without(default, "rules")
assert(#no_rules == #default - 1)
for _, fn in ipairs(no_rules) do assert(fn ~= P.rules) end
assert(same(pipeline.insert(no_rules, "fill", P.rules), default), "rules back after fill: the default again")
assert(#pipeline.without(default, "grid") == #default - 1 and pipeline.without(default, "grid")[1] == P.pattern)

-- The paper's order: the connectors (§3.4) before the pipes (§3.5), whose map
-- leaves out the edges the connectors cross.
local where = {}
for i, fn in ipairs(default) do where[fn] = i end
assert(where[P.rules] < where[P.connectors] and where[P.connectors] < where[P.pipes] and where[P.pipes] < where[P.paint],
  "connectors do not run between the rules and the pipes")

-- The list given is never changed (pipeline.default is every style's).
assert(same(default, before), "pipeline.default changed")

-- Errors name what is wrong and suggest the closest name in the list.
fails(function() pipeline.insert(default, "conectors", mine) end,
  "pipeline.insert: no phase 'conectors' (did you mean 'connectors'?)")
fails(function() pipeline.without(default, "rulez") end, "pipeline.without: no phase 'rulez' (did you mean 'rules'?)")
fails(function() pipeline.without(default, "nothing_like_it") end, "pipeline.without: no phase 'nothing_like_it'")
fails(function() pipeline.without(no_rules, "rules") end, "pipeline.without: the list has no phase 'rules'")
fails(function() pipeline.insert(default, other, mine) end, "pipeline.insert: the list has no phase of that function")
fails(function() pipeline.insert(default, 3, mine) end, "got a number")
fails(function() pipeline.insert(default, "paint", "metal") end, "pipeline.insert: the new phase must be a function, got a string")
-- ... at the line of the call, where a style author looks
local msg = fails(function() pipeline.insert(default, "nope", mine) end, "no phase 'nope'")
assert(msg:find("test_pipeline.lua:%d+:"), "the error does not name the calling line: " .. msg)

-- The steampunk style is the default pipeline with its metals before paint.
local steampunk = require "styles.steampunk"
assert(same(steampunk.phases, pipeline.insert(default, "pipes", steampunk.phases[14])))
assert(pipeline.name(steampunk.phases[14]) == nil and steampunk.phases[15] == P.paint)

print("pipeline: ok")
