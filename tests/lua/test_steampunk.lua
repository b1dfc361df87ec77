-- The steampunk rule pack (rules/steampunk): every rule, applied directly to a
-- spread of parents over many seeds, returns valid shapes inside the parent's
-- footprint, standing on its base or on a final child, within the pack's
-- growth limit (a chimney may rise to three times its parent), never sharing
-- volume, in the parent's material or the style's trim, the same for the same
-- seed. Then the pack runs the way the runner does, to the end, and the
-- steampunk style runs over a small frame with its materials and parts.
local nurnie = require "nurnie"
local shape = require "nurnie.shape"
local testing = require "nurnie.testing"
local steampunk = require "styles.steampunk"

local EPS = 1e-9
local SEEDS = 120
local GROWTH = { chimney = 3.0 }     -- the rest: 1.6

local pack = require "steampunk.pack"
assert(pack.name == "steampunk" and pack.version:match "^%d+%.%d+%.%d+$" and #pack.description > 10)
assert(#pack.rules >= 6, "the pack has its rules")
local names = {}
for _, rule in ipairs(pack.rules) do
  assert(not names[rule.name], "two rules named " .. rule.name)
  names[rule.name] = true
end
for _, n in ipairs { "riveted", "gabled", "gauges", "banded", "chimney", "flanged", "battery" } do
  assert(names[n], "no rule named " .. n)
end

local function near(a, b, eps) return math.abs(a - b) <= (eps or 1e-9) end

local function parents(kind)
  local list, r = {}, nurnie.rng(7, "test", "steampunk-" .. kind)
  for _, short in ipairs { 0.3, 0.45, 0.6, 0.9, 1.5, 2.5, 4 } do
    for _, aspect in ipairs { 1, 1.2, 1.6, 2.5, 4 } do
      for _, h in ipairs { 0.08, 0.2, 0.5, 1.2, 2.5 } do
        local u0, v0 = r:range(-5, 5), r:range(-5, 5)
        local w, d = short * aspect, short
        if r:chance(0.5) then w, d = d, w end
        local extra = { material = r:chance(0.5) and "iron" or nil }
        local s = shape[kind]({ u0, v0, u0 + w, v0 + d }, r:pick { 0, 0.1, 1.3 }, h * r:range(0.8, 1.2), extra)
        s.depth = r:int(0, 2)
        list[#list + 1] = s
      end
    end
  end
  return list
end
local PARENTS = { cuboid = parents("cuboid"), cylinder = parents("cylinder") }

local function overlap_area(a, b)
  local du = math.min(a[3], b[3]) - math.max(a[1], b[1])
  local dv = math.min(a[4], b[4]) - math.max(a[2], b[2])
  if du <= 1e-9 or dv <= 1e-9 then return 0 end
  return du * dv
end

-- Round footprints are circles (the rules only make round ones square).
local function round(s) return s.kind == "cylinder" or s.kind == "cone" end
local function plan_overlap(a, b)
  if round(a) and round(b) then
    local au, av = shape.centre(a.rect)
    local bu, bv = shape.centre(b.rect)
    local ra, rb = shape.short_side(a.rect) / 2, shape.short_side(b.rect) / 2
    return math.sqrt((au - bu) ^ 2 + (av - bv) ^ 2) < ra + rb - 1e-7
  end
  return overlap_area(a.rect, b.rect) > 1e-9
end

local function refused_by_all(s, ctx)
  for _, rule in ipairs(pack.rules) do
    if rule.kind == s.kind and (not rule.condition or rule.condition(s, ctx)) then return false, rule.name end
  end
  return true
end

local function check_output(rule, p, out, ctx)
  local where = rule.name .. " on " .. shape.serialise(p)
  assert(type(out) == "table" and #out > 0, where .. ": no shapes")
  local ceiling = p.base + (GROWTH[rule.name] or 1.6) * p.height
  local trim = ctx.params.trim_material
  for i, c in ipairs(out) do
    local ok, msg = shape.check(c)
    assert(ok, where .. ": child " .. i .. ": " .. tostring(msg))
    assert(c.depth == p.depth + 1, where .. ": child " .. i .. " at depth " .. c.depth)
    assert(c.material == p.material or (trim and c.material == trim), where .. ": child " .. i .. " in " .. tostring(c.material))
    assert(shape.contains(p.rect, c.rect, EPS), where .. ": child " .. i .. " outside the footprint")
    assert(c.base >= p.base - EPS, where .. ": child " .. i .. " below the base")
    assert(c.base + c.height <= ceiling + EPS, where .. ": child " .. i .. " too tall: " .. shape.serialise(c))
    local stands = near(c.base, p.base)
    for j, o in ipairs(out) do
      if j ~= i and near(o.base + o.height, c.base, 1e-7) and overlap_area(o.rect, c.rect) > 0 then
        stands = true
        assert(o.final, where .. ": child " .. j .. " carries child " .. i .. " but is not final")
      end
    end
    assert(stands, where .. ": child " .. i .. " floats: " .. shape.serialise(c))
    if c.final then
      local refused, by = refused_by_all(c, ctx)
      assert(refused, where .. ": rule " .. tostring(by) .. " accepts a final shape")
    end
    for j = i + 1, #out do
      local o = out[j]
      if plan_overlap(c, o) then
        local lo, hi = math.max(c.base, o.base), math.min(c.base + c.height, o.base + o.height)
        assert(hi - lo <= 1e-7, where .. ": children " .. i .. " and " .. j .. " overlap")
      end
    end
  end
end

local function no_math_random(fn)
  local saved = math.random
  math.random = function() error("a rule used math.random", 2) end
  local ok, a = pcall(fn)
  math.random = saved
  if not ok then error(a, 0) end
  return a
end

local CTXS = {
  { params = {}, node = { has_tag = function() return false end } },
  { params = { trim_material = "brass" }, node = { has_tag = function() return false end } },
}

for _, rule in ipairs(pack.rules) do
  local list, applied = PARENTS[rule.kind], 0
  assert(list, rule.name .. ": kind " .. tostring(rule.kind))
  for seed = 1, SEEDS do
    for k = 0, 4 do
      local p = list[(seed * 5 + k * 31) % #list + 1]
      local ctx = CTXS[seed % 2 + 1]
      if not rule.condition or rule.condition(p, ctx) then
        local before = shape.serialise(p)
        local out = no_math_random(function() return rule.apply(p, ctx, nurnie.rng(seed, "t", rule.name)) end)
        assert(shape.serialise(p) == before, rule.name .. " changed its parent")
        check_output(rule, p, out, ctx)
        local again = rule.apply(p, ctx, nurnie.rng(seed, "t", rule.name))
        assert(shape.serialise_list(out) == shape.serialise_list(again), rule.name .. ": not deterministic")
        applied = applied + 1
      end
    end
  end
  assert(applied > 20, rule.name .. " applied only " .. applied .. " times")
end

-- The whole pack, recursively, as the runner would: it ends, and stays bounded.
do
  local grammar = require "nurnie.grammar"
  local ctx = { params = { rule_depth = 3, rule_chance = 1, trim_material = "brass" }, rule_counts = {},
                node = CTXS[1].node, rules = grammar.load { "steampunk" } }
  local total = 0
  for seed = 1, 40 do
    for _, kind in ipairs { "cuboid", "cylinder" } do
      local p = PARENTS[kind][(seed * 13) % #PARENTS[kind] + 1]
      local out = grammar.rewrite(shape.copy(p, { depth = 0 }), ctx, nurnie.rng(seed, "t", "runner"), {})
      assert(#out >= 1 and #out < 5000, "the runner made " .. #out .. " shapes")
      total = total + #out
    end
  end
  assert(total > 80)
end

-- The style: on a small plate, its own materials, parts and rules are used.
local PLATE = [[{ "nurnie_frame": 1, "nodes": [
  { "name": "deck", "origin": [0, 0, 0], "u": [1, 0, 0], "v": [0, 0, -1], "size": [40, 30] } ] }]]
local seen = { materials = {}, parts = 0, rules = 0 }
for seed = 1, 4 do
  local contexts = testing.run(steampunk, PLATE, seed)
  testing.each_panel(contexts, function(panel)
    if panel.material then seen.materials[panel.material] = true end
    local n = panel.nurnie
    if n and n.kind == "kitbash" then
      assert(n.part.name:match "^steampunk_", "a part from outside the steampunk set: " .. n.part.name)
      assert(not n.part.name:match "funnel" and not n.part.name:match "propeller", "an engine part off an engine node")
      seen.parts = seen.parts + 1
    end
    for _, s in ipairs(panel.shapes or {}) do
      if s.material then seen.materials[s.material] = true end
    end
  end)
  for id, count in pairs(contexts[1].rule_counts) do
    if id:match "^steampunk%." then seen.rules = seen.rules + count end
  end
end
assert(seen.materials.iron and seen.materials.brass, "no iron plates or brass trim")
assert(seen.parts > 10, "few steampunk parts: " .. seen.parts)
assert(seen.rules > 10, "the steampunk rules were hardly used")
for name, rgb in pairs(steampunk.materials) do
  assert(#rgb == 3, name)
end
print("steampunk: ok")
