-- nurnie.job: what runs for every job (a node, or a mirror pair).
--
-- The engine hands over the node, its meshes and the raw overrides; this file
-- checks the style, merges its parameters (the style's defaults, then the
-- frame's params for the node, then --set), builds the context every phase
-- sees, and runs the style's phases in order.

local nurnie = require "nurnie"
local grammar = require "nurnie.grammar"
local params = require "nurnie.params"

local job = {}

local STYLE_KEYS = { "description", "materials", "name", "node", "packs", "params", "phases", "version" }

local function fail(where, fmt, ...)
  error(where .. ": " .. string.format(fmt, ...), 0)
end

local function check_keys(style, path)
  local u = params.unknown_keys(style, STYLE_KEYS)[1]
  if u then fail(path, "unknown key '%s' in the style table%s", u.key, u.hint) end
end

local function check_phases(style, path)
  local phases = style.phases
  if type(phases) ~= "table" or #phases == 0 then
    fail(path, "phases: must be a non-empty list of functions, got %s", params.describe(phases))
  end
  for i, phase in ipairs(phases) do
    if type(phase) ~= "function" then
      fail(path, "phases[%d]: must be a function, got %s", i, params.describe(phase))
    end
  end
end

-- materials = { name = {r, g, b}, ... }: colours of the style's own materials.
local function check_materials(style, path)
  local m = style.materials
  if m == nil then return end
  if type(m) ~= "table" then fail(path, "materials: must be a table of name = {r, g, b}, got %s", params.describe(m)) end
  for name, rgb in pairs(m) do
    if type(name) ~= "string" or #name > 63 or not name:match("^[%w_%.%-]+$") then
      fail(path, "materials: '%s' is not a material name (1 to 63 of A-Z a-z 0-9 _ . -)", tostring(name))
    end
    local ok = type(rgb) == "table" and #rgb == 3
    for k = 1, 3 do ok = ok and type(rgb[k]) == "number" and rgb[k] >= 0 and rgb[k] <= 1 end
    if not ok then fail(path, "materials.%s: must be {r, g, b}, three numbers from 0 to 1", name) end
  end
end

-- The style's colours, given to every mesh of the job (in sorted order: the
-- same run makes the same bytes).
local function paint(style, meshes)
  local names = {}
  for name in pairs(style.materials or {}) do names[#names + 1] = name end
  table.sort(names)
  for _, mesh in ipairs(meshes) do
    for _, name in ipairs(names) do mesh:color(name, style.materials[name]) end
  end
end

--- Checks what a style file returned and fills in what it may leave out.
function job.check_style(style, path)
  if type(style) ~= "table" then
    fail(path, "a style must return a table (name, params, phases), got %s", params.describe(style))
  end
  check_keys(style, path)
  for _, key in ipairs { "name", "description", "version" } do
    if style[key] ~= nil and type(style[key]) ~= "string" then
      fail(path, "%s: must be a string, got %s", key, params.describe(style[key]))
    end
  end
  if style.node ~= nil and type(style.node) ~= "function" then
    fail(path, "node: must be a function(ctx), got %s", params.describe(style.node))
  end
  check_phases(style, path)
  if style.packs ~= nil then
    if type(style.packs) ~= "table" then fail(path, "packs: must be a list of pack names, got %s", params.describe(style.packs)) end
    for i, name in ipairs(style.packs) do
      if type(name) ~= "string" then fail(path, "packs[%d]: must be a pack name, got %s", i, params.describe(name)) end
    end
  end
  params.check_defaults(style.params or {}, path)
  check_materials(style, path)
  return style
end

local Context = {}
Context.__index = Context

--- A random stream of its own for a phase: what one phase draws never shifts another's.
function Context:stream(phase)
  return nurnie.rng(self.seed, self.node.name, phase)
end

local function new_context(j, style, merged)
  return setmetatable({
    style = style,
    params = merged,
    node = j.node,
    partner = j.partner,
    mesh = j.mesh,
    partner_mesh = j.partner and j.partner_mesh or nil,
    layout = j.layout,
    partner_layout = j.partner and j.partner_layout or nil,
    rng = j.rng,
    seed = j.seed,
  }, Context)
end

local function merge_params(j, style)
  local node = j.node
  local where = string.format("%s: node %d '%s'", j.frame, node.index - 1, node.name)
  local merged = params.merge(style.params or {}, node:params(), where)
  merged = params.apply_sets(merged, style.params or {}, j.sets, style.name)
  params.check_ranges(merged, require("nurnie.pipeline").ranges, where)
  return merged
end

-- With a clock (the engine passes one only when timings are asked for), each
-- phase's seconds go to ctx.phase_times as {name, seconds}, in run order.
local function run_phases(ctx, phases, clock)
  if not clock then
    for _, phase in ipairs(phases) do phase(ctx) end
    return
  end
  local name, times = require("nurnie.pipeline").name, {}
  for i, phase in ipairs(phases) do
    local t0 = clock()
    phase(ctx)
    times[#times + 1] = { name(phase) or ("phase " .. i), clock() - t0 }
  end
  ctx.phase_times = times
end

--- Runs one job: the style's node hook, then each phase in order; returns the context.
function job.run(j)
  local style = job.check_style(j.style_chunk(), j.style)
  style.name = style.name or j.style:match("([^/]+)%.lua$") or j.style
  local ctx = new_context(j, style, merge_params(j, style))
  ctx.rules = grammar.load(style.packs)
  ctx.rule_counts = {}
  paint(style, { ctx.mesh, ctx.partner_mesh })
  ctx.levels = j.levels -- --lod: the coarser levels the shapes are ranked for (nurnie.lod)
  if style.node then style.node(ctx) end
  run_phases(ctx, style.phases, j.clock)
  -- --lod: the levels are cut once everything is drawn, as their triangles
  -- are measured (nurnie.lod).
  if j.levels then require("nurnie.lod").finish(ctx, j.levels) end
  return ctx
end

return job
