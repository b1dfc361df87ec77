-- expect: node: must be a function(ctx), got a number
return { params = {}, node = 5, phases = { function() end } }
