-- expect: rect is empty or inverted
return { params = {}, phases = { function(ctx) ctx.mesh:cuboid({1, 0, 0, 1}, 2) end } }
