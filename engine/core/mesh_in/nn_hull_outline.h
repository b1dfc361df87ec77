/* nn_hull_outline: a planar region's boundary as a node: its loops, the
 * rectangle it is laid out in, and its outline with holes.
 *
 * Owns: chaining the region's boundary edges into loops (at a vertex where
 * the region touches itself, the loop takes the first edge clockwise from
 * where it came, which keeps every loop simple); the rectangle: of least area
 * round the outer loop's convex hull (rotating calipers), so a cell follows
 * the hull's own lines, or with u along a given direction (the axis of a
 * mirror plane that cuts the region); and the check that an outline is what
 * a version-2 frame accepts (docs/frames.md), so that nothing written is
 * refused on load. The loops keep every welded point, so that two regions'
 * outlines meet at the same points along the edge they share. */
#ifndef NN_HULL_OUTLINE_H
#define NN_HULL_OUTLINE_H

#include "nn_clip.h"
#include "nn_hull_region.h"

#define NN_HULL_OUTLINE_MAX 16384

typedef struct nn_hull_loops {
    int *v;     /* vertex indices, loop after loop */
    int *end;   /* per loop: one past its last vertex */
    int n, nv;
} nn_hull_loops;

typedef struct nn_hull_rect {
    double o[3], u[3], v[3]; /* a corner and the unit edges; u x v is the region's normal */
    double size[2];
} nn_hull_rect;

/* The boundary loops of region `ri`. 0, or -1 out of memory. */
int nn_hull_loops_find(const nn_hull_mesh *m, const nn_hull_topo *t, const nn_hull_regions *g, int ri, nn_hull_loops *out);
void nn_hull_loops_free(nn_hull_loops *l);

/* A frame (e0, e1) of the plane with normal n, e0 x e1 = n. */
void nn_hull_plane_basis(const double *n, double *e0, double *e1);

/* The rectangle round region ri's loops. want_u: NULL for the one of least
 * area, else a direction in the plane that u (or v) must follow. */
void nn_hull_rect_find(const nn_hull_mesh *m, const nn_hull_region *r, const nn_hull_loops *l, const double *want_u,
                       nn_hull_rect *out);

/* The rectangle with the given unit edges u, v (u x v the region's
 * normal) round the loops: its corner and size. A mirror pair's second
 * region is fitted with the first one's edges mirrored. */
void nn_hull_rect_fit(const nn_hull_mesh *m, const nn_hull_region *r, const nn_hull_loops *l, const double *u, const double *v,
                      nn_hull_rect *out);

/* The loops in the rectangle's (s, t), clamped into [0, size]: the outer
 * loops counter-clockwise, holes clockwise. 0, or -1 out of memory. */
int nn_hull_loops_poly(const nn_hull_mesh *m, const nn_hull_loops *l, const nn_hull_rect *b, nn_poly *out);

/* Ear clipping of the counter-clockwise simple polygon xy (n points, at
 * most NN_HULL_EAR2D_MAX): n - 2 triangles of point indices into tri (3 each,
 * counter-clockwise). -1 when n is out of range or out of memory. */
#define NN_HULL_EAR2D_MAX 1024
int nn_hull_ear_clip(const double *xy, int n, int *tri);

/* 1 when p is one counter-clockwise outer ring followed by holes strictly
 * inside it, nothing crossing or touching, at most NN_HULL_OUTLINE_MAX
 * points, so a frame loads it; else 0. */
int nn_hull_poly_ok(const nn_poly *p);

#endif
