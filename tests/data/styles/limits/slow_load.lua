-- The same slow compare as slow_compare.lua, but while the style file itself
-- loads (which the run does once before its jobs, to find the packs it uses).
local a = string.rep("x", 1 << 26)
local b = string.rep("x", 1 << 25) .. string.rep("x", 1 << 25)
local same = 0
for _ = 1, 1e9 do if a == b then same = same + 1 end end
return { name = "slow_load", params = {}, phases = {} }
