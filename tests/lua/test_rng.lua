-- nurnie.rng: streams keyed by (seed, node, phase), reproducible and independent.
local nurnie = require "nurnie"

local function draws(r, n)
  local t = {}
  for i = 1, n do t[i] = r:float() end
  return table.concat(t, ",")
end

assert(draws(nurnie.rng(7, "hull", "cuboids"), 50) == draws(nurnie.rng(7, "hull", "cuboids"), 50), "same key, different draws")
assert(draws(nurnie.rng(7, "hull", "cuboids"), 50) ~= draws(nurnie.rng(8, "hull", "cuboids"), 50), "seed ignored")
assert(draws(nurnie.rng(7, "hull", "cuboids"), 50) ~= draws(nurnie.rng(7, "wing", "cuboids"), 50), "node ignored")
assert(draws(nurnie.rng(7, "hull", "cuboids"), 50) ~= draws(nurnie.rng(7, "hull", "wedges"), 50), "phase ignored")
assert(draws(nurnie.rng(7, "ab", "c"), 10) ~= draws(nurnie.rng(7, "a", "bc"), 10), "keys run together")

local r = nurnie.rng(1, "n", "p")
local counts, n = {}, 60000
for _ = 1, n do
  local k = r:int(1, 6)
  assert(k >= 1 and k <= 6 and math.type(k) == "integer")
  counts[k] = (counts[k] or 0) + 1
end
for k = 1, 6 do assert(math.abs(counts[k] / n - 1 / 6) < 0.01, "int is biased at " .. k) end

local hits = 0
for _ = 1, n do if r:chance(0.3) then hits = hits + 1 end end
assert(math.abs(hits / n - 0.3) < 0.01, "chance(0.3) gave " .. hits / n)

for _ = 1, 1000 do
  local x = r:range(2, 5)
  assert(x >= 2 and x < 5)
  local y = r:range { -1, 1 }
  assert(y >= -1 and y < 1)
end
assert(not pcall(r.range, r, 5, 2), "a reversed range is accepted")
assert(not pcall(r.int, r, 3, 1), "an empty interval is accepted")
assert(not pcall(r.pick, r, {}), "pick from an empty list")

local list = { 1, 2, 3, 4, 5, 6, 7, 8 }
r:shuffle(list)
table.sort(list)
for i = 1, 8 do assert(list[i] == i, "shuffle is not a permutation") end
local seen = {}
for _ = 1, 2000 do seen[r:pick { "a", "b", "c" }] = true end
assert(seen.a and seen.b and seen.c)
print("rng: ok")
