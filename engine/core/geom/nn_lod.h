/* nn_lod: levels of detail of a mesh chunk — which faces each level keeps.
 *
 * Owns: the rank of every face (runs of faces added under one rank, so that
 * tagging costs a few bytes a shape, not one a face), the chunk's cut per
 * level, the triangles per rank and per level, and a level's view (a compact
 * copy of the chunk holding the faces that level keeps, with the solids whose
 * faces it keeps). What rank a shape gets and where each level cuts are the
 * scripts' decisions (scripts/nurnie/lod.lua); this module only counts and
 * filters.
 *
 * A face's rank is 0 .. NN_LOD_ONLY_LAST: the higher, the longer it stays.
 * Level 0 keeps every face but those of rank NN_LOD_ONLY_LAST; level k keeps
 * the faces of rank cut[k] and above (still not NN_LOD_ONLY_LAST), or, when
 * cut[k] is NN_LOD_ONLY_LAST, those faces alone (the hull plates merged into
 * one per node, which stand for the whole node at its coarsest). A face of
 * rank NN_LOD_STANDIN + r stands in for shapes of rank r that leave a hole
 * when they go (a plate under a box that stands on the hull in its place):
 * it is in the levels that drop rank r but keep the plates. A chunk without
 * ranks (m->lod NULL) keeps every face at every level. */
#ifndef NN_LOD_H
#define NN_LOD_H

#include <stddef.h>
#include <stdint.h>

#include "nn_mesh.h"

#define NN_LOD_MAX 8          /* coarser levels at most: --lod's range */
#define NN_LOD_RANKS 256
#define NN_LOD_ONLY_LAST 255  /* faces of the coarsest level alone */
#define NN_LOD_KEEP 254       /* the hull plates: every level but the merged one */
#define NN_LOD_STANDIN 256    /* + r: in place of rank r where it is dropped */
#define NN_LOD_ALL_RANKS 512  /* ranks and stand-ins */

typedef struct nn_lod_run {
    size_t first; /* the run's first face; it lasts until the next run's */
    uint16_t rank;
} nn_lod_run;

typedef struct nn_lod {
    nn_lod_run *runs;
    size_t nruns, cap;
    uint16_t rank;                  /* of the faces added from now on */
    int levels;                     /* coarser levels cut (0: none yet) */
    uint8_t cut[NN_LOD_MAX + 1];    /* cut[0] is 0 */
} nn_lod;

/* The faces added to m from now on have this rank (0 .. NN_LOD_ALL_RANKS - 1).
 * 0, or -1 when out of memory or out of range. */
int nn_lod_set_rank(nn_mesh *m, int rank);

/* Triangles of m per rank, stand-ins after, into tris[NN_LOD_ALL_RANKS]. */
void nn_lod_histogram(const nn_mesh *m, uint64_t tris[NN_LOD_ALL_RANKS]);

/* The cut of levels 1 .. n (cut[0] .. cut[n-1]); levels above n are level
 * n's. 0, or -1 (n out of 1..NN_LOD_MAX, a cut not in 0..255, or one below
 * the level before's: a coarser level keeps less). */
int nn_lod_set_cuts(nn_mesh *m, const int *cut, int n);

/* 1 when level k of m keeps the faces of this rank. */
int nn_lod_keeps(const nn_mesh *m, int k, unsigned rank);

/* Triangles of m at level k. */
uint64_t nn_lod_triangles(const nn_mesh *m, int k);

/* Faces, triangles and vertices (those its faces use) of m at level k, as
 * its view has them. 0, or -1 when out of memory. */
int nn_lod_count(const nn_mesh *m, int k, uint64_t *faces, uint64_t *tris, uint64_t *verts);

/* A compact copy of m with the faces of level k, named `name` (NULL: m's);
 * NULL when out of memory. */
nn_mesh *nn_lod_view(const nn_mesh *m, int k, const char *name);

void nn_lod_free(nn_lod *l);

#endif
