-- expect: the frame's text is more than the limit of 16 MiB
-- One list of 4096 numbers, shared 4096 times in every node's params: 10^5
-- nodes would write 10^12 values; the text's cap stops the walk at 16 MiB.
local row = {}
for i = 1, 4096 do row[i] = i end
local grid = {}
for i = 1, 4096 do grid[i] = row end
local node = { name = "a", origin = { 0, 0, 0 }, u = { 1, 0, 0 }, v = { 0, 1, 0 }, size = { 4, 4 }, params = { grid = grid } }
local nodes = {}
for i = 1, 100000 do nodes[i] = node end
return { nodes = nodes }
