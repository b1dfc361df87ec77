-- expect: a __gc metamethod is not allowed (finalizers run where no limit can stop them)
-- Lua runs finalizers with hooks off, so an endless loop in one would hang the
-- run past every limit: a script's tables may not have a __gc.
local mt = { __gc = true }
KEEP = setmetatable({}, mt)
mt.__gc = function() while true do end end
return { params = {}, phases = { function() end } }
