/* nn_tris: triangles read back from a mesh file nurnie wrote (glb, ply), or
 * gathered from a run's chunks as they are written, for a preview render.
 *
 * Owns: the triangle list (positions, indices, a material per triangle and a
 * colour per material, as nn_render_mesh takes them), its growth as chunks are
 * gathered (nn_tris_acc), and read-only mapping of the file it comes from. The readers take what nurnie writes and refuse the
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

/* A triangle list growing as chunks arrive, its materials kept by name. What
 * a preview needs only: 12 bytes a vertex, 14 a triangle. */
typedef struct nn_tris_acc {
    nn_tris t;
    size_t cap_verts, cap_tris;
    char **names; /* per material of t */
    int cap_materials;
} nn_tris_acc;

/* Room for n more vertices (xyz each) to fill, the first of them numbered
 * *first; NULL when out of memory or past 2^32 vertices. */
float *nn_tris_acc_verts(nn_tris_acc *a, size_t n, uint32_t *first);
/* Room for n more triangles (3 indices each) to fill, and *mat for their
 * materials; NULL when out of memory or past 2^32 triangles. */
uint32_t *nn_tris_acc_tris(nn_tris_acc *a, size_t n, uint16_t **mat);
/* The number of the material `name`, added with colour rgb when first seen;
 * -1 when out of memory or past 65535 materials. */
int nn_tris_acc_material(nn_tris_acc *a, const char *name, const float rgb[3]);
void nn_tris_acc_free(nn_tris_acc *a);

#endif
