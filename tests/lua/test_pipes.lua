-- Pipes (paper §3.5) through the whole pipeline: every run follows the edges
-- between sub-panels, never the edge between a cuboid and its wedge, and no
-- nurnie's footprint reaches into a pipe after the room-making squeeze.
local testing = require "nurnie.testing"
local imperial = require "styles.imperial"

local FRAME = [[{ "nurnie_frame": 1, "symmetry": "x", "nodes": [
  { "name": "deck", "origin": [-30, 0, -20], "u": [0, 0, 1], "v": [1, 0, 0], "size": [40, 60] } ] }]]
local EPS = 1e-6

-- The plan-view corridor a pipe segment occupies.
local function corridor(a, b, r)
  return { math.min(a[1], b[1]) - r, math.min(a[2], b[2]) - r, math.max(a[1], b[1]) + r, math.max(a[2], b[2]) + r }
end

local function overlaps(p, q)
  return math.min(p[3], q[3]) - math.max(p[1], q[1]) > EPS and math.min(p[4], q[4]) - math.max(p[2], q[2]) > EPS
end

local function on_edge(a, b, panels)
  for _, panel in ipairs(panels) do
    local r = panel.rect
    if math.abs(a[1] - b[1]) < EPS and (math.abs(a[1] - r[1]) < EPS or math.abs(a[1] - r[3]) < EPS) then return true end
    if math.abs(a[2] - b[2]) < EPS and (math.abs(a[2] - r[2]) < EPS or math.abs(a[2] - r[4]) < EPS) then return true end
  end
  return false
end

-- The edges pattern cells share, as segments.
local function pattern_joins(cells)
  local list = {}
  for i, a in ipairs(cells) do
    for j = i + 1, #cells do
      local b = cells[j]
      if a.pattern and b.pattern then
        local p, q = a.rect, b.rect
        for _, x in ipairs { { p[3], q[1] }, { q[3], p[1] } } do
          if math.abs(x[1] - x[2]) < EPS then list[#list + 1] = { x[1], math.max(p[2], q[2]), x[1], math.min(p[4], q[4]) } end
        end
        for _, y in ipairs { { p[4], q[2] }, { q[4], p[2] } } do
          if math.abs(y[1] - y[2]) < EPS then list[#list + 1] = { math.max(p[1], q[1]), y[1], math.min(p[3], q[3]), y[1] } end
        end
      end
    end
  end
  return list
end

-- True when the segment runs along one of those shared edges.
local function along(a, b, joins)
  for _, j in ipairs(joins) do
    if j[1] == j[3] and math.abs(a[1] - j[1]) < EPS and math.abs(b[1] - j[1]) < EPS then
      if math.min(math.max(a[2], b[2]), j[4]) - math.max(math.min(a[2], b[2]), j[2]) > EPS then return true end
    elseif j[2] == j[4] and math.abs(a[2] - j[2]) < EPS and math.abs(b[2] - j[2]) < EPS then
      if math.min(math.max(a[1], b[1]), j[3]) - math.max(math.min(a[1], b[1]), j[1]) > EPS then return true end
    end
  end
  return false
end

local runs, squeezed = 0, 0
for seed = 1, 8 do
  local contexts = testing.run(imperial, FRAME, seed, { "pipe_destinations=8", "pattern_density=0.3" })
  for _, ctx in ipairs(contexts) do
    local r = ctx.params.pipe_radius
    local joins = pattern_joins(ctx.cells)
    for _, side in ipairs(ctx.sides) do
      for _, run in ipairs(side.pipes or {}) do
        runs = runs + 1
        for i = 2, #run do
          local a, b = run[i - 1], run[i]
          assert(math.abs(a[1] - b[1]) < EPS or math.abs(a[2] - b[2]) < EPS, "a pipe segment is not along an edge")
          assert(on_edge(a, b, side.panels) or on_edge(a, b, ctx.cells), "a pipe segment lies on no edge of the layout")
          assert(not along(a, b, joins), "a pipe runs between two pattern cells")
          local c = corridor(a, b, r)
          for _, panel in ipairs(side.panels) do
            local n = panel.nurnie
            if n and n.kind ~= "wedge" then
              assert(not overlaps(n.rect, c), "a " .. n.kind .. " reaches into a pipe (seed " .. seed .. ")")
              for _, s in ipairs(panel.shapes or {}) do assert(not overlaps(s.rect, c), "a rule's shape reaches into a pipe") end
            end
            if panel.squeezed then squeezed = squeezed + 1 end
          end
        end
      end
    end
  end
end
assert(runs > 10, "only " .. runs .. " pipe runs")
assert(squeezed > 0, "no nurnie was squeezed to make room")
print("pipes: ok (" .. runs .. " runs)")
