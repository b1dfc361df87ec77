-- expect: nodes[1] 'a': origin: must be finite numbers
return { nodes = { { name = "a", origin = { 0, 0 / 0, 0 }, u = { 1, 0, 0 }, v = { 0, 1, 0 }, size = { 1, 1 } } } }
