-- nurnie.shape: the shapes that substitution rules (paper §3.4) rewrite, and
-- the rectangle arithmetic the rules are written in.
--
-- A shape is a plain table in node-local coordinates:
--
--   { kind = "cuboid" | "cylinder" | "cone" | "pyramid" | "wedge" | ...,
--                                -- a kind of shape (nurnie.kinds: shape = true)
--     rect = {u0, v0, u1, v1},   -- the plan footprint
--     base = h0, height = h,     -- it stands from h0 up to h0 + h
--     depth = 0,                 -- rule generations above it (0: placed by a phase)
--     material = nil | name,     -- nil: named after its kind
--     high = "u0" | "u1" | "v0" | "v1",  -- wedges only: the tall side (a kind's `fields`)
--     segments = nil | int,      -- round kinds only
--     final = nil | true }       -- set by rules on blocks that others stand on:
--                                -- no rule rewrites a final shape
--
-- Rectangles are {u0, v0, u1, v1} with u0 < u1 and v0 < v1; every helper
-- returns new tables and never changes its arguments.

local kinds = require "nurnie.kinds"
local params = require "nurnie.params"

local shape = {}

--- The kinds of shape, as the registry lists them (a pack's join them), and a
--- wedge's sides.
shape.KINDS = kinds.SHAPES
shape.SIDES = kinds.get("wedge").fields.high

---------------------------------------------------------------------------
-- Rectangles

function shape.width(r) return r[3] - r[1] end
function shape.depth_of(r) return r[4] - r[2] end
function shape.long_side(r) return math.max(r[3] - r[1], r[4] - r[2]) end
function shape.short_side(r) return math.min(r[3] - r[1], r[4] - r[2]) end

--- Longer side over shorter side (>= 1).
function shape.aspect(r)
  return shape.long_side(r) / shape.short_side(r)
end

function shape.centre(r) return 0.5 * (r[1] + r[3]), 0.5 * (r[2] + r[4]) end

function shape.copy_rect(r) return { r[1], r[2], r[3], r[4] } end

--- `r` shrunk by `d` on every side (or by `du` along u and `dv` along v when
--- a fourth argument is given); on each axis the inset is clamped to 45% of
--- the extent, so the result is never empty or inverted. A negative inset
--- grows the rectangle.
function shape.inset(r, d, dv)
  local du = d
  dv = dv or d
  local w, h = r[3] - r[1], r[4] - r[2]
  du = math.min(du, 0.45 * w)
  dv = math.min(dv, 0.45 * h)
  return { r[1] + du, r[2] + dv, r[3] - du, r[4] - dv }
end

--- The fractional sub-rectangle of `r` from (fu0, fv0) to (fu1, fv1), each in [0, 1].
function shape.sub(r, fu0, fv0, fu1, fv1)
  local w, h = r[3] - r[1], r[4] - r[2]
  return { r[1] + w * fu0, r[2] + h * fv0, r[1] + w * fu1, r[2] + h * fv1 }
end

--- The rectangle of size (w, h) centred in `r` (each clamped to r's extent).
function shape.centred(r, w, h)
  local cu, cv = shape.centre(r)
  w = math.min(w, r[3] - r[1])
  h = math.min(h, r[4] - r[2])
  return { cu - 0.5 * w, cv - 0.5 * h, cu + 0.5 * w, cv + 0.5 * h }
end

--- The largest square centred in `r`.
function shape.square(r)
  local s = shape.short_side(r)
  return shape.centred(r, s, s)
end

-- n spans of [a, b] with a gap of gap_fraction of the pitch between neighbours;
-- the outer ends are flush with a and b.
local function spans(a, b, n, gap_fraction)
  local len = b - a
  local gap = len / n * math.max(0, math.min(gap_fraction or 0, 0.9))
  local each = (len - (n - 1) * gap) / n
  local out = {}
  for i = 0, n - 1 do
    local lo = a + i * (each + gap)
    out[i + 1] = { lo, (i == n - 1) and b or lo + each }
  end
  return out
end

--- `n` rectangles side by side along the longer side of `r`, spanning its
--- shorter side, with a gap of `gap_fraction` of the pitch between them;
--- the first and last are flush with r's ends. In order of increasing u (or v).
function shape.row(r, n, gap_fraction)
  n = math.max(1, math.floor(n))
  local out = {}
  if r[3] - r[1] >= r[4] - r[2] then
    for i, s in ipairs(spans(r[1], r[3], n, gap_fraction)) do out[i] = { s[1], r[2], s[2], r[4] } end
  else
    for i, s in ipairs(spans(r[2], r[4], n, gap_fraction)) do out[i] = { r[1], s[1], r[3], s[2] } end
  end
  return out
end

--- An nu x nv grid of rectangles over `r` with gaps of `gap_fraction` of the
--- pitch between them, flush with r's edges; rows of increasing u, one row per v.
function shape.grid(r, nu, nv, gap_fraction)
  nu, nv = math.max(1, math.floor(nu)), math.max(1, math.floor(nv))
  local us, vs = spans(r[1], r[3], nu, gap_fraction), spans(r[2], r[4], nv, gap_fraction)
  local out = {}
  for _, v in ipairs(vs) do
    for _, u in ipairs(us) do out[#out + 1] = { u[1], v[1], u[2], v[2] } end
  end
  return out
end

--- Whether `inner` lies inside `outer` (within eps, default 1e-9).
function shape.contains(outer, inner, eps)
  eps = eps or 1e-9
  return inner[1] >= outer[1] - eps and inner[2] >= outer[2] - eps
     and inner[3] <= outer[3] + eps and inner[4] <= outer[4] + eps
end

---------------------------------------------------------------------------
-- Shapes

-- Positional arguments win over `extra`; the other fields of `extra` are
-- merged in as they are (plain assignments, so the order pairs() visits them
-- in does not matter).
local POSITIONAL = { kind = true, rect = true, base = true, height = true }

local function merge(s, extra)
  if extra then
    for k, v in pairs(extra) do
      if not POSITIONAL[k] then s[k] = v end
    end
  end
  return s
end

local function make(kind, rect, base, height, extra)
  local s = { kind = kind, rect = shape.copy_rect(rect), base = base or 0, height = height, depth = 0 }
  return merge(s, extra)
end

--- A shape of any kind at depth 0; shape.cuboid and the rest name theirs.
shape.new = make

function shape.cuboid(rect, base, height, extra) return make("cuboid", rect, base, height, extra) end
function shape.cylinder(rect, base, height, extra) return make("cylinder", rect, base, height, extra) end
function shape.cone(rect, base, height, extra) return make("cone", rect, base, height, extra) end
function shape.pyramid(rect, base, height, extra) return make("pyramid", rect, base, height, extra) end

--- A wedge, tallest along `high` ("u0", "u1", "v0", "v1").
function shape.wedge(rect, base, height, high, extra)
  local s = make("wedge", rect, base, height, extra)
  s.high = high
  return s
end

--- A shape made by a rule from `parent`: one generation deeper, in the
--- parent's material unless `extra` says otherwise (`extra` may carry
--- material, high, segments, final, ...; never depth).
function shape.child(parent, kind, rect, base, height, extra)
  local s = make(kind, rect, base, height, extra)
  s.depth = (parent.depth or 0) + 1
  if s.material == nil then s.material = parent.material end
  return s
end

--- A copy of `s` (its rect copied too), with the fields of `extra` replaced.
function shape.copy(s, extra)
  local c = {}
  for k, v in pairs(s) do c[k] = v end
  c.rect = shape.copy_rect(s.rect)
  if extra then
    for k, v in pairs(extra) do c[k] = v end
    if extra.rect then c.rect = shape.copy_rect(extra.rect) end
  end
  return c
end

function shape.top(s) return s.base + s.height end

local function finite(x) return type(x) == "number" and x == x and x > -math.huge and x < math.huge end

local function one_of(values)
  if #values == 1 then return values[1] end
  return table.concat(values, ", ", 1, #values - 1) .. " or " .. values[#values]
end

local function member(values, v)
  for _, x in ipairs(values) do
    if x == v then return true end
  end
  return false
end

-- The fields its kind asks of a shape (a wedge's high side), or what is wrong.
local function check_fields(s, kind)
  local fields = kind.fields
  if not fields then return true end -- most kinds: no table made, nothing sorted, for every shape
  for _, f in ipairs(params.sorted_keys(fields)) do
    if not member(fields[f], s[f]) then return nil, string.format("%s: %s must be %s", s.kind, f, one_of(fields[f])) end
  end
  return true
end

--- true, or nil and what is wrong with `s`.
function shape.check(s)
  if type(s) ~= "table" then return nil, "a shape is a table" end
  local kind = kinds.get(s.kind)
  if not (kind and kind.shape) then
    return nil, string.format("'%s' is not a kind of shape (%s)", tostring(s.kind), table.concat(shape.KINDS, ", "))
  end
  local r = s.rect
  if type(r) ~= "table" then return nil, s.kind .. ": no rect" end
  for i = 1, 4 do
    if not finite(r[i]) then return nil, s.kind .. ": rect[" .. i .. "] is not a finite number" end
  end
  if not (r[1] < r[3] and r[2] < r[4]) then return nil, s.kind .. ": rect is empty or inverted" end
  if not finite(s.base) then return nil, s.kind .. ": base is not a finite number" end
  if not (finite(s.height) and s.height > 0) then return nil, s.kind .. ": height must be > 0" end
  if math.type(s.depth) ~= "integer" or s.depth < 0 then return nil, s.kind .. ": depth must be an integer >= 0" end
  if s.material ~= nil and type(s.material) ~= "string" then return nil, s.kind .. ": material must be a string" end
  local ok, why = check_fields(s, kind)
  if not ok then return nil, why end
  if s.segments ~= nil then
    if not kind.round then
      return nil, string.format("%s: segments: only a round kind (%s) takes them", s.kind, one_of(kinds.names("round")))
    end
    if math.type(s.segments) ~= "integer" or s.segments < 3 or s.segments > 256 then
      return nil, s.kind .. ": segments must be an integer from 3 to 256"
    end
  end
  return true
end

local function num(x) return string.format("%.17g", x) end

local function value(v)
  if type(v) == "number" then return num(v) end
  if type(v) == "table" then
    local t = {}
    for i, x in ipairs(v) do t[i] = value(x) end
    return "[" .. table.concat(t, ",") .. "]"
  end
  return tostring(v)
end

--- A deterministic one-line text of `s` (for comparing outputs and for logs):
--- kind, rect, then every other field in sorted order.
function shape.serialise(s)
  local keys = {}
  for k in pairs(s) do
    if k ~= "kind" and k ~= "rect" then keys[#keys + 1] = tostring(k) end
  end
  table.sort(keys)
  local parts = { tostring(s.kind), value(s.rect) }
  for _, k in ipairs(keys) do parts[#parts + 1] = k .. "=" .. value(s[k]) end
  return table.concat(parts, " ")
end

--- The same for a list of shapes, one per line.
function shape.serialise_list(list)
  local lines = {}
  for i, s in ipairs(list) do lines[i] = shape.serialise(s) end
  return table.concat(lines, "\n")
end

--- Draws `s` into `mesh` (a nurnie.Mesh), as its kind's row says; `ctx`, the
--- job's context, is handed on to the kind (optional).
function shape.emit(mesh, s, ctx)
  local kind = kinds.get(s.kind)
  if not (kind and kind.shape) then
    error(string.format("shape.emit: '%s' is not a kind of shape (%s)", tostring(s.kind),
      table.concat(shape.KINDS, ", ")), 2)
  end
  kind.emit(mesh, s, s.base, s.height, ctx)
end

--- Draws every shape of a list.
function shape.emit_all(mesh, list, ctx)
  for _, s in ipairs(list) do shape.emit(mesh, s, ctx) end
end

return shape
