-- expect: (field 'dump')
local s = string.dump(function() end)
return {}
