-- nurnie.check: `nurnie check PACK_OR_STYLE` — loads a pack or a style in the
-- sandbox and reports every problem it finds, one line each naming the file,
-- without generating a ship: missing rule files, bad manifest fields, rules
-- and kinds that fail on test shapes, style tables the engine would refuse, packs a
-- style cannot load, parameters that nothing reads (a typo, usually: the
-- closest valid name is given), and a style that fails on a small test frame
-- run in memory.
--
-- Each check returns { problems = {...}, warnings = {...} }; a warning is
-- worth knowing but not wrong (a clash of rule names, a condition that never
-- holds on the test shapes).

local nurnie = require "nurnie"
local grammar = require "nurnie.grammar"
local job = require "nurnie.job"
local kinds = require "nurnie.kinds"
local packs = require "nurnie.packs"
local params = require "nurnie.params"
local shape = require "nurnie.shape"
local testing = require "nurnie.testing"

local check = {}

--- Names a pack may not take: the engine's own scripts/ come first on the
--- require path, so a pack of these names would be hidden by them.
check.RESERVED = { nurnie = true, styles = true }

--- The frame a style is tried on: a deck split by the mirror plane (a mirror
--- pair), an `engine` wall standing on its back edge (a concave seam) and a
--- small `bridge` block — about one second of work for the default pipeline.
check.FRAME = [[
{ "nurnie_frame": 1, "name": "check", "symmetry": "x",
  "nodes": [
    { "name": "deck", "origin": [-20, 0, 14], "u": [1, 0, 0], "v": [0, 0, -1], "size": [40, 28] },
    { "name": "wall", "origin": [-12, 0, -14], "u": [1, 0, 0], "v": [0, 1, 0], "size": [24, 10],
      "tags": ["engine"] },
    { "name": "bridge", "origin": [-4, 10, -14], "u": [1, 0, 0], "v": [0, 0, 1], "size": [8, 6],
      "tags": ["bridge"] } ] }
]]

check.SEEDS = { 1, 2 }

local function new_report()
  return { problems = {}, warnings = {} }
end

