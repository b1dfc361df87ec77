-- nurnie.params: a style's parameters — their kinds, the merge of defaults,
-- frame params and --set overrides, and messages that name the closest valid
-- parameter when a name is mistyped.

local params = {}

--- "a number", "a string", "a list", ... for messages.
function params.describe(v)
  local t = type(v)
  if t == "nil" then return "nothing" end
  if t == "table" then return "a table" end
  if t == "userdata" then return "an object" end
  return (t:match("^[aeiou]") and "an " or "a ") .. t
end

-- Levenshtein distance; names are short, so the quadratic table is fine.
local function distance(a, b)
  local prev = {}
  for j = 0, #b do prev[j] = j end
  for i = 1, #a do
    local cur = { [0] = i }
    for j = 1, #b do
      local cost = a:byte(i) == b:byte(j) and 0 or 1
      cur[j] = math.min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost)
    end
    prev = cur
  end
  return prev[#b]
end

--- The candidate closest to name, if it is close enough to be a typo.
function params.closest(name, candidates)
  local best, best_d
  for _, c in ipairs(candidates) do
    local d = distance(name, c)
    if d <= math.max(2, #name // 3) and (not best_d or d < best_d or (d == best_d and c < best)) then
      best, best_d = c, d
    end
  end
  return best
end

--- The keys of t in a fixed order (sorted by their text), so that messages
--- about a table come in the same order on every run.
function params.sorted_keys(t)
  local keys, n, strings = {}, 0, true
  for k in pairs(t) do
    n = n + 1
    keys[n] = k
    strings = strings and type(k) == "string"
  end
  -- Names alone (every job sorts the style's parameters): the plain < on
  -- strings is the same order as on their text, without a call per comparison.
  if strings then table.sort(keys)
  else table.sort(keys, function(a, b) return tostring(a) < tostring(b) end) end
  return keys
end
local sorted_keys = params.sorted_keys

--- The keys of t that are not among `names`, in sorted order, each as
--- { key = its text, hint = " (did you mean 'x'?)" or "" }: what a message
--- about a mistyped field needs.
function params.unknown_keys(t, names)
  local known = {}
  for _, n in ipairs(names) do known[n] = true end
  local out = {}
  for _, k in ipairs(sorted_keys(t)) do
    local key = tostring(k)
    if not known[key] then
      local hint = params.closest(key, names)
      out[#out + 1] = { key = key, hint = hint and (" (did you mean '" .. hint .. "'?)") or "" }
    end
  end
  return out
end

-- The kind of a parameter value: "number", "boolean", "string" or "list"
-- (a list of numbers, such as a range {lo, hi}); nil for anything else.
local function kind(v)
  local t = type(v)
  if t == "number" or t == "boolean" or t == "string" then return t end
  if t ~= "table" or #v == 0 then return nil end
  for k, x in pairs(v) do
    if math.type(k) ~= "integer" or type(x) ~= "number" then return nil end
  end
  return "list"
end

local function copy(v)
  if type(v) ~= "table" then return v end
  local c = {}
  for i, x in ipairs(v) do c[i] = x end
  return c
end

--- Checks a style's own defaults: names, and values of a known kind.
function params.check_defaults(defaults, where)
  if type(defaults) ~= "table" then
    error(string.format("%s: params: must be a table of defaults, got %s", where, params.describe(defaults)), 0)
  end
  for _, k in ipairs(sorted_keys(defaults)) do
    if type(k) ~= "string" or not k:match("^[%a_][%w_]*$") then
      error(string.format("%s: params: '%s' is not a parameter name (letters, digits, _)", where, tostring(k)), 0)
    end
    if not kind(defaults[k]) then
      error(string.format("%s: params.%s: a default must be a number, boolean, string or list of numbers, got %s",
        where, k, params.describe(defaults[k])), 0)
    end
  end
end

local function unknown(where, name, defaults)
  local hint = params.closest(name, sorted_keys(defaults))
  return string.format("%s: unknown parameter '%s'%s", where, name,
    hint and (" (did you mean '" .. hint .. "'?)") or "")
end

local function check_value(where, name, default, value)
  local want, got = kind(default), kind(value)
  if want ~= got then
    error(string.format("%s: params.%s: must be %s, got %s", where, name,
      want == "list" and "a list of numbers" or params.describe(default), params.describe(value)), 0)
  end
  if want == "list" and #value ~= #default then
    error(string.format("%s: params.%s: must be a list of %d numbers, got %d", where, name, #default, #value), 0)
  end
  if want == "number" and (value ~= value or math.abs(value) == math.huge) then
    error(string.format("%s: params.%s: must be a finite number", where, name), 0)
  end
end

--- defaults overlaid with overrides (a table from the frame); every override
--- must name a known parameter and have the default's kind.
--- Refuses a number outside its range, ranges = { name = {lo, hi} }, and a
--- string not among its choices, ranges = { name = {"a", "b", ...} }, for the
--- names merged has; before any phase runs, in one line.
function params.check_ranges(merged, ranges, where)
  local names = {}
  for name in pairs(ranges) do names[#names + 1] = name end
  table.sort(names)
  for _, name in ipairs(names) do
    local v, r = merged[name], ranges[name]
    if type(r[1]) == "string" then
      local ok, quoted = false, {}
      for i, choice in ipairs(r) do
        ok = ok or v == choice
        quoted[i] = '"' .. choice .. '"'
      end
      if v ~= nil and not ok then
        local list = #quoted > 1 and table.concat(quoted, ", ", 1, #quoted - 1) .. " or " .. quoted[#quoted] or quoted[1]
        error(string.format('%s: params.%s: must be %s, got "%s"', where, name, list, tostring(v)), 0)
      end
    elseif type(v) == "number" and (v < r[1] or v > r[2]) then
      local hi = r[2] == math.huge and "" or string.format(" to %g", r[2])
      error(string.format("%s: params.%s: %g is out of range (%g%s)", where, name, v, r[1], hi == "" and " or more" or hi), 0)
    end
  end
end

function params.merge(defaults, overrides, where)
  local merged = {}
  for k, v in pairs(defaults) do merged[k] = copy(v) end
  for _, k in ipairs(sorted_keys(overrides)) do
    if defaults[k] == nil then error(unknown(where, tostring(k), defaults), 0) end
    check_value(where, k, defaults[k], overrides[k])
    merged[k] = copy(overrides[k])
  end
  return merged
end

local BOOLEANS = { ["true"] = true, yes = true, on = true, ["1"] = true,
                   ["false"] = false, no = false, off = false, ["0"] = false }

-- The text of --set key=value read as the kind the default has.
local function parse_value(text, default)
  local want = kind(default)
  if want == "number" then return tonumber(text) end
  if want == "boolean" then return BOOLEANS[text:lower()] end
  if want == "string" then return text end
  local list = {}
  for item in (text .. ","):gmatch("([^,]*),") do
    local x = tonumber(item)
    if not x then return nil end
    list[#list + 1] = x
  end
  return list
end

--- Applies --set overrides ("key=value" strings, in order) to merged.
function params.apply_sets(merged, defaults, sets, style_name)
  for _, s in ipairs(sets) do
    local where = "--set " .. s
    local key, text = s:match("^([^=]+)=(.*)$")
    if not key then error(where .. ": expected key=value", 0) end
    if defaults[key] == nil then
      error(unknown(where, key, defaults) .. " of style '" .. style_name .. "'", 0)
    end
    local value = parse_value(text, defaults[key])
    if value == nil then
      error(string.format("%s: '%s' is not %s", where, text,
        kind(defaults[key]) == "list" and "a comma-separated list of numbers" or params.describe(defaults[key])), 0)
    end
    check_value(where, key, defaults[key], value)
    merged[key] = value
  end
  return merged
end

return params
