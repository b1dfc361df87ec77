-- nurnie.hull: whole ships from boxes, for frame scripts (docs/frame-scripts.md).
--
-- A ship is a set of axis-aligned boxes: x across (the mirror plane is
-- x = 0), y up, z along, the nose towards +z. Every box is centred on the
-- plane or has a mirror twin, made with it: symmetry by construction. The
-- frame is the surface of their union, worked out on the half x >= 0 and
-- mirrored, so that each node pairs exactly with its image. Each face of a
-- box, less what other boxes cover or share, is cut into as few rectangles as
-- a greedy merge finds; faces where two boxes meet are dropped, and a part
-- stacked on a face splits it around its footprint, so no two nodes overlap
-- and neighbours share exact edges (coordinates are kept on a grid of
-- QUANTUM, where the arithmetic is exact). Tags are given to a box or to one
-- face of it, and its nodes carry them.
local hull = {}

local QUANTUM = 0.25       -- every coordinate is a multiple of this
local MAX_BOXES = 4000     -- a frame script's ship, not a city

-- The six faces: the axis of the normal, its sign, and the node's (u, v)
-- axes, chosen so that u x v points outwards.
local FACES = {
  right  = { axis = 1, sign = 1, u = 2, v = 3 },
  left   = { axis = 1, sign = -1, u = 3, v = 2 },
  top    = { axis = 2, sign = 1, u = 3, v = 1 },
  bottom = { axis = 2, sign = -1, u = 1, v = 3 },
  front  = { axis = 3, sign = 1, u = 1, v = 2 },
  back   = { axis = 3, sign = -1, u = 2, v = 1 },
}
local FACE_ORDER = { "top", "bottom", "right", "left", "front", "back" }
local MIRROR_FACE = { right = "left", left = "right", top = "top", bottom = "bottom", front = "front", back = "back" }

