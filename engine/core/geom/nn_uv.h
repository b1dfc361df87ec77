/* nn_uv: texture coordinates of mesh chunks, computed as they are written.
 *
 * Owns: the texel density (NN_UV_UNIT), the maps from a node-local point and a
 * face's projection (nn_uv_proj in nn_mesh.h) to (u, v), and per chunk the
 * table of the distinct (vertex, projection) pairs its faces use, which OBJ vt
 * lines and PLY vertices are written from.
 *
 * A chunk stores no UVs: a vertex's node-local coordinates come back from its
 * world position through the chunk's transform (an orthonormal basis, mirrored
 * or not), so a mirrored chunk gets the UVs of the chunk it mirrors. The maps,
 * with (s, t, h) the local point and the normal's axis first:
 *   +s: ( t, h)   -s: (-t, h)   +t: (-s, h)   -t: (s, h)   +h: (s, t)   -h: (-s, t)
 * each divided by NN_UV_UNIT: seen from outside, u runs right and v up, so a
 * texture is never mirrored, and v follows the height on every wall. */
#ifndef NN_UV_H
#define NN_UV_H

#include <stddef.h>
#include <stdint.h>

#include "nn_mesh.h"

/* World (= node-local) units per UV unit, the same across the whole ship: one
 * grid cell of the default styles (8 units) is one texture repeat. */
#define NN_UV_UNIT 8.0

/* (u, v) of vertex `vertex` of m under projection `proj` (an nn_uv_proj). */
void nn_uv_of(const nn_mesh *m, uint32_t vertex, int proj, float uv[2]);

/* The same in two steps, for a writer that maps one vertex several ways: its
 * node-local (s, t, h), then (u, v) of those under `proj`. */
void nn_uv_local(const nn_mesh *m, uint32_t vertex, double sth[3]);
void nn_uv_map(const double sth[3], int proj, float uv[2]);

typedef struct nn_uv_table {
    uint8_t *used;   /* per vertex: bit p set when a face uses it with projection p */
    uint32_t *first; /* per vertex: the pairs of the vertices before it */
    size_t count;    /* distinct pairs */
} nn_uv_table;

/* Fills t for m. 0, or -1 when out of memory or past 2^32 - 1 pairs. */
int nn_uv_table_build(nn_uv_table *t, const nn_mesh *m);

/* The index in [0, count) of a pair some face uses: pairs are numbered by
 * vertex, then by projection. */
static inline uint32_t nn_uv_table_index(const nn_uv_table *t, uint32_t vertex, int proj)
{
    /* Bits set in 0..63 (6 projections), by nibbles: no popcount instruction
     * is assumed. */
    static const uint8_t ones[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};
    unsigned below = t->used[vertex] & ((1u << proj) - 1u);
    return t->first[vertex] + ones[below & 15] + ones[below >> 4];
}

void nn_uv_table_free(nn_uv_table *t);

#endif
