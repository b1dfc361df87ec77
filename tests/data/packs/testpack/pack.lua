-- A pack for the tests: one rule that always applies to a cuboid and splits it
-- in two along u, so the depth limit and the counting can be checked.
return {
  name = "testpack",
  version = "0.1.0",
  description = "halves cuboids, for the tests",
  rules = {
    {
      name = "halve",
      kind = "cuboid",
      weight = 1,
      apply = function(s, ctx, rng)
        local r, m = s.rect, (s.rect[1] + s.rect[3]) / 2
        return {
          { kind = "cuboid", rect = { r[1], r[2], m, r[4] }, base = s.base, height = s.height, depth = s.depth + 1 },
          { kind = "cuboid", rect = { m, r[2], r[3], r[4] }, base = s.base, height = s.height * 0.8, depth = s.depth + 1 },
        }
      end,
    },
  },
}
