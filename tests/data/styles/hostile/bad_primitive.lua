-- expect: cuboid
return { params = {}, phases = { function(ctx) ctx.mesh:cuboid({0, 0, 1, 1}, -2) end } }
