-- expect: params.cell: a default must be a number, boolean, string or list of numbers
return { params = { cell = { a = 1 } }, phases = { function() end } }
