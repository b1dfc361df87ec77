-- expect: nodes[1] 'vast': size: 1e+12 is beyond the limit of 1e+06
return { symmetry = "x", nodes = { { name = "vast", origin = { -5, 0, 0 }, u = { 1, 0, 0 }, v = { 0, 0, -1 }, size = { 1e12, 1e12 } } } }
