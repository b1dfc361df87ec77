-- nurnie.studio: what `nurnie serve` asks of a style — its parameters, their
-- kinds, defaults and ranges (pipeline.ranges, which every run checks), and
-- the bounds of the sliders the page draws for them, as one JSON text.
--
-- The server checks a request's values against this table before a run, and
-- the page builds its panel from it: the two read the same description.

local params = require "nurnie.params"
local pipeline = require "nurnie.pipeline"

local studio = {}

local function quote(s)
  return '"' .. s:gsub('[%c"\\]', function(c)
    if c == '"' then return '\\"' end
    if c == "\\" then return "\\\\" end
    return string.format("\\u%04x", c:byte())
  end) .. '"'
end

-- A number as JSON: %.17g gives it back exactly; an infinity (an open
-- range's top) has no JSON, so it is null.
local function number(x)
  if x ~= x or x == math.huge or x == -math.huge then return "null" end
  if math.type(x) == "integer" then return string.format("%d", x) end
  return string.format("%.17g", x)
end

local function list(xs, fn)
  local out = {}
  for i, x in ipairs(xs) do out[i] = fn(x) end
  return "[" .. table.concat(out, ",") .. "]"
end

-- Slider bounds for a number: its range where the pipeline gives one (an
-- open top becomes four times the default, at least 1), else from 0 (or
-- four times a negative default) to four times the default.
local function slider(default, range)
  local lo = range and range[1] or (default < 0 and 4 * default or 0)
  local hi = range and range[2] or nil
  if not hi or hi == math.huge then hi = math.max(4 * math.abs(default), lo + 1, 1) end
  return lo, hi
end

local function kind_of(v)
  local t = type(v)
  if t == "table" then return "list" end
  return t
end

local function describe(name, default, range)
  local kind = kind_of(default)
  local f = { '"name":' .. quote(name), '"kind":' .. quote(kind) }
  if kind == "number" then
    f[#f + 1] = '"default":' .. number(default)
    f[#f + 1] = '"integer":' .. tostring(math.type(default) == "integer")
  elseif kind == "boolean" then
    f[#f + 1] = '"default":' .. tostring(default)
  elseif kind == "string" then
    f[#f + 1] = '"default":' .. quote(default)
  else
    f[#f + 1] = '"default":' .. list(default, number)
    f[#f + 1] = '"integer":' .. tostring(math.type(default[1]) == "integer")
  end
  if range and type(range[1]) == "string" then
    f[#f + 1] = '"choices":' .. list(range, quote)
  elseif range then
    f[#f + 1] = '"range":' .. list(range, number)
  end
  if kind == "number" or kind == "list" then
    local d = kind == "number" and default or math.max(table.unpack(default))
    local lo, hi = slider(d, range)
    if kind == "list" and not range then lo = math.min(lo, table.unpack(default)) end
    f[#f + 1] = '"min":' .. number(lo)
    f[#f + 1] = '"max":' .. number(hi)
  end
  return "{" .. table.concat(f, ",") .. "}"
end

--- The style's parameters as JSON: {"name", "description", "params": [{name,
--- kind, default, range or choices, integer, min, max}, ...]} in name order;
--- { error = {message} } when the style does not load.
function studio.params(chunk, load_error)
  if not chunk then return { error = { load_error } } end
  local ok, style = pcall(chunk)
  if not ok then return { error = { tostring(style) } } end
  if type(style) ~= "table" then
    return { error = { "a style must return a table, got " .. params.describe(style) } }
  end
  local defaults = type(style.params) == "table" and style.params or {}
  local ok2, err = pcall(params.check_defaults, defaults, "style")
  if not ok2 then return { error = { tostring(err) } } end
  local out = {}
  for _, name in ipairs(params.sorted_keys(defaults)) do
    out[#out + 1] = describe(name, defaults[name], pipeline.ranges[name])
  end
  local json = "{" .. table.concat({
    '"name":' .. quote(type(style.name) == "string" and style.name or ""),
    '"description":' .. quote(type(style.description) == "string" and style.description or ""),
    '"params":[' .. table.concat(out, ",") .. "]",
  }, ",") .. "}"
  return { json = { json } }
end

return studio
