-- The steampunk rule pack: what the paper's future work imagines (§5) —
-- Victorian machinery instead of greebles. Boiler plate with rivet rows,
-- pitched works roofs and gauge housings for cuboids; banded boiler drums,
-- chimney stacks, flanged standpipes with valves and rows of boilers for
-- cylinders.
--
-- The rules are written as the core pack's are (rules/core): children made
-- with nurnie.shape.child, final where others stand on them, and no rule
-- takes a final shape. Trim (bands, flanges, rivets) is drawn in the style's
-- trim_material, if it has one.
return {
  name = "steampunk",
  version = "1.0.0",
  engine = "0.1",
  description = "Victorian machinery: riveted plate, gabled roofs, gauges; banded boilers, chimneys, standpipes, boiler rows",
  rules = {
    require "steampunk.riveted",
    require "steampunk.gabled",
    require "steampunk.gauges",
    require "steampunk.banded",
    require "steampunk.chimney",
    require "steampunk.flanged",
    require "steampunk.battery",
  },
}
