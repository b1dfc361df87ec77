/* nn_cover: cells of a grid against a node's outline (nn_cover.h). */
#include "nn_cover.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nn_clip.h"
#include "nn_outline.h"

int nn_cover_clip_rect(const nn_poly *outline, nn_rect r, nn_poly *out)
{
    nn_poly rect = {0};
    int rc = nn_poly_add_rect(&rect, r.u0, r.v0, r.u1, r.v1) || nn_clip(outline, &rect, NN_CLIP_AND, 0, out) ? -1 : 0;
    nn_poly_free(&rect);
    return rc;
}

/* Marks the columns an edge of the strip passes over, but not an edge the
 * clip made along the strip's own top or bottom (those cross no cell). */
static void mark_columns(const nn_grid *g, const nn_poly *strip, double t0, double t1, double eps, unsigned char *near)
{
    for (int r = 0; r < strip->nrings; r++) {
        size_t a = nn_poly_ring_start(strip, r), c = nn_poly_ring_count(strip, r);
        for (size_t k = 0; k < c; k++) {
            const double *p = strip->xy + 2 * (a + k), *q = strip->xy + 2 * (a + (k + 1) % c);
            int flat_edge = fabs(p[1] - q[1]) <= eps && (fabs(p[1] - t0) <= eps || fabs(p[1] - t1) <= eps);
            if (flat_edge) continue;
            double lo = fmin(p[0], q[0]) - eps, hi = fmax(p[0], q[0]) + eps;
            int i0 = (int)floor(lo / g->du), i1 = (int)floor(hi / g->du);
            if (i0 < 0) i0 = 0;
            if (i1 > g->nu - 1) i1 = g->nu - 1;
            for (int i = i0; i <= i1; i++) near[i] = 1;
        }
    }
}

/* A cell an edge passes over: clipped, and classified by its area. */
static int classify_near(nn_grid *g, const nn_poly *strip, int i, int j, double tol, size_t at)
{
    nn_poly *piece = calloc(1, sizeof *piece);
    if (!piece) return -1;
    nn_rect r = nn_grid_cell(g, i, j);
    if (nn_cover_clip_rect(strip, r, piece)) {
        nn_poly_free(piece);
        free(piece);
        return -1;
    }
    double whole = (r.u1 - r.u0) * (r.v1 - r.v0), area = nn_poly_area(piece);
    double slack = tol * 2 * ((r.u1 - r.u0) + (r.v1 - r.v0));
    if (area >= whole - slack || area <= slack) {
        g->cover[at] = area <= slack ? NN_COVER_OUTSIDE : NN_COVER_INSIDE;
        nn_poly_free(piece);
        free(piece);
        return 0;
    }
    g->cover[at] = NN_COVER_CROSSING;
    g->piece[at] = piece;
    return 0;
}

static int classify_row(nn_grid *g, const nn_poly *outline, int j, double tol, unsigned char *near)
{
    nn_rect row = {0, nn_grid_cell(g, 0, j).v0, g->width, nn_grid_cell(g, 0, j).v1};
    nn_poly strip = {0};
    if (nn_cover_clip_rect(outline, row, &strip)) return -1;
    memset(near, 0, (size_t)g->nu);
    mark_columns(g, &strip, row.v0, row.v1, tol, near);
    int rc = 0, run_cover = -1;
    for (int i = 0; !rc && i < g->nu; i++) {
        size_t at = (size_t)j * (size_t)g->nu + (size_t)i;
        if (near[i]) {
            rc = classify_near(g, &strip, i, j, tol, at);
            run_cover = -1;
            continue;
        }
        if (run_cover < 0) {
            nn_rect r = nn_grid_cell(g, i, j);
            run_cover = nn_outline_contains(&strip, 0.5 * (r.u0 + r.u1), 0.5 * (r.v0 + r.v1)) ? NN_COVER_INSIDE
                                                                                               : NN_COVER_OUTSIDE;
        }
        g->cover[at] = (unsigned char)run_cover;
    }
    nn_poly_free(&strip);
    return rc;
}

int nn_cover_classify(nn_grid *g, const nn_poly *outline, double tol, nn_error *err)
{
    size_t n = (size_t)g->nu * (size_t)g->nv;
    if (!g->cover && !(g->cover = malloc(n))) return nn_error_set(err, "out of memory");
    if (!g->piece && !(g->piece = calloc(n, sizeof *g->piece))) return nn_error_set(err, "out of memory");
    unsigned char *near = malloc((size_t)g->nu);
    if (!near) return nn_error_set(err, "out of memory");
    int rc = 0;
    for (int j = 0; !rc && j < g->nv; j++) rc = classify_row(g, outline, j, tol, near);
    free(near);
    return rc ? nn_error_set(err, "out of memory, or an outline's coordinates too large to clip") : 0;
}
