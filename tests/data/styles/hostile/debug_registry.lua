-- expect: (global 'debug')
local r = debug.getregistry()
return {}
