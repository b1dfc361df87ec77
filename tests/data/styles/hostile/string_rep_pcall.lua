-- expect: --max-memory
local t = {}
for i = 1, 40 do t[i] = pcall(string.rep, 'x', 2^29) end
return { phases = { function() end } }
