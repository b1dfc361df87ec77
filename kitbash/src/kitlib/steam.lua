-- kitlib.steam: the hardware of the steampunk parts (kitbash/src/steampunk_*.lua)
-- built on kitlib.shapes: upright wheels and rings, handwheels, flanges, banded
-- drums and rivet rows. Not a part itself.
local K = require "kitlib.shapes"

local S = {}

local TAU = 2 * math.pi

--- A ring standing upright in the s-h plane (its axis along t): centre
--- (cs, hc), radii r_out > r_in, from t0 to t1, as n convex pieces.
function S.upright_ring(mesh, cs, hc, r_out, r_in, t0, t1, n)
  for k = 0, n - 1 do
    local a0, a1 = TAU * k / n, TAU * (k + 1) / n
    K.extrude(mesh, "t", t0, t1, {
      { cs + r_in * math.cos(a0), hc + r_in * math.sin(a0) },
      { cs + r_out * math.cos(a0), hc + r_out * math.sin(a0) },
      { cs + r_out * math.cos(a1), hc + r_out * math.sin(a1) },
      { cs + r_in * math.cos(a1), hc + r_in * math.sin(a1) },
    })
  end
end

--- count spokes in the s-h plane from radius r0 to r1 around (cs, hc), width w.
function S.upright_spokes(mesh, cs, hc, r0, r1, w, t0, t1, count, phase)
  phase = phase or 0
  for k = 0, count - 1 do
    local a = phase + TAU * k / count
    local ca, sa = math.cos(a), math.sin(a)
    local ps, ph = -sa * 0.5 * w, ca * 0.5 * w -- half the width, across the spoke
    K.extrude(mesh, "t", t0, t1, {
      { cs + r0 * ca - ps, hc + r0 * sa - ph }, { cs + r1 * ca - ps, hc + r1 * sa - ph },
      { cs + r1 * ca + ps, hc + r1 * sa + ph }, { cs + r0 * ca + ps, hc + r0 * sa + ph },
    })
  end
end

--- A handwheel lying level at height h on a stem at (cs, ct): rim, spokes, hub.
function S.handwheel(mesh, cs, ct, r, h, base)
  mesh:cylinder(K.around(cs, ct, 0.18 * r), h - base + 0.02, { base = base, segments = 8 })
  K.annulus(mesh, cs, ct, r, 0.8 * r, h, h + 0.22 * r, 14)
  local w = 0.09 * r
  K.box(mesh, cs - 0.85 * r, ct - w, cs + 0.85 * r, ct + w, h + 0.04 * r, h + 0.16 * r)
  K.box(mesh, cs - w, ct - 0.85 * r, cs + w, ct + 0.85 * r, h + 0.05 * r, h + 0.15 * r)
end

--- A flange on a horizontal pipe along `axis`: a short wider disc at a, with
--- a ring of bolt heads standing proud of it.
function S.flange(mesh, axis, a, c, hc, r, n)
  K.hcyl(mesh, axis, a - 0.02, a + 0.02, c, hc, 1.5 * r, n or 16)
  for k = 0, 5 do
    local ang = TAU * k / 6 + TAU / 12
    local x, y = c + 1.25 * r * math.cos(ang), hc + 1.25 * r * math.sin(ang)
    K.hcyl(mesh, axis, a - 0.03, a + 0.03, x, y, 0.12 * r, 6)
  end
end

--- A horizontal drum along `axis` from a0 to a1 with n raised bands.
function S.banded_drum(mesh, axis, a0, a1, c, hc, r, bands, n)
  K.hcyl(mesh, axis, a0, a1, c, hc, r, n)
  for k = 1, bands do
    local a = a0 + (a1 - a0) * k / (bands + 1)
    K.hcyl(mesh, axis, a - 0.015, a + 0.015, c, hc, r * 1.06, n)
  end
end

--- A row of rivet heads along a line on a level face at height h.
function S.rivets(mesh, s0, t0, s1, t1, count, h, d)
  d = d or 0.025
  for k = 0, count - 1 do
    local f = count == 1 and 0.5 or k / (count - 1)
    mesh:cylinder(K.around(s0 + (s1 - s0) * f, t0 + (t1 - t0) * f, 0.5 * d), 0.5 * d, { base = h, segments = 6 })
  end
end

--- A round gauge lying face up at (cs, ct), radius r, its face at height h:
--- a bezel ring, the dial and a needle.
function S.gauge(mesh, cs, ct, r, h, ang)
  mesh:cylinder(K.around(cs, ct, r), 0.25 * r, { base = h - 0.25 * r, segments = 16 })
  K.annulus(mesh, cs, ct, r * 1.08, r * 0.86, h, h + 0.18 * r, 16)
  local ca, sa = math.cos(ang), math.sin(ang)
  local w = 0.06 * r
  K.solid(mesh, {
    K.at({ { cs - sa * w, ct + ca * w }, { cs + ca * 0.75 * r, ct + sa * 0.75 * r }, { cs + sa * w, ct - ca * w } }, h),
    K.at({ { cs - sa * w, ct + ca * w }, { cs + ca * 0.75 * r, ct + sa * 0.75 * r }, { cs + sa * w, ct - ca * w } }, h + 0.05 * r),
  })
  K.bolt(mesh, cs, ct, 0.14 * r, h, 0.08 * r)
end

return S
