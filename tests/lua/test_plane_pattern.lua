-- Pattern cells at the mirror plane (issue 19, item 7): on the halves of a node
-- the plane cuts, the neighbour across the plane of a cell at the cut is that
-- cell's own image (the pair shares its cells), so a stamp meeting the plane
-- joins its image as it would inside the uncut node: the cell's mask counts
-- the plane's side, and its tile model's slab reaches the plane; under
-- pattern_touch "apart" a stamp keeps off the plane, as off its image. Before, the
-- cut counted as a node border, and a stamp across the plane was drawn as two
-- stamps with a border each, a double line or a gap down the middle.
local nurnie = require "nurnie"
local testing = require "nurnie.testing"
local pipeline = require "nurnie.pipeline"
local P = pipeline.phases

-- A deck the plane x = 0 cuts (u along x, v along x: both ways the cut can
-- fall), and a wall beside it, whole.
local FRAME = [[{ "nurnie_frame": 1, "symmetry": "x", "nodes": [
  { "name": "deck", "origin": [-24, 0, 0], "u": [1, 0, 0], "v": [0, 0, 1], "size": [48, 24] },
  { "name": "roof", "origin": [-20, 10, 0], "u": [0, 0, 1], "v": [1, 0, 0], "size": [24, 40] },
  { "name": "wall", "origin": [30, 0, 0], "u": [0, 0, 1], "v": [0, 1, 0], "size": [24, 16] } ] }]]

local STYLE = { name = "plane-pattern", description = "grid and pattern cells",
                params = pipeline.with {}, phases = { P.grid, P.pattern } }

-- The grid direction (0 +u, 1 +v, 2 -u, 3 -v) of the node's edge on x = 0,
-- found from its corners here, not by the code under test; nil for none.
local function plane_side(node)
  local o, u, v, w, h = node.origin, node.u, node.v, node.width, node.height
  local function x(s, t) return o[1] + s * u[1] + t * v[1] end
  local edges = { { x(w, 0), x(w, h) }, { x(0, h), x(w, h) }, { x(0, 0), x(0, h) }, { x(0, 0), x(w, 0) } }
  for d, e in ipairs(edges) do
    if math.abs(e[1]) < 1e-9 and math.abs(e[2]) < 1e-9 then return d - 1 end
  end
end

-- node.cut names that side on the halves, and nothing on a whole node.
local frame = assert(nurnie.frame(FRAME, "test.json"))
local halves = 0
for _, node in ipairs(frame:nodes()) do
  local side = plane_side(node)
  if node.half ~= 0 then
    halves = halves + 1
    assert(side ~= nil, node.name .. ": a half with no edge on the plane")
    assert(node.cut == side, string.format("%s: cut %s, its edge on the plane is %d", node.name, tostring(node.cut), side))
  else
    assert(node.cut == nil, node.name .. ": a whole node has no cut, got " .. tostring(node.cut))
  end
end
assert(halves == 4, "expected the deck and the roof in halves, got " .. halves .. " halves")

-- Over many seeds, every pattern cell's mask is the one its pattern
-- neighbours give, counted here from the cells, with the plane's side counted
-- at the cut; and under "apart" no stamp reaches the plane (it would touch its
-- image).
local DI, DJ = { 1, 0, -1, 0 }, { 0, 1, 0, -1 }
local function check(seed, sets, apart)
  local at_plane, checked = 0, 0
  for _, ctx in ipairs(testing.run(STYLE, FRAME, seed, sets)) do
    local side = plane_side(ctx.node)
    local nu, nv = ctx.grid:size()
    local pattern = {}
    for _, cell in ipairs(ctx.cells) do
      if cell.pattern then pattern[cell.j * (nu + 1) + cell.i] = true end
    end
    for _, cell in ipairs(ctx.cells) do
      if cell.pattern then
        checked = checked + 1
        local want = 0
        for d = 0, 3 do
          local ni, nj = cell.i + DI[d + 1], cell.j + DJ[d + 1]
          local beyond = ni < 1 or ni > nu or nj < 1 or nj > nv
          if beyond and d == side then
            at_plane = at_plane + 1
            assert(not apart, string.format("seed %d, %s: under apart, pattern cell (%d, %d) at the plane",
              seed, ctx.node.name, cell.i, cell.j))
            want = want | 1 << d
          elseif not beyond and pattern[nj * (nu + 1) + ni] then
            want = want | 1 << d
          end
        end
        assert(cell.mask == want, string.format("seed %d, %s: pattern cell (%d, %d)%s: mask %d, its neighbours "
          .. "give %d", seed, ctx.node.name, cell.i, cell.j, want ~= cell.mask and side and " near the plane" or "",
          cell.mask, want))
        assert(cell.class == ctx.grid:class(cell.i, cell.j))
      end
    end
  end
  return at_plane, checked
end

local at_plane, checked = 0, 0
for seed = 1, 40 do
  local a, c = check(seed, { "pattern_density=0.4", "cell=4", "nomino=4" })
  at_plane, checked = at_plane + a, checked + c
  check(seed, { "pattern_density=0.3", "cell=4", "nomino=4", "pattern_touch=apart" }, true)
end
assert(at_plane > 20, "too few pattern cells at the plane to tell: " .. at_plane .. " of " .. checked)
print(string.format("ok: %d pattern cells, %d at the mirror plane, each joined to its image", checked, at_plane))
