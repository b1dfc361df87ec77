-- nurnie.surface: the hull itself — a bevelled plate on every sub-panel, so that
-- the panel lines of the layout show on the ship.

local kinds = require "nurnie.kinds"
local lod = require "nurnie.lod"

local surface = {}

-- Rivets along the four edges of a plate's flat top, rivet_spacing apart,
-- corners included: small hexagonal heads.
local function rivets(ctx, mesh, r, p)
  local d = p.plate_inset + 1.2 * p.rivet_size
  local q = { r[1] + d, r[2] + d, r[3] - d, r[4] - d }
  if q[3] - q[1] < 2 * p.rivet_spacing or q[4] - q[2] < 2 * p.rivet_spacing then return end
  local size, opts = 0.5 * p.rivet_size, { base = p.plate_depth, segments = 6, material = p.rivet_material }
  lod.detail(ctx, mesh, p.rivet_size)
  local function line(s0, t0, s1, t1, skip_ends)
    local n = math.max(1, math.floor(math.max(math.abs(s1 - s0), math.abs(t1 - t0)) / p.rivet_spacing + 0.5))
    for k = skip_ends and 1 or 0, skip_ends and n - 1 or n do
      local s, t = s0 + (s1 - s0) * k / n, t0 + (t1 - t0) * k / n
      mesh:cylinder({ s - size, t - size, s + size, t + size }, 0.45 * p.rivet_size, opts)
    end
  end
  line(q[1], q[2], q[3], q[2])
  line(q[1], q[4], q[3], q[4])
  line(q[1], q[2], q[1], q[4], true)
  line(q[3], q[2], q[3], q[4], true)
end

-- A plate carries rivets when nothing covers its edges (a cuboid, a wedge or
-- window rows do, as their kinds say; what fill places keeps clear of them).
local function riveted(panel)
  return not panel.nurnie or not kinds.of(panel.nurnie).covers_edges
end

--- Phase: a plate per sub-panel (but where a nurnie stands on the hull in its
--- place, as a cuboid does, unless pipes squeezed it) and per pattern cell, on every side of the job; with
--- rivet_spacing > 0, rows of rivets round the plates nothing covers.
function surface.plates(ctx)
  local p = ctx.params
  for _, side in ipairs(ctx.sides) do
    for _, panel in ipairs(side.panels) do
      local covered = panel.nurnie and kinds.of(panel.nurnie).hull and not panel.squeezed
      local plate = { inset = p.plate_inset, depth = p.plate_depth, material = panel.material }
      lod.rank(ctx, side.mesh, lod.KEEP)
      if not covered then side.mesh:plate(panel.rect, plate)
      else lod.under(ctx, side.mesh, panel, function() side.mesh:plate(panel.rect, plate) end) end
      if p.rivet_spacing > 0 and riveted(panel) then rivets(ctx, side.mesh, panel.rect, p) end
    end
    lod.rank(ctx, side.mesh, lod.KEEP)
    for _, cell in ipairs(ctx.cells) do
      if cell.pattern then
        side.mesh:plate(cell.rect, { inset = p.plate_inset, depth = p.plate_depth, material = cell.material })
      end
    end
    -- The cells an outline crosses: a plate over the part inside it, no rivets.
    for _, cell in ipairs(ctx.hull_cells or {}) do
      side.mesh:poly_plate(cell.piece, { inset = p.plate_inset, depth = p.plate_depth, material = cell.material })
    end
  end
end

return surface
