-- expect: memory limit
-- args: --max-memory 64
local t = {}
for i = 1, 1e9 do t[i] = string.rep('x', 4096) .. i end
