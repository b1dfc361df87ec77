-- expect: phases[2]: must be a function, got a string
return { params = {}, phases = { function() end, 'cells' } }
