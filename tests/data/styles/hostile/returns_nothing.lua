-- expect: a style must return a table (name, params, phases), got nothing
local style = { phases = { function() end } }
