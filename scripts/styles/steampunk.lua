-- steampunk: the paper's own idea for future work (§5) — Victorian
-- technology in place of greebles. Large riveted iron plates; boilers,
-- chimneys, gauges, valves, flywheels and gears from the steampunk kitbash
-- parts; thick brass and copper pipes with flanges every few feet; the
-- steampunk rule pack for the secondary geometry, with a few of the core
-- rules for detail at smaller scales.

local pipeline = require "nurnie.pipeline"

local METALS = { brass = true, copper = true, iron = true }

-- Each part is cast in the metal its tags name (a boiler in copper, a gauge
-- board in brass); the paint phase leaves a material it finds alone.
local function metal_by_tag(ctx)
  for _, side in ipairs(ctx.sides) do
    for _, panel in ipairs(side.panels) do
      local n = panel.nurnie
      if n and n.kind == "kitbash" and not n.material then
        for _, tag in ipairs(n.part.tags) do
          if METALS[tag] then n.material = tag end
        end
      end
    end
  end
end

return {
  name = "steampunk",
  description = "Victorian machinery: riveted iron plate, boilers, chimneys, gauges, brass and copper pipes",
  packs = { "steampunk", "core.stepped", "core.row", "core.subdivide" },
  params = pipeline.with {
    cell = 10,
    nomino = 3,
    pattern_density = 0.05,
    splits = 3,
    split_k = 0.3,
    split_pick = "top", -- always among the largest 30%: plates of even size in courses, as riveted iron is laid (not the paper's pick)
    min_panel = 1.4,
    symmetric_split = 0.85,
    plate_inset = 0.05,
    plate_depth = 0.1,
    rivet_spacing = 0.42,
    rivet_size = 0.1,
    cuboid_fraction = 0.22,
    cuboid_height = { 0.3, 1.3 },
    wedge_chance = 0.15,
    kitbash_chance = 0.55,
    kitbash_tag = "steampunk",
    kitbash_exclude = "engine",   -- funnels and screws only where the frame says engine
    fill_primitives = "cylinder",
    fill_height = { 0.4, 1.1 },
    fill_max_height = 4,
    tile_height = 2.0,
    rule_chance = 0.85,
    connector_width = 0.14,
    pipe_destinations = 7,
    pipe_bend_penalty = 10,
    pipe_radius = 0.3,
    pipe_collar_spacing = 1.4,
    plate_material = "iron,iron,iron,steel",
    nurnie_material = "iron,iron,copper",
    kitbash_material = "iron",
    pipe_material = "brass,copper",
    collar_material = "brass",
    connector_material = "copper",
    rivet_material = "brass",
    trim_material = "brass",
  },
  materials = {
    iron = { 0.30, 0.29, 0.28 },
    steel = { 0.46, 0.47, 0.49 },
    brass = { 0.80, 0.63, 0.27 },
    copper = { 0.74, 0.41, 0.24 },
    pattern = { 0.34, 0.32, 0.30 },
    engine = { 0.26, 0.25, 0.24 },
    window = { 0.95, 0.78, 0.42 },
  },
  -- The paper's pipeline, with the metals chosen before the paint phase
  -- (which keeps them) picks the rest.
  phases = pipeline.insert(pipeline.default, "pipes", metal_by_tag),
}
