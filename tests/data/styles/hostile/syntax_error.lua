-- expect: syntax_error.lua:3:
return {
  phases = { function(ctx) end end },
}
