-- expect: rng_misuse.lua:3: bad argument #2 to 'int' (interval is empty)
return function(seed, rng)
  local n = rng:int(5, 1)
end
