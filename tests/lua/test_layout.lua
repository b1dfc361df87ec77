-- nurnie.layout helpers that need no frame: which panel edges lie on a seam.
local layout = require "nurnie.layout"

local r = { 0, 0, 2, 1 }
assert(layout.touches(r, { 0, 0, 0, 5 }), "left edge on a vertical seam")
assert(layout.touches(r, { 2, -1, 2, 0.5 }), "right edge, partial overlap")
assert(layout.touches(r, { -3, 0, 3, 0 }), "bottom edge on a horizontal seam")
assert(layout.touches(r, { 1, 1, 5, 1 }), "top edge, partial overlap")
assert(not layout.touches(r, { 1, 0, 1, 1 }), "a line through the middle is not an edge")
assert(not layout.touches(r, { 0, 1, 0, 3 }), "meeting at a corner only")
assert(not layout.touches(r, { 3, 0, 3, 1 }), "a parallel line elsewhere")
assert(not layout.touches(r, { 0, 0, 1, 1 }), "a slanted segment")
print("layout: ok")
