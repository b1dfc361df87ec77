/* nn_hull_clean: a read hull made fit for regions: vertices welded, faces
 * with no area dropped, faces turned outward, and the mesh's topology.
 *
 * Owns: the weld (a hash grid with cells the size of the tolerance, a
 * millionth of the bounding box's diagonal, so it is linear, not quadratic),
 * the edge adjacency (an edge shared by exactly two faces joins them; one on
 * three or more faces is non-manifold and joins none, tolerated, never
 * refused), connected components, and orientation: a component is made
 * consistent from its first face; a closed one is then turned outward by its
 * signed volume, an open one keeps the winding most of its area had. */
#ifndef NN_HULL_CLEAN_H
#define NN_HULL_CLEAN_H

#include "nn_error.h"
#include "nn_hull_mesh.h"

typedef struct nn_hull_topo {
    int *adj;     /* 3 per triangle: the face across edge k (corner k to k+1), or -1 */
    int *comp;    /* per triangle: its component */
    int ncomp;
    unsigned char *closed; /* per component: 1 when every edge has two faces */
    double lo[3], hi[3];   /* bounding box */
    double diag;           /* its diagonal (> 0) */
    double tol;            /* the weld tolerance */
} nn_hull_topo;

/* Welds, drops degenerate faces, orients, and fills t. 0, or -1 with err set
 * (out of memory, or nothing left: every face had no area). */
int nn_hull_clean(nn_hull_mesh *m, nn_hull_topo *t, nn_error *err);

void nn_hull_topo_free(nn_hull_topo *t);

#endif
