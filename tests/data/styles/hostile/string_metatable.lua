-- expect: attempt to index a string value
getmetatable('').__index = function() return 'pwned' end
return {}
