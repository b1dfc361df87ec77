-- expect: runtime_error.lua:3: attempt to perform arithmetic
local function boom(ctx)
  return ctx.params.nothing + 1
end
return { params = {}, phases = { boom } }
