-- expect: step limit of 20000000 exceeded
-- args: --max-steps 20000000
-- gsub calls its function once per match, from C: charged per call.
local s = string.rep("a", 10000)
while true do s:gsub("a", function(c) return c end) end
