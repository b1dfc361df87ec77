-- expect: step limit of 20000000 exceeded
-- args: --max-steps 20000000
-- Coroutine switches cost far more than the instructions they run: each one
-- is charged to the budget, so this stops about as soon as `while true do end`.
local co = coroutine.wrap(function() while true do coroutine.yield() end end)
while true do co() end
