-- expect: --max-steps
-- table.move over 10^12 slots of an empty table: a C loop, charged per element.
pcall(table.move, {}, 1, 1e12, 2)
return { params = {}, phases = { function() end } }