-- Rounded half away from zero, so that q(-x) == -q(x): a part and its image
-- made apart (an array's two end slots) land on the same grid points.
local function q(x)
  local k = math.floor(math.abs(x) / QUANTUM + 0.5) * QUANTUM
  return x < 0 and -k or k
end

local function fail(level, fmt, ...) error(string.format(fmt, ...), level + 1) end

local function check_vec(v, n, what, level)
  if type(v) ~= "table" or #v ~= n then fail(level + 1, "%s: must be a list of %d numbers", what, n) end
  for i = 1, n do
    if type(v[i]) ~= "number" or v[i] ~= v[i] or math.abs(v[i]) > 1e6 then
      fail(level + 1, "%s[%d]: must be a finite number", what, i)
    end
  end
end

local function add_unique(list, items)
  for _, t in ipairs(items) do
    local seen = false
    for _, have in ipairs(list) do seen = seen or have == t end
    if not seen then list[#list + 1] = t end
  end
end

---------------------------------------------------------------------------
-- Boxes and their twins

local Ship, Box, Face = {}, {}, {}
Ship.__index, Box.__index, Face.__index = Ship, Box, Face

function hull.new(opts)
  opts = opts or {}
  return setmetatable({ boxes = {}, names = {} }, Ship)
end

local function same_extent(b, min, max)
  for a = 1, 3 do
    if b.min[a] ~= min[a] or b.max[a] ~= max[a] then return false end
  end
  return true
end

-- A box by its corners, quantised; off the plane, with its twin. A box the
-- ship already has (an array's slot on the far side, say) is that box.
function Ship:add(min, max, opts, level)
  level = (level or 1) + 1
  opts = opts or {}
  local lo, hi = {}, {}
  for a = 1, 3 do
    lo[a], hi[a] = q(math.min(min[a], max[a])), q(math.max(min[a], max[a]))
    if hi[a] - lo[a] < QUANTUM then fail(level, "a box must be at least %g on every side", QUANTUM) end
  end
  if lo[1] < 0 and hi[1] > 0 and lo[1] ~= -hi[1] then
    fail(level, "a box crossing the mirror plane must be centred on it (x from %g to %g)", lo[1], hi[1])
  end
  for _, b in ipairs(self.boxes) do
    if same_extent(b, lo, hi) then return b end
  end
  if #self.boxes + 2 > MAX_BOXES then fail(level, "more than %d boxes", MAX_BOXES) end
  local base = opts.name or "part"
  if type(base) ~= "string" or not base:match("^[%w_]+$") or #base > 24 then
    fail(level, "name: 1 to 24 of A-Z a-z 0-9 _, got %s", tostring(base))
  end
  self.names[base] = (self.names[base] or 0) + 1
  local name = base .. self.names[base]
  local tags, face_tags = {}, {}
  local b = setmetatable({ ship = self, min = lo, max = hi, name = name, tags = tags, face_tags = face_tags,
                           side = lo[1] >= 0 and hi[1] > 0 and lo[1] ~= -hi[1] and 1 or lo[1] < 0 and hi[1] <= 0 and -1 or 0 },
                         Box)
  self.boxes[#self.boxes + 1] = b
  if b.side ~= 0 then
    -- the twin shares the tags; its faces' tags are kept under the names of
    -- the right-hand box's faces
    local twin = setmetatable({ ship = self, min = { -hi[1], lo[2], lo[3] }, max = { -lo[1], hi[2], hi[3] },
                                name = name, tags = tags, face_tags = face_tags, side = -b.side }, Box)
    b.twin, twin.twin = twin, b
    self.boxes[#self.boxes + 1] = twin
  end
  if opts.tags then b:tag(table.unpack(opts.tags)) end
  return b
end

-- ship:box { size = {w, h, l}, at = {x, y, z} (its centre), name =, tags = }
function Ship:box(opts)
  check_vec(opts.size, 3, "box: size", 2)
  local at = opts.at or { 0, 0, 0 }
  check_vec(at, 3, "box: at", 2)
  local min, max = {}, {}
  for a = 1, 3 do min[a], max[a] = at[a] - opts.size[a] / 2, at[a] + opts.size[a] / 2 end
  local b = self:add(min, max, opts, 2) -- not a tail call: error levels count this frame
  return b
end

-- ship:taper { size = {w, h, l}, at = {x, y, z}, toward = "front" | "back",
-- scale = {sx, sy} (the far end's width and height, as fractions), steps = n,
-- anchor = "bottom" | "centre" | "top", name =, tags = }: a box narrowing in
-- steps along z, each step a box of its own. Returns the list of steps, the
-- widest first.
function Ship:taper(opts)
  check_vec(opts.size, 3, "taper: size", 2)
  local at = opts.at or { 0, 0, 0 }
  local steps = opts.steps or 4
  if type(steps) ~= "number" or steps < 1 or steps > 64 then fail(2, "taper: steps must be 1 to 64") end
  local scale = opts.scale or { 0.3, 1 }
  local dir = (opts.toward or "front") == "front" and 1 or -1
  local w, h, l = opts.size[1], opts.size[2], opts.size[3]
  local step_l = l / steps
  local parts = {}
  for k = 0, steps - 1 do
    local f = steps == 1 and 0 or k / (steps - 1)
    local sw, sh = w * (1 + (scale[1] - 1) * f), h * (1 + (scale[2] - 1) * f)
    local y0 = at[2] - h / 2
    if opts.anchor == "centre" then y0 = at[2] - sh / 2 elseif opts.anchor == "top" then y0 = at[2] + h / 2 - sh end
    local z0 = at[3] - dir * l / 2 + dir * k * step_l
    local z1 = z0 + dir * step_l
    parts[#parts + 1] = self:add({ at[1] - sw / 2, y0, z0 }, { at[1] + sw / 2, y0 + sh, z1 },
                                 { name = opts.name, tags = opts.tags }, 2)
  end
  return parts
end

-- A wedge: a taper whose width narrows to a point-like nose and whose height holds.
function Ship:wedge(opts)
  local o = {}
  for k, v in pairs(opts) do o[k] = v end -- copied field by field; nothing here reaches the output
  o.scale = opts.scale or { 0.15, 1 }
  return self:taper(o)
end

function Box:tag(...)
  add_unique(self.tags, { ... })
  return self
end

function Box:face(name)
  local f = FACES[name]
  if not f then fail(2, "no face '%s' (top, bottom, left, right, front, back)", tostring(name)) end
  local lo, hi = {}, {}
  for a = 1, 3 do lo[a], hi[a] = self.min[a], self.max[a] end
  lo[f.axis] = f.sign > 0 and self.max[f.axis] or self.min[f.axis]
  hi[f.axis] = lo[f.axis]
  return setmetatable({ box = self, name = name, axis = f.axis, sign = f.sign, min = lo, max = hi }, Face)
end

function Box:size() return { self.max[1] - self.min[1], self.max[2] - self.min[2], self.max[3] - self.min[3] } end

function Box:centre()
  return { (self.min[1] + self.max[1]) / 2, (self.min[2] + self.max[2]) / 2, (self.min[3] + self.max[3]) / 2 }
end

---------------------------------------------------------------------------
-- Faces: where parts stand

-- The face's own tags (of this box's face; on a twin, of the right-hand box's).
function Face:tag(...)
  local key = self.box.side < 0 and MIRROR_FACE[self.name] or self.name
  local list = self.box.face_tags[key] or {}
  self.box.face_tags[key] = list
  add_unique(list, { ... })
  return self
end

-- The two in-plane axes, in world order.
local function plane_axes(f)
  local a, b
  for k = 1, 3 do
    if k ~= f.axis then
      if a then b = k else a = k end
    end
  end
  return a, b
end

function Face:extent()
  local a, b = plane_axes(self)
  return self.max[a] - self.min[a], self.max[b] - self.min[b]
end

-- The part of the face inset by m on every side (or {ma, mb} per axis).
function Face:inset(m)
  local a, b = plane_axes(self)
  local ma, mb = type(m) == "table" and m[1] or m, type(m) == "table" and m[2] or m
  local lo, hi = { self.min[1], self.min[2], self.min[3] }, { self.max[1], self.max[2], self.max[3] }
  lo[a], hi[a] = lo[a] + ma, hi[a] - ma
  lo[b], hi[b] = lo[b] + mb, hi[b] - mb
  if hi[a] <= lo[a] or hi[b] <= lo[b] then fail(2, "inset: %s is larger than half the face", tostring(m)) end
  return setmetatable({ box = self.box, name = self.name, axis = self.axis, sign = self.sign, min = lo, max = hi },
                      Face)
end

-- A box standing on the face: face:stack { size = {sx, sy, sz} (world axes),
-- at = {a, b} (offsets from the face's centre along its two axes, in world
-- order), name =, tags = }.
function Face:stack(opts)
  check_vec(opts.size, 3, "stack: size", 2)
  local a, b = plane_axes(self)
  local at = opts.at or { 0, 0 }
  check_vec(at, 2, "stack: at", 2)
  local min, max = {}, {}
  local ca, cb = (self.min[a] + self.max[a]) / 2 + at[1], (self.min[b] + self.max[b]) / 2 + at[2]
  min[a], max[a] = ca - opts.size[a] / 2, ca + opts.size[a] / 2
  min[b], max[b] = cb - opts.size[b] / 2, cb + opts.size[b] / 2
  local p = self.min[self.axis]
  if self.sign > 0 then min[self.axis], max[self.axis] = p, p + opts.size[self.axis]
  else min[self.axis], max[self.axis] = p - opts.size[self.axis], p end
  local b = self.box.ship:add(min, max, opts, 2)
  return b
end

-- A box over the face (inset by opts.inset, at most a quarter of each side,
-- so that a slot too small for the inset still gets its part), depth outwards.
function Face:extrude(depth, opts)
  opts = opts or {}
  if type(depth) ~= "number" or not (depth > 0) then fail(2, "extrude: depth must be a positive number") end
  local f = self
  if opts.inset then
    local a, b = self:extent()
    f = self:inset { math.min(opts.inset, a / 4), math.min(opts.inset, b / 4) }
  end
  local min, max = { f.min[1], f.min[2], f.min[3] }, { f.max[1], f.max[2], f.max[3] }
  if self.sign > 0 then max[self.axis] = max[self.axis] + depth else min[self.axis] = min[self.axis] - depth end
  local b = self.box.ship:add(min, max, opts, 2)
  return b
end

-- n slots along the face's longer axis (or opts.along, a world axis "x",
-- "y", "z"), opts.gap apart and opts.margin in from the ends: fn(slot, i)
-- for each, a slot being a face. On a face across the mirror plane the slots
-- are symmetric, so each slot's part and its image are one pair.
function Face:array(n, fn, opts)
  opts = opts or {}
  if type(n) ~= "number" or n < 1 or n > 256 or n ~= math.floor(n) then fail(2, "array: n must be 1 to 256") end
  local a, b = plane_axes(self)
  local axis = ({ x = 1, y = 2, z = 3 })[opts.along or ""]
  if not axis then axis = (self.max[a] - self.min[a]) >= (self.max[b] - self.min[b]) and a or b end
  local gap, margin = opts.gap or 0, opts.margin or 0
  local lo, hi = self.min[axis] + margin, self.max[axis] - margin
  local slot = (hi - lo - gap * (n - 1)) / n
  if slot <= 0 then fail(2, "array: %d slots do not fit", n) end
  local out = {}
  for i = 1, n do
    local s0 = lo + (i - 1) * (slot + gap)
    local min, max = { self.min[1], self.min[2], self.min[3] }, { self.max[1], self.max[2], self.max[3] }
    min[axis], max[axis] = s0, s0 + slot
    local face = setmetatable({ box = self.box, name = self.name, axis = self.axis, sign = self.sign, min = min,
                                max = max }, Face)
    out[i] = fn(face, i) or face
  end
  return out
end

---------------------------------------------------------------------------
-- The surface of the union, on the half x >= 0

-- Does box o hide the point just outside face (axis, sign, plane p) of box
-- number i, either by standing there or by having the same face there first?
local function hides(o, j, i, axis, sign, p)
  if sign > 0 then
    return (o.min[axis] <= p and p < o.max[axis]) or (o.max[axis] == p and j < i)
  end
  return (o.min[axis] < p and p <= o.max[axis]) or (o.min[axis] == p and j < i)
end

local function sorted_unique(list)
  table.sort(list)
  local out = {}
  for _, x in ipairs(list) do
    if out[#out] ~= x then out[#out + 1] = x end
  end
  return out
end

local function index_of(list, x)
  for i, y in ipairs(list) do
    if y == x then return i end
  end
end

-- The visible part of the rectangle [u0,u1] x [v0,v1], less the rectangles
-- in holes, as few rectangles as a greedy merge finds: rows along u first.
local function visible_rects(u0, u1, v0, v1, holes)
  local us, vs = { u0, u1 }, { v0, v1 }
  for _, h in ipairs(holes) do
    us[#us + 1], us[#us + 2] = math.max(u0, h[1]), math.min(u1, h[2])
    vs[#vs + 1], vs[#vs + 2] = math.max(v0, h[3]), math.min(v1, h[4])
  end
  us, vs = sorted_unique(us), sorted_unique(vs)
  local nu, nv = #us - 1, #vs - 1
  local open = {}
  for j = 1, nv do
    for i = 1, nu do open[(j - 1) * nu + i] = true end
  end
  for _, h in ipairs(holes) do
    local i0, i1 = index_of(us, math.max(u0, h[1])), index_of(us, math.min(u1, h[2])) - 1
    local j0, j1 = index_of(vs, math.max(v0, h[3])), index_of(vs, math.min(v1, h[4])) - 1
    for j = j0, j1 do
      for i = i0, i1 do open[(j - 1) * nu + i] = false end
    end
  end
  local rects = {}
  for j = 1, nv do
    for i = 1, nu do
      if open[(j - 1) * nu + i] then
        local ie = i
        while ie < nu and open[(j - 1) * nu + ie + 1] do ie = ie + 1 end
        local je = j
        local grow = true
        while grow and je < nv do
          for k = i, ie do grow = grow and open[je * nu + k] end
          if grow then je = je + 1 end
        end
        for jj = j, je do
          for k = i, ie do open[(jj - 1) * nu + k] = false end
        end
        rects[#rects + 1] = { us[i], us[ie + 1], vs[j], vs[je + 1] }
      end
    end
  end
  return rects
end

local UNIT = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }

local function node_of(name, fname, p, r, tags)
  local f = FACES[fname]
  local origin = { 0, 0, 0 }
  origin[f.axis], origin[f.u], origin[f.v] = p, r[1], r[3]
  local node = { name = name, origin = origin, u = UNIT[f.u], v = UNIT[f.v], size = { r[2] - r[1], r[4] - r[3] } }
  if #tags > 0 then node.tags = tags end
  return node
end

-- The rectangle r of face fname mirrored across x = 0.
local function mirror_rect(fname, r)
  local f = FACES[fname]
  if f.axis == 1 then return { r[3], r[4], r[1], r[2] } end -- right (y, z) <-> left (z, y)
  local m = { r[1], r[2], r[3], r[4] }
  if f.u == 1 then m[1], m[2] = -r[2], -r[1] end
  if f.v == 1 then m[3], m[4] = -r[4], -r[3] end
  return m
end

local function face_nodes(ship, i, b, fname, out)
  local f = FACES[fname]
  local p = f.sign > 0 and b.max[f.axis] or b.min[f.axis]
  if f.axis == 1 and p < 0 then return end
  local lo, hi = { b.min[1], b.min[2], b.min[3] }, { b.max[1], b.max[2], b.max[3] }
  if lo[1] < 0 then lo[1] = 0 end -- the half x >= 0; the rest is its image
  local u0, u1, v0, v1 = lo[f.u], hi[f.u], lo[f.v], hi[f.v]
  local holes = {}
  for j, o in ipairs(ship.boxes) do
    if j ~= i and hides(o, j, i, f.axis, f.sign, p) and o.min[f.u] < u1 and o.max[f.u] > u0 and o.min[f.v] < v1
       and o.max[f.v] > v0 then
      holes[#holes + 1] = { o.min[f.u], o.max[f.u], o.min[f.v], o.max[f.v] }
    end
  end
  local tags = {}
  add_unique(tags, b.tags)
  add_unique(tags, b.face_tags[fname] or {})
  local across = f.u == 1 and 1 or f.v == 1 and 3 or nil -- the rect's x range, if it has one
  for k, r in ipairs(visible_rects(u0, u1, v0, v1, holes)) do
    local id = b.name .. "-" .. fname .. k
    if across and r[across] == 0 then
      -- touching the plane: one node centred on it, which the engine halves
      local c = { r[1], r[2], r[3], r[4] }
      c[across] = -r[across + 1]
      out[#out + 1] = node_of(id, fname, p, c, tags)
    else
      out[#out + 1] = node_of(id .. "r", fname, p, r, tags)
      local mf = MIRROR_FACE[fname]
      local mp = f.axis == 1 and -p or p
      out[#out + 1] = node_of(b.name .. "-" .. mf .. k .. "l", mf, mp, mirror_rect(fname, r), tags)
    end
  end
end

-- The frame table: { symmetry = "x", nodes = {...} }, nodes in the order the
-- boxes were made, each box's faces in FACE_ORDER.
function Ship:frame()
  local nodes = {}
  for i, b in ipairs(self.boxes) do
    if b.max[1] > 0 then
      for _, fname in ipairs(FACE_ORDER) do face_nodes(self, i, b, fname, nodes) end
    end
  end
  if #nodes == 0 then fail(2, "the ship has no boxes") end
  return { symmetry = "x", nodes = nodes }
end

-- The ship's bounding box: {min = {x, y, z}, max = {x, y, z}}.
function Ship:bounds()
  local lo, hi = { math.huge, math.huge, math.huge }, { -math.huge, -math.huge, -math.huge }
  for _, b in ipairs(self.boxes) do
    for a = 1, 3 do
      lo[a], hi[a] = math.min(lo[a], b.min[a]), math.max(hi[a], b.max[a])
    end
  end
  return { min = lo, max = hi }
end

hull.QUANTUM = QUANTUM
hull.FACES = FACE_ORDER
return hull
