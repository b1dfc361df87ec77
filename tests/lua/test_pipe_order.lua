-- Connectors (§3.4) before pipes (§3.5), as in the paper: no pipe runs along
-- or across the edge two parts a connector joins share, no connector's bar
-- passes through a pipe, each connector still stands on its parts once the
-- pipes have squeezed them, and every network's source and destinations are
-- distinct edges.
local nurnie = require "nurnie"
local testing = require "nurnie.testing"
local imperial = require "styles.imperial"

local FRAMES = {
  -- examples/frames/plate.json
  [[{ "nurnie_frame": 1, "nodes": [
    { "name": "plate", "origin": [0, 0, 0], "u": [1, 0, 0], "v": [0, 0, -1], "size": [64, 48] } ] }]],
  -- a deck across the plane of symmetry: a mirror pair
  [[{ "nurnie_frame": 1, "symmetry": "x", "nodes": [
    { "name": "deck", "origin": [-30, 0, -20], "u": [0, 0, 1], "v": [1, 0, 0], "size": [40, 60] } ] }]],
}
local EPS = 1e-6

-- Every pipe_tree call's source and destinations, by wrapping the maps the
-- pipes phase builds.
local calls = {}
local planar_map = nurnie.planar_map
nurnie.planar_map = function(...)
  local real = planar_map(...)
  local proxy = {}
  return setmetatable(proxy, { __index = function(_, name)
    if name == "pipe_tree" then
      return function(_, source, dests, ...)
        calls[#calls + 1] = { source = source, dests = dests }
        return real:pipe_tree(source, dests, ...)
      end
    end
    return function(_, ...) return real[name](real, ...) end
  end })
end

-- The stretch of edge rectangles a and b share, as {x0, y0, x1, y1}.
local function shared(a, b)
  for _, x in ipairs { { a[3], b[1] }, { b[3], a[1] } } do
    if math.abs(x[1] - x[2]) < EPS then return { x[1], math.max(a[2], b[2]), x[1], math.min(a[4], b[4]) } end
  end
  for _, y in ipairs { { a[4], b[2] }, { b[4], a[2] } } do
    if math.abs(y[1] - y[2]) < EPS then return { math.max(a[1], b[1]), y[1], math.min(a[3], b[3]), y[1] } end
  end
end

-- True when segment p-q runs along edge e or crosses its inside.
local function meets(p, q, e)
  local x0, x1 = math.min(p[1], q[1]), math.max(p[1], q[1])
  local y0, y1 = math.min(p[2], q[2]), math.max(p[2], q[2])
  if math.abs(e[1] - e[3]) < EPS then -- a vertical edge
    if math.abs(x0 - x1) < EPS then -- ... and segment: along it?
      return math.abs(x0 - e[1]) < EPS and math.min(y1, e[4]) - math.max(y0, e[2]) > EPS
    end
    return x0 < e[1] - EPS and x1 > e[1] + EPS and y0 > e[2] + EPS and y0 < e[4] - EPS
  end
  if math.abs(y0 - y1) < EPS then
    return math.abs(y0 - e[2]) < EPS and math.min(x1, e[3]) - math.max(x0, e[1]) > EPS
  end
  return y0 < e[2] - EPS and y1 > e[2] + EPS and x0 > e[1] + EPS and x0 < e[3] - EPS
end

local function overlaps(p, q)
  return math.min(p[3], q[3]) - math.max(p[1], q[1]) > EPS and math.min(p[4], q[4]) - math.max(p[2], q[2]) > EPS
end

local function within(r, q)
  return r[1] >= q[1] - EPS and r[2] >= q[2] - EPS and r[3] <= q[3] + EPS and r[4] <= q[4] + EPS
end

local connected, checked, squeezed = 0, 0, 0
for f, frame in ipairs(FRAMES) do
  for seed = 1, 12 do
    local sets = { "kitbash_chance=0.9", "connector_chance=1", "pipe_destinations=12" }
    for _, ctx in ipairs(testing.run(imperial, frame, seed, sets)) do
      local p = ctx.params
      local r, tube_top = p.pipe_radius, p.plate_depth + 2 * p.pipe_radius
      for _, c in ipairs(ctx.connectors) do
        connected = connected + 1
        local edge = assert(shared(c.a.rect, c.b.rect), "a connector between panels that share no edge")
        for _, run in ipairs(c.side.pipes or {}) do
          for i = 2, #run do
            local a, b = run[i - 1], run[i]
            checked = checked + 1
            assert(not meets(a, b, edge), string.format(
              "frame %d seed %d: a pipe runs along or across the edge a connector crosses", f, seed))
            local tube = { math.min(a[1], b[1]) - r, math.min(a[2], b[2]) - r, math.max(a[1], b[1]) + r, math.max(a[2], b[2]) + r }
            for _, s in ipairs(c.shapes) do
              assert(s.base >= tube_top or not overlaps(s.rect, tube),
                string.format("frame %d seed %d: a connector passes through a pipe", f, seed))
            end
          end
        end
        -- Each riser stands on a copy of its part as the part now is.
        for k, panel in ipairs { c.a, c.b } do
          local n = assert(panel.nurnie, "a connector on a panel a pipe took")
          if panel.squeezed then squeezed = squeezed + 1 end
          local on = false
          for _, copy in ipairs(n.copies) do on = on or within(c.shapes[k].rect, copy) end
          assert(on, string.format("frame %d seed %d: a connector's riser stands off its part", f, seed))
        end
      end
    end
  end
end
assert(connected > 50 and checked > 1000, "only " .. connected .. " connectors, " .. checked .. " segments checked")

-- The ends of every network: distinct, and the source none of the destinations.
local networks = 0
for _, call in ipairs(calls) do
  networks = networks + 1
  local seen = { [call.source] = true }
  for _, d in ipairs(call.dests) do
    assert(not seen[d], "edge " .. d .. " drawn twice as a network's end (network " .. networks .. ")")
    seen[d] = true
  end
end
assert(networks > 30, "only " .. networks .. " networks")
print("pipe order: ok (" .. connected .. " connectors, " .. squeezed .. " squeezed parts, " .. networks .. " networks)")
