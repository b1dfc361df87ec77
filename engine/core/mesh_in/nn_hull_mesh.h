/* nn_hull_mesh: the one indexed triangle mesh every hull reader fills.
 *
 * Owns: positions as doubles, triangles as vertex indices, the hard limits on
 * both (messages name the file), polygons triangulated as they are added (ear
 * clipping in the polygon's own plane, a fan for very large ones), and the
 * checks a reader's result must pass: finite coordinates, indices in range, at
 * least one face. */
#ifndef NN_HULL_MESH_H
#define NN_HULL_MESH_H

#include <stddef.h>

#include "nn_error.h"

#define NN_HULL_MAX_VERTS (1 << 24)
#define NN_HULL_MAX_TRIS (1 << 24)
/* Polygons with more corners than this are fanned, not ear-clipped (which is
 * quadratic). */
#define NN_HULL_EAR_MAX 256

typedef struct nn_hull_mesh {
    const char *path; /* for messages; not owned */
    double *pos;      /* x, y, z per vertex */
    int nverts, cap_verts;
    int *tri;         /* three vertex indices per triangle, counter-clockwise outside */
    int ntris, cap_tris;
} nn_hull_mesh;

void nn_hull_mesh_free(nn_hull_mesh *m);

/* Appends a vertex. 0, or -1 with err set (not finite, too many). */
int nn_hull_mesh_vert(nn_hull_mesh *m, double x, double y, double z, nn_error *err);

/* Appends a polygon of n >= 3 corners (indices not yet checked: a reader may
 * name vertices it has not read yet), triangulated. Fewer than 3 corners is
 * refused. 0, or -1 with err set. */
int nn_hull_mesh_face(nn_hull_mesh *m, const int *idx, int n, nn_error *err);

/* The checks every reader ends with: at least one face, every index in range,
 * every coordinate finite. 0, or -1 with err set. */
int nn_hull_mesh_check(const nn_hull_mesh *m, nn_error *err);

/* Multiplies every coordinate by s (then checks them finite). */
int nn_hull_mesh_scale(nn_hull_mesh *m, double s, nn_error *err);

#endif
