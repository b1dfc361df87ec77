/* nn_hull_overlap: parts of a hull that overlap (boxes joined into one
 * object without booleans, an engine pod sunk into the hull): no detail
 * inside another closed part.
 *
 * Owns: the closed components' bounding boxes and faces (and a grid of the
 * boxes, so that a region meets only the parts near it), and cutting a
 * region's outline by every other closed component's cross-section in the
 * region's plane: that component's triangles sliced by the plane, the
 * segments chained into loops (each segment runs with the solid on its left,
 * so the loops are counter-clockwise seen from outside), and nn_clip's
 * difference. Where two parts have coplanar faces, the lower-numbered
 * component keeps its face: a higher-numbered one is sliced just below the
 * plane (inside it) and a lower-numbered one just above. Other parts that
 * bulge over a region in the slab above it leave that stretch bare (plain
 * surface); the region's own part is left to the seams. */
#ifndef NN_HULL_OVERLAP_H
#define NN_HULL_OVERLAP_H

#include "nn_clip.h"
#include "nn_hull_outline.h"

typedef struct nn_hull_parts nn_hull_parts;

/* NULL on out of memory. */
nn_hull_parts *nn_hull_parts_new(const nn_hull_mesh *m, const nn_hull_topo *t);
void nn_hull_parts_free(nn_hull_parts *p);

/* The slab above a region that detail may grow into: parts are sliced at
 * these heights too, and where one bulges out over the region (a pod half
 * sunk in the deck is wider above it than where it meets it), the region
 * gets plates only. */
#define NN_HULL_SLAB_CUTS 5
#define NN_HULL_SLAB {0.25, 0.5, 1.0, 2.0, 4.0}

/* poly (region ri's outline in rect's (s, t)) less the cross-sections of the
 * other closed parts. With quiet non-NULL, the part of what is left that lies
 * under the cross-sections in the slab above is moved from poly to quiet.
 * *cut is set to 1 when anything was taken away. 0, or -1 out of memory. */
int nn_hull_overlap_cut(nn_hull_parts *p, const nn_hull_regions *g, int ri, const nn_hull_rect *rect, nn_poly *poly,
                        nn_poly *quiet, int *cut);

#endif
