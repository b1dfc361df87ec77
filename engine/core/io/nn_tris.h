/* nn_tris: triangles read back from a mesh file nurnie wrote (glb, ply), for
 * a preview render.
 *
 * Owns: the triangle list (positions, indices, a material per triangle and a
 * colour per material, as nn_render_mesh takes them) and read-only mapping of
 * the file it comes from. The readers take what nurnie writes and refuse the
 * rest with a one-line message naming the file; no input crashes them. */
#ifndef NN_TRIS_H
#define NN_TRIS_H

#include <stddef.h>
#include <stdint.h>

#include "nn_error.h"

typedef struct nn_tris {
    float *pos;       /* xyz per vertex */
    size_t nverts;
    uint32_t *tri;    /* 3 per triangle */
    uint16_t *mat;    /* per triangle, < nmaterials */
    size_t ntris;
    float (*rgb)[3];  /* per material, display values (like an MTL's Kd) */
    int nmaterials;
} nn_tris;

/* Room for `nverts` vertices and `ntris` triangles and `nmaterials` colours
 * (counts set); the arrays are left to fill. 0, or -1 when out of memory. */
int nn_tris_alloc(nn_tris *t, size_t nverts, size_t ntris, int nmaterials);
void nn_tris_free(nn_tris *t);

/* The whole file mapped read-only; NULL with err "<path>: <why>" (also for an
 * empty file). Unmap with nn_tris_unmap. */
const unsigned char *nn_tris_map(const char *path, size_t *len, nn_error *err);
void nn_tris_unmap(const unsigned char *p, size_t len);

#endif
