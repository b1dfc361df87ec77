-- expect: is not allowed
require '/etc/passwd'
return {}
