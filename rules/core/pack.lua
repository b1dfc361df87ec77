-- The core rule pack: the paper's seven substitution rules (§3.4) — six for
-- cuboids (Figure 4) and the tiered stack for cylinders (Figure 5).
--
-- Every rule returns shapes made with nurnie.shape.child (one generation
-- deeper than the shape it rewrites, in its material). Blocks that other
-- children stand on come back with `final = true`; every rule here refuses a
-- final shape, so a runner never pulls a block from under what stands on it.
return {
  name = "core",
  version = "1.0.0",
  description = "The paper's substitution rules: stepped, grille, row, rim, cap and subdivide for cuboids; tiered for cylinders",
  engine = "0.1",
  rules = {
    require "core.stepped",
    require "core.grille",
    require "core.row",
    require "core.rim",
    require "core.cap",
    require "core.subdivide",
    require "core.tiered",
  },
}
