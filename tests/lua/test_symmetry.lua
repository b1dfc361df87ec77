-- Approximate symmetry of the nurnies (paper §2.1.3) on mirror pairs, over many
-- seeds: a twin panel (the same rectangle as a panel of the primary side, in
-- the same cell) gets its primary's nurnie and shapes when symmetric_nurnie is
-- 1; draws its own when it is 0; and with the defaults, large twins are
-- mirrored more often than small ones.
local testing = require "nurnie.testing"
local nurnies = require "nurnie.nurnies"
local shape = require "nurnie.shape"
local imperial = require "styles.imperial"
local steampunk = require "styles.steampunk"

-- Two pairs: a deck the plane cuts in two halves, and two walls mirrored across it.
local FRAME = [[{ "nurnie_frame": 1, "symmetry": "x", "nodes": [
  { "name": "deck", "origin": [-24, 0, 0], "u": [1, 0, 0], "v": [0, 0, 1], "size": [48, 24] },
  { "name": "wall-l", "origin": [-30, 0, 0], "u": [0, 1, 0], "v": [0, 0, 1], "size": [16, 24] },
  { "name": "wall-r", "origin": [30, 0, 0], "u": [0, 0, 1], "v": [0, 1, 0], "size": [24, 16] } ] }]]

-- Pipes, connectors and pattern models are mirrored by phases of their own.
local BASE = { "pipe_destinations=0", "connector_chance=0", "pattern_density=0", "cell=8" }
local function sets(...)
  local out = { table.unpack(BASE) }
  for _, s in ipairs { ... } do out[#out + 1] = s end
  return out
end

local function num(x) return string.format("%.17g", x) end
local function rect(r) return num(r[1]) .. "," .. num(r[2]) .. "," .. num(r[3]) .. "," .. num(r[4]) end

-- Everything a panel was given, as text: its nurnie (kind, rects, height, part,
-- wedge side, and the rect of the panel a wedge leans on) and its shapes.
local function given(panel)
  local n = panel.nurnie
  if not n then return "none" end
  local t = { n.kind, rect(n.rect), num(n.height), tostring(n.high), tostring(n.material) }
  if n.part then t[#t + 1] = n.part.name end
  for _, c in ipairs(n.copies or {}) do t[#t + 1] = rect(c) end
  if n.against then t[#t + 1] = "against " .. rect(n.against.rect) end
  if panel.shapes then t[#t + 1] = shape.serialise_list(panel.shapes) end
  return table.concat(t, " ")
end

-- Calls fn(twin, primary, share, ctx) for every panel of a pair's side 2 that
-- has a twin on side 1 (found here, not by the code under test).
local function each_twin(contexts, fn)
  for _, ctx in ipairs(contexts) do
    if ctx.partner then
      local a, b = ctx.sides[1].panels, ctx.sides[2].panels
      local used = {}
      for _, q in ipairs(b) do
        for _, m in ipairs(a) do
          local r, s = q.rect, m.rect
          if not used[m] and m.cell == q.cell and r[1] == s[1] and r[2] == s[2] and r[3] == s[3] and r[4] == s[4] then
            used[m] = true
            local c = q.cell.rect
            fn(q, m, (r[3] - r[1]) * (r[4] - r[2]) / ((c[3] - c[1]) * (c[4] - c[2])), ctx)
            break
          end
        end
      end
    end
  end
end

-- 1. Every decision mirrored: every twin is given exactly its primary's.
for _, style in ipairs { imperial, steampunk } do
  local twins, kinds = 0, {}
  for seed = 1, 10 do
    local contexts = testing.run(style, FRAME, seed, sets("symmetric_split=1", "symmetric_nurnie=1"))
    each_twin(contexts, function(q, m, _, ctx)
      twins = twins + 1
      assert(given(q) == given(m), string.format("%s seed %d: a twin differs from its primary:\n  %s\n  %s",
        style.name, seed, given(m), given(q)))
      if q.nurnie then
        kinds[q.nurnie.kind] = true
        if q.nurnie.against then
          local own = false
          for _, panel in ipairs(ctx.sides[2].panels) do own = own or panel == q.nurnie.against end
          assert(own, "a twin's wedge leans on a panel of the other side")
        end
      end
      if q.shapes then kinds.rules = true end
    end)
    -- With every split mirrored, every panel of side 2 has its twin.
    for _, ctx in ipairs(contexts) do
      if ctx.partner then assert(#ctx.sides[1].panels == #ctx.sides[2].panels) end
    end
  end
  assert(twins > 500, "hardly any twins: " .. twins)
  for _, k in ipairs { "cuboid", "wedge", "kitbash", "rules" } do
    assert(kinds[k], style.name .. ": no twin was given a " .. k)
  end
end

-- 2. No decision mirrored: the twins draw for themselves, and most differ.
local same, total = 0, 0
for seed = 1, 6 do
  local contexts = testing.run(imperial, FRAME, seed, sets("symmetric_split=1", "symmetric_nurnie=0"))
  each_twin(contexts, function(q, m)
    total = total + 1
    if given(q) == given(m) then same = same + 1 end
  end)
end
assert(total > 300 and same < 0.1 * total, string.format("symmetric_nurnie=0: %d of %d twins the same", same, total))

-- 3. The defaults: larger twins are mirrored more often. The share of a panel
-- is its area over its cell's: with six splits a cell most panels are small
-- (under 0.05: a chance of 0.8^2.4 = 0.58), with one split most are large
-- (over 0.25: 0.8^2.1 = 0.62, at a half 0.8^1.75 = 0.68). The decision is
-- nurnies.twins' (`mirrored`); what the twins were given follows it: nearly
-- every mirrored twin is given its primary's (not all: a wedge whose cuboid's
-- twin differs is drawn anew), hardly any other.
-- Side 2's panels mirrored, each to its primary, as nurnies.twins says (by index).
local memo = setmetatable({}, { __mode = "k" })
local function mirrored_of(ctx)
  if memo[ctx] then return memo[ctx] end
  local t, out = nurnies.twins(ctx), {}
  memo[ctx] = out
  for i, j in ipairs(t.index) do
    if j then out[t.b[i]] = t.a[j] end
  end
  return out
end
local small, large = { m = 0, all = 0 }, { m = 0, all = 0 }
local given_same = { [true] = { same = 0, all = 0 }, [false] = { same = 0, all = 0 } }
for run = 1, 80 do
  local seed, splits = (run + 1) // 2, run % 2 == 0 and "splits=1" or "splits=6"
  local contexts = testing.run(imperial, FRAME, seed, sets("symmetric_split=1", splits))
  each_twin(contexts, function(q, m, share, ctx)
    if q.blocked or m.blocked then return end
    local mirrored = mirrored_of(ctx)[q] == m
    local g = given_same[mirrored]
    g.all = g.all + 1
    if given(q) == given(m) then g.same = g.same + 1 end
    local bucket = share < 0.05 and small or share > 0.25 and large or nil
    if bucket then
      bucket.all = bucket.all + 1
      if mirrored then bucket.m = bucket.m + 1 end
    end
  end)
end
assert(small.all > 1000 and large.all > 1000, string.format("too few twins: %d small, %d large", small.all, large.all))
local s_small, s_large = small.m / small.all, large.m / large.all
print(string.format("twins mirrored: %.3f of %d small, %.3f of %d large", s_small, small.all, s_large, large.all))
assert(s_small < s_large - 0.04, "larger twins are not mirrored more often")
assert(math.abs(s_small - 0.58) < 0.04 and s_large > 0.6 and s_large < 0.72, "the shares are not symmetric_nurnie 0.8's")
local yes, no = given_same[true], given_same[false]
print(string.format("given the primary's: %.3f of %d mirrored twins, %.3f of %d others", yes.same / yes.all, yes.all,
  no.same / no.all, no.all))
assert(yes.same > 0.8 * yes.all and no.same < 0.1 * no.all, "what the twins are given does not follow the decision")
