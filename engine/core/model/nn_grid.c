/* nn_grid: a node's regular grid of cells and its pattern cells (paper §3.1). */
#include "nn_grid.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nn_clip.h"

/* Neighbour offsets by direction: 0 = +u, 1 = +v, 2 = -u, 3 = -v. */
static const int dir_di[4] = {1, 0, -1, 0};
static const int dir_dj[4] = {0, 1, 0, -1};

static int check_size(double x, const char *name, nn_error *err)
{
    if (!isfinite(x) || x <= 0) return nn_error_set(err, "%s must be a positive finite number, got %g", name, x);
    return 0;
}

/* Cells along one side: as square as the node allows, at least one. Kept as a
 * double so that an absurd ratio is still counted (and refused), not overflowed. */
static double cells_along(double extent, double cell)
{
    double n = round(extent / cell);
    return n < 1 ? 1 : n;
}

static int positive(double x) { return isfinite(x) && x > 0; }

double nn_grid_count(double width, double height, double cell)
{
    if (!positive(width) || !positive(height) || !positive(cell)) return 0;
    return cells_along(width, cell) * cells_along(height, cell);
}

nn_grid *nn_grid_new(double width, double height, double cell, nn_error *err)
{
    if (check_size(width, "width", err) || check_size(height, "height", err) || check_size(cell, "cell", err))
        return NULL;
    double nu = cells_along(width, cell), nv = cells_along(height, cell);
    if (!(nu * nv <= (double)NN_GRID_MAX_CELLS)) {
        nn_error_set(err, "cell %g makes %.15g cells on a %g x %g node, more than the limit of %ld (raise cell)",
                     cell, nu * nv, width, height, NN_GRID_MAX_CELLS);
        return NULL;
    }
    nn_grid *g = malloc(sizeof *g);
    if (!g) {
        nn_error_set(err, "out of memory");
        return NULL;
    }
    g->nu = (int)nu;
    g->nv = (int)nv;
    g->du = width / g->nu;
    g->dv = height / g->nv;
    g->width = width;
    g->height = height;
    g->cover = NULL;
    g->piece = NULL;
    g->mirror = 0;
    g->pattern = calloc((size_t)g->nu * (size_t)g->nv, 1);
    if (!g->pattern) {
        free(g);
        nn_error_set(err, "out of memory");
        return NULL;
    }
    return g;
}

void nn_grid_free(nn_grid *g)
{
    if (!g) return;
    free(g->pattern);
    for (size_t k = 0; g->piece && k < (size_t)g->nu * (size_t)g->nv; k++)
        if (g->piece[k]) {
            nn_poly_free(g->piece[k]);
            free(g->piece[k]);
        }
    free(g->piece);
    free(g->cover);
    free(g);
}

static int inside(const nn_grid *g, long long i, long long j)
{
    return i >= 0 && j >= 0 && i < g->nu && j < g->nv;
}

/* The far edges use the node's size itself, so the grid ends exactly on the
 * node's border (nu * du can miss it by a rounding step). */
static double edge_u(const nn_grid *g, int i) { return i >= g->nu ? g->width : i * g->du; }
static double edge_v(const nn_grid *g, int j) { return j >= g->nv ? g->height : j * g->dv; }

nn_rect nn_grid_cell(const nn_grid *g, int i, int j)
{
    nn_rect r = {edge_u(g, i), edge_v(g, j), edge_u(g, i + 1), edge_v(g, j + 1)};
    return r;
}

int nn_grid_cover(const nn_grid *g, int i, int j)
{
    if (!inside(g, i, j)) return NN_COVER_OUTSIDE;
    return g->cover ? g->cover[(size_t)j * (size_t)g->nu + (size_t)i] : NN_COVER_INSIDE;
}

int nn_grid_is_edge(const nn_grid *g, int i, int j)
{
    if (!inside(g, i, j)) return 0;
    if (i == 0 || j == 0 || i == g->nu - 1 || j == g->nv - 1) return 1;
    if (!g->cover) return 0;
    for (int d = 0; d < 4; d++)
        if (nn_grid_cover(g, i + dir_di[d], j + dir_dj[d]) != NN_COVER_INSIDE) return 1;
    return 0;
}

