-- expect: params: must be a table of defaults, got a string
return { params = "cell=8", phases = { function() end } }
