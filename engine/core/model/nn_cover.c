/* nn_cover: cells of a grid against a node's outline (nn_cover.h).
 *
 * A block of cells is halved, along its longer side, until the outline's part
 * in it is nothing (every cell outside), the whole block (every cell inside),
 * or one cell (inside, outside, or crossing with that part as its piece).
 * Each level clips only what the level above left, so the work is about the
 * outline's points times the depth (log2 of the cells), plus the cells near
 * the outline: a 16384-point outline is not clipped once per row. */
#include "nn_cover.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nn_clip.h"

int nn_cover_clip_rect(const nn_poly *outline, nn_rect r, nn_poly *out)
{
    nn_poly rect = {0};
    int rc = nn_poly_add_rect(&rect, r.u0, r.v0, r.u1, r.v1) || nn_clip(outline, &rect, NN_CLIP_AND, 0, out) ? -1 : 0;
    nn_poly_free(&rect);
    return rc;
}

typedef struct block {
    int i0, j0, i1, j1; /* cells [i0, i1) x [j0, j1) */
} block;

static nn_rect block_rect(const nn_grid *g, block b)
{
    nn_rect lo = nn_grid_cell(g, b.i0, b.j0), hi = nn_grid_cell(g, b.i1 - 1, b.j1 - 1);
    return (nn_rect){lo.u0, lo.v0, hi.u1, hi.v1};
}

static void fill(nn_grid *g, block b, unsigned char cover)
{
    for (int j = b.j0; j < b.j1; j++) memset(g->cover + (size_t)j * (size_t)g->nu + (size_t)b.i0, cover, (size_t)(b.i1 - b.i0));
}

/* part: the outline's part in block b (owned here). */
static int classify(nn_grid *g, block b, nn_poly *part, double tol)
{
    nn_rect r = block_rect(g, b);
    double whole = (r.u1 - r.u0) * (r.v1 - r.v0), area = nn_poly_area(part);
    /* What clipping loses to rounding (a quantum along each side), no more:
     * a slack of the tolerance times a large block's sides could swallow a
     * small hole whole. */
    double slack = fmin(tol, 4 * NN_CLIP_QUANTUM) * 2 * ((r.u1 - r.u0) + (r.v1 - r.v0));
    int one = b.i1 - b.i0 == 1 && b.j1 - b.j0 == 1;
    if (area <= slack) {
        fill(g, b, NN_COVER_OUTSIDE);
        nn_poly_free(part);
        return 0;
    }
    if (area >= whole - slack) {
        fill(g, b, NN_COVER_INSIDE);
        nn_poly_free(part);
        return 0;
    }
    if (one) {
        size_t at = (size_t)b.j0 * (size_t)g->nu + (size_t)b.i0;
        nn_poly *piece = malloc(sizeof *piece);
        if (!piece) return nn_poly_free(part), -1;
        *piece = *part;
        g->cover[at] = NN_COVER_CROSSING;
        g->piece[at] = piece;
        return 0;
    }
    block h[2] = {b, b};
    if (b.i1 - b.i0 >= b.j1 - b.j0) h[0].i1 = h[1].i0 = b.i0 + (b.i1 - b.i0) / 2;
    else h[0].j1 = h[1].j0 = b.j0 + (b.j1 - b.j0) / 2;
    int rc = 0;
    for (int k = 0; !rc && k < 2; k++) {
        nn_poly sub = {0};
        rc = nn_cover_clip_rect(part, block_rect(g, h[k]), &sub);
        if (rc) nn_poly_free(&sub);
        else rc = classify(g, h[k], &sub, tol);
    }
    nn_poly_free(part);
    return rc;
}

int nn_cover_classify(nn_grid *g, const nn_poly *outline, double tol, nn_error *err)
{
    size_t n = (size_t)g->nu * (size_t)g->nv;
    if (!g->cover && !(g->cover = malloc(n))) return nn_error_set(err, "out of memory");
    if (!g->piece && !(g->piece = calloc(n, sizeof *g->piece))) return nn_error_set(err, "out of memory");
    block all = {0, 0, g->nu, g->nv};
    nn_poly part = {0};
    int rc = nn_cover_clip_rect(outline, block_rect(g, all), &part);
    if (rc) nn_poly_free(&part);
    else rc = classify(g, all, &part, tol);
    return rc ? nn_error_set(err, "out of memory, or an outline's coordinates too large to clip") : 0;
}
