local shape = require "nurnie.shape"
return {
  name = "here", kind = "cuboid",
  apply = function(s) return { shape.child(s, "cuboid", shape.inset(s.rect, 0.1), s.base, s.height) } end,
}
