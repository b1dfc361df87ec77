-- expect: phases: must be a non-empty list of functions, got a string
return { params = {}, phases = "grid, cuboids" }
