-- expect: unknown key 'phase' in the style table (did you mean 'phases'?)
return { params = {}, phase = { function() end } }
