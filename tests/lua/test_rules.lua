-- The core rule pack (paper §3.4, Figures 4 and 5) and nurnie.shape.
--
-- Each rule is applied directly (not through the grammar runner) to a spread
-- of parent shapes over hundreds of seeds: what it returns must be valid
-- shapes inside the parent's footprint, standing on the parent's base or on
-- another child, no taller than 1.6 times the parent, never overlapping one
-- another, and the same for the same seed. Then the whole pack is run the way
-- a runner would, to the end, to see that the recursion stays bounded.
local nurnie = require "nurnie"
local shape = require "nurnie.shape"

local EPS = 1e-9
local GROWTH = 1.6
local SEEDS = 300

local function near(a, b, eps) return math.abs(a - b) <= (eps or 1e-9) end

---------------------------------------------------------------------------
-- nurnie.shape

do
  local r = { 1, 2, 4, 3 }
  assert(shape.width(r) == 3 and shape.depth_of(r) == 1)
  local c = shape.cuboid(r, 0.5, 2, { material = "hull" })
  assert(c.kind == "cuboid" and c.base == 0.5 and c.height == 2 and c.depth == 0 and c.material == "hull")
  assert(c.rect ~= r and c.rect[3] == 4, "a constructor must copy the rect")
  for _, k in ipairs { "cylinder", "cone", "pyramid" } do
    local s = shape[k](r, 0, 1)
    assert(s.kind == k and shape.check(s), k)
  end
  local w = shape.wedge(r, 0, 1, "v1")
  assert(w.kind == "wedge" and w.high == "v1" and shape.check(w))
  assert(not shape.check(shape.wedge(r, 0, 1, "up")), "a wedge with a bad side passed")
  assert(not shape.check(shape.cuboid({ 1, 0, 0, 1 }, 0, 1)), "an inverted rect passed")
  assert(not shape.check(shape.cuboid(r, 0, 0)), "a flat shape passed")
  assert(not shape.check(shape.cuboid(r, 0 / 0, 1)), "a NaN base passed")
  assert(not shape.check({ kind = "blob", rect = r, base = 0, height = 1, depth = 0 }), "an unknown kind passed")

  local ch = shape.child(c, "cylinder", { 1, 2, 2, 3 }, 2.5, 0.3, { segments = 8 })
  assert(ch.depth == 1 and ch.material == "hull" and ch.segments == 8 and ch.base == 2.5)
  local ch2 = shape.child(ch, "cuboid", { 1, 2, 2, 3 }, 0, 1, { material = "x", depth = 7 })
  assert(ch2.depth == 2 and ch2.material == "x", "child: depth is the parent's plus one, material may be replaced")

  -- inset never inverts, on either axis
  for _, d in ipairs { 0, 0.1, 0.5, 1, 10 } do
    local q = shape.inset(r, d)
    assert(q[1] < q[3] and q[2] < q[4], "inset " .. d .. " inverted the rect")
    assert(shape.contains(r, q), "inset left the rect")
  end
  local q = shape.inset(r, 0.4)
  assert(near(q[1], 1.4) and near(q[3], 3.6) and near(q[2], 2.4) and near(q[4], 2.6), "inset clamps each axis on its own")

  local sub = shape.sub(r, 0.25, 0, 0.5, 1)
  assert(near(sub[1], 1.75) and near(sub[3], 2.5) and sub[2] == 2 and sub[4] == 3)

  for _, rr in ipairs { { 0, 0, 5, 1 }, { 0, 0, 1, 5 }, { -2, 3, 1, 4.5 } } do
    for n = 1, 6 do
      local row = shape.row(rr, n, 0.2)
      assert(#row == n)
      local along_u = shape.width(rr) >= shape.depth_of(rr)
      for i, x in ipairs(row) do
        assert(x[1] < x[3] and x[2] < x[4] and shape.contains(rr, x, EPS), "row cell outside")
        if i > 1 then
          local gap = along_u and x[1] - row[i - 1][3] or x[2] - row[i - 1][4]
          assert(gap > 0, "row cells touch or overlap")
        end
      end
      assert(near(along_u and row[1][1] or row[1][2], along_u and rr[1] or rr[2]), "row not flush at its start")
      assert(near(along_u and row[n][3] or row[n][4], along_u and rr[3] or rr[4]), "row not flush at its end")
    end
  end
  local g = shape.grid({ 0, 0, 3, 2 }, 3, 2, 0.1)
  assert(#g == 6)
  for _, x in ipairs(g) do assert(shape.contains({ 0, 0, 3, 2 }, x, EPS) and x[1] < x[3] and x[2] < x[4]) end
  assert(g[1][1] == 0 and g[1][2] == 0 and near(g[6][3], 3) and near(g[6][4], 2))
  assert(g[2][1] > g[1][3] and g[4][2] > g[1][4], "grid cells in rows of increasing u, then v")

  assert(shape.contains({ 0, 0, 1, 1 }, { 0, 0, 1, 1 }))
  assert(not shape.contains({ 0, 0, 1, 1 }, { 0, 0, 1.01, 1 }))
  assert(shape.contains({ 0, 0, 1, 1 }, { 0, 0, 1.01, 1 }, 0.02))

  -- copies and serialisation
  local cp = shape.copy(ch, { height = 9 })
  assert(cp.height == 9 and ch.height == 0.3 and cp.rect ~= ch.rect and cp.segments == 8)
  assert(shape.serialise(ch) == shape.serialise(shape.copy(ch)))
  assert(shape.serialise(ch) ~= shape.serialise(cp))

  -- emit draws every kind
  local mesh = nurnie.mesh("t")
  local _, f0 = mesh:counts()
  local drawn = {
    shape.cuboid(r, 0, 1), shape.cylinder(r, 1, 1, { segments = 6 }), shape.cone(r, 0, 1),
    shape.pyramid(r, 0, 1), shape.wedge(r, 0.2, 1, "u0", { material = "wedge_x" }),
  }
  for _, s in ipairs(drawn) do
    local _, before = mesh:counts()
    shape.emit(mesh, s)
    local _, after = mesh:counts()
    assert(after > before, "emit drew nothing for " .. s.kind)
  end
  local _, f1 = mesh:counts()
  assert(f1 > f0)
end

---------------------------------------------------------------------------
-- The pack's manifest

local pack = require "core.pack"
assert(pack.name == "core", "pack name")
assert(type(pack.version) == "string" and pack.version:match "^%d+%.%d+%.%d+$", "pack version")
assert(type(pack.description) == "string" and #pack.description > 10, "pack description")
assert(type(pack.rules) == "table" and #pack.rules == 7, "the paper has seven rules")
local names, kinds = {}, { cuboid = 0, cylinder = 0 }
for _, rule in ipairs(pack.rules) do
  assert(type(rule.name) == "string" and rule.name ~= "", "a rule without a name")
  assert(not names[rule.name], "two rules named " .. rule.name)
  names[rule.name] = true
  assert(kinds[rule.kind], rule.name .. ": kind " .. tostring(rule.kind))
  kinds[rule.kind] = kinds[rule.kind] + 1
  assert(type(rule.weight) == "number" and rule.weight > 0, rule.name .. ": weight")
  assert(rule.condition == nil or type(rule.condition) == "function", rule.name .. ": condition")
  assert(type(rule.apply) == "function", rule.name .. ": apply")
end
assert(kinds.cuboid == 6 and kinds.cylinder == 1, "six cuboid rules and one cylinder rule")
for _, n in ipairs { "stepped", "grille", "row", "rim", "cap", "subdivide", "tiered" } do
  assert(names[n], "no rule named " .. n)
end
assert(pack.rules[7].kind == "cylinder" and pack.rules[7].name == "tiered")

---------------------------------------------------------------------------
-- Parents: sizes 0.3-6, aspects 1-5, depths 0-3, a few bases, heights,
-- materials, positions; both orientations.

local CTX = { params = {}, node = { has_tag = function() return false end } }

local function make_parents(kind)
  local list = {}
  local r = nurnie.rng(1, "test", "parents-" .. kind)
  local shorts = { 0.3, 0.45, 0.55, 0.6, 0.8, 1.0, 1.5, 2.5, 4, 6 }
  local aspects = { 1, 1.3, 2, 3.5, 5 }
  local heights = { 0.05, 0.15, 0.4, 0.9, 2 }
  for _, sh in ipairs(shorts) do
    for _, a in ipairs(aspects) do
      local long = math.min(sh * a, 6)
      for _, ht in ipairs(heights) do
        local u0, v0 = r:range(-10, 10), r:range(-10, 10)
        local w, d = long, sh
        if r:chance(0.5) then w, d = d, w end
        local extra = { material = r:chance(0.5) and "hull" or nil }
        if kind == "cylinder" and r:chance(0.5) then extra.segments = r:int(6, 32) end
        local s = shape[kind]({ u0, v0, u0 + w, v0 + d }, r:pick { 0, 0.12, 1.7 }, ht * r:range(0.8, 1.2), extra)
        s.depth = r:int(0, 3)
        list[#list + 1] = s
      end
    end
  end
  return list
end

local PARENTS = { cuboid = make_parents("cuboid"), cylinder = make_parents("cylinder") }

local KNOWN_KIND = { cuboid = true, cylinder = true, cone = true, pyramid = true, wedge = true }

local function overlap_area(a, b)
  local du = math.min(a[3], b[3]) - math.max(a[1], b[1])
  local dv = math.min(a[4], b[4]) - math.max(a[2], b[2])
  if du <= 1e-9 or dv <= 1e-9 then return 0 end
  return du * dv
end

local function refused_by_all(s)
  for _, rule in ipairs(pack.rules) do
    if rule.kind == s.kind and (not rule.condition or rule.condition(s, CTX)) then return false, rule.name end
  end
  return true
end

-- Everything a rule's output must be, for parent p.
local function check_output(rule, p, out)
  local where = rule.name .. " on " .. shape.serialise(p)
  assert(type(out) == "table" and #out > 0, where .. ": no shapes")
  local ceiling = p.base + GROWTH * p.height
  for i, c in ipairs(out) do
    local ok, msg = shape.check(c)
    assert(ok, where .. ": child " .. i .. ": " .. tostring(msg))
    assert(KNOWN_KIND[c.kind], where .. ": kind")
    assert(c.depth == p.depth + 1, where .. ": child " .. i .. " at depth " .. c.depth)
    assert(c.material == p.material, where .. ": child " .. i .. " lost the material")
    assert(c.rect ~= p.rect, where .. ": a child shares the parent's rect table")
    assert(shape.contains(p.rect, c.rect, EPS), where .. ": child " .. i .. " outside the footprint: " .. shape.serialise(c))
    assert(c.base >= p.base - EPS, where .. ": child " .. i .. " below the base")
    assert(c.base + c.height <= ceiling + EPS, where .. ": child " .. i .. " taller than 1.6x: " .. shape.serialise(c))
    -- It stands on the parent's base or on top of another child under it.
    local stands = near(c.base, p.base)
    for j, o in ipairs(out) do
      if j ~= i and near(o.base + o.height, c.base, 1e-7) and overlap_area(o.rect, c.rect) > 0 then
        stands = true
        -- What carries another child is final: no rule pulls it from under.
        assert(o.final, where .. ": child " .. j .. " carries child " .. i .. " but is not final")
      end
    end
    assert(stands, where .. ": child " .. i .. " floats: " .. shape.serialise(c))
    if c.final then
      local refused, by = refused_by_all(c)
      assert(refused, where .. ": rule " .. tostring(by) .. " accepts a final shape")
    end
    -- No two children share volume (rects stand in for round footprints).
    for j = i + 1, #out do
      local o = out[j]
      if overlap_area(c.rect, o.rect) > 1e-9 then
        local lo, hi = math.max(c.base, o.base), math.min(c.base + c.height, o.base + o.height)
        assert(hi - lo <= 1e-7, where .. ": children " .. i .. " and " .. j .. " overlap")
      end
    end
  end
  -- Nothing replaced the parent by an identical, rewritable copy (the
  -- runner would rewrite it for ever).
  for _, c in ipairs(out) do
    if not c.final and c.kind == p.kind and near(c.base, p.base) and near(c.height, p.height) then
      local same = true
      for k = 1, 4 do same = same and near(c.rect[k], p.rect[k]) end
      assert(not same, where .. ": returned the parent itself, rewritable")
    end
  end
end

-- Every random draw comes from the rng argument.
local function no_math_random(fn)
  local saved = math.random
  math.random = function() error("a rule used math.random", 2) end
  local ok, a = pcall(fn)
  math.random = saved
  if not ok then error(a, 0) end
  return a
end

local stats = {}
for _, rule in ipairs(pack.rules) do
  local st = { holds = 0, refused = 0, applied = 0, outputs = {} }
  stats[rule.name] = st
  local parents = PARENTS[rule.kind]
  -- The wrong kind is never taken.
  local other = rule.kind == "cuboid" and PARENTS.cylinder[200] or PARENTS.cuboid[200]
  assert(not rule.condition or not rule.condition(other, CTX), rule.name .. " takes a " .. other.kind)

  for _, p in ipairs(parents) do
    local holds = not rule.condition or rule.condition(p, CTX)
    if holds then st.holds = st.holds + 1 else st.refused = st.refused + 1 end
  end
  assert(st.holds > 0, rule.name .. ": the condition never holds")

  for seed = 1, SEEDS do
    -- Seven parents per seed, different ones for different seeds.
    for k = 0, 6 do
      local p = parents[(seed * 7 + k * 37) % #parents + 1]
      if not rule.condition or rule.condition(p, CTX) then
        local before = shape.serialise(p)
        local out = no_math_random(function() return rule.apply(p, CTX, nurnie.rng(seed, "test", rule.name)) end)
        assert(shape.serialise(p) == before, rule.name .. " changed its parent")
        check_output(rule, p, out)
        local again = rule.apply(p, CTX, nurnie.rng(seed, "test", rule.name))
        assert(shape.serialise_list(out) == shape.serialise_list(again), rule.name .. ": same seed, different output")
        st.applied = st.applied + 1
        if k == 0 then st.outputs[shape.serialise_list(out)] = true end
      end
    end
  end
  assert(st.applied >= SEEDS, rule.name .. ": applied only " .. st.applied .. " times")
  local distinct = 0
  for _ in pairs(st.outputs) do distinct = distinct + 1 end
  assert(distinct > 10, rule.name .. ": hardly varies with the seed (" .. distinct .. " outputs)")
end

-- Conditions keep rules away from what is too small to read.
for _, p in ipairs(PARENTS.cuboid) do
  local small = shape.width(p.rect) < 0.6 or shape.depth_of(p.rect) < 0.6
  for _, rule in ipairs(pack.rules) do
    if small and (rule.name == "grille" or rule.name == "cap" or rule.name == "subdivide") then
      assert(not rule.condition(p, CTX), rule.name .. " takes a shape under 0.6 across")
    end
    if shape.short_side(p.rect) < 0.25 then assert(not rule.condition(p, CTX), rule.name .. " takes a sliver") end
  end
end
-- and each of them refuses something, too
for _, rule in ipairs(pack.rules) do
  assert(stats[rule.name].refused > 0, rule.name .. ": the condition refuses nothing")
end

---------------------------------------------------------------------------
-- The pack as a runner would use it: rewrite until no rule applies (no depth
-- limit of the runner's), choosing by weight. The recursion must end by
-- itself, stay inside the root's footprint and above its base, and give
-- detail at more than one scale.

local function run_pack(root, rng)
  local done, todo, steps = {}, { root }, 0
  while #todo > 0 do
    local s = table.remove(todo)
    local list, total = {}, 0
    for _, rule in ipairs(pack.rules) do
      if rule.kind == s.kind and (not rule.condition or rule.condition(s, CTX)) then
        list[#list + 1] = rule
        total = total + rule.weight
      end
    end
    if #list == 0 then
      done[#done + 1] = s
    else
      local x, pick = rng:float() * total, list[#list]
      for _, rule in ipairs(list) do
        x = x - rule.weight
        if x < 0 then pick = rule; break end
      end
      steps = steps + 1
      assert(steps < 5000, "the rules do not stop rewriting")
      for _, c in ipairs(pick.apply(s, CTX, rng)) do todo[#todo + 1] = c end
    end
  end
  return done
end

local deepest, most = 0, 0
for seed = 1, 40 do
  for _, root in ipairs {
    shape.cuboid({ 0, 0, 6, 5 }, 0.12, 1.2), shape.cuboid({ 0, 0, 4, 1.2 }, 0, 0.6),
    shape.cuboid({ 0, 0, 1.5, 1.5 }, 0, 0.4), shape.cylinder({ 0, 0, 2, 2 }, 0, 1.5),
  } do
    local a = run_pack(root, nurnie.rng(seed, "test", "pack"))
    local b = run_pack(root, nurnie.rng(seed, "test", "pack"))
    assert(shape.serialise_list(a) == shape.serialise_list(b), "the pack is not deterministic")
    most = math.max(most, #a)
    for _, s in ipairs(a) do
      assert(shape.check(s))
      assert(shape.contains(root.rect, s.rect, EPS) and s.base >= root.base - EPS, "recursion left the root")
      deepest = math.max(deepest, s.depth)
    end
  end
end
assert(deepest >= 3, "the recursion never goes three levels deep")
assert(deepest <= 5, "the recursion goes " .. deepest .. " levels deep")
assert(most < 3000, "one root grew " .. most .. " shapes")
