-- expect: nosuchpack
return { params = {}, packs = { "nosuchpack" }, phases = { function() end } }
