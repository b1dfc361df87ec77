-- expect: nodes[1] 'a': params: nested too deep
local p = {}
p.self = p
return { nodes = { { name = "a", origin = { 0, 0, 0 }, u = { 1, 0, 0 }, v = { 0, 1, 0 }, size = { 1, 1 }, params = p } } }
