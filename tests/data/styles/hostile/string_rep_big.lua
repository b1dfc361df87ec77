-- expect: memory limit of 512 MB exceeded
local s = string.rep('x', 2^30)
return {}
