-- expect: string.find: on a string of 40 bytes this pattern could take more than 1e+09 steps
-- Exponential backtracking happens inside one C call, where the step hook
-- never fires: the pattern's bound is refused before it runs.
local s = string.rep("a", 40)
local found = s:find(string.rep("a*", 8) .. "b")
return { params = {}, phases = { function() end } }
