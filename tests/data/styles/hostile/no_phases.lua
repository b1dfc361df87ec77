-- expect: phases: must be a non-empty list of functions
return { params = { cell = 4 } }
