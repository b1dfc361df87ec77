-- expect: face limit of 1000 per node exceeded (raise it with --max-faces)
-- args: --max-faces 1000
-- The limit raised inside a pcall must not let the script carry on growing the
-- mesh (C memory the Lua cap does not see).
local function bomb(ctx)
  while true do pcall(ctx.mesh.cuboid, ctx.mesh, {0, 0, 1, 1}, 1) end
end
return { params = {}, phases = { bomb } }
