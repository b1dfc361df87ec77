-- expect: step limit
-- args: --max-steps 20000000
while true do pcall(function() while true do end end) end
