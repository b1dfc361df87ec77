-- expect: --max-faces
-- args: --max-faces 1000
return { params = {}, phases = { function(ctx) for i = 1, 1e9 do ctx.mesh:pyramid({0, 0, 1, 1}, 1) end end } }
