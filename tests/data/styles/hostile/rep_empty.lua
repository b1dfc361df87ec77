-- expect: --max-steps
-- string.rep of an empty string loops without allocating: charged to the steps.
local ok = pcall(string.rep, "", 1e15)
return { params = {}, phases = { function() end } }
