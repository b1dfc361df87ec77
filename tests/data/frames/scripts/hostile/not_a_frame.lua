-- expect: a frame script must return a frame table or a function(seed, rng) returning one, got number
return function(seed, rng) return 42 end
