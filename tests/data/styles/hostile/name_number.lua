-- expect: name: must be a string, got a number
return { name = 7, params = {}, phases = { function() end } }
