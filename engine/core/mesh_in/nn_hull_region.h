/* nn_hull_region: a cleaned hull cut into planar regions.
 *
 * Owns: the flood fill over the edge adjacency that grows a region from its
 * lowest-numbered face while the next face's normal is within `angle` of the
 * seed's and its corners are within a tolerance of the seed's plane (a
 * hundred-thousandth of the bounding box's diagonal, and for an angle above
 * 1 degree a twentieth of it times the growth of the angle's sine); each region's plane, area and
 * faces. Regions are numbered in the order of their seeds, so the result
 * depends on the mesh alone. */
#ifndef NN_HULL_REGION_H
#define NN_HULL_REGION_H

#include "nn_error.h"
#include "nn_hull_clean.h"
#include "nn_hull_mesh.h"

typedef struct nn_hull_region {
    double n[3];  /* unit normal, outward */
    double d;     /* the plane n . p = d */
    double area;
    double c[3];  /* area-weighted centroid */
    int comp;     /* its component */
    int first, count; /* its faces: nn_hull_regions.tris[first .. first + count) */
} nn_hull_region;

typedef struct nn_hull_regions {
    nn_hull_region *r;
    int n;
    int *of;   /* per triangle: its region */
    int *tris; /* triangles, grouped by region, in face order within each */
} nn_hull_regions;

/* angle in degrees (> 0). 0, or -1 with err set (out of memory). */
int nn_hull_regions_find(const nn_hull_mesh *m, const nn_hull_topo *t, double angle, nn_hull_regions *out, nn_error *err);
void nn_hull_regions_free(nn_hull_regions *g);

/* The unit normal and twice the area of triangle i. */
double nn_hull_tri_normal(const nn_hull_mesh *m, int i, double *n);

#endif
