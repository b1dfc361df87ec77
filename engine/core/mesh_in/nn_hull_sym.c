/* nn_hull_sym: see nn_hull_sym.h. */
#include "nn_hull_sym.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "nn_hull.h"

#define SYM_MIN 0.95

static uint64_t cell_hash(int64_t x, int64_t y, int64_t z)
{
    uint64_t h = (uint64_t)x * 0x9E3779B97F4A7C15ull ^ (uint64_t)y * 0xC2B2AE3D27D4EB4Full ^ (uint64_t)z * 0x165667B19E3779F9ull;
    return (h ^ h >> 31) * 0xBF58476D1CE4E5B9ull;
}

double nn_hull_sym_match(const nn_hull_regions *g, const nn_hull_topo *t, int axis, double at, int *mate)
{
    int n = g->n;
    double tol = t->diag * 1e-4, cell = 2 * tol;
    size_t cap = 1;
    while (cap < 2 * (size_t)n) cap <<= 1;
    int *head = malloc(cap * sizeof(int)), *next = malloc((size_t)n * sizeof(int));
    int64_t *key = malloc(3 * cap * sizeof(int64_t));
    if (!head || !next || !key) {
        free(head), free(next), free(key);
        return -1;
    }
    for (size_t i = 0; i < cap; i++) head[i] = -1;
    for (int i = 0; i < n; i++) {
        int64_t c[3];
        for (int k = 0; k < 3; k++) c[k] = (int64_t)floor(g->r[i].c[k] / cell);
        size_t s = cell_hash(c[0], c[1], c[2]) & (cap - 1);
        while (head[s] >= 0 && memcmp(key + 3 * s, c, sizeof c)) s = (s + 1) & (cap - 1);
        memcpy(key + 3 * s, c, sizeof c);
        next[i] = head[s];
        head[s] = i;
    }
    double total = 0, matched = 0;
    for (int i = 0; i < n; i++) {
        const nn_hull_region *r = &g->r[i];
        double q[3] = {r->c[0], r->c[1], r->c[2]}, qn[3] = {r->n[0], r->n[1], r->n[2]};
        q[axis] = 2 * at - q[axis];
        qn[axis] = -qn[axis];
        mate[i] = -1;
        total += r->area;
        int64_t c[3];
        for (int k = 0; k < 3; k++) c[k] = (int64_t)floor(q[k] / cell);
        int best = -1;
        for (int dx = -1; dx <= 1; dx++)
            for (int dy = -1; dy <= 1; dy++)
                for (int dz = -1; dz <= 1; dz++) {
                    int64_t w[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
                    for (size_t s = cell_hash(w[0], w[1], w[2]) & (cap - 1); head[s] >= 0; s = (s + 1) & (cap - 1)) {
                        if (memcmp(key + 3 * s, w, sizeof w)) continue;
                        /* A few candidates a cell: many regions at one place
                         * (faces stacked on each other) must not make it quadratic. */
                        int looked = 0;
                        for (int j = head[s]; j >= 0 && looked < 64; j = next[j], looked++) {
                            const nn_hull_region *o = &g->r[j];
                            double d2 = 0, dn = 0;
                            for (int k = 0; k < 3; k++) d2 += (o->c[k] - q[k]) * (o->c[k] - q[k]), dn += o->n[k] * qn[k];
                            if (d2 > tol * tol || dn < 0.9998 || fabs(o->area - r->area) > 0.01 * r->area) continue;
                            if (best < 0 || j < best) best = j;
                        }
                        break;
                    }
                }
        mate[i] = best;
        if (best >= 0) matched += r->area;
    }
    free(head), free(next), free(key);
    return total > 0 ? matched / total : 0;
}

int nn_hull_sym_choose(const nn_hull_regions *g, const nn_hull_topo *t, int want, int *axis, double *at, int *mate)
{
    *axis = -1;
    *at = 0;
    if (want == NN_HULL_SYM_NONE) return 0;
    double best = -1;
    int best_axis = -1;
    for (int a = 0; a < 3; a++) {
        if (want != NN_HULL_SYM_AUTO && want != a + 1) continue;
        double c = (t->lo[a] + t->hi[a]) / 2;
        double f = nn_hull_sym_match(g, t, a, c, mate);
        if (f < 0) return -1;
        if (f >= SYM_MIN && f > best + 1e-12) best = f, best_axis = a;
    }
    if (best_axis < 0) return 0;
    *axis = best_axis;
    *at = (t->lo[best_axis] + t->hi[best_axis]) / 2;
    /* A centre within a millionth of the size from 0 is 0, not noise. */
    if (fabs(*at) < t->diag * 1e-9) *at = 0;
    return nn_hull_sym_match(g, t, best_axis, *at, mate) < 0 ? -1 : 0;
}
