-- nurnie.grammar: secondary geometry (paper §3.4) — substitution rules from rule
-- packs, applied to shapes recursively, so the model shows detail at several
-- scales.
--
-- A rule pack is a folder on the pack search path holding pack.lua, which
-- returns { name, version, description, rules = { rule, ... } }. A rule is a
-- table { name, kind, weight, condition = fn(shape, ctx), apply = fn(shape,
-- ctx, rng) -> shapes }. A shape is rewritten by one of the rules that apply to
-- it, picked by weight, and its replacements in turn, until none applies or
-- rule_depth is reached; what remains is drawn.

local nurnie = require "nurnie"
local params = require "nurnie.params"
local shape = require "nurnie.shape"

local grammar = {}

local PACK_KEYS = { description = true, engine = true, name = true, parts = true, rules = true, styles = true,
                    version = true }

local function fail(fmt, ...)
  error(string.format(fmt, ...), 0)
end

local function check_rule(pack, i, rule)
  local where = string.format("pack '%s': rules[%d]", pack, i)
  if type(rule) ~= "table" then fail("%s: must be a table, got %s", where, params.describe(rule)) end
  if type(rule.name) ~= "string" or not rule.name:match("^[%w_]+$") then
    fail("%s: name: must be a word of letters, digits and _", where)
  end
  where = string.format("pack '%s': rule '%s'", pack, rule.name)
  if type(rule.kind) ~= "string" then fail("%s: kind: must be the kind of shape it rewrites", where) end
  if type(rule.apply) ~= "function" then fail("%s: apply: must be a function(shape, ctx, rng)", where) end
  if rule.condition ~= nil and type(rule.condition) ~= "function" then
    fail("%s: condition: must be a function(shape, ctx)", where)
  end
  local w = rule.weight or 1
  if type(w) ~= "number" or w <= 0 or w ~= w or w == math.huge then fail("%s: weight: must be a positive number", where) end
end

local function check_pack(name, pack)
  if type(pack) ~= "table" then fail("pack '%s': pack.lua must return a table, got %s", name, params.describe(pack)) end
  for k in pairs(pack) do
    if not PACK_KEYS[k] then fail("pack '%s': unknown key '%s' in pack.lua", name, tostring(k)) end
  end
  for _, key in ipairs { "name", "version", "description" } do
    if type(pack[key]) ~= "string" then fail("pack '%s': %s: must be a string", name, key) end
  end
  if pack.name ~= name then fail("pack '%s': name: says '%s'", name, pack.name) end
  if type(pack.rules) ~= "table" then fail("pack '%s': rules: must be a list of rules", name) end
  local seen = {}
  for i, rule in ipairs(pack.rules) do
    check_rule(name, i, rule)
    if seen[rule.name] then fail("pack '%s': two rules are named '%s'", name, rule.name) end
    seen[rule.name] = true
  end
end

--- The rules of the packs a style lists, in order, each knowing its pack.
--- An entry "pack.rule" takes that one rule alone.
function grammar.load(packs)
  local rules = {}
  for _, entry in ipairs(packs or {}) do
    local name, only = entry:match("^([%w_%-]+)%.([%w_]+)$")
    name = name or entry
    local ok, pack = pcall(require, name .. ".pack")
    if not ok then fail("pack '%s': %s", name, pack) end
    check_pack(name, pack)
    local found = false
    for _, rule in ipairs(pack.rules) do
      if not only or rule.name == only then
        rules[#rules + 1] = { pack = name, id = name .. "." .. rule.name, rule = rule }
        found = true
      end
    end
    if only and not found then fail("pack '%s' has no rule '%s'", name, only) end
  end
  return rules
end

local function applicable(rules, s, ctx)
  local list, total = {}, 0
  for _, r in ipairs(rules) do
    if r.rule.kind == s.kind and (not r.rule.condition or r.rule.condition(s, ctx)) then
      list[#list + 1] = r
      total = total + (r.rule.weight or 1)
    end
  end
  return list, total
end

local function pick(list, total, rng)
  local x = rng:float() * total
  for _, r in ipairs(list) do
    x = x - (r.rule.weight or 1)
    if x < 0 then return r end
  end
  return list[#list]
end

-- A rule that fails is named with its pack, and keeps its traceback.
local function apply(r, s, ctx, rng)
  local ok, out = xpcall(r.rule.apply, function(m)
    return nurnie.traceback(string.format("rule %s failed: %s", r.id, tostring(m)), 2)
  end, s, ctx, rng)
  if not ok then error(out, 0) end
  if type(out) ~= "table" then fail("rule %s returned %s, not a list of shapes", r.id, params.describe(out)) end
  return out
end

--- Rewrites shape s by the rules until none applies or rule_depth is reached,
--- appending what remains to out. A shape marked `final` (one that others
--- stand on) is never rewritten, whatever pack the rules come from.
function grammar.rewrite(s, ctx, rng, out)
  local p = ctx.params
  if not s.final and s.depth < p.rule_depth and rng:chance(p.rule_chance) then
    local list, total = applicable(ctx.rules, s, ctx)
    if #list > 0 then
      local r = pick(list, total, rng)
      ctx.rule_counts[r.id] = (ctx.rule_counts[r.id] or 0) + 1
      for _, child in ipairs(apply(r, s, ctx, rng)) do
        child.depth = child.depth or s.depth + 1
        grammar.rewrite(child, ctx, rng, out)
      end
      return out
    end
  end
  out[#out + 1] = s
  return out
end

-- Cuboids with a wedge against them stay as they are: the wedge is lined up
-- with the face the rules would change.
local function carries_wedge(side)
  local held = {}
  for _, panel in ipairs(side.panels) do
    local n = panel.nurnie
    if n and n.kind == "wedge" then held[n.against] = true end
  end
  return held
end

local REWRITTEN = { cuboid = true, cylinder = true }

--- Phase: every cuboid and cylinder nurnie is rewritten by the style's rules;
--- the shapes that result go to panel.shapes.
function grammar.phase(ctx)
  local rng = ctx:stream("rules")
  ctx.rule_counts = ctx.rule_counts or {}
  if #ctx.rules == 0 then return end
  for _, side in ipairs(ctx.sides) do
    local held = carries_wedge(side)
    for _, panel in ipairs(side.panels) do
      local n = panel.nurnie
      if n and REWRITTEN[n.kind] and not held[panel] then
        local base = n.kind == "cuboid" and 0 or ctx.params.plate_depth
        local s = shape[n.kind](n.rect, base, n.height)
        s.depth = 0
        panel.shapes = grammar.rewrite(s, ctx, rng, {})
      end
    end
  end
end

return grammar
