local pipeline = require "nurnie.pipeline"
return { packs = { "badmanifest" }, params = pipeline.with {}, phases = pipeline.default }
