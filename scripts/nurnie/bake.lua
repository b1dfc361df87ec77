-- nurnie.bake: turns a kitbash part script (kitbash/src/*.lua) into geometry
-- and a manifest entry. Called by `nurnie bake` once per part.

local params = require "nurnie.params"

local bake = {}

local function fail(path, fmt, ...)
  error(path .. ": " .. string.format(fmt, ...), 0)
end

local function check_rect(path, where, r)
  if type(r) ~= "table" or #r ~= 4 then fail(path, "%s: a rect is {u0, v0, u1, v1}", where) end
  for i = 1, 4 do
    if type(r[i]) ~= "number" or r[i] < 0 or r[i] > 1 then fail(path, "%s: %d must be in [0, 1]", where, i) end
  end
  if r[1] >= r[3] or r[2] >= r[4] then fail(path, "%s: the rect is empty or inverted", where) end
end

local function check_part(part, path, file_name)
  if type(part) ~= "table" then fail(path, "a part script must return a table, got %s", params.describe(part)) end
  if part.name ~= file_name then fail(path, "name: must be '%s' (the file's name), got %s", file_name, tostring(part.name)) end
  if type(part.build) ~= "function" then fail(path, "build: must be a function(mesh, rng)") end
  if type(part.tags) ~= "table" then fail(path, "tags: must be a list of strings") end
  for i, tag in ipairs(part.tags) do
    if type(tag) ~= "string" or not tag:match("^[a-z0-9_]+$") then fail(path, "tags[%d]: must be a word of a-z 0-9 _", i) end
  end
  for i, top in ipairs(part.tops or {}) do
    check_rect(path, "tops[" .. i .. "].rect", top.rect)
    if type(top.height) ~= "number" or top.height < 0 then fail(path, "tops[%d].height: must be a number >= 0", i) end
  end
end

local function json_list(items, fmt)
  local out = {}
  for i, x in ipairs(items) do out[i] = fmt(x) end
  return "[" .. table.concat(out, ", ") .. "]"
end

local function top_json(top)
  local r = top.rect
  return string.format('{"rect": [%.4f, %.4f, %.4f, %.4f], "height": %.4f}', r[1], r[2], r[3], r[4], top.height)
end

--- Builds the part into mesh; returns the manifest's "tags" and "tops" as JSON.
function bake.run(part, mesh, rng, path, file_name)
  check_part(part, path, file_name)
  part.build(mesh, rng)
  local tags = json_list(part.tags, function(t) return '"' .. t .. '"' end)
  return tags, json_list(part.tops or {}, top_json)
end

return bake
