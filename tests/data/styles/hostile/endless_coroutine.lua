-- expect: step limit of 20000000 exceeded
-- args: --max-steps 20000000
-- A coroutine runs under the same budget, and its error caught by resume
-- does not stop the limit.
local co = coroutine.wrap(function() while true do end end)
while true do pcall(co) end
