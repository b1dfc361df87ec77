/* nn_hull_sym: the mirror plane of a hull, found from its regions.
 *
 * Owns: for each of the planes x, y, z through the bounding box's centre,
 * matching every region with the region at its mirror image (centroid within
 * a tolerance scaled to the mesh, mirrored normal, same area within 1%); a
 * plane is accepted when the matched regions are at least 95% of the area,
 * and `auto` takes the accepted plane with the most (x first on a tie). */
#ifndef NN_HULL_SYM_H
#define NN_HULL_SYM_H

#include "nn_hull_region.h"

/* The matched fraction of the area for plane `axis` (0..2) = at; mate[i] is
 * region i's mirror image (i itself for one the plane cuts into mirror
 * halves), or -1. -1 on out of memory. */
double nn_hull_sym_match(const nn_hull_regions *g, const nn_hull_topo *t, int axis, double at, int *mate);

/* The plane for `want` (enum nn_hull_symmetry): *axis -1 for none. mate is
 * filled for the plane chosen. 0, or -1 out of memory. */
int nn_hull_sym_choose(const nn_hull_regions *g, const nn_hull_topo *t, int want, int *axis, double *at, int *mate);

#endif
