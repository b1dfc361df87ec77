-- expect: nodes: 10000000 nodes is more than the limit of 100000
-- One node listed 10^7 times: cheap to make, refused by its count before a
-- single node is read or written.
local node = { name = "a", origin = { 0, 0, 0 }, u = { 1, 0, 0 }, v = { 0, 1, 0 }, size = { 4, 4 } }
local nodes = {}
for i = 1, 1e7 do nodes[i] = node end
return { nodes = nodes }
