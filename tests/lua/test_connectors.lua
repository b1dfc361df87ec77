-- Square pipe connectors (paper §3.4, Figure 6): only between neighbouring
-- kitbash parts that both have a flat top, rising above both, and never
-- leaving the two panels they join.
local testing = require "nurnie.testing"
local connectors = require "nurnie.connectors"
local imperial = require "styles.imperial"

local FRAME = [[{ "nurnie_frame": 1, "nodes": [
  { "name": "deck", "origin": [0, 0, 0], "u": [1, 0, 0], "v": [0, 0, -1], "size": [64, 48] } ] }]]
local EPS = 1e-6

-- Corners, edge midpoints and centre over one of the two panels.
local function within_union(r, a, b)
  local function inside(p, q) return p[1] >= q[1] - EPS and p[2] >= q[2] - EPS and p[1] <= q[3] + EPS and p[2] <= q[4] + EPS end
  local mu, mv = (r[1] + r[3]) / 2, (r[2] + r[4]) / 2
  for _, p in ipairs { { r[1], r[2] }, { r[3], r[2] }, { r[1], r[4] }, { r[3], r[4] }, { mu, mv },
                       { mu, r[2] }, { mu, r[4] }, { r[1], mv }, { r[3], mv } } do
    if not (inside(p, a) or inside(p, b)) then return false end
  end
  return true
end

local made = 0
for seed = 1, 10 do
  local contexts = testing.run(imperial, FRAME, seed, { "kitbash_chance=0.9", "connector_chance=1" })
  for _, ctx in ipairs(contexts) do
    for _, c in ipairs(ctx.connectors) do
      made = made + 1
      for _, panel in ipairs { c.a, c.b } do
        assert(panel.nurnie.kind == "kitbash", "a connector on a " .. panel.nurnie.kind)
        assert(#panel.nurnie.part.tops > 0, "a connector on a part without a flat top: " .. panel.nurnie.part.name)
      end
      assert(connectors.adjacent(c.a.rect, c.b.rect), "a connector between panels that do not touch")
      local floor = ctx.params.plate_depth + math.max(c.a.nurnie.height, c.b.nurnie.height)
      for k, s in ipairs(c.shapes) do
        assert(s.material == "connector" and s.kind == "cuboid")
        assert(within_union(s.rect, c.a.rect, c.b.rect), "a connector leaves the two panels it joins")
        assert(s.base + s.height > floor, "a connector does not rise above both parts")
        if k > 2 then assert(s.base >= floor, "the run passes through a part") end
      end
    end
  end
end
assert(made > 20, "only " .. made .. " connectors over 10 seeds")
print("connectors: ok (" .. made .. " connectors)")
