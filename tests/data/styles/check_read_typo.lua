-- nurnie check: a phase reading a parameter the style does not declare.
local function plates(ctx)
  local p = ctx.params
  for i = 0, 3 do
    ctx.mesh:plate({ i * 4, 0, i * 4 + 4, 4 }, { inset = p.inset, depth = p.deph or 0.2 })
  end
end
return {
  name = "readtypo",
  description = "reads ctx.params.deph, declares depth",
  params = { inset = 0.1, depth = 0.2 },
  phases = { plates },
}
-- check: a phase reads ctx.params.deph, which the style does not declare (did you mean 'depth'?)
-- problems: 1
