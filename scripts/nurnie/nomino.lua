-- nurnie.nomino: random n-ominoes, the shapes of the pattern cells (paper §3.1).

local nomino = {}

local STEPS = { { 1, 0 }, { 0, 1 }, { -1, 0 }, { 0, -1 } }

local function key(i, j) return i .. "," .. j end

-- The free 4-neighbours of the shape so far, in a fixed order.
local function frontier(cells, taken)
  local list, seen = {}, {}
  for _, c in ipairs(cells) do
    for _, d in ipairs(STEPS) do
      local i, j = c[1] + d[1], c[2] + d[2]
      local k = key(i, j)
      if not taken[k] and not seen[k] then
        seen[k] = true
        list[#list + 1] = { i, j }
      end
    end
  end
  return list
end

-- Offsets moved so that the smallest are 0, sorted by row then column.
local function normalise(cells)
  local mi, mj = math.huge, math.huge
  for _, c in ipairs(cells) do mi, mj = math.min(mi, c[1]), math.min(mj, c[2]) end
  local out = {}
  for n, c in ipairs(cells) do out[n] = { c[1] - mi, c[2] - mj } end
  table.sort(out, function(a, b) return a[2] < b[2] or (a[2] == b[2] and a[1] < b[1]) end)
  return out
end

--- A random n-omino: one cell grown n - 1 times by a random free neighbour.
--- Returns its cells as a list of {di, dj} offsets from 0.
function nomino.random(n, rng)
  assert(math.type(n) == "integer" and n >= 1 and n <= 64, "nomino: n must be an integer from 1 to 64")
  local cells, taken = { { 0, 0 } }, { [key(0, 0)] = true }
  while #cells < n do
    local c = rng:pick(frontier(cells, taken))
    cells[#cells + 1] = c
    taken[key(c[1], c[2])] = true
  end
  return normalise(cells)
end

--- True when the cells form one 4-connected piece.
function nomino.connected(cells)
  if #cells == 0 then return false end
  local at, reached, queue = {}, { [key(cells[1][1], cells[1][2])] = true }, { cells[1] }
  for _, c in ipairs(cells) do at[key(c[1], c[2])] = true end
  local count, head = 1, 1
  while head <= #queue do
    local c = queue[head]
    head = head + 1
    for _, d in ipairs(STEPS) do
      local k = key(c[1] + d[1], c[2] + d[2])
      if at[k] and not reached[k] then
        reached[k] = true
        count = count + 1
        queue[#queue + 1] = { c[1] + d[1], c[2] + d[2] }
      end
    end
  end
  return count == #cells
end

return nomino
