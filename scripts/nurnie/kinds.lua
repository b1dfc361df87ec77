-- nurnie.kinds: the registry of nurnie kinds. A kind is what `panel.nurnie.kind`
-- (placed by a phase) and `shape.kind` (made by a rule) name; its row says
-- all the pipeline needs to know of it — how it is drawn, whether the rules
-- take it, the parameter it is painted from, whether it stands in place of its
-- plate or covers the plate's edges — so that no phase tests a kind's name,
-- and a new kind is one row. A pack adds rows in its manifest
-- (`kinds = { require "mypack.antenna" }`); they join when the pack is loaded.
--
--   { name = "antenna",             -- a word: the `kind` of nurnies and shapes
--     emit = function(mesh, s, base, height, ctx) ... end,
--                                   -- draws s (its rect, material and fields)
--                                   -- from base up by height; ctx is the job's
--                                   -- context, or nil outside a run
--     shape = true,                 -- a shape: drawn from its rect, base, height,
--                                   -- material and `fields` alone, so rules may
--                                   -- make it and rewrite it
--     rewritten = false,            -- the rules phase rewrites the placed ones
--     fill = true,                  -- fill_primitives may name it
--     round = false,                -- it takes `segments`
--     fields = { high = {...} },    -- the fields a shape of it must carry, and
--                                   -- the values each may take
--     material = "nurnie_material", -- the parameter it is painted from (nil:
--                                   -- none; "plate_material": its plate's own)
--     hull = false,                 -- it stands on the hull in place of its plate
--     covers_edges = false,         -- its plate's edges carry no rivets
--     stand = function(n, plate) return base, height end }
--                                   -- where a placed one stands (default: on its
--                                   -- plate, or the hull; n.height tall)

local params = require "nurnie.params"

local kinds = {}

--- The fields of a row and what each must be.
kinds.FIELDS = {
  name = "string", emit = "function", stand = "function", material = "string", fields = "table",
  shape = "boolean", rewritten = "boolean", fill = "boolean", round = "boolean", hull = "boolean",
  covers_edges = "boolean",
}
kinds.KEYS = params.sorted_keys(kinds.FIELDS)

--- The rows in the order they were registered, and by name.
kinds.list = {}
local BY_NAME, SOURCE = {}, {}

--- The names of the kinds of shape, in the order they were registered (shape.KINDS).
kinds.SHAPES = {}

---------------------------------------------------------------------------
-- The built-in kinds

-- Box-like solids take base and material; round ones their segments too.
local function solid(method)
  return function(mesh, s, base, height)
    mesh[method](mesh, s.rect, height, { base = base, material = s.material })
  end
end

local function round(method)
  return function(mesh, s, base, height)
    mesh[method](mesh, s.rect, height, { base = base, material = s.material, segments = s.segments })
  end
end

local function wedge(mesh, s, base, height)
  mesh:wedge(s.rect, height, s.high, { base = base, material = s.material })
end

-- A part, once per copy of the row it was placed in; with n.socket (tags.engines
-- sets "engine") a socket of that kind on top of each copy, facing out of the
-- node, as wide as the copy: where a game attaches the exhaust.
local function kitbash(mesh, n, base, height)
  for _, r in ipairs(n.copies) do
    mesh:part(n.part, r, height, { base = base, material = n.material })
    if n.socket then
      mesh:socket(n.socket, (r[1] + r[3]) / 2, (r[2] + r[4]) / 2, base + height,
        { size = math.min(r[3] - r[1], r[4] - r[2]) })
    end
  end
end

-- Rows of windows across a panel, running along its level axis (n.axis: 1
-- along u, 2 along v): each row a sill with mullions standing on it; the
-- dark gaps between them are the windows, their glass in window_material,
-- their frames in the plate's material.
local function windows(mesh, n, base, height, ctx)
  local p = ctx.params
  local a = n.axis
  local r = n.rect
  local l0, l1, c0, c1 = r[a], r[a + 2], r[3 - a], r[5 - a]
  local nrows = math.max(1, math.floor((c1 - c0) / p.window_rows))
  local count = math.max(1, math.floor((l1 - l0) / p.window_pitch))
  local mull = 0.3 * (l1 - l0) / count
  local function box(la, lb, ca, cb, h0, h, mat)
    local q = a == 1 and { la, ca, lb, cb } or { ca, la, cb, lb }
    mesh:cuboid(q, h, { base = h0, material = mat })
  end
  for k = 0, nrows - 1 do
    local pitch = (c1 - c0) / nrows
    local ca, cb = c0 + (k + 0.3) * pitch, c0 + (k + 0.7) * pitch
    box(l0, l1, ca, cb, base, 0.06, n.material)
    box(l0, l1, ca + 0.02 * pitch, cb - 0.02 * pitch, base + 0.06, 0.02, p.window_material)
    for j = 0, count do
      local x = l0 + j * ((l1 - l0 - mull) / count)
      box(x, x + mull, ca, cb, base + 0.06, height, n.material)
    end
  end
  -- A "window" socket at the panel's middle, facing out: a light for the bridge.
  mesh:socket("window", (r[1] + r[3]) / 2, (r[2] + r[4]) / 2, base + height,
    { size = math.min(r[3] - r[1], r[4] - r[2]) })
end

-- A wedge leans on a cuboid: its height is the cuboid's top above the hull,
-- and it rises to it from its own plate.
local function leaning(n, plate) return plate, n.height - plate end

local SIDES = { "u0", "u1", "v0", "v1" }

-- In this order: the order of shape.KINDS, which styles pick from.
local BUILT_IN = {
  { name = "cuboid", emit = solid "cuboid", shape = true, rewritten = true, hull = true, covers_edges = true,
    material = "nurnie_material" },
  { name = "cylinder", emit = round "cylinder", shape = true, rewritten = true, round = true, fill = true,
    material = "nurnie_material" },
  { name = "cone", emit = round "cone", shape = true, round = true, fill = true, material = "nurnie_material" },
  { name = "pyramid", emit = solid "pyramid", shape = true, fill = true, material = "nurnie_material" },
  { name = "wedge", emit = wedge, shape = true, fields = { high = SIDES }, stand = leaning, covers_edges = true,
    material = "nurnie_material" },
  { name = "kitbash", emit = kitbash, material = "kitbash_material" },
  { name = "windows", emit = windows, covers_edges = true, material = "plate_material" },
}

---------------------------------------------------------------------------
-- Checking and registering a row

local WANT = { string = "a string", ["function"] = "a function", boolean = "true or false", table = "a table" }

local function check_fields(fields, add)
  for _, f in ipairs(params.sorted_keys(fields)) do
    local values = fields[f]
    local ok = type(f) == "string" and type(values) == "table" and #values > 0
    for _, v in ipairs(ok and values or {}) do ok = ok and type(v) == "string" end
    if not ok then
      return add("fields: must map each field's name to the list of its values, as { high = { \"u0\", \"u1\" } }")
    end
  end
end

--- Every problem of a row, each "where: what" (where: "kind 'NAME'", or
--- "kinds[i]" while it has no name), in a fixed order; not its clashes with
--- other rows (kinds.clash).
function kinds.problems(row, i)
  local out = {}
  local where = i and string.format("kinds[%d]", i) or "a kind"
  local function add(fmt, ...) out[#out + 1] = where .. ": " .. string.format(fmt, ...) end
  if type(row) ~= "table" then
    add("must be a table, got %s", params.describe(row))
    return out
  end
  if type(row.name) ~= "string" or not row.name:match("^[%a_][%w_]*$") then
    add("name: must be a word of letters, digits and _")
  else
    where = string.format("kind '%s'", row.name)
  end
  for _, u in ipairs(params.unknown_keys(row, kinds.KEYS)) do add("unknown key '%s'%s", u.key, u.hint) end
  if type(row.emit) ~= "function" then add("emit: must be a function(mesh, s, base, height, ctx)") end
  for _, k in ipairs(kinds.KEYS) do
    local want = kinds.FIELDS[k]
    if k ~= "name" and k ~= "emit" and row[k] ~= nil and type(row[k]) ~= want then
      add("%s: must be %s, got %s", k, WANT[want], params.describe(row[k]))
    end
  end
  if type(row.material) == "string" and not row.material:match("^[%a_][%w_]*$") then
    add("material: must name the parameter it is painted from, such as \"nurnie_material\"")
  end
  if type(row.fields) == "table" then check_fields(row.fields, add) end
  if not row.shape then
    for _, k in ipairs { "rewritten", "fill", "fields" } do
      if row[k] then add("%s: only a kind of shape (shape = true) may have it", k) end
    end
  elseif row.fill and type(row.fields) == "table" and next(row.fields) then
    add("fill: fill places a kind without fields; this one needs %s", table.concat(params.sorted_keys(row.fields), ", "))
  end
  return out
end

--- Why `row` may not join as it is named (nil when it may): another row has
--- that name. The same row again (a pack loaded twice) is no clash.
function kinds.clash(row)
  local other = type(row) == "table" and BY_NAME[row.name]
  if other and other ~= row then
    return string.format("kind '%s': the name is taken by %s", row.name, SOURCE[other])
  end
end

--- Adds a row to the registry (source: who registers it, such as "pack
--- 'antenna'", for messages); raises its first problem. Registering the same
--- row again does nothing.
function kinds.register(row, source)
  local problem = kinds.problems(row)[1] or kinds.clash(row)
  if problem then error(problem, 2) end
  if BY_NAME[row.name] then return row end
  kinds.list[#kinds.list + 1] = row
  BY_NAME[row.name] = row
  SOURCE[row] = source or "a script"
  if row.shape then kinds.SHAPES[#kinds.SHAPES + 1] = row.name end
  return row
end

for _, row in ipairs(BUILT_IN) do kinds.register(row, "a built-in kind") end

---------------------------------------------------------------------------
-- What the phases ask

--- The row of the kind `name`, or nil.
function kinds.get(name)
  return BY_NAME[name]
end

--- The names of the kinds, in the order registered; with `flag` ("shape",
--- "fill", ...), only those whose row has it.
function kinds.names(flag)
  local out = {}
  for _, row in ipairs(kinds.list) do
    if not flag or row[flag] then out[#out + 1] = row.name end
  end
  return out
end

--- The row of a nurnie's or shape's kind; an unknown kind is an error that
--- lists the known ones.
function kinds.of(n)
  local row = BY_NAME[n.kind]
  if not row then
    error(string.format("unknown kind '%s' (the kinds: %s)", tostring(n.kind), table.concat(kinds.names(), ", ")), 2)
  end
  return row
end

--- Where a placed nurnie stands: its base and height, on a plate whose top is
--- `plate` above the hull.
function kinds.stand(n, plate)
  local row = kinds.of(n)
  if row.stand then return row.stand(n, plate) end
  return row.hull and 0 or plate, n.height
end

--- Draws a placed nurnie into `mesh`, standing where its kind says.
function kinds.draw(mesh, n, plate, ctx)
  local base, height = kinds.stand(n, plate)
  kinds.of(n).emit(mesh, n, base, height, ctx)
end

--- The fields a shape of kind `name` needs, each a value drawn from rng (a
--- wedge's high side), as a table for shape.new's `extra`.
function kinds.random_fields(name, rng)
  local fields, out = BY_NAME[name].fields or {}, {}
  for _, f in ipairs(params.sorted_keys(fields)) do out[f] = rng:pick(fields[f]) end
  return out
end

return kinds
