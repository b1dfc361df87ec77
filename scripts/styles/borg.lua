-- borg: the cube of the paper's Figure 8 — "resistance is futile". Dense,
-- dark and chaotic: small cells split many times with next to no symmetry,
-- nearly half the sub-panels raised as blocks, the rules allowed to recurse
-- deep, and a tangle of thin conduits that turn wherever they like.

local pipeline = require "nurnie.pipeline"

return {
  name = "borg",
  description = "Figure 8's cube: dense, dark, chaotic machinery with little symmetry and many conduits",
  packs = { "core" },
  params = pipeline.with {
    cell = 7,
    nomino = 5,
    pattern_density = 0.12,
    splits = 7,
    split_k = 0.35,         -- with the paper's pick (split_pick "percentile"): any panel but the smallest 35%, so sizes scatter
    min_panel = 0.35,
    symmetric_split = 0.1,
    plate_inset = 0.04,
    plate_depth = 0.1,
    cuboid_fraction = 0.45,
    cuboid_height = { 0.2, 1.8 },
    wedge_chance = 0.25,
    kitbash_chance = 0.6,
    fill_height = { 0.3, 1.0 },
    fill_max_height = 3.5,
    tile_height = 3.5,
    rule_depth = 4,
    rule_chance = 0.95,
    connector_chance = 0.9,
    pipe_destinations = 20,
    pipe_bend_penalty = 1,
    pipe_radius = 0.2,
    pipe_collar_spacing = 2,
    plate_material = "borg_hull",
    nurnie_material = "borg_machine,borg_machine,borg_plating",
    kitbash_material = "borg_machine",
    pipe_material = "borg_conduit",
    collar_material = "borg_machine",
    connector_material = "borg_conduit",
    window_material = "borg_glow",
  },
  materials = {
    borg_hull = { 0.17, 0.18, 0.18 },
    borg_plating = { 0.24, 0.25, 0.25 },
    borg_machine = { 0.11, 0.12, 0.12 },
    borg_conduit = { 0.10, 0.22, 0.13 },
    borg_glow = { 0.25, 0.95, 0.35 },
    pattern = { 0.14, 0.15, 0.15 },
    engine = { 0.09, 0.10, 0.10 },
  },
  phases = pipeline.default,
}
