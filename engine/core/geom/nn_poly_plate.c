/* nn_poly_plate: a flat plate over a polygon piece (nn_poly_plate.h). */
#include "nn_poly_plate.h"

#include <math.h>
#include <stdlib.h>

#include "nn_triangulate.h"

/* Every group of p (an outer ring and its holes) triangulated at height h. */
static int flat(nn_mesh *m, const nn_poly *p, double h, int material)
{
    for (int g = 0; g < p->nrings;) {
        int end = nn_poly_group_end(p, g);
        unsigned *tri = NULL;
        size_t n = 0;
        if (nn_poly_ring_area(p, g) <= 0) { /* a stray hole: nothing to fill */
            g = end;
            continue;
        }
        if (nn_triangulate(p, g, end, &tri, &n)) return -1;
        size_t first = nn_poly_ring_start(p, g), last = nn_poly_ring_start(p, end - 1) + nn_poly_ring_count(p, end - 1);
        long base = (long)m->nverts;
        int rc = 0;
        for (size_t i = first; !rc && i < last; i++)
            rc = nn_mesh_vertex(m, p->xy[2 * i], p->xy[2 * i + 1], h) < 0;
        for (size_t k = 0; !rc && k < n; k++) {
            long idx[3];
            for (int c = 0; c < 3; c++) idx[c] = base + (long)(tri[3 * k + c] - first);
            rc = nn_mesh_face_uv(m, material, 3, idx, NN_UV_POS_H);
        }
        free(tri);
        if (rc) return -1;
        g = end;
    }
    return 0;
}

/* A wall under each edge of the top, from height 0 to h; the filled side of
 * an edge is on its left, so the wall faces right. */
static int walls(nn_mesh *m, const nn_poly *top, double h, int material)
{
    for (int r = 0; r < top->nrings; r++) {
        size_t a = nn_poly_ring_start(top, r), c = nn_poly_ring_count(top, r);
        for (size_t k = 0; k < c; k++) {
            const double *p = top->xy + 2 * (a + k), *q = top->xy + 2 * (a + (k + 1) % c);
            long idx[4] = {nn_mesh_vertex(m, p[0], p[1], 0), nn_mesh_vertex(m, q[0], q[1], 0),
                           nn_mesh_vertex(m, q[0], q[1], h), nn_mesh_vertex(m, p[0], p[1], h)};
            if (idx[0] < 0 || idx[1] < 0 || idx[2] < 0 || idx[3] < 0) return -1;
            if (nn_mesh_face_uv(m, material, 4, idx, NN_UV_POS_H)) return -1;
        }
    }
    return 0;
}

static int build(nn_mesh *m, const nn_poly *piece, double inset, double depth, int material)
{
    nn_poly top = {0}, groove = {0};
    int rc = 0;
    if (depth == 0 || inset == 0) {
        rc = flat(m, piece, depth, material);
        if (!rc && depth > 0) rc = walls(m, piece, depth, material);
        return rc;
    }
    rc = nn_clip_offset(piece, -inset, 0, &top);
    if (!rc && top.nrings == 0) rc = flat(m, piece, 0, material); /* too thin for its inset */
    else if (!rc) {
        rc = nn_clip(piece, &top, NN_CLIP_MINUS, 0, &groove) || flat(m, &top, depth, material) ||
             walls(m, &top, depth, material) || flat(m, &groove, 0, material);
    }
    nn_poly_free(&top);
    nn_poly_free(&groove);
    return rc ? -1 : 0;
}

int nn_mesh_poly_plate(nn_mesh *m, const nn_poly *piece, double inset, double depth, int material, nn_error *err)
{
    const char *what = "poly_plate";
    if (!isfinite(inset) || inset < 0)
        return nn_error_set(err, "%s: inset must be a non-negative finite number, got %g", what, inset);
    if (!isfinite(depth) || depth < 0)
        return nn_error_set(err, "%s: depth must be a non-negative finite number, got %g", what, depth);
    if (material < 0 || material >= m->nmaterials) return nn_error_set(err, "%s: no such material %d", what, material);
    size_t nv = m->nverts, ni = m->nindex, nf = m->nfaces;
    if (build(m, piece, inset, depth, material)) {
        m->nverts = nv, m->nindex = ni, m->nfaces = nf;
        return nn_error_set(err, "%s: out of memory, or coordinates too large", what);
    }
    return 0;
}
