-- expect: materials.hull: must be {r, g, b}, three numbers from 0 to 1
return { params = {}, materials = { hull = { 2, 0, 0 } }, phases = { function() end } }
