-- nurnie.testing: runs a style over a frame inside a script, the way the engine
-- runs jobs, and hands back every job's context — for tests of styles and
-- phases (`nurnie test`), which can then check what each phase decided.

local nurnie = require "nurnie"
local job = require "nurnie.job"

local testing = {}

local function find(nodes, name)
  for _, n in ipairs(nodes) do if n.name == name then return n end end
end

local function new_job(style, node, partner, seed, sets)
  return {
    style = "test-style.lua", frame = "test.json", seed = seed, sets = sets or {},
    style_chunk = function() return style end,
    node = node, partner = partner,
    mesh = nurnie.mesh(node.name), partner_mesh = partner and nurnie.mesh(partner.name),
    layout = nurnie.layout(), partner_layout = partner and nurnie.layout(),
    rng = nurnie.rng(seed, node.name, "style"),
  }
end

--- Runs `style` (a style table) on every job of the frame given as JSON text;
--- returns the jobs' contexts in frame order.
function testing.run(style, frame_json, seed, sets)
  local frame = assert(nurnie.frame(frame_json, "test.json"))
  local nodes, contexts = frame:nodes(), {}
  for _, node in ipairs(nodes) do
    if node.primary then
      local partner = node.partner and find(nodes, node.partner)
      contexts[#contexts + 1] = job.run(new_job(style, node, partner, seed, sets))
    end
  end
  contexts.frame = frame
  return contexts
end

--- Calls fn(panel, side, ctx) for every sub-panel of every side of every job.
function testing.each_panel(contexts, fn)
  for _, ctx in ipairs(contexts) do
    for _, side in ipairs(ctx.sides) do
      for _, panel in ipairs(side.panels) do fn(panel, side, ctx) end
    end
  end
end

return testing
