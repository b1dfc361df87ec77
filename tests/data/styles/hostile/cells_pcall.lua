-- expect: more than the limit of 1000000 per node (raise cell, or the limit with --max-cells)
-- A grid too big for the cell limit, tried under pcall; the script falls back,
-- but a limit, once hit, is the run's error.
local nurnie = require "nurnie"
local function grid(ctx)
  if not pcall(nurnie.grid, 1e6, 1e6, 0.5) then ctx.grid = nurnie.grid(8, 8, 1) end
  local x = 0
  for i = 1, 100 do x = x + i end
end
return { params = {}, phases = { grid } }
