-- expect: --max-steps
-- A __len that claims 2^62 elements turns table.remove into a C loop that long.
local t = setmetatable({}, { __len = function() return 2^62 end })
pcall(table.remove, t, 1)
return { params = {}, phases = { function() end } }
