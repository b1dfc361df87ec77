-- kitlib.shapes: raw-geometry helpers shared by the kitbash part scripts
-- (kitbash/src/*.lua). Not a part itself: `nurnie bake` only bakes the .lua
-- files at the top of kitbash/src, and finds this one through `require`
-- (a part script's own folder is on the require path).
--
-- Every solid made here is one convex piece with vertices of its own, like the
-- engine's primitives: each face is wound counter-clockwise seen from outside
-- by construction (it is checked against the piece's centre and flipped if
-- need be), so callers never think about winding. Solids resting on h = 0 are
-- open at the bottom, as the primitives are; raised ones are closed.
--
-- Coordinates are a part's unit footprint: s, t in [0, 1], h >= 0.

local K = {}

local MAT = "kitbash"
local TAU = 2 * math.pi
local EPS = 1e-9

-- ---- the convex solid ------------------------------------------------------

local function newell(ps)
  local nx, ny, nz = 0, 0, 0
  for k = 1, #ps do
    local a, b = ps[k], ps[k % #ps + 1]
    nx = nx + (a[2] - b[2]) * (a[3] + b[3])
    ny = ny + (a[3] - b[3]) * (a[1] + b[1])
    nz = nz + (a[1] - b[1]) * (a[2] + b[2])
  end
  return nx, ny, nz
end

--- A convex solid lofted through `rings`: lists of points {s, t, h}, every
--- ring with the same count (or a single point, for an apex), in the same
--- rotational order. Walls join consecutive rings; the first and last rings
--- are capped, except a first ring lying on h = 0 (the part's flat bottom).
function K.solid(mesh, rings)
  local cs, ct, ch, n = 0, 0, 0, 0
  for _, ring in ipairs(rings) do
    for _, p in ipairs(ring) do cs, ct, ch, n = cs + p[1], ct + p[2], ch + p[3], n + 1 end
  end
  cs, ct, ch = cs / n, ct / n, ch / n
  local ids = {}
  for i, ring in ipairs(rings) do
    ids[i] = {}
    for k, p in ipairs(ring) do ids[i][k] = mesh:vertex(p[1], p[2], p[3]) end
  end
  local function emit(corners) -- list of {ring, k}
    local ps, vs = {}, {}
    for j, c in ipairs(corners) do
      ps[j] = rings[c[1]][c[2]]
      vs[j] = ids[c[1]][c[2]]
    end
    local nx, ny, nz = newell(ps)
    local area = math.sqrt(nx * nx + ny * ny + nz * nz)
    if area < 1e-12 then return end
    local fs, ft, fh = 0, 0, 0
    for _, p in ipairs(ps) do fs, ft, fh = fs + p[1], ft + p[2], fh + p[3] end
    fs, ft, fh = fs / #ps - cs, ft / #ps - ct, fh / #ps - ch
    if nx * fs + ny * ft + nz * fh < 0 then
      local r = {}
      for j = #vs, 1, -1 do r[#r + 1] = vs[j] end
      vs = r
    end
    mesh:face(MAT, table.unpack(vs))
  end
  for i = 1, #rings - 1 do
    local a, b = rings[i], rings[i + 1]
    local m = math.max(#a, #b)
    if m > 1 then
      for k = 1, m do
        local k1 = k % m + 1
        if #a == 1 then emit({ { i + 1, k }, { i + 1, k1 }, { i, 1 } })
        elseif #b == 1 then emit({ { i, k }, { i, k1 }, { i + 1, 1 } })
        else emit({ { i, k }, { i, k1 }, { i + 1, k1 }, { i + 1, k } }) end
      end
    end
  end
  local function cap(i)
    local ring = rings[i]
    local m = #ring
    if m < 3 then return end
    local k = 2
    while k + 2 <= m do
      emit({ { i, 1 }, { i, k }, { i, k + 1 }, { i, k + 2 } })
      k = k + 2
    end
    if k + 1 <= m then emit({ { i, 1 }, { i, k }, { i, k + 1 } }) end
  end
  local grounded = true
  for _, p in ipairs(rings[1]) do if p[3] > EPS then grounded = false end end
  if not grounded then cap(1) end
  cap(#rings)
end

-- ---- rings -------------------------------------------------------------------

--- Plan polygon -> ring at height h.
function K.at(poly, h)
  local ring = {}
  for k, p in ipairs(poly) do ring[k] = { p[1], p[2], h } end
  return ring
end

--- The rectangle r = {u0, v0, u1, v1} as a plan polygon.
function K.rect(r)
  return { { r[1], r[2] }, { r[3], r[2] }, { r[3], r[4] }, { r[1], r[4] } }
end

--- r shrunk by d on every side (d may differ per axis: ds, dt).
function K.inset(r, ds, dt)
  dt = dt or ds
  return { r[1] + ds, r[2] + dt, r[3] - ds, r[4] - dt }
end

--- r with its corners cut by c (an octagon; c = 0 gives the rectangle).
function K.octagon(r, c)
  return {
    { r[1] + c, r[2] }, { r[3] - c, r[2] }, { r[3], r[2] + c }, { r[3], r[4] - c },
    { r[3] - c, r[4] }, { r[1] + c, r[4] }, { r[1], r[4] - c }, { r[1], r[2] + c },
  }
end

--- n points on the ellipse inscribed in r, starting at angle `phase`.
function K.circle(r, n, phase)
  phase = phase or 0
  local cs, ct = 0.5 * (r[1] + r[3]), 0.5 * (r[2] + r[4])
  local rs, rt = 0.5 * (r[3] - r[1]), 0.5 * (r[4] - r[2])
  local poly = {}
  for k = 0, n - 1 do
    local a = phase + TAU * k / n
    poly[k + 1] = { cs + rs * math.cos(a), ct + rt * math.sin(a) }
  end
  return poly
end

--- The square rect of side 2 * radius centred on (s, t).
function K.around(s, t, rs, rt)
  rt = rt or rs
  return { s - rs, t - rt, s + rs, t + rt }
end

-- ---- vertical solids -------------------------------------------------------

--- A prism on the plan polygon from h0 to h1.
function K.prism(mesh, poly, h0, h1)
  K.solid(mesh, { K.at(poly, h0), K.at(poly, h1) })
end

--- A box on r with its top edges bevelled by b (a flat top of inset(r, b)).
function K.bevel_box(mesh, r, h, b, base)
  base = base or 0
  K.solid(mesh, {
    K.at(K.rect(r), base), K.at(K.rect(r), base + h - b), K.at(K.rect(K.inset(r, b)), base + h),
  })
end

--- An octagonal prism on r (corners cut by c) with its top edges bevelled by b.
function K.oct_box(mesh, r, h, c, b, base)
  base = base or 0
  if b and b > 0 then
    K.solid(mesh, {
      K.at(K.octagon(r, c), base), K.at(K.octagon(r, c), base + h - b),
      K.at(K.octagon(K.inset(r, b), math.max(0, c - 0.4 * b)), base + h),
    })
  else
    K.prism(mesh, K.octagon(r, c), base, base + h)
  end
end

--- A frustum from the ellipse in r0 at h0 to the ellipse in r1 at h1.
function K.frustum(mesh, r0, h0, r1, h1, n)
  K.solid(mesh, { K.at(K.circle(r0, n), h0), K.at(K.circle(r1, n), h1) })
end

--- A dome (half ellipsoid) on the ellipse in r, from base up by height.
function K.dome(mesh, r, base, height, n, steps)
  steps = steps or 4
  local rings = {}
  local cs, ct = 0.5 * (r[1] + r[3]), 0.5 * (r[2] + r[4])
  local rs, rt = 0.5 * (r[3] - r[1]), 0.5 * (r[4] - r[2])
  for k = 0, steps - 1 do
    local a = (math.pi / 2) * k / steps
    local f = math.cos(a)
    rings[#rings + 1] = K.at(K.circle({ cs - rs * f, ct - rt * f, cs + rs * f, ct + rt * f }, n), base + height * math.sin(a))
  end
  rings[#rings + 1] = { { cs, ct, base + height } }
  K.solid(mesh, rings)
end

--- A segmented ring (an annulus standing from h0 to h1) as n convex pieces:
--- rims, collars and duct walls with a real hole in the middle.
function K.annulus(mesh, cs, ct, r_out, r_in, h0, h1, n, gap)
  gap = gap or 0
  for k = 0, n - 1 do
    local a0, a1 = TAU * (k + gap) / n, TAU * (k + 1 - gap) / n
    local poly = {
      { cs + r_in * math.cos(a0), ct + r_in * math.sin(a0) },
      { cs + r_out * math.cos(a0), ct + r_out * math.sin(a0) },
      { cs + r_out * math.cos(a1), ct + r_out * math.sin(a1) },
      { cs + r_in * math.cos(a1), ct + r_in * math.sin(a1) },
    }
    K.prism(mesh, poly, h0, h1)
  end
end

--- An ellipsoid inscribed in r in plan, centred at height hc, vertical radius rh.
function K.sphere(mesh, r, hc, rh, n, steps)
  steps = steps or 4
  local cs, ct = 0.5 * (r[1] + r[3]), 0.5 * (r[2] + r[4])
  local rs, rt = 0.5 * (r[3] - r[1]), 0.5 * (r[4] - r[2])
  local rings = { { { cs, ct, hc - rh } } }
  for k = 1, 2 * steps - 1 do
    local a = -math.pi / 2 + math.pi * k / (2 * steps)
    local f = math.cos(a)
    rings[#rings + 1] = K.at(K.circle({ cs - rs * f, ct - rt * f, cs + rs * f, ct + rt * f }, n), hc + rh * math.sin(a))
  end
  rings[#rings + 1] = { { cs, ct, hc + rh } }
  K.solid(mesh, rings)
end

--- A rectangular frame (four boxes) between rects outer and inner, h0 to h1.
function K.frame(mesh, o, i, h0, h1)
  K.box(mesh, o[1], o[2], o[3], i[2], h0, h1)
  K.box(mesh, o[1], i[4], o[3], o[4], h0, h1)
  K.box(mesh, o[1], i[2], i[1], i[4], h0, h1)
  K.box(mesh, i[3], i[2], o[3], i[4], h0, h1)
end

-- ---- horizontal solids -----------------------------------------------------

-- Maps (along, across, h) to (s, t, h) for an axis "s" or "t".
local function orient(axis, a, c, h)
  if axis == "s" then return { a, c, h } end
  return { c, a, h }
end

--- A horizontal cylinder along `axis` ("s" or "t") from a0 to a1, its axis at
--- (across = c, h = hc), radius r (rh for the vertical radius if elliptic).
function K.hcyl(mesh, axis, a0, a1, c, hc, r, n, rh)
  rh = rh or r
  local rings = { {}, {} }
  for k = 0, n - 1 do
    local ang = -0.5 * math.pi + TAU * k / n
    local x, y = c + r * math.cos(ang), hc + rh * math.sin(ang)
    rings[1][k + 1] = orient(axis, a0, x, y)
    rings[2][k + 1] = orient(axis, a1, x, y)
  end
  K.solid(mesh, rings)
end

--- A horizontal frustum along `axis`: radius r0 at a0, r1 at a1.
function K.hfrustum(mesh, axis, a0, r0, a1, r1, c, hc, n)
  local rings = { {}, {} }
  for k = 0, n - 1 do
    local ang = -0.5 * math.pi + TAU * k / n
    rings[1][k + 1] = orient(axis, a0, c + r0 * math.cos(ang), hc + r0 * math.sin(ang))
    rings[2][k + 1] = orient(axis, a1, c + r1 * math.cos(ang), hc + r1 * math.sin(ang))
  end
  K.solid(mesh, rings)
end

--- A horizontal capsule tank along `axis` from a0 to a1 (dome ends of depth
--- `dome` included), axis at (c, hc), radius r.
function K.capsule(mesh, axis, a0, a1, c, hc, r, n, dome, steps)
  steps = steps or 4
  local rings = { { orient(axis, a0, c, hc) } }
  local function ring(a, rad)
    local out = {}
    for k = 0, n - 1 do
      local ang = -0.5 * math.pi + TAU * k / n
      out[k + 1] = orient(axis, a, c + rad * math.cos(ang), hc + rad * math.sin(ang))
    end
    rings[#rings + 1] = out
  end
  for k = 1, steps do
    local q = (math.pi / 2) * k / steps
    ring(a0 + dome * (1 - math.cos(q)), r * math.sin(q))
  end
  for k = steps, 1, -1 do
    local q = (math.pi / 2) * k / steps
    ring(a1 - dome * (1 - math.cos(q)), r * math.sin(q))
  end
  rings[#rings + 1] = { orient(axis, a1, c, hc) }
  K.solid(mesh, rings)
end

--- A convex profile {{across, h}, ...} extruded along `axis` from a0 to a1.
function K.extrude(mesh, axis, a0, a1, profile)
  local rings = { {}, {} }
  for k, p in ipairs(profile) do
    rings[1][k] = orient(axis, a0, p[1], p[2])
    rings[2][k] = orient(axis, a1, p[1], p[2])
  end
  K.solid(mesh, rings)
end

--- A flat blade: a slab of length r0..r1 from (cs, ct) at angle `ang`, width w,
--- pitched so its surface rises by `pitch` across its width, centred at height
--- hm, thickness th. For fan rotors.
function K.blade(mesh, cs, ct, ang, r0, r1, w, hm, pitch, th)
  local ca, sa = math.cos(ang), math.sin(ang)
  local ps = {}
  for _, q in ipairs({ { r0, -1 }, { r1, -1 }, { r1, 1 }, { r0, 1 } }) do
    local along, side = q[1], q[2] * 0.5 * w
    ps[#ps + 1] = { cs + along * ca - side * sa, ct + along * sa + side * ca, hm + q[2] * 0.5 * pitch }
  end
  local bot, top = {}, {}
  for k, p in ipairs(ps) do
    bot[k] = { p[1], p[2], p[3] - 0.5 * th }
    top[k] = { p[1], p[2], p[3] + 0.5 * th }
  end
  K.solid(mesh, { bot, top })
end

-- ---- small hardware -------------------------------------------------------

--- A hex bolt head of across-size d at (s, t), from base up by h.
function K.bolt(mesh, s, t, d, base, h)
  mesh:cylinder(K.around(s, t, 0.5 * d), h, { base = base, segments = 6 })
end

--- count bolts evenly from (s0, t0) to (s1, t1), ends included.
function K.bolt_row(mesh, s0, t0, s1, t1, count, d, base, h)
  for k = 0, count - 1 do
    local f = count == 1 and 0.5 or k / (count - 1)
    K.bolt(mesh, s0 + (s1 - s0) * f, t0 + (t1 - t0) * f, d, base, h)
  end
end

--- count bolts on a circle of radius R around (cs, ct).
function K.bolt_ring(mesh, cs, ct, R, count, d, base, h, phase)
  phase = phase or 0
  for k = 0, count - 1 do
    local a = phase + TAU * k / count
    K.bolt(mesh, cs + R * math.cos(a), ct + R * math.sin(a), d, base, h)
  end
end

--- A box from h0 to h1 on {s0, t0, s1, t1} (mesh:cuboid, spelled by corners).
function K.box(mesh, s0, t0, s1, t1, h0, h1)
  mesh:cuboid({ s0, t0, s1, t1 }, h1 - h0, { base = h0 })
end

return K
