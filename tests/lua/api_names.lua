-- Prints every name of the Lua API as the engine registers it at run time,
-- one "KIND NAME" line each, for tests/cli/test_api_docs.sh to find in
-- docs/styles.md and scripts/meta/nurnie.lua. Not a test itself (run it with
-- `nurnie test`; its name does not start with test_).
--
-- The fields of a Node and a Part come from an __index function, which no
-- pairs can list: they are found by asking a node and a part for every word
-- of FIELD_CANDIDATES, which test_api_docs.sh puts before this file (every
-- word of the engine's C source, so a field is found however its lookup is
-- written).
local nurnie = require "nurnie"
local candidates = assert(FIELD_CANDIDATES, "FIELD_CANDIDATES: run this through test_api_docs.sh")

local function keys(t)
  local out = {}
  for k in pairs(t) do
    if type(k) == "string" and not k:match("^__") then out[#out + 1] = k end
  end
  table.sort(out)
  return out
end

local function methods(kind, value, field)
  local mt = getmetatable(value)
  assert(type(mt) == "table", kind .. " has no metatable")
  local t = mt[field or "__index"]
  assert(type(t) == "table", kind .. ": " .. (field or "__index") .. " is not a table")
  for _, k in ipairs(keys(t)) do print(kind .. " " .. k) end
end

for _, k in ipairs(keys(nurnie)) do print("nurnie " .. k) end

-- A mirror pair, so that every field of a node has a value (partner among them).
local frame = assert(nurnie.frame([[{ "nurnie_frame": 1, "symmetry": "x", "nodes": [
  { "name": "left", "origin": [-20, 0, 0], "u": [0, 0, 1], "v": [1, 0, 0], "size": [16, 12], "tags": ["t"] },
  { "name": "right", "origin": [8, 0, 0], "u": [0, 0, 1], "v": [1, 0, 0], "size": [16, 12] } ] }]], "api.json"))
methods("Mesh", nurnie.mesh("api"))
methods("Rng", nurnie.rng(1, "api", "api"))
methods("Layout", nurnie.layout())
methods("Grid", nurnie.grid(8, 8, 2))
methods("PlanarMap", nurnie.planar_map { { 0, 0, 1, 1 }, { 1, 0, 2, 1 } })
methods("Frame", frame)
methods("Node", frame:nodes()[1], "methods")
local names = nurnie.parts()
assert(#names > 0 and nurnie.part(names[1]), "no kitbash part to look at")

-- A word is a field when the value answers it and it is not a method.
local function fields(kind, value)
  local mt = getmetatable(value)
  local methods = type(mt) == "table" and type(mt.methods) == "table" and mt.methods or {}
  for _, k in ipairs(candidates) do
    if methods[k] == nil and not k:match("^__") then
      local ok, v = pcall(function() return value[k] end)
      if ok and v ~= nil then print(kind .. ".field " .. k) end
    end
  end
end
local node = frame:nodes()[1]
assert(node.partner ~= nil, "the probe's node has no partner")
fields("Node", node)
fields("Part", nurnie.part(names[1]))

-- The modules of scripts/nurnie a style or a pack uses, and what they export.
local MODULES = { "pipeline", "shape", "kinds", "nomino", "params", "grammar", "packs", "testing", "layout", "nurnies",
                  "pipes", "connectors", "surface", "tiles" }
for _, extra in ipairs { "tags", "paint" } do
  if pcall(require, "nurnie." .. extra) then MODULES[#MODULES + 1] = extra end
end
for _, m in ipairs(MODULES) do
  local mod = require("nurnie." .. m)
  for _, k in ipairs(keys(mod)) do print("module " .. m .. "." .. k) end
end
for _, k in ipairs(keys(require("nurnie.pipeline").phases)) do print("module pipeline.phases." .. k) end
for _, k in ipairs(keys(require("nurnie.pipeline").params)) do print("param " .. k) end
