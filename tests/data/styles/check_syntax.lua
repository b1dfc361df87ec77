-- nurnie check: a style that does not parse.
return {
  name = "syntax",
  phases = { function(ctx) end end },
}
-- check: '}' expected near 'end'
-- problems: 1
