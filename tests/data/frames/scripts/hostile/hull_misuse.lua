-- expect: hull_misuse.lua:6: a box crossing the mirror plane must be centred on it
-- The hull library's errors name the script's line.
local hull = require "nurnie.hull"
return function(seed, rng)
  local ship = hull.new()
  ship:box { size = { 10, 10, 10 }, at = { 2, 0, 0 } }
  return ship:frame()
end
