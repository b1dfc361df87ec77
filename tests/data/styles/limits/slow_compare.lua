-- Every instruction compares two 64 MB strings: few steps, much time.
local a = string.rep("x", 1 << 26)
local b = string.rep("x", 1 << 25) .. string.rep("x", 1 << 25)
local function slow(ctx)
  local same = 0
  for _ = 1, 1e9 do if a == b then same = same + 1 end end
  ctx.same = same
end
return { name = "slow_compare", params = {}, phases = { slow } }
