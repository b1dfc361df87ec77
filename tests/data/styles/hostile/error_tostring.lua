-- expect: --max-steps
-- args: --max-steps 20000000
-- An error object whose __tostring never returns: the message handler runs
-- it, under the same budget.
error(setmetatable({}, { __tostring = function() while true do end end }))
