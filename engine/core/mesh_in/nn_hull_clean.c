/* nn_hull_clean: see nn_hull_clean.h. */
#include "nn_hull_clean.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

void nn_hull_topo_free(nn_hull_topo *t)
{
    free(t->adj);
    free(t->comp);
    free(t->closed);
    memset(t, 0, sizeof *t);
}

static uint64_t mix(int64_t x, int64_t y, int64_t z)
{
    uint64_t h = (uint64_t)x * 0x9E3779B97F4A7C15ull ^ (uint64_t)y * 0xC2B2AE3D27D4EB4Full ^ (uint64_t)z * 0x165667B19E3779F9ull;
    h ^= h >> 29;
    return h * 0xBF58476D1CE4E5B9ull;
}

/* Each vertex maps to the first earlier vertex within tol (in any of the 27
 * cells round its own), in input order, so the result does not depend on
 * anything but the mesh. */
static int weld(nn_hull_mesh *m, double tol, nn_error *err)
{
    int n = m->nverts;
    size_t cap = 1;
    while (cap < 2 * (size_t)n) cap <<= 1;
    int *head = malloc(cap * sizeof(int)), *next = malloc((size_t)n * sizeof(int)), *map = malloc((size_t)n * sizeof(int));
    int64_t *key = malloc(cap * 3 * sizeof(int64_t));
    if (!head || !next || !map || !key) {
        free(head), free(next), free(map), free(key);
        return nn_error_at(err, m->path, "", "out of memory");
    }
    for (size_t i = 0; i < cap; i++) head[i] = -1;
    int nout = 0;
    for (int i = 0; i < n; i++) {
        const double *p = m->pos + 3 * (size_t)i;
        int64_t c[3];
        for (int k = 0; k < 3; k++) c[k] = (int64_t)floor(p[k] / tol);
        int found = -1;
        for (int dx = -1; dx <= 1 && found < 0; dx++)
            for (int dy = -1; dy <= 1 && found < 0; dy++)
                for (int dz = -1; dz <= 1 && found < 0; dz++) {
                    int64_t q[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
                    for (size_t s = mix(q[0], q[1], q[2]) & (cap - 1); head[s] >= 0; s = (s + 1) & (cap - 1)) {
                        if (key[3 * s] != q[0] || key[3 * s + 1] != q[1] || key[3 * s + 2] != q[2]) continue;
                        for (int r = head[s]; r >= 0 && found < 0; r = next[r]) {
                            const double *o = m->pos + 3 * (size_t)r;
                            double d2 = (o[0] - p[0]) * (o[0] - p[0]) + (o[1] - p[1]) * (o[1] - p[1]) + (o[2] - p[2]) * (o[2] - p[2]);
                            if (d2 <= tol * tol) found = r;
                        }
                        break;
                    }
                }
        if (found >= 0) {
            map[i] = map[found];
            continue;
        }
        /* A new representative, filed in its own cell. */
        size_t s = mix(c[0], c[1], c[2]) & (cap - 1);
        while (head[s] >= 0 && (key[3 * s] != c[0] || key[3 * s + 1] != c[1] || key[3 * s + 2] != c[2])) s = (s + 1) & (cap - 1);
        key[3 * s] = c[0];
        key[3 * s + 1] = c[1];
        key[3 * s + 2] = c[2];
        next[i] = head[s];
        head[s] = i;
        map[i] = nout++;
    }
    /* Compact: a representative is always the first of its class, so moving
     * positions down in order never overwrites one not yet moved. */
    for (int i = 0, o = 0; i < n; i++)
        if (map[i] == o) {
            memmove(m->pos + 3 * (size_t)o, m->pos + 3 * (size_t)i, 3 * sizeof(double));
            o++;
        }
    m->nverts = nout;
    for (size_t i = 0; i < 3 * (size_t)m->ntris; i++) m->tri[i] = map[m->tri[i]];
    free(head), free(next), free(map), free(key);
    return 0;
}

static double tri_area2(const nn_hull_mesh *m, const int *t, double *nrm)
{
    const double *a = m->pos + 3 * (size_t)t[0], *b = m->pos + 3 * (size_t)t[1], *c = m->pos + 3 * (size_t)t[2];
    double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    if (nrm) memcpy(nrm, n, sizeof n);
    return sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

/* Half-edges bucketed by their lower vertex (a counting sort, linear). */
static int adjacency(nn_hull_mesh *m, int *adj, nn_error *err)
{
    int nv = m->nverts;
    size_t nh = 3 * (size_t)m->ntris;
    int *start = calloc((size_t)nv + 1, sizeof(int)), *he = malloc(nh * sizeof(int));
    if (!start || !he) {
        free(start), free(he);
        return nn_error_at(err, m->path, "", "out of memory");
    }
    for (size_t h = 0; h < nh; h++) {
        int a = m->tri[h], b = m->tri[h % 3 == 2 ? h - 2 : h + 1];
        start[(a < b ? a : b) + 1]++;
    }
    for (int v = 0; v < nv; v++) start[v + 1] += start[v];
    int *fill = malloc((size_t)nv * sizeof(int));
    if (!fill) {
        free(start), free(he);
        return nn_error_at(err, m->path, "", "out of memory");
    }
    memcpy(fill, start, (size_t)nv * sizeof(int));
    for (size_t h = 0; h < nh; h++) {
        int a = m->tri[h], b = m->tri[h % 3 == 2 ? h - 2 : h + 1];
        he[fill[a < b ? a : b]++] = (int)h;
    }
    free(fill);
    for (size_t h = 0; h < nh; h++) adj[h] = -1;
    /* Within a bucket, half-edges sorted by their upper vertex: a vertex on a
     * million faces costs n log n, not n^2. */
    uint64_t *key = malloc(nh * sizeof(uint64_t));
    if (!key) {
        free(start), free(he);
        return nn_error_at(err, m->path, "", "out of memory");
    }
    for (int v = 0; v < nv; v++) {
        int n = start[v + 1] - start[v];
        uint64_t *k = key + start[v];
        for (int i = 0; i < n; i++) {
            int h = he[start[v] + i], a = m->tri[h], b = m->tri[h % 3 == 2 ? h - 2 : h + 1];
            k[i] = (uint64_t)(a < b ? b : a) << 32 | (uint32_t)h;
        }
        qsort(k, (size_t)n, sizeof *k, cmp_u64);
        for (int i = 0; i < n;) {
            int j = i;
            while (j < n && k[j] >> 32 == k[i] >> 32) j++;
            if (j - i == 2) {
                int h0 = (int)(uint32_t)k[i], h1 = (int)(uint32_t)k[i + 1];
                adj[h0] = h1 / 3;
                adj[h1] = h0 / 3;
            }
            i = j;
        }
    }
    free(key);
    free(start), free(he);
    return 0;
}

static void flip(nn_hull_mesh *m, int *adj, int t)
{
    int *v = m->tri + 3 * (size_t)t, s = v[1];
    v[1] = v[2];
    v[2] = s;
    int *a = adj + 3 * (size_t)t;
    s = a[0];
    a[0] = a[2];
    a[2] = s;
}

/* Does triangle t run along the edge a -> b? */
static int runs(const nn_hull_mesh *m, int t, int a, int b)
{
    const int *v = m->tri + 3 * (size_t)t;
    for (int k = 0; k < 3; k++)
        if (v[k] == a && v[(k + 1) % 3] == b) return 1;
    return 0;
}

int nn_hull_clean(nn_hull_mesh *m, nn_hull_topo *t, nn_error *err)
{
    memset(t, 0, sizeof *t);
    for (int k = 0; k < 3; k++) t->lo[k] = INFINITY, t->hi[k] = -INFINITY;
    for (int i = 0; i < m->nverts; i++)
        for (int k = 0; k < 3; k++) {
            double x = m->pos[3 * (size_t)i + k];
            if (x < t->lo[k]) t->lo[k] = x;
            if (x > t->hi[k]) t->hi[k] = x;
        }
    double d2 = 0;
    for (int k = 0; k < 3; k++) d2 += (t->hi[k] - t->lo[k]) * (t->hi[k] - t->lo[k]);
    t->diag = sqrt(d2);
    if (!(t->diag > 0)) return nn_error_at(err, m->path, "", "every vertex is at one point: no surface");
    t->tol = t->diag * 1e-6;
    if (weld(m, t->tol, err)) return -1;
    /* Faces with a repeated corner or no area carry no surface. */
    int nt = 0;
    double min_area2 = t->diag * t->diag * 1e-12;
    for (int i = 0; i < m->ntris; i++) {
        int *v = m->tri + 3 * (size_t)i;
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2] || tri_area2(m, v, NULL) <= min_area2) continue;
        memmove(m->tri + 3 * (size_t)nt++, v, 3 * sizeof(int));
    }
    m->ntris = nt;
    if (!nt) return nn_error_at(err, m->path, "", "every face has no area: no surface");
    t->adj = malloc(3 * (size_t)nt * sizeof(int));
    t->comp = malloc((size_t)nt * sizeof(int));
    int *queue = malloc((size_t)nt * sizeof(int));
    unsigned char *flipped = calloc((size_t)nt, 1);
    if (!t->adj || !t->comp || !queue || !flipped || adjacency(m, t->adj, err)) {
        free(queue), free(flipped);
        nn_hull_topo_free(t);
        return err && err->msg[0] ? -1 : nn_error_at(err, m->path, "", "out of memory");
    }
    for (int i = 0; i < nt; i++) t->comp[i] = -1;
    int cap_c = 0;
    for (int seed = 0; seed < nt; seed++) {
        if (t->comp[seed] >= 0) continue;
        int c = t->ncomp++;
        if (c >= cap_c) {
            cap_c = cap_c ? 2 * cap_c : 64;
            unsigned char *q = realloc(t->closed, (size_t)cap_c);
            if (!q) {
                free(queue), free(flipped);
                nn_hull_topo_free(t);
                return nn_error_at(err, m->path, "", "out of memory");
            }
            t->closed = q;
        }
        int qh = 0, qt = 0, closed = 1;
        queue[qt++] = seed;
        t->comp[seed] = c;
        double kept = 0, turned = 0;
        while (qh < qt) {
            int f = queue[qh++];
            const int *v = m->tri + 3 * (size_t)f;
            double a = tri_area2(m, v, NULL);
            if (flipped[f]) turned += a;
            else kept += a;
            for (int k = 0; k < 3; k++) {
                int g = t->adj[3 * (size_t)f + k];
                if (g < 0) {
                    closed = 0;
                    continue;
                }
                if (t->comp[g] >= 0) continue;
                /* A consistent neighbour runs the shared edge the other way. */
                if (runs(m, g, v[k], v[(k + 1) % 3])) {
                    flip(m, t->adj, g);
                    flipped[g] = 1;
                }
                t->comp[g] = c;
                queue[qt++] = g;
            }
        }
        double vol = 0;
        const double *o = m->pos + 3 * (size_t)m->tri[3 * (size_t)seed];
        for (int i = 0; i < qt; i++) {
            const int *v = m->tri + 3 * (size_t)queue[i];
            const double *a = m->pos + 3 * (size_t)v[0], *b = m->pos + 3 * (size_t)v[1], *cc = m->pos + 3 * (size_t)v[2];
            double A[3] = {a[0] - o[0], a[1] - o[1], a[2] - o[2]}, B[3] = {b[0] - o[0], b[1] - o[1], b[2] - o[2]};
            double C[3] = {cc[0] - o[0], cc[1] - o[1], cc[2] - o[2]};
            vol += A[0] * (B[1] * C[2] - B[2] * C[1]) + A[1] * (B[2] * C[0] - B[0] * C[2]) + A[2] * (B[0] * C[1] - B[1] * C[0]);
        }
        int turn = closed ? vol < 0 : turned > kept;
        if (turn)
            for (int i = 0; i < qt; i++) flip(m, t->adj, queue[i]);
        t->closed[c] = (unsigned char)closed;
    }
    free(queue), free(flipped);
    return 0;
}