/* Outside the grid counts as "not a pattern cell", which is what masks and the
 * stamping rule want at the border. */
static int pattern_at(const nn_grid *g, long long i, long long j)
{
    return inside(g, i, j) && g->pattern[(size_t)j * (size_t)g->nu + (size_t)i];
}

int nn_grid_is_pattern(const nn_grid *g, int i, int j)
{
    return pattern_at(g, i, j);
}

/* The neighbour of (i, j) in direction d is a pattern cell; beyond a
 * mirrored border it is the cell's image, a pattern cell when the cell is
 * one (`self`: counted as one, for a cell about to be stamped). */
static int neighbour_pattern(const nn_grid *g, long long i, long long j, int d, int self)
{
    long long ni = i + dir_di[d], nj = j + dir_dj[d];
    if (!inside(g, ni, nj) && (g->mirror >> d & 1)) return self || pattern_at(g, i, j);
    return pattern_at(g, ni, nj);
}

/* Under "apart" a cell touching its own image across the mirror plane
 * touches another stamp, as the two would inside the uncut node. */
static int touches_pattern(const nn_grid *g, long long i, long long j)
{
    for (int d = 0; d < 4; d++)
        if (neighbour_pattern(g, i, j, d, 1)) return 1;
    return 0;
}

/* A cell a stamp may mark: in the grid and, with an outline, wholly inside it. */
static int stampable(const nn_grid *g, long long i, long long j)
{
    return inside(g, i, j) && (!g->cover || g->cover[(size_t)j * (size_t)g->nu + (size_t)i] == NN_COVER_INSIDE);
}

int nn_grid_can_stamp(const nn_grid *g, const int *offsets, int n, int i, int j, enum nn_stamp_rule rule)
{
    if (!g || !offsets || n <= 0) return 0;
    int fresh = 0;
    for (int c = 0; c < n; c++) {
        /* long long: an int offset added to an int anchor cannot overflow */
        long long ci = (long long)i + offsets[2 * c], cj = (long long)j + offsets[2 * c + 1];
        int ok = stampable(g, ci, cj) && !pattern_at(g, ci, cj);
        if (rule != NN_STAMP_FREE) {
            if (!ok || (rule == NN_STAMP_APART && touches_pattern(g, ci, cj))) return 0;
        } else if (!ok) {
            continue; /* clipped by the border or outline, or already marked */
        }
        /* A cell listed twice in the shape is marked, and counted, once. */
        int twice = 0;
        for (int e = 0; e < c && !twice; e++)
            twice = (long long)i + offsets[2 * e] == ci && (long long)j + offsets[2 * e + 1] == cj;
        fresh += !twice;
    }
    return fresh;
}

int nn_grid_stamp(nn_grid *g, const int *offsets, int n, int i, int j, enum nn_stamp_rule rule)
{
    /* Checked in full first, so a shape that does not fit marks nothing. */
    int fresh = nn_grid_can_stamp(g, offsets, n, i, j, rule);
    if (fresh == 0) return -1;
    for (int c = 0; c < n; c++) {
        long long ci = (long long)i + offsets[2 * c], cj = (long long)j + offsets[2 * c + 1];
        if (stampable(g, ci, cj)) g->pattern[(size_t)cj * (size_t)g->nu + (size_t)ci] = 1;
    }
    return fresh;
}

int nn_stamp_rule_from_name(const char *name)
{
    static const char *const names[] = {[NN_STAMP_APART] = "apart", [NN_STAMP_TOUCH] = "touch", [NN_STAMP_FREE] = "free"};
    for (int r = 0; name && r < (int)(sizeof names / sizeof names[0]); r++)
        if (!strcmp(name, names[r])) return r;
    return -1;
}

int nn_grid_mask(const nn_grid *g, int i, int j)
{
    int mask = 0;
    for (int d = 0; d < 4; d++)
        if (neighbour_pattern(g, i, j, d, 0)) mask |= 1 << d;
    return mask;
}