local function problem(rep, fmt, ...)
  rep.problems[#rep.problems + 1] = string.format(fmt, ...)
end

local function warning(rep, fmt, ...)
  rep.warnings[#rep.warnings + 1] = "warning: " .. string.format(fmt, ...)
end

local function one_line(msg)
  return (tostring(msg):gsub("\n.*", ""))
end

---------------------------------------------------------------------------
-- Packs

-- While pack.lua loads, a module that cannot be required is reported and
-- stood in for, so every missing rule file is found, not only the first.
local MISSING = setmetatable({}, { __name = "missing module" })

local function tolerant_require(rep, file)
  local real = require
  require = function(name)
    local ok, m = pcall(real, name)
    if ok then return m end
    if tostring(m):find("not found", 1, true) then
      problem(rep, "%s: require \"%s\": no file %s.lua (a missing rule file?)", file, tostring(name),
        tostring(name):gsub("%.", "/"))
    else
      problem(rep, "%s: require \"%s\" failed: %s", file, tostring(name), one_line(m))
    end
    return MISSING
  end
  return function() require = real end
end

-- A spread of parents for a rule: sizes, aspects, heights and depths.
local function test_shapes(kind)
  local list, r = {}, nurnie.rng(1, "check", "shapes-" .. kind)
  for _, short in ipairs { 0.3, 0.6, 1, 2, 4 } do
    for _, aspect in ipairs { 1, 2.5 } do
      for _, h in ipairs { 0.12, 0.5, 1.5 } do
        local w, d = short * aspect, short
        if r:chance(0.5) then w, d = d, w end
        local u0, v0 = r:range(-4, 4), r:range(-4, 4)
        local s = shape.new(kind, { u0, v0, u0 + w, v0 + d }, 0.12, h, kinds.random_fields(kind, r))
        s.depth = r:int(0, 2)
        list[#list + 1] = s
      end
    end
  end
  return list
end

local function describe_shape(s)
  return string.format("a test %s %.3gx%.3g, %.3g high, at depth %d", s.kind, shape.width(s.rect),
    shape.depth_of(s.rect), s.height, s.depth)
end

-- The context a rule sees in a run, near enough: the pipeline's parameters,
-- a node of the test frame, a stream per phase.
local function rule_context()
  local pipeline = require "nurnie.pipeline"
  local frame = assert(nurnie.frame(check.FRAME, "check.json"))
  local p = {}
  for k, v in pairs(pipeline.params) do p[k] = v end
  p.rule_chance, p.rule_depth = 1, 3
  return setmetatable({ params = p, node = frame:nodes()[1], seed = 1, rules = {}, rule_counts = {}, sides = {},
                        frame = frame }, { __index = { stream = function(_, phase)
                          return nurnie.rng(1, "check", phase) end } })
end

-- What a rule returned for parent s: a list of valid shapes, each deeper.
local function output_problem(s, out)
  if type(out) ~= "table" then return "returns " .. params.describe(out) .. ", not a list of shapes" end
  for i, c in ipairs(out) do
    if type(c) ~= "table" then return "returns " .. params.describe(c) .. " as shape " .. i end
    local filled = shape.copy(c, { depth = c.depth or s.depth + 1 })
    local ok, why = shape.check(filled)
    if not ok then return "returns a bad shape " .. i .. ": " .. why end
    if filled.depth <= s.depth then
      return string.format("returns shape %d at depth %d, no deeper than its parent (make it with "
        .. "shape.child): the rules would rewrite it for ever", i, filled.depth)
    end
  end
end

local function outside(s, out)
  for _, c in ipairs(out) do
    if type(c) == "table" and type(c.rect) == "table" and not shape.contains(s.rect, c.rect, 1e-6) then return true end
  end
end

-- Applies the rule to every test shape its condition takes, over a few seeds.
local function try_rule(rep, file, rule, ctx)
  local where = string.format("%s: rule '%s'", file, rule.name)
  local kind = kinds.get(rule.kind)
  if not (kind and kind.shape) then
    return problem(rep, "%s: kind: '%s' is not a kind of shape (%s)", where, tostring(rule.kind),
      table.concat(shape.KINDS, ", "))
  end
  local taken, spills = 0, false
  for _, s in ipairs(test_shapes(rule.kind)) do
    local ok, holds = true, true
    if rule.condition then ok, holds = pcall(rule.condition, shape.copy(s), ctx) end
    if not ok then return problem(rep, "%s: condition fails on %s: %s", where, describe_shape(s), one_line(holds)) end
    if holds then
      taken = taken + 1
      for seed = 1, 3 do
        local done, out = pcall(rule.apply, shape.copy(s), ctx, nurnie.rng(seed, "check", rule.name))
        if not done then return problem(rep, "%s: fails on %s: %s", where, describe_shape(s), one_line(out)) end
        local bad = output_problem(s, out)
        if bad then return problem(rep, "%s: %s, given %s", where, bad, describe_shape(s)) end
        spills = spills or outside(s, out)
      end
    end
  end
  if taken == 0 then warning(rep, "%s: its condition refuses every test shape: it may never apply", where) end
  if spills then warning(rep, "%s: some shapes it returns reach outside their parent's footprint", where) end
end

-- Draws every test shape of a kind of shape, as shape.emit and, placed on a
-- plate, as the emit phase does: it must not fail, and it should draw something.
local function try_kind(rep, file, row, ctx)
  local where = string.format("%s: kind '%s'", file, row.name)
  local mesh = nurnie.mesh("check")
  for _, s in ipairs(test_shapes(row.name)) do
    local ok, err = pcall(shape.emit, mesh, shape.copy(s), ctx)
    if ok then ok, err = pcall(kinds.draw, mesh, shape.copy(s), 0.12, ctx) end
    if not ok then return problem(rep, "%s: emit fails on %s: %s", where, describe_shape(s), one_line(err)) end
  end
  local _, faces = mesh:counts()
  if faces == 0 then warning(rep, "%s: emit draws nothing on any test shape", where) end
end

-- The pack's rules together, as the rules phase runs them: the recursion must
-- stay bounded.
local function try_together(rep, file, name, m, ctx)
  local list = {}
  for _, rule in ipairs(m.rules or {}) do
    list[#list + 1] = { pack = name, id = name .. "." .. rule.name, rule = rule }
  end
  if #list == 0 then return end
  ctx.rules = list
  for _, root in ipairs { shape.cuboid({ 0, 0, 6, 4 }, 0.12, 1.2), shape.cylinder({ 0, 0, 2, 2 }, 0.12, 1.5) } do
    local ok, out = pcall(grammar.rewrite, root, ctx, nurnie.rng(1, "check", "together"), {})
    if ok and #out > 20000 then
      warning(rep, "%s: the rules grow %d shapes from one test %s (rule_depth 3)", file, #out, root.kind)
    end
  end
end

--- `nurnie check` of the pack in folder `name`; `folder` names it in messages.
function check.pack(name, folder)
  local rep, file = new_report(), folder .. "/pack.lua"
  if check.RESERVED[name] then
    problem(rep, "%s: the name '%s' is taken by the engine's own scripts/; rename the folder", file, name)
  end
  local restore = tolerant_require(rep, file)
  local ok, m = pcall(require, name .. ".pack")
  restore()
  if not ok then
    problem(rep, "%s: %s", file, one_line(m))
    return rep
  end
  if m == MISSING then return rep end
  for _, p in ipairs(packs.problems(name, m, function(r) return r == MISSING end)) do problem(rep, "%s: %s", file, p) end
  if type(m) ~= "table" then return rep end
  -- Its sound kinds join, so that its rules may make them; each is drawn.
  local ctx, own = rule_context(), {}
  for i, row in ipairs(type(m.kinds) == "table" and m.kinds or {}) do
    if #kinds.problems(row, i) == 0 and pcall(kinds.register, row, "pack '" .. name .. "'") then
      own[#own + 1] = row
    end
  end
  for _, row in ipairs(own) do
    if row.shape then try_kind(rep, file, row, ctx) end
  end
  local rules = type(m.rules) == "table" and m.rules or {}
  for _, rule in ipairs(rules) do
    if rule ~= MISSING and type(rule) == "table" and type(rule.apply) == "function" and type(rule.name) == "string" then
      try_rule(rep, file, rule, ctx)
    end
  end
  if #rep.problems == 0 then try_together(rep, file, name, m, ctx) end
  rep.styles = packs.style_names(m)
  rep.parts = type(m.parts) == "string" and packs.inside_path(m.parts) and { m.parts } or {}
  return rep
end

---------------------------------------------------------------------------
-- Styles

local NOOP_PHASES = { function() end }

-- What job.check_style (the engine's own check, the one source of truth)
-- says of a minimal style holding these fields; nil when it takes them.
local function verdict(path, fields)
  local t = { phases = NOOP_PHASES }
  for k, v in pairs(fields) do t[k] = v end
  local ok, err = pcall(job.check_style, t, path)
  if not ok then return one_line(err) end
end

local function check_table(rep, style, path)
  for _, k in ipairs(params.sorted_keys(style)) do
    if k ~= "phases" and k ~= "params" then
      local why = verdict(path, { [k] = style[k] })
      if why then problem(rep, "%s", why) end
    end
  end
  local phases = style.phases
  if type(phases) ~= "table" or #phases == 0 then
    problem(rep, "%s: phases: must be a non-empty list of functions, got %s", path, params.describe(phases))
  else
    for i, phase in ipairs(phases) do
      if type(phase) ~= "function" then
        problem(rep, "%s: phases[%d]: must be a function, got %s", path, i, params.describe(phase))
      end
    end
  end
  if type(style.params) == "table" then
    for _, k in ipairs(params.sorted_keys(style.params)) do
      local why = verdict(path, { params = { [k] = style.params[k] } })
      if why then problem(rep, "%s", why) end
    end
  elseif style.params ~= nil then
    problem(rep, "%s", verdict(path, { params = style.params }) or (path .. ": params: must be a table"))
  end
end

-- Every pack the style lists loads, and no rule name comes from two of them.
local function check_packs(rep, style, path)
  if type(style.packs) ~= "table" then return end
  local listed, rule_from = {}, {}
  for _, entry in ipairs(style.packs) do
    if type(entry) == "string" then
      if listed[entry] then warning(rep, "%s: packs: '%s' is listed twice (its rules count double)", path, entry) end
      listed[entry] = true
      local ok, rules = pcall(grammar.load, { entry })
      if not ok then
        problem(rep, "%s: packs: %s", path, one_line(rules))
      else
        for _, r in ipairs(rules) do
          local other = rule_from[r.rule.name]
          if other and other ~= r.pack then
            warning(rep, "%s: packs '%s' and '%s' both have a rule '%s' (both apply, as %s.%s and %s.%s)", path,
              other, r.pack, r.rule.name, other, r.rule.name, r.pack, r.rule.name)
          end
          rule_from[r.rule.name] = rule_from[r.rule.name] or r.pack
        end
      end
    end
  end
end

-- ctx.params, recording every name read.
local function recording(real, reads)
  return setmetatable({}, {
    __index = function(_, k) reads[k] = true; return real[k] end,
    __newindex = function(_, k, v) real[k] = v end,
    __pairs = function() return next, real, nil end,
    __len = function() return #real end,
  })
end

-- The style with a node hook that records the parameters its phases read.
local function traced(style, reads)
  local t = {}
  for k, v in pairs(style) do t[k] = v end
  t.node = function(ctx)
    ctx.params = recording(ctx.params, reads)
    if style.node then style.node(ctx) end
  end
  return t
end

local function dry_run(rep, style, path)
  local reads = {}
  for _, seed in ipairs(check.SEEDS) do
    local ok, err = pcall(testing.run, traced(style, reads), check.FRAME, seed)
    if not ok then
      problem(rep, "%s: fails on the test frame (seed %d): %s", path, seed, one_line(err))
      return nil
    end
  end
  return reads
end

-- A parameter nothing read is a typo, usually, when a name that was read (or
-- one the pipeline knows) is close to it; and a name read that the style does
-- not declare is one when a declared name is close.
local function check_reads(rep, style, path, reads, overrides)
  local pipeline = require "nurnie.pipeline"
  local declared = style.params or {}
  local candidates = {}
  for k in pairs(reads) do if declared[k] ~= nil then candidates[#candidates + 1] = k end end
  for k in pairs(pipeline.params) do if not reads[k] then candidates[#candidates + 1] = k end end
  table.sort(candidates)
  for _, k in ipairs(params.sorted_keys(declared)) do
    if not reads[k] and pipeline.params[k] == nil then
      local others = {}
      for _, c in ipairs(candidates) do if c ~= k then others[#others + 1] = c end end
      local hint = params.closest(k, others)
      if hint then
        problem(rep, "%s: params: unknown parameter '%s' (did you mean '%s'?): nothing reads it", path, k, hint)
      elseif overrides[k] then
        problem(rep, "%s: pipeline.with: '%s' is not a parameter of the pipeline, and no phase read it", path, k)
      else
        warning(rep, "%s: params.%s: no phase read it on the test frame", path, k)
      end
    end
  end
  local names = params.sorted_keys(declared)
  for _, k in ipairs(params.sorted_keys(reads)) do
    if declared[k] == nil and type(k) == "string" then
      local hint = params.closest(k, names)
      if hint then
        problem(rep, "%s: a phase reads ctx.params.%s, which the style does not declare (did you mean '%s'?)",
          path, k, hint)
      end
    end
  end
end

-- Runs the style file, recording what it hands to pipeline.with.
local function load_style(chunk)
  local pipeline = require "nurnie.pipeline"
  local real_with, overrides = pipeline.with, {}
  pipeline.with = function(o)
    if type(o) == "table" then for k in pairs(o) do overrides[k] = true end end
    return real_with(o)
  end
  local ok, style = pcall(chunk)
  pipeline.with = real_with
  return ok, style, overrides
end

--- `nurnie check` of a style file (chunk: the file loaded, or nil and why not).
function check.style(chunk, load_error, path)
  local rep = new_report()
  if not chunk then
    problem(rep, "%s", one_line(load_error))
    return rep
  end
  local ok, style, overrides = load_style(chunk)
  if not ok then
    problem(rep, "%s: fails when loaded: %s", path, one_line(style))
    return rep
  end
  if type(style) ~= "table" then
    local _, err = pcall(job.check_style, style, path)
    problem(rep, "%s", one_line(err))
    return rep
  end
  check_table(rep, style, path)
  check_packs(rep, style, path)
  if type(style.description) ~= "string" then
    warning(rep, "%s: description: none, so `nurnie styles` shows none", path)
  end
  if #rep.problems > 0 then return rep end
  local reads = dry_run(rep, style, path)
  if reads then check_reads(rep, style, path, reads, overrides) end
  return rep
end

return check
