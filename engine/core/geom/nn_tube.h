/* nn_tube: the paper's pipes (§3.5) — round tubes lying just above the hull
 * along a polyline, bent with mitred joints, and the short "bolted collars"
 * slid over them to suggest segments bolted together.
 *
 * Both are closed solids (capped at both ends, unlike the other primitives,
 * which stand open on the hull), wound outward, also under a mirroring
 * transform (nn_mesh_face re-winds). Coordinates are node-local: the axis runs
 * through (s, t) points at the constant height h.
 *
 * Vertex layout of one call, from the mesh's vertex count before it: `rings`
 * rings of `segments` vertices each, ring by ring along the path, vertex k of a
 * ring at angle 2 pi k / segments from the left of the direction of travel
 * (the +s x +t side) towards +h; then the centre of the start cap and the
 * centre of the end cap. A tube of p distinct points with j joints (interior
 * points that are not collinear) has j + 2 rings; a collar has 2. Faces: the
 * walls, `segments` quads per stretch between rings, then `segments` triangles
 * per cap, start cap first. */
#ifndef NN_TUBE_H
#define NN_TUBE_H

#include "nn_error.h"
#include "nn_mesh.h"

#define NN_TUBE_SEGMENTS_MIN 3
#define NN_TUBE_SEGMENTS_MAX 64
/* The sharpest turn a joint may make, in degrees: beyond it the mitre ring
 * would stretch more than 1 / cos(85 deg) ~ 11.5 times the radius. */
#define NN_TUBE_MAX_TURN_DEG 170.0

/* A tube of `radius` with `segments` sides whose axis runs through the npts
 * points (pts[2i], pts[2i + 1]) at height `height`. At each interior point the
 * ring lies in the plane bisecting the two directions, stretched by
 * 1 / cos(turn / 2) across the bisector so that both sides keep the radius.
 * Consecutive points closer than 1e-9 radius count as one; interior points
 * where the path does not turn (|sin| < 1e-9) get no ring.
 *
 * Returns 0, or -1 with err set ("tube: ...") and nothing added, when: fewer
 * than 2 distinct points, a non-finite number, radius <= 0, segments outside
 * 3..64, a turn of 170 degrees or more, a stretch too short for the mitres at
 * its two ends (the wall would fold over), a bad material, a vertex beyond
 * float range, out of memory. */
int nn_mesh_tube(nn_mesh *m, const double *pts, int npts, double height, double radius,
                 int segments, int material, nn_error *err);

/* A closed cylinder of `radius` and `length` centred at (s, t, height), its
 * axis along (dir_s, dir_t) (normalised here; must not be zero). Returns 0, or
 * -1 with err set ("collar: ...") and nothing added. */
int nn_mesh_collar(nn_mesh *m, double s, double t, double dir_s, double dir_t, double height,
                   double radius, double length, int segments, int material, nn_error *err);

#endif
