/* nn_tris: triangles read back from a mesh file nurnie wrote (glb, ply), or
 * gathered from a run's chunks as they are written, for a preview render.
 *
 * Owns: the triangle list (positions, indices, a material per triangle and a
 * colour per material, as the renderer takes them), the solids kept as
 * placements of unit shapes instead of as their triangles (a ship's boxes and
 * parts are millions of copies of a few dozen shapes: the renderer instances
 * them), their growth as chunks are gathered (nn_tris_acc), and read-only
 * mapping of the file they come from. The readers take what nurnie writes and
 * refuse the rest with a one-line message naming the file; no input crashes
 * them. */
#ifndef NN_TRIS_H
#define NN_TRIS_H

#include <stddef.h>
#include <stdint.h>

#include "nn_error.h"

/* A unit shape's own triangles, in its unit cube. */
typedef struct nn_tris_shape {
    float *pos;    /* xyz per vertex */
    uint32_t *tri; /* 3 per triangle */
    uint32_t nverts, ntris;
} nn_tris_shape;

/* One solid: shape `shape` mapped by the affine xf (p -> A p + b, A's columns
 * xf[0..2], xf[3..5], xf[6..8], b xf[9..11]: Embree's column-major 3x4), all
 * of it in material `mat`. 56 bytes, whatever the shape's size. */
typedef struct nn_tris_place {
    float xf[12];
    uint32_t shape;
    uint16_t mat;
} nn_tris_place;

typedef struct nn_tris {
    float *pos;       /* xyz per vertex */
    size_t nverts;
    uint32_t *tri;    /* 3 per triangle */
    uint16_t *mat;    /* per triangle, < nmaterials */
    size_t ntris;
    float (*rgb)[3];  /* per material, display values (like an MTL's Kd) */
    int nmaterials;
    nn_tris_shape *shapes; /* NULL with nshapes 0 when every solid is triangles */
    int nshapes;
    nn_tris_place *places; /* each shape < nshapes, mat < nmaterials */
    size_t nplaces;
} nn_tris;

/* Room for `nverts` vertices and `ntris` triangles and `nmaterials` colours
 * (counts set), and no shapes; the arrays are left to fill. 0, or -1 when out
 * of memory. nn_tris_free frees the shapes and placements too. */
int nn_tris_alloc(nn_tris *t, size_t nverts, size_t ntris, int nmaterials);
void nn_tris_free(nn_tris *t);

/* The whole file mapped read-only; NULL with err "<path>: <why>" (also for an
 * empty file). Unmap with nn_tris_unmap. */
const unsigned char *nn_tris_map(const char *path, size_t *len, nn_error *err);
void nn_tris_unmap(const unsigned char *p, size_t len);

/* What tells shapes apart, for whoever adds them: a pointer and a number. */
typedef struct nn_tris_key {
    const void *ptr;
    uint64_t n;
} nn_tris_key;

/* A triangle list growing as chunks arrive, its materials kept by name, its
 * shapes by a key of the caller's. What a preview needs only: 12 bytes a
 * vertex, 14 a triangle, 56 a placement. */
typedef struct nn_tris_acc {
    nn_tris t;
    size_t cap_verts, cap_tris, cap_places;
    char **names; /* per material of t */
    int cap_materials;
    nn_tris_key *keys; /* per shape of t */
    int cap_shapes;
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
/* The number of the shape of key `key`, or -1 when there is none yet. */
int nn_tris_acc_find_shape(const nn_tris_acc *a, nn_tris_key key);
/* Adds a shape of key `key`, taking over sh's arrays (malloc'ed) whatever
 * happens. Its number, or -1 when out of memory. */
int nn_tris_acc_add_shape(nn_tris_acc *a, nn_tris_key key, nn_tris_shape *sh);
/* Room for one more placement to fill; NULL when out of memory. */
nn_tris_place *nn_tris_acc_place(nn_tris_acc *a);
void nn_tris_acc_free(nn_tris_acc *a);

#endif
