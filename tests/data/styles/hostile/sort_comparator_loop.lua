-- expect: step limit of 20000000 exceeded
-- args: --max-steps 20000000
-- table.sort calls the comparator n log n times from C: charged per call.
local t = {}
for i = 1, 1000 do t[i] = i end
while true do table.sort(t, function(a, b) return a > b end) end
