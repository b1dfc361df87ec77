-- nurnie.grammar: secondary geometry (paper §3.4) — substitution rules from rule
-- packs, applied to shapes recursively, so the model shows detail at several
-- scales.
--
-- A rule pack is a folder on the pack search path holding pack.lua (see
-- nurnie.packs for the manifest). A rule is a
-- table { name, kind, weight, condition = fn(shape, ctx), apply = fn(shape,
-- ctx, rng) -> shapes }. A shape is rewritten by one of the rules that apply to
-- it, picked by weight, and its replacements in turn, until none applies or
-- rule_depth is reached; what remains is drawn. On a mirror pair, a twin
-- panel whose decisions are mirrored (nurnie.nurnies.twins) and that holds
-- its primary's very nurnie gets a copy of the primary's shapes, rather than
-- rules drawn for itself (paper §2.1.3).

local nurnie = require "nurnie"
local kinds = require "nurnie.kinds"
local nurnies = require "nurnie.nurnies"
local packs = require "nurnie.packs"
local params = require "nurnie.params"
local shape = require "nurnie.shape"

local grammar = {}

local function fail(fmt, ...)
  error(string.format(fmt, ...), 0)
end

--- The rules of the packs a style lists, in order, each knowing its pack.
--- An entry "pack.rule" takes that one rule alone. Manifests are checked by
--- nurnie.packs (the same checks `nurnie check` reports in full).
function grammar.load(list)
  local rules = {}
  for _, entry in ipairs(list or {}) do
    local name, only = packs.entry(entry)
    local pack = packs.load(name)
    local found = false
    for _, rule in ipairs(pack.rules or {}) do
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
      if ctx.rule_trail then ctx.rule_trail[#ctx.rule_trail + 1] = r.id end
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

-- Nurnies that another leans against (a cuboid with a wedge) stay as they
-- are: the wedge is lined up with the face the rules would change.
local function leaned_on(side)
  local held = {}
  for _, panel in ipairs(side.panels) do
    local n = panel.nurnie
    if n and n.against then held[n.against] = true end
  end
  return held
end

-- The same shape to rewrite: what shape.new takes of a nurnie.
local function same_start(a, b)
  local r, q = a.rect, b.rect
  return a.kind == b.kind and a.base == b.base and a.height == b.height
    and r[1] == q[1] and r[2] == q[2] and r[3] == q[3] and r[4] == q[4]
end

-- The twin's copy of its primary's shapes; the rules they came from count again.
local function copy_shapes(ctx, shapes, trail)
  local out = {}
  for i, s in ipairs(shapes) do out[i] = shape.copy(s) end
  for _, id in ipairs(trail) do ctx.rule_counts[id] = ctx.rule_counts[id] + 1 end
  return out
end

--- Phase: every nurnie of a kind the rules rewrite (nurnie.kinds: cuboids and
--- cylinders) is rewritten by the style's rules, from where it stands; the
--- shapes that result go to panel.shapes. A mirrored twin that starts from
--- the same shape as its primary takes a copy of the primary's shapes.
function grammar.phase(ctx)
  local rng = ctx:stream("rules")
  ctx.rule_counts = ctx.rule_counts or {}
  if #ctx.rules == 0 then return end
  local plate = ctx.params.plate_depth
  local t = nurnies.twins(ctx)
  local made = {} -- by side 1's index: the shape a rewritten panel started from, and the rules applied
  for k, side in ipairs(ctx.sides) do
    local held = leaned_on(side)
    local index = t and k == 2 and t.index
    local panels = side.panels
    for i = 1, #panels do
      local panel = panels[i]
      local n = panel.nurnie
      if n and kinds.of(n).rewritten and not held[panel] then
        local base, height = kinds.stand(n, plate)
        local start = shape.new(n.kind, n.rect, base, height)
        local j = index and index[i]
        local from = j and made[j]
        if from and same_start(from.start, start) then
          panel.shapes = copy_shapes(ctx, t.a[j].shapes, from.trail)
        else
          if t and k == 1 then ctx.rule_trail = {} end
          panel.shapes = grammar.rewrite(start, ctx, rng, {})
          if t and k == 1 then made[i] = { start = start, trail = ctx.rule_trail } end
          ctx.rule_trail = nil
        end
      end
    end
  end
end

return grammar
