-- finned: the default pipeline with the core rules and the pack's fins, and
-- only the pack's own kitbash part (which must be in the library when the
-- style lists its pack).
local nurnie = require "nurnie"
local pipeline = require "nurnie.pipeline"
return {
  name = "finned",
  description = "core rules and fins, towers from the pack's parts",
  packs = { "core", "fullpack" },
  params = pipeline.with { kitbash_tag = "fullpack", kitbash_chance = 0.6 },
  node = function(ctx)
    assert(nurnie.part("fullpack_tower"), "the pack's parts are not in the kitbash library")
  end,
  phases = pipeline.default,
}
