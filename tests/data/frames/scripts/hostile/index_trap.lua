-- expect: nodes[1]: name: must be a string
-- A node whose fields come from an __index that never returns: the frame is
-- read without metamethods, so it is a node with no name.
local trap = setmetatable({}, { __index = function() while true do end end })
return { nodes = { trap } }
