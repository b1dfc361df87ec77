-- expect: --max-memory
-- args: --max-memory 64
local t = {}
while true do pcall(function() for i = 1, 1e9 do t[#t + 1] = string.rep('y', 4096) .. i end end) end
