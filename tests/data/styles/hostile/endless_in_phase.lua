-- expect: --max-steps
-- args: --max-steps 20000000
local function spin(ctx) local x = 0 while true do x = x + 1 end end
return { params = {}, phases = { spin } }
