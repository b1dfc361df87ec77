local pipeline = require "nurnie.pipeline"
return { packs = { "nosuchpack" }, params = pipeline.with {}, phases = pipeline.default }
