-- nurnie.packs: rule packs, the unit of sharing — their manifests (pack.lua),
-- what they provide (rules, nurnie kinds, kitbash parts, styles), the engine version they
-- need, and what the command line asks of them (`nurnie packs`, `nurnie styles`,
-- the parts and files of a run).
--
-- A pack is a folder on the pack search path holding pack.lua, which returns
--
--   { name = "mypack", version = "1.0.0", description = "one line",
--     engine = "0.1",                       -- optional: the oldest nurnie it runs on
--     rules = { require "mypack.fins" },    -- optional: substitution rules
--     kinds = { require "mypack.antenna" }, -- optional: nurnie kinds (nurnie.kinds)
--     parts = "parts",                      -- optional: a kitbash folder in the pack
--     styles = { "finned" } }               -- optional: styles/finned.lua in the pack
--
-- The sandbox cannot list folders, so the engine finds the pack folders and
-- hands their names in; everything read from a manifest is checked here.

local nurnie = require "nurnie"
local kinds = require "nurnie.kinds"
local params = require "nurnie.params"

local packs = {}

packs.KEYS = { "description", "engine", "kinds", "name", "parts", "rules", "styles", "version" }

---------------------------------------------------------------------------
-- Versions

--- {major, minor, patch} of "1", "1.2" or "1.2.3" (a "-suffix" is ignored); nil
--- for anything else.
function packs.parse_version(text)
  if type(text) ~= "string" then return nil end
  local core = text:match("^(%d+[%.%d]*)%-?[%w%.]*$")
  if not core or core:sub(-1) == "." or core:find("..", 1, true) then return nil end
  local v = {}
  for n in core:gmatch("%d+") do v[#v + 1] = tonumber(n) end
  if #v > 3 then return nil end
  for i = #v + 1, 3 do v[i] = 0 end
  return v
end

--- Whether version text `have` is `need` or newer.
function packs.at_least(have, need)
  local a, b = packs.parse_version(have), packs.parse_version(need)
  if not a or not b then return false end
  for i = 1, 3 do
    if a[i] ~= b[i] then return a[i] > b[i] end
  end
  return true
end

---------------------------------------------------------------------------
-- The manifest

local function check_rule(i, rule, add)
  if type(rule) ~= "table" then return add("rules[%d]: must be a table, got %s", i, params.describe(rule)) end
  if type(rule.name) ~= "string" or not rule.name:match("^[%w_]+$") then
    return add("rules[%d]: name: must be a word of letters, digits and _", i)
  end
  local where = string.format("rule '%s'", rule.name)
  if type(rule.kind) ~= "string" then add("%s: kind: must be the kind of shape it rewrites", where) end
  if type(rule.apply) ~= "function" then add("%s: apply: must be a function(shape, ctx, rng)", where) end
  if rule.condition ~= nil and type(rule.condition) ~= "function" then
    add("%s: condition: must be a function(shape, ctx)", where)
  end
  local w = rule.weight or 1
  if type(w) ~= "number" or w <= 0 or w ~= w or w == math.huge then add("%s: weight: must be a positive number", where) end
  return true
end

local function check_rules(m, add, skip)
  if m.rules == nil then return end
  if type(m.rules) ~= "table" then return add("rules: must be a list of rules, got %s", params.describe(m.rules)) end
  local seen = {}
  for i, rule in ipairs(m.rules) do
    if not (skip and skip(rule)) and check_rule(i, rule, add) then
      if seen[rule.name] then add("two rules are named '%s'", rule.name) end
      seen[rule.name] = true
    end
  end
end

-- The pack's kinds: each row as nurnie.kinds checks it, no two of a name, and
-- none of a name another source (the engine, a pack loaded before) registered.
local function check_kinds(m, add)
  if m.kinds == nil then return end
  if type(m.kinds) ~= "table" then return add("kinds: must be a list of kinds, got %s", params.describe(m.kinds)) end
  local seen = {}
  for i, row in ipairs(m.kinds) do
    local problems = kinds.problems(row, i)
    for _, p in ipairs(problems) do add("%s", p) end
    if #problems == 0 then
      if seen[row.name] then add("two kinds are named '%s'", row.name) end
      seen[row.name] = true
      local clash = kinds.clash(row)
      if clash then add("%s", clash) end
    end
  end
end

--- Whether p names a folder inside the pack: relative, no "..", no odd characters.
function packs.inside_path(p)
  if p == "" or p:sub(1, 1) == "/" or not p:match("^[%w_%-%./]+$") then return false end
  for seg in p:gmatch("[^/]+") do
    if seg == ".." then return false end
  end
  return true
end

local function check_provides(m, add)
  if m.parts ~= nil and (type(m.parts) ~= "string" or not packs.inside_path(m.parts)) then
    add("parts: must be the name of a folder inside the pack, such as \"parts\"")
  end
  if m.styles ~= nil then
    if type(m.styles) ~= "table" then return add("styles: must be a list of style names, got %s", params.describe(m.styles)) end
    local seen = {}
    for i, s in ipairs(m.styles) do
      if type(s) ~= "string" or not s:match("^[%w_%-]+$") then
        add("styles[%d]: must be the name of a file in the pack's styles/ folder, without .lua", i)
      elseif seen[s] then
        add("styles: '%s' is listed twice", s)
      else
        seen[s] = true
      end
    end
  end
end

local function check_engine(m, add)
  if m.engine == nil then return end
  if not packs.parse_version(m.engine) then
    return add("engine: must be the oldest nurnie version the pack runs on, such as \"%s\"", nurnie.version)
  end
  if not packs.at_least(nurnie.version, m.engine) then
    add("needs nurnie %s or newer (engine = \"%s\"); this is nurnie %s", m.engine, m.engine, nurnie.version)
  end
end

--- Every problem with the manifest `m` of the pack in folder `name`, in a
--- fixed order, each "field: what is wrong". `skip(rule)` (optional) passes
--- over rules already reported elsewhere.
function packs.problems(name, m, skip)
  local out = {}
  local function add(fmt, ...) out[#out + 1] = string.format(fmt, ...) end
  if type(m) ~= "table" then
    add("pack.lua must return a table, got %s", params.describe(m))
    return out
  end
  for _, u in ipairs(params.unknown_keys(m, packs.KEYS)) do add("unknown key '%s' in pack.lua%s", u.key, u.hint) end
  for _, key in ipairs { "name", "version", "description" } do
    if type(m[key]) ~= "string" then add("%s: must be a string", key) end
  end
  if type(m.name) == "string" and m.name ~= name then add("name: says '%s', but the folder is '%s'", m.name, name) end
  if type(m.version) == "string" and not packs.parse_version(m.version) then
    add("version: '%s' is not a version such as 1.0.0", m.version)
  end
  if type(m.description) == "string" and (m.description == "" or m.description:find("\n")) then
    add("description: must be one line")
  end
  check_engine(m, add)
  check_rules(m, add, skip)
  check_kinds(m, add)
  check_provides(m, add)
  return out
end

--- Raises the first problem of a manifest, named with its pack.
function packs.check(name, m)
  local p = packs.problems(name, m)
  if #p > 0 then error(string.format("pack '%s': %s", name, p[1]), 0) end
  return m
end

--- Adds the kinds of a checked manifest to the registry (again: nothing).
function packs.register_kinds(name, m)
  for _, row in ipairs(m.kinds or {}) do kinds.register(row, string.format("pack '%s'", name)) end
end

--- The checked manifest of the pack `name`, found on the require path; its
--- kinds join the registry.
function packs.load(name)
  local ok, m = pcall(require, name .. ".pack")
  if not ok then error(string.format("pack '%s': %s", name, tostring(m)), 0) end
  packs.register_kinds(name, packs.check(name, m))
  return m
end

--- The pack and rule named by an entry of a style's `packs` list: "core" or
--- "core.stepped".
function packs.entry(entry)
  local name, only = entry:match("^([%w_%-]+)%.([%w_]+)$")
  return name or entry, only
end

---------------------------------------------------------------------------
-- What the command line asks. Each returns a table of string lists, the way
-- the engine reads them back.

local function names_of(rules)
  local out = {}
  for i, r in ipairs(rules or {}) do out[i] = r.name end
  return out
end

--- The style names a manifest lists that are well formed, each once.
function packs.style_names(m)
  local out, seen = {}, {}
  for _, s in ipairs(type(m.styles) == "table" and m.styles or {}) do
    if type(s) == "string" and s:match("^[%w_%-]+$") and not seen[s] then
      seen[s] = true
      out[#out + 1] = s
    end
  end
  return out
end

--- `nurnie packs`: what the pack in folder `name` says of itself.
function packs.describe(name)
  local ok, m = pcall(require, name .. ".pack")
  if not ok then return { error = { tostring(m) } } end
  local problems = packs.problems(name, m)
  if type(m) ~= "table" then return { error = problems } end
  local out = { error = problems }
  for _, key in ipairs { "name", "version", "description", "engine", "parts" } do
    if type(m[key]) == "string" then out[key] = { m[key] } end
  end
  if #problems == 0 then
    out.rules = names_of(m.rules)
    out.styles = packs.style_names(m)
  end
  return out
end

-- A style file's table, or nil and what went wrong.
local function run_style(chunk, load_error)
  if not chunk then return nil, load_error end
  local ok, style = pcall(chunk)
  if not ok then return nil, tostring(style) end
  if type(style) ~= "table" then return nil, "a style must return a table, got " .. params.describe(style) end
  return style
end

--- `nurnie styles`: a style file's description and the packs it uses.
function packs.style_info(chunk, load_error)
  local style, err = run_style(chunk, load_error)
  if not style then return { error = { err } } end
  local out = { packs = {} }
  if type(style.description) == "string" then out.description = { style.description } end
  if type(style.name) == "string" then out.name = { style.name } end
  for _, entry in ipairs(type(style.packs) == "table" and style.packs or {}) do
    if type(entry) == "string" then out.packs[#out.packs + 1] = entry end
  end
  return out
end

--- Before a run: the packs the style uses, their kitbash folders (as
--- "pack/folder", relative to the search folder holding the pack) and every
--- module the style and its packs require, so --watch knows what to watch.
--- Problems are left for the run itself to report.
function packs.plan(chunk, load_error)
  local modules, seen = {}, {}
  local real_require = require
  require = function(name)
    if type(name) == "string" and not seen[name] then
      seen[name] = true
      modules[#modules + 1] = name
    end
    return real_require(name)
  end
  local out = { modules = modules, packs = {}, parts = {} }
  local style = run_style(chunk, load_error)
  for _, entry in ipairs(style and type(style.packs) == "table" and style.packs or {}) do
    local name = type(entry) == "string" and packs.entry(entry) or nil
    if name and not seen["@" .. name] then
      seen["@" .. name] = true
      out.packs[#out.packs + 1] = name
      local ok, m = pcall(packs.load, name)
      if ok and m.parts then out.parts[#out.parts + 1] = name .. "/" .. m.parts end
    end
  end
  require = real_require
  return out
end

return packs
