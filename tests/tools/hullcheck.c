/* hullcheck: checks a ship against the hull mesh it was grown on, for the CLI
 * tests (tests/cli/test_hulls.sh).
 *
 *   hullcheck HULL.obj SHIP.obj [--height H] [--cover D] [--max-uncovered F]
 *             [--inside-tol T] [--samples N] [--seed S] [--scale K]
 *
 * Both files are read as OBJ by the engine's read-back (nn_obj_read: what
 * nurnie writes and what other tools write alike); --scale multiplies the
 * hull's coordinates, as `nurnie run --scale` does. The checks:
 *
 *   empty      the ship has triangles;
 *   outside    every ship vertex lies within the hull's bounding box grown by
 *              H (default 10: the style's tallest nurnie, and some);
 *   inside     no ship vertex lies inside a closed connected part of the hull
 *              deeper than T (default 0.01) below that part's surface: a
 *              nurnie grown into the hull, or detail on a face that another
 *              part hides. Inside is by ray parity (three rays of skewed
 *              directions, the majority), depth the distance to the part's
 *              own triangles;
 *   uncovered  the hull's surface is covered: N (default 20000) points sampled
 *              over the hull's faces, area-weighted with a fixed seed, each
 *              must have ship geometry within D (default 0.5: plate depth and
 *              a little), or ship geometry over it within H along its face's
 *              normal (a nurnie standing on the bare hull, whose bottom face
 *              is not written); a sample inside another closed part is exempt
 *              (that face is hidden). At most the fraction F (default 0.005)
 *              may be uncovered.
 *
 * A part is closed when every one of its edges (after welding equal
 * positions) has an even number of faces: a box, two boxes sharing an edge,
 * not a box without its top. Known blind spot: faces lying exactly on another
 * part's surface (two boxes stacked face to face) are not exempt.
 *
 * Prints one line per failed check on stderr, with counts, the worst case and
 * an example, and a summary on stdout. Exit status: 0 all good, 1 a check
 * failed, 2 a file cannot be read (or bad usage). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_format.h"
#include "nn_tris.h"

typedef struct opts {
    const char *hull, *ship;
    double height, cover, max_uncovered, inside_tol, scale;
    long samples;
    uint64_t seed;
} opts;

/* A triangle mesh in double, welded: equal positions are one vertex. */
typedef struct mesh {
    double *p;     /* xyz per vertex */
    size_t nv;
    uint32_t *t;   /* 3 per triangle, no degenerate ones */
    size_t nt;
    double lo[3], hi[3];
} mesh;

static void die_oom(void)
{
    fprintf(stderr, "hullcheck: out of memory\n");
    exit(2);
}

static void *xmalloc(size_t n)
{
    void *p = malloc(n ? n : 1);
    if (!p) die_oom();
    return p;
}

static void *xcalloc(size_t n, size_t s)
{
    void *p = calloc(n ? n : 1, s ? s : 1);
    if (!p) die_oom();
    return p;
}

/* ---- vectors ----------------------------------------------------------------- */

static void sub3(double *o, const double *a, const double *b)
{
    o[0] = a[0] - b[0], o[1] = a[1] - b[1], o[2] = a[2] - b[2];
}
static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void cross3(double *o, const double *a, const double *b)
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

/* Squared distance from p to triangle abc (Ericson, Real-Time Collision
 * Detection, 5.1.5: the closest point by Voronoi regions). */
static double dist2_tri(const double *p, const double *a, const double *b, const double *c)
{
    double ab[3], ac[3], ap[3], bp[3], cp[3], q[3];
    sub3(ab, b, a), sub3(ac, c, a), sub3(ap, p, a);
    double d1 = dot3(ab, ap), d2 = dot3(ac, ap);
    if (d1 <= 0 && d2 <= 0) return dot3(ap, ap);
    sub3(bp, p, b);
    double d3 = dot3(ab, bp), d4 = dot3(ac, bp);
    if (d3 >= 0 && d4 <= d3) return dot3(bp, bp);
    double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        double v = d1 / (d1 - d3);
        for (int k = 0; k < 3; k++) q[k] = a[k] + v * ab[k] - p[k];
        return dot3(q, q);
    }
    sub3(cp, p, c);
    double d5 = dot3(ab, cp), d6 = dot3(ac, cp);
    if (d6 >= 0 && d5 <= d6) return dot3(cp, cp);
    double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        double w = d2 / (d2 - d6);
        for (int k = 0; k < 3; k++) q[k] = a[k] + w * ac[k] - p[k];
        return dot3(q, q);
    }
    double va = d3 * d6 - d5 * d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
        double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        for (int k = 0; k < 3; k++) q[k] = b[k] + w * (c[k] - b[k]) - p[k];
        return dot3(q, q);
    }
    double den = 1 / (va + vb + vc), v = vb * den, w = vc * den;
    for (int k = 0; k < 3; k++) q[k] = a[k] + ab[k] * v + ac[k] * w - p[k];
    return dot3(q, q);
}

static const double *vtx(const mesh *m, uint32_t i) { return m->p + 3 * (size_t)i; }

static double tri_area(const mesh *m, size_t t)
{
    double e1[3], e2[3], n[3];
    const uint32_t *c = m->t + 3 * t;
    sub3(e1, vtx(m, c[1]), vtx(m, c[0]));
    sub3(e2, vtx(m, c[2]), vtx(m, c[0]));
    cross3(n, e1, e2);
    return 0.5 * sqrt(dot3(n, n));
}

/* ---- reading and welding ----------------------------------------------------- */

/* Open addressing over the float bits of the positions. */
static uint64_t hash_pos(const float *p)
{
    uint32_t b[3];
    float z[3] = {p[0] + 0.0f, p[1] + 0.0f, p[2] + 0.0f}; /* -0 is 0 */
    memcpy(b, z, sizeof b);
    uint64_t h = b[0] * 0x9E3779B97F4A7C15ull ^ b[1] * 0xC2B2AE3D27D4EB4Full ^ b[2] * 0x165667B19E3779F9ull;
    return h ^ (h >> 29);
}

/* 0; 1 the file has no faces; 2 it cannot be read (message printed). */
static int read_mesh(const char *path, double scale, mesh *m)
{
    nn_tris t;
    nn_error err = {0};
    memset(m, 0, sizeof *m);
    if (nn_format_obj.read(path, &t, &err) != 0) {
        if (strstr(err.msg, "no faces")) return 1;
        fprintf(stderr, "hullcheck: %s\n", err.msg);
        return 2;
    }
    size_t cap = 16;
    while (cap < 2 * t.nverts) cap *= 2;
    uint32_t *slot = xmalloc(cap * sizeof *slot), *remap = xmalloc((t.nverts ? t.nverts : 1) * sizeof *remap);
    memset(slot, 0xff, cap * sizeof *slot);
    m->p = xmalloc(3 * (t.nverts ? t.nverts : 1) * sizeof *m->p);
    for (size_t i = 0; i < t.nverts; i++) {
        const float *q = t.pos + 3 * i;
        size_t h = (size_t)(hash_pos(q) & (cap - 1));
        for (;; h = (h + 1) & (cap - 1)) {
            if (slot[h] == UINT32_MAX) {
                slot[h] = (uint32_t)m->nv;
                for (int k = 0; k < 3; k++) m->p[3 * m->nv + k] = (double)q[k] * scale;
                remap[i] = (uint32_t)m->nv++;
                break;
            }
            const double *w = m->p + 3 * (size_t)slot[h];
            if (w[0] == (double)q[0] * scale && w[1] == (double)q[1] * scale && w[2] == (double)q[2] * scale) {
                remap[i] = slot[h];
                break;
            }
        }
    }
    free(slot);
    m->t = xmalloc(3 * (t.ntris ? t.ntris : 1) * sizeof *m->t);
    for (size_t i = 0; i < t.ntris; i++) {
        uint32_t a = remap[t.tri[3 * i]], b = remap[t.tri[3 * i + 1]], c = remap[t.tri[3 * i + 2]];
        if (a == b || b == c || a == c) continue;
        m->t[3 * m->nt] = a, m->t[3 * m->nt + 1] = b, m->t[3 * m->nt + 2] = c;
        if (tri_area(m, m->nt) > 0) m->nt++;
    }
    free(remap);
    nn_tris_free(&t);
    for (int k = 0; k < 3; k++) m->lo[k] = INFINITY, m->hi[k] = -INFINITY;
    for (size_t i = 0; i < m->nv; i++)
        for (int k = 0; k < 3; k++) {
            m->lo[k] = fmin(m->lo[k], m->p[3 * i + k]);
            m->hi[k] = fmax(m->hi[k], m->p[3 * i + k]);
        }
    return m->nt ? 0 : 1;
}

static void mesh_free(mesh *m)
{
    free(m->p);
    free(m->t);
}

/* ---- the hull's parts ----------------------------------------------------------- */

static uint32_t find(uint32_t *parent, uint32_t i)
{
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

typedef struct parts {
    int n;
    int *of_tri;        /* part per triangle */
    unsigned char *closed;
} parts;

static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

/* Connected parts (triangles sharing a vertex), and which are closed. */
static void find_parts(const mesh *h, parts *ps)
{
    uint32_t *parent = xmalloc(h->nv * sizeof *parent);
    for (size_t i = 0; i < h->nv; i++) parent[i] = (uint32_t)i;
    for (size_t t = 0; t < h->nt; t++)
        for (int k = 1; k < 3; k++) {
            uint32_t a = find(parent, h->t[3 * t]), b = find(parent, h->t[3 * t + k]);
            if (a != b) parent[a] = b;
        }
    int *id = xmalloc(h->nv * sizeof *id);
    for (size_t i = 0; i < h->nv; i++) id[i] = -1;
    ps->n = 0;
    ps->of_tri = xmalloc(h->nt * sizeof *ps->of_tri);
    for (size_t t = 0; t < h->nt; t++) {
        uint32_t r = find(parent, h->t[3 * t]);
        if (id[r] < 0) id[r] = ps->n++;
        ps->of_tri[t] = id[r];
    }
    /* Edges as (part, lo, hi) keys: a part is closed when each appears an even number of times. */
    uint64_t *e = xmalloc(3 * h->nt * sizeof *e);
    for (size_t t = 0; t < h->nt; t++)
        for (int k = 0; k < 3; k++) {
            uint64_t a = h->t[3 * t + k], b = h->t[3 * t + (k + 1) % 3];
            e[3 * t + k] = a < b ? a << 32 | b : b << 32 | a;
        }
    qsort(e, 3 * h->nt, sizeof *e, cmp_u64);
    ps->closed = xmalloc((size_t)ps->n + 1);
    memset(ps->closed, 1, (size_t)ps->n + 1);
    for (size_t i = 0; i < 3 * h->nt;) {
        size_t j = i;
        while (j < 3 * h->nt && e[j] == e[i]) j++;
        if ((j - i) % 2) ps->closed[id[find(parent, (uint32_t)(e[i] >> 32))]] = 0;
        i = j;
    }
    free(e);
    free(id);
    free(parent);
}

/* ---- a grid of triangles for distance queries ------------------------------------- */

typedef struct grid3 {
    double lo[3], cell;
    int dim[3];
    uint32_t *start; /* CSR: cell c holds items[start[c] .. start[c+1]) */
    uint32_t *items;
} grid3;

static void cell_range(const grid3 *g, const double *lo, const double *hi, int *a, int *b)
{
    for (int k = 0; k < 3; k++) {
        double x0 = floor((lo[k] - g->lo[k]) / g->cell), x1 = floor((hi[k] - g->lo[k]) / g->cell);
        a[k] = (int)fmax(0, fmin(g->dim[k] - 1, x0));
        b[k] = (int)fmax(0, fmin(g->dim[k] - 1, x1));
        if (x1 < 0 || x0 > g->dim[k] - 1) a[k] = 1, b[k] = 0; /* outside: empty */
    }
}

static void tri_box(const mesh *m, size_t t, double *lo, double *hi)
{
    for (int k = 0; k < 3; k++) lo[k] = INFINITY, hi[k] = -INFINITY;
    for (int c = 0; c < 3; c++)
        for (int k = 0; k < 3; k++) {
            double x = vtx(m, m->t[3 * t + c])[k];
            lo[k] = fmin(lo[k], x), hi[k] = fmax(hi[k], x);
        }
}

/* About `per_axis` cells along the longest side, at least `min_cell` each. */
static void grid3_build(grid3 *g, const mesh *m, int per_axis, double min_cell)
{
    double ext = 0;
    for (int k = 0; k < 3; k++) ext = fmax(ext, m->hi[k] - m->lo[k]);
    g->cell = fmax(ext / per_axis, min_cell);
    if (!(g->cell > 0)) g->cell = 1;
    size_t ncell = 1;
    for (int k = 0; k < 3; k++) {
        g->lo[k] = m->lo[k] - 0.5 * g->cell;
        g->dim[k] = (int)((m->hi[k] - g->lo[k]) / g->cell) + 1;
        ncell *= (size_t)g->dim[k];
    }
    g->start = xcalloc(ncell + 1, sizeof *g->start);
    for (int pass = 0; pass < 2; pass++) {
        for (size_t t = 0; t < m->nt; t++) {
            double lo[3], hi[3];
            int a[3], b[3];
            tri_box(m, t, lo, hi);
            cell_range(g, lo, hi, a, b);
            for (int z = a[2]; z <= b[2]; z++)
                for (int y = a[1]; y <= b[1]; y++)
                    for (int x = a[0]; x <= b[0]; x++) {
                        size_t c = ((size_t)z * g->dim[1] + y) * g->dim[0] + x;
                        if (pass == 0) g->start[c + 1]++;
                        else g->items[g->start[c]++] = (uint32_t)t;
                    }
        }
        if (pass == 0) {
            for (size_t c = 0; c < ncell; c++) g->start[c + 1] += g->start[c];
            g->items = xmalloc(((size_t)g->start[ncell] + 1) * sizeof *g->items);
        } else {
            for (size_t c = ncell; c > 0; c--) g->start[c] = g->start[c - 1];
            g->start[0] = 0;
        }
    }
}

/* Whether a triangle of part `part` (-1: any) lies within r of p. */
static int near_part(const grid3 *g, const mesh *m, const parts *ps, int part, const double *p, double r)
{
    double lo[3] = {p[0] - r, p[1] - r, p[2] - r}, hi[3] = {p[0] + r, p[1] + r, p[2] + r};
    int a[3], b[3];
    cell_range(g, lo, hi, a, b);
    for (int z = a[2]; z <= b[2]; z++)
        for (int y = a[1]; y <= b[1]; y++)
            for (int x = a[0]; x <= b[0]; x++) {
                size_t c = ((size_t)z * g->dim[1] + y) * g->dim[0] + x;
                for (uint32_t i = g->start[c]; i < g->start[c + 1]; i++) {
                    uint32_t t = g->items[i];
                    if (part >= 0 && ps->of_tri[t] != part) continue;
                    const uint32_t *v = m->t + 3 * (size_t)t;
                    if (dist2_tri(p, vtx(m, v[0]), vtx(m, v[1]), vtx(m, v[2])) <= r * r) return 1;
                }
            }
    return 0;
}

/* The distance from p to the nearest triangle of `part`, for a vertex found
 * inside it: searched within r, 2r, 4r, ... up to `most`; `most` if none. */
static double part_dist(const grid3 *g, const mesh *m, const parts *ps, int part, const double *p, double r,
                        double most)
{
    for (; r < most; r *= 2) {
        double lo[3] = {p[0] - r, p[1] - r, p[2] - r}, hi[3] = {p[0] + r, p[1] + r, p[2] + r}, best = INFINITY;
        int a[3], b[3];
        cell_range(g, lo, hi, a, b);
        for (int z = a[2]; z <= b[2]; z++)
            for (int y = a[1]; y <= b[1]; y++)
                for (int x = a[0]; x <= b[0]; x++) {
                    size_t c = ((size_t)z * g->dim[1] + y) * g->dim[0] + x;
                    for (uint32_t i = g->start[c]; i < g->start[c + 1]; i++) {
                        uint32_t t = g->items[i];
                        if (ps->of_tri[t] != part) continue;
                        const uint32_t *v = m->t + 3 * (size_t)t;
                        best = fmin(best, dist2_tri(p, vtx(m, v[0]), vtx(m, v[1]), vtx(m, v[2])));
                    }
                }
        /* Only a triangle within r is sure to be the nearest of all. */
        if (best <= r * r) return sqrt(best);
    }
    return most;
}

/* ---- ray parity ------------------------------------------------------------------ */

/* A ray p + s d (s > 0) with d[axis] = 1 and small skews on the other two
 * axes, irrational enough that the ray meets no hull edge or vertex exactly.
 * Sheared by d, the ray is a line along `axis`: triangles are binned on the
 * 2D grid of the other two (sheared) coordinates, and the ray meets those of
 * the one cell under it. */
typedef struct ray2 {
    int axis, u, v;
    double du, dv;        /* d[u], d[v] */
    double lo[2], cell[2];
    int dim;
    uint32_t *start, *items;
    double (*proj)[3][2]; /* each triangle's corners, sheared */
} ray2;

static void shear(const ray2 *r, const double *p, double *o)
{
    o[0] = p[r->u] - p[r->axis] * r->du;
    o[1] = p[r->v] - p[r->axis] * r->dv;
}

static void ray2_build(ray2 *r, const mesh *m, int axis, double du, double dv)
{
    r->axis = axis, r->u = (axis + 1) % 3, r->v = (axis + 2) % 3, r->du = du, r->dv = dv;
    r->proj = xmalloc(m->nt * sizeof *r->proj);
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (size_t t = 0; t < m->nt; t++)
        for (int c = 0; c < 3; c++) {
            shear(r, vtx(m, m->t[3 * t + c]), r->proj[t][c]);
            for (int k = 0; k < 2; k++) lo[k] = fmin(lo[k], r->proj[t][c][k]), hi[k] = fmax(hi[k], r->proj[t][c][k]);
        }
    int dim = (int)fmin(512, fmax(8, 2 * sqrt((double)m->nt)));
    r->dim = dim;
    for (int k = 0; k < 2; k++) {
        r->lo[k] = lo[k];
        r->cell[k] = (hi[k] - lo[k]) / dim;
        if (!(r->cell[k] > 0)) r->cell[k] = 1;
    }
    size_t ncell = (size_t)dim * dim;
    r->start = xcalloc(ncell + 1, sizeof *r->start);
    for (int pass = 0; pass < 2; pass++) {
        for (size_t t = 0; t < m->nt; t++) {
            int a[2], b[2];
            for (int k = 0; k < 2; k++) {
                double mn = fmin(fmin(r->proj[t][0][k], r->proj[t][1][k]), r->proj[t][2][k]);
                double mx = fmax(fmax(r->proj[t][0][k], r->proj[t][1][k]), r->proj[t][2][k]);
                a[k] = (int)fmax(0, fmin(dim - 1, floor((mn - r->lo[k]) / r->cell[k])));
                b[k] = (int)fmax(0, fmin(dim - 1, floor((mx - r->lo[k]) / r->cell[k])));
            }
            for (int y = a[1]; y <= b[1]; y++)
                for (int x = a[0]; x <= b[0]; x++) {
                    size_t c = (size_t)y * dim + x;
                    if (pass == 0) r->start[c + 1]++;
                    else r->items[r->start[c]++] = (uint32_t)t;
                }
        }
        if (pass == 0) {
            for (size_t c = 0; c < ncell; c++) r->start[c + 1] += r->start[c];
            r->items = xmalloc(((size_t)r->start[ncell] + 1) * sizeof *r->items);
        } else {
            for (size_t c = ncell; c > 0; c--) r->start[c] = r->start[c - 1];
            r->start[0] = 0;
        }
    }
}

static void ray2_free(ray2 *r)
{
    free(r->start);
    free(r->items);
    free(r->proj);
}

/* Toggles par[part] for every triangle the ray from p crosses; the parts
 * touched are appended to touched[*nt] (each once). */
static void ray2_cast(const ray2 *r, const mesh *m, const parts *ps, const double *p, unsigned char *par,
                      int *touched, int *ntouched, unsigned char *seen)
{
    double q[2];
    shear(r, p, q);
    double fx = floor((q[0] - r->lo[0]) / r->cell[0]), fy = floor((q[1] - r->lo[1]) / r->cell[1]);
    if (fx < 0 || fy < 0 || fx >= r->dim || fy >= r->dim) return;
    size_t c = (size_t)fy * r->dim + (size_t)fx;
    for (uint32_t i = r->start[c]; i < r->start[c + 1]; i++) {
        uint32_t t = r->items[i];
        int part = ps->of_tri[t];
        if (!ps->closed[part]) continue;
        const double(*P)[2] = r->proj[t];
        /* Barycentric coordinates of q in the sheared triangle. */
        double d = (P[1][0] - P[0][0]) * (P[2][1] - P[0][1]) - (P[2][0] - P[0][0]) * (P[1][1] - P[0][1]);
        if (d == 0) continue; /* seen edge-on: the ray glances along it */
        double l1 = ((q[0] - P[0][0]) * (P[2][1] - P[0][1]) - (P[2][0] - P[0][0]) * (q[1] - P[0][1])) / d;
        double l2 = ((P[1][0] - P[0][0]) * (q[1] - P[0][1]) - (q[0] - P[0][0]) * (P[1][1] - P[0][1])) / d;
        double l0 = 1 - l1 - l2;
        if (l0 < 0 || l1 < 0 || l2 < 0) continue;
        const uint32_t *v = m->t + 3 * (size_t)t;
        double at = l0 * vtx(m, v[0])[r->axis] + l1 * vtx(m, v[1])[r->axis] + l2 * vtx(m, v[2])[r->axis];
        if (at <= p[r->axis]) continue;
        par[part] ^= 1;
        if (!seen[part]) seen[part] = 1, touched[(*ntouched)++] = part;
    }
}

/* The closed parts p is inside of (by two rays of three), into in[], their count. */
typedef struct inside_q {
    const mesh *m;
    const parts *ps;
    ray2 rays[3];
    unsigned char *par[3], *seen;
    int *votes, *touched, *in;
} inside_q;

static void inside_init(inside_q *q, const mesh *m, const parts *ps)
{
    q->m = m, q->ps = ps;
    /* Skews of no common measure with any grid a modeller snaps to. */
    ray2_build(&q->rays[0], m, 2, 0.0123456789 * M_SQRT2, 0.0098765432 * M_PI);
    ray2_build(&q->rays[1], m, 0, 0.0111111111 * M_E, -0.0134567891 * M_SQRT2);
    ray2_build(&q->rays[2], m, 1, -0.0105050505 * M_PI, 0.0121212121 * M_E);
    for (int k = 0; k < 3; k++) q->par[k] = xcalloc((size_t)ps->n, 1);
    q->seen = xcalloc((size_t)ps->n, 1);
    q->votes = xcalloc((size_t)ps->n, sizeof *q->votes);
    q->touched = xmalloc(((size_t)ps->n + 1) * sizeof *q->touched);
    q->in = xmalloc(((size_t)ps->n + 1) * sizeof *q->in);
}

static void inside_free(inside_q *q)
{
    for (int k = 0; k < 3; k++) ray2_free(&q->rays[k]), free(q->par[k]);
    free(q->seen), free(q->votes), free(q->touched), free(q->in);
}

static int inside_parts(inside_q *q, const double *p)
{
    int nt = 0, nin = 0;
    for (int k = 0; k < 3; k++) ray2_cast(&q->rays[k], q->m, q->ps, p, q->par[k], q->touched, &nt, q->seen);
    for (int i = 0; i < nt; i++) {
        int part = q->touched[i];
        int v = q->par[0][part] + q->par[1][part] + q->par[2][part];
        if (v >= 2) q->in[nin++] = part;
        q->par[0][part] = q->par[1][part] = q->par[2][part] = 0;
        q->seen[part] = 0;
    }
    return nin;
}

/* ---- the random samples ----------------------------------------------------------- */

static uint64_t splitmix(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static double uniform(uint64_t *s) { return (double)(splitmix(s) >> 11) * 0x1.0p-53; }

typedef struct sample {
    double p[3], n[3]; /* n: its face's unit normal, once needed */
    uint64_t key;      /* its cell in the coverage grid */
    int tri;
} sample;

static int cmp_sample(const void *a, const void *b)
{
    uint64_t x = ((const sample *)a)->key, y = ((const sample *)b)->key;
    return x < y ? -1 : x > y;
}


/* ---- segments along the hull's normals, for samples under ship geometry -------------- */

/* A sample the ship's geometry hides, seen along the hull face's normal: a
 * nurnie standing on the bare hull (its bottom face, which no one sees, is
 * not written) covers the hull under it although no face of it lies within
 * D. One entry per grid cell the segment p .. p + len n passes through. */
typedef struct seg_entry {
    uint64_t key;
    long sample;
} seg_entry;

static int cmp_seg(const void *a, const void *b)
{
    uint64_t x = ((const seg_entry *)a)->key, y = ((const seg_entry *)b)->key;
    return x < y ? -1 : x > y;
}

#define KEY_LIMIT ((1L << 21) - 1)

static uint64_t key_of(long x, long y, long z) { return (uint64_t)x | (uint64_t)y << 21 | (uint64_t)z << 42; }

/* The cells of the segment (Amanatides and Woo's traversal), appended. */
static void seg_cells(const double *glo, double cell, const double *p, const double *n, double len, long sample,
                      seg_entry **e, size_t *ne, size_t *cap)
{
    long c[3], step[3];
    double tmax[3], tdelta[3];
    for (int k = 0; k < 3; k++) {
        double x = (p[k] - glo[k]) / cell;
        c[k] = (long)floor(x);
        step[k] = n[k] > 0 ? 1 : n[k] < 0 ? -1 : 0;
        tdelta[k] = step[k] ? cell / fabs(n[k]) : INFINITY;
        tmax[k] = step[k] > 0   ? ((double)(c[k] + 1) - x) * tdelta[k]
                  : step[k] < 0 ? (x - (double)c[k]) * tdelta[k]
                                : INFINITY;
    }
    for (int guard = 0; guard < 100000; guard++) {
        if (c[0] < 0 || c[1] < 0 || c[2] < 0 || c[0] > KEY_LIMIT || c[1] > KEY_LIMIT || c[2] > KEY_LIMIT) return;
        if (*ne == *cap) {
            *cap = *cap ? 2 * *cap : 4096;
            *e = realloc(*e, *cap * sizeof **e);
            if (!*e) die_oom();
        }
        (*e)[(*ne)++] = (seg_entry){.key = key_of(c[0], c[1], c[2]), .sample = sample};
        int k = tmax[0] <= tmax[1] && tmax[0] <= tmax[2] ? 0 : tmax[1] <= tmax[2] ? 1 : 2;
        if (tmax[k] > len) return;
        c[k] += step[k];
        tmax[k] += tdelta[k];
    }
}

/* Whether the segment p .. p + len n meets triangle abc (Moller and Trumbore). */
static int seg_hits(const double *p, const double *n, double len, const double *a, const double *b, const double *c)
{
    double e1[3], e2[3], h[3], s[3], q[3];
    sub3(e1, b, a), sub3(e2, c, a);
    cross3(h, n, e2);
    double det = dot3(e1, h);
    if (fabs(det) < 1e-300) return 0;
    double inv = 1 / det;
    sub3(s, p, a);
    double u = dot3(s, h) * inv;
    if (u < 0 || u > 1) return 0;
    cross3(q, s, e1);
    double v = dot3(n, q) * inv;
    if (v < 0 || u + v > 1) return 0;
    double t = dot3(e2, q) * inv;
    return t >= 0 && t <= len;
}

/* Binary search: the first index of a key-sorted array whose key is >= key. */
#define LOWER_BOUND(arr, n, k, out)                                                                                    \
    do {                                                                                                               \
        long lo_ = 0, hi_ = (long)(n);                                                                                 \
        while (lo_ < hi_) {                                                                                            \
            long mid_ = (lo_ + hi_) / 2;                                                                               \
            if ((arr)[mid_].key < (k)) lo_ = mid_ + 1;                                                                 \
            else hi_ = mid_;                                                                                           \
        }                                                                                                              \
        (out) = lo_;                                                                                                   \
    } while (0)

/* ---- main --------------------------------------------------------------------------- */

static void usage(void)
{
    fprintf(stderr, "usage: hullcheck HULL.obj SHIP.obj [--height H] [--cover D] [--max-uncovered F] "
                    "[--inside-tol T] [--samples N] [--seed S] [--scale K]\n");
    exit(2);
}

static double num_arg(const char *name, const char *s)
{
    char *e;
    double x = strtod(s, &e);
    if (e == s || *e || !isfinite(x) || x < 0) {
        fprintf(stderr, "hullcheck: %s: '%s' is not a number >= 0\n", name, s);
        exit(2);
    }
    return x;
}

static void parse(int argc, char **argv, opts *o)
{
    *o = (opts){.height = 10, .cover = 0.5, .max_uncovered = 0.005, .inside_tol = 0.01, .scale = 1,
                .samples = 20000, .seed = 1};
    int pos = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (a[0] == '-' && a[1] == '-') {
            if (i + 1 >= argc) usage();
            const char *v = argv[++i];
            if (!strcmp(a, "--height")) o->height = num_arg(a, v);
            else if (!strcmp(a, "--cover")) o->cover = num_arg(a, v);
            else if (!strcmp(a, "--max-uncovered")) o->max_uncovered = num_arg(a, v);
            else if (!strcmp(a, "--inside-tol")) o->inside_tol = num_arg(a, v);
            else if (!strcmp(a, "--scale")) o->scale = num_arg(a, v);
            else if (!strcmp(a, "--samples")) o->samples = (long)num_arg(a, v);
            else if (!strcmp(a, "--seed")) o->seed = (uint64_t)num_arg(a, v);
            else usage();
        } else if (pos == 0) o->hull = a, pos++;
        else if (pos == 1) o->ship = a, pos++;
        else usage();
    }
    if (pos != 2 || !(o->scale > 0) || o->samples < 1 || !(o->cover > 0)) usage();
}

int main(int argc, char **argv)
{
    opts o;
    parse(argc, argv, &o);
    mesh hull, ship;
    int rc = read_mesh(o.hull, o.scale, &hull);
    if (rc == 1) fprintf(stderr, "hullcheck: %s: the hull has no faces\n", o.hull);
    if (rc) return mesh_free(&hull), 2;
    rc = read_mesh(o.ship, 1, &ship);
    if (rc) {
        /* Nothing else can be checked against an empty ship. */
        if (rc == 1) fprintf(stderr, "hullcheck: %s: empty: the ship has no triangles\n", o.ship);
        mesh_free(&hull);
        mesh_free(&ship);
        return rc == 1 ? 1 : 2;
    }
    long failed = 0;

    parts ps;
    find_parts(&hull, &ps);
    int nclosed = 0;
    for (int i = 0; i < ps.n; i++) nclosed += ps.closed[i];
    double diag = 0;
    for (int k = 0; k < 3; k++) diag += (hull.hi[k] - hull.lo[k]) * (hull.hi[k] - hull.lo[k]);
    diag = sqrt(diag);

    /* outside */
    size_t outside = 0;
    double worst_out = 0, ex_out[3] = {0};
    for (size_t i = 0; i < ship.nv; i++) {
        const double *p = vtx(&ship, (uint32_t)i);
        double beyond = 0;
        for (int k = 0; k < 3; k++)
            beyond = fmax(beyond, fmax(hull.lo[k] - o.height - p[k], p[k] - hull.hi[k] - o.height));
        if (beyond > 0) {
            if (beyond > worst_out) worst_out = beyond, memcpy(ex_out, p, sizeof ex_out);
            outside++;
        }
    }
    if (outside) {
        fprintf(stderr, "hullcheck: %s: outside: %zu of %zu vertices beyond the box of %s grown by %g "
                        "(up to %g beyond, at (%g, %g, %g))\n",
                o.ship, outside, ship.nv, o.hull, o.height, worst_out, ex_out[0], ex_out[1], ex_out[2]);
        failed++;
    }

    /* inside */
    grid3 hg;
    grid3_build(&hg, &hull, 48, diag / 4096);
    inside_q iq;
    inside_init(&iq, &hull, &ps);
    size_t inside = 0;
    double ex_in[3] = {0}, deepest = 0;
    int ex_part = -1;
    if (nclosed)
        for (size_t i = 0; i < ship.nv; i++) {
            const double *p = vtx(&ship, (uint32_t)i);
            int n = inside_parts(&iq, p);
            for (int j = 0; j < n; j++)
                if (!near_part(&hg, &hull, &ps, iq.in[j], p, o.inside_tol)) {
                    double d = part_dist(&hg, &hull, &ps, iq.in[j], p, 2 * o.inside_tol, diag);
                    if (d > deepest) deepest = d, memcpy(ex_in, p, sizeof ex_in), ex_part = iq.in[j];
                    inside++;
                    break;
                }
        }
    if (inside) {
        fprintf(stderr, "hullcheck: %s: inside: %zu of %zu vertices deeper than %g inside a closed part of %s "
                        "(the deepest %.3g, at (%g, %g, %g) in part %d of %d)\n",
                o.ship, inside, ship.nv, o.inside_tol, o.hull, deepest, ex_in[0], ex_in[1], ex_in[2], ex_part,
                ps.n);
        failed++;
    }

    /* uncovered: samples area-weighted over the hull's faces */
    double *cum = xmalloc(hull.nt * sizeof *cum), total = 0;
    for (size_t t = 0; t < hull.nt; t++) cum[t] = total += tri_area(&hull, t);
    long ns = o.samples;
    sample *s = xmalloc((size_t)ns * sizeof *s);
    uint64_t rng = o.seed;
    double cell = fmax(o.cover, diag / 256);
    double glo[3];
    /* Room below the hull for segments and ship geometry reaching H beyond it. */
    for (int k = 0; k < 3; k++) glo[k] = hull.lo[k] - o.height - 2 * cell;
    long nsamp = 0, exempt = 0;
    for (long i = 0; i < ns; i++) {
        double x = uniform(&rng) * total;
        size_t a = 0, b = hull.nt - 1;
        while (a < b) {
            size_t mid = (a + b) / 2;
            if (cum[mid] < x) a = mid + 1;
            else b = mid;
        }
        double r1 = sqrt(uniform(&rng)), r2 = uniform(&rng);
        const uint32_t *v = hull.t + 3 * a;
        double p[3];
        for (int k = 0; k < 3; k++)
            p[k] = (1 - r1) * vtx(&hull, v[0])[k] + r1 * (1 - r2) * vtx(&hull, v[1])[k] + r1 * r2 * vtx(&hull, v[2])[k];
        /* Hidden inside another closed part (and not on its surface): exempt. */
        int n = inside_parts(&iq, p), hidden = 0;
        for (int j = 0; j < n && !hidden; j++)
            if (iq.in[j] != ps.of_tri[a] && !near_part(&hg, &hull, &ps, iq.in[j], p, diag * 1e-6)) hidden = 1;
        if (hidden) {
            exempt++;
            continue;
        }
        sample *q = &s[nsamp++];
        memcpy(q->p, p, sizeof p);
        q->tri = (int)a;
        uint64_t c[3];
        for (int k = 0; k < 3; k++) c[k] = (uint64_t)floor((p[k] - glo[k]) / cell);
        q->key = key_of((long)c[0], (long)c[1], (long)c[2]);
    }
    free(cum);
    qsort(s, (size_t)nsamp, sizeof *s, cmp_sample);
    unsigned char *covered = xcalloc((size_t)nsamp, 1);
    double c2 = o.cover * o.cover;
    for (size_t t = 0; t < ship.nt; t++) {
        double lo[3], hi[3];
        long a[3], b[3];
        tri_box(&ship, t, lo, hi);
        int skip = 0;
        for (int k = 0; k < 3; k++) {
            a[k] = (long)floor((lo[k] - o.cover - glo[k]) / cell);
            b[k] = (long)floor((hi[k] + o.cover - glo[k]) / cell);
            if (b[k] < 0 || a[k] > KEY_LIMIT) skip = 1;
            a[k] = a[k] < 0 ? 0 : a[k], b[k] = b[k] > KEY_LIMIT ? KEY_LIMIT : b[k];
        }
        if (skip) continue;
        const uint32_t *v = ship.t + 3 * t;
        for (long z = a[2]; z <= b[2]; z++)
            for (long y = a[1]; y <= b[1]; y++)
                for (long x = a[0]; x <= b[0]; x++) {
                    uint64_t key = key_of(x, y, z);
                    long i;
                    LOWER_BOUND(s, nsamp, key, i);
                    for (; i < nsamp && s[i].key == key; i++)
                        if (!covered[i] &&
                            dist2_tri(s[i].p, vtx(&ship, v[0]), vtx(&ship, v[1]), vtx(&ship, v[2])) <= c2)
                            covered[i] = 1;
                }
    }
    /* The samples still bare: covered if the ship stands over them, within
     * H along their face's normal. */
    seg_entry *se = NULL;
    size_t nse = 0, cap_se = 0;
    for (long i = 0; i < nsamp; i++) {
        if (covered[i]) continue;
        double e1[3], e2[3], nrm[3];
        const uint32_t *v = hull.t + 3 * (size_t)s[i].tri;
        sub3(e1, vtx(&hull, v[1]), vtx(&hull, v[0]));
        sub3(e2, vtx(&hull, v[2]), vtx(&hull, v[0]));
        cross3(nrm, e1, e2);
        double l = sqrt(dot3(nrm, nrm));
        for (int k = 0; k < 3; k++) s[i].n[k] = nrm[k] / l;
        seg_cells(glo, cell, s[i].p, s[i].n, o.height, i, &se, &nse, &cap_se);
    }
    if (nse) {
        qsort(se, nse, sizeof *se, cmp_seg);
        for (size_t t = 0; t < ship.nt; t++) {
            double lo[3], hi[3];
            long a[3], b[3];
            tri_box(&ship, t, lo, hi);
            int skip = 0;
            for (int k = 0; k < 3; k++) {
                a[k] = (long)floor((lo[k] - glo[k]) / cell);
                b[k] = (long)floor((hi[k] - glo[k]) / cell);
                if (b[k] < 0 || a[k] > KEY_LIMIT) skip = 1;
                a[k] = a[k] < 0 ? 0 : a[k], b[k] = b[k] > KEY_LIMIT ? KEY_LIMIT : b[k];
            }
            if (skip) continue;
            const uint32_t *v = ship.t + 3 * t;
            for (long z = a[2]; z <= b[2]; z++)
                for (long y = a[1]; y <= b[1]; y++)
                    for (long x = a[0]; x <= b[0]; x++) {
                        uint64_t key = key_of(x, y, z);
                        long i;
                        LOWER_BOUND(se, nse, key, i);
                        for (; i < (long)nse && se[i].key == key; i++) {
                            const sample *q = &s[se[i].sample];
                            if (!covered[se[i].sample] && seg_hits(q->p, q->n, o.height, vtx(&ship, v[0]),
                                                                   vtx(&ship, v[1]), vtx(&ship, v[2])))
                                covered[se[i].sample] = 2;
                        }
                    }
        }
    }
    free(se);
    long uncovered = 0, hidden = 0;
    double ex_un[3] = {0};
    for (long i = 0; i < nsamp; i++) hidden += covered[i] == 2;
    for (long i = 0; i < nsamp; i++)
        if (!covered[i]) {
            if (!uncovered) memcpy(ex_un, s[i].p, sizeof ex_un);
            uncovered++;
        }
    double frac = nsamp ? (double)uncovered / (double)nsamp : 0;
    if (frac > o.max_uncovered) {
        fprintf(stderr, "hullcheck: %s: uncovered: %.2f%% of the surface of %s (%ld of %ld samples farther than %g "
                        "from the ship, e.g. (%g, %g, %g)), more than %g%%\n",
                o.ship, 100 * frac, o.hull, uncovered, nsamp, o.cover, ex_un[0], ex_un[1], ex_un[2],
                100 * o.max_uncovered);
        failed++;
    }
    printf("hullcheck: %s on %s: %zu vertices, %zu triangles; hull %zu triangles in %d parts (%d closed); "
           "%zu outside, %zu inside; %.3f%% uncovered (%ld of %ld samples; %ld covered from above; "
           "%ld hidden in the hull, exempt)%s\n",
           o.ship, o.hull, ship.nv, ship.nt, hull.nt, ps.n, nclosed, outside, inside, 100 * frac, uncovered, nsamp,
           hidden, exempt, failed ? "" : ": ok");
    free(covered);
    free(s);
    inside_free(&iq);
    free(hg.start), free(hg.items);
    free(ps.of_tri), free(ps.closed);
    mesh_free(&hull);
    mesh_free(&ship);
    return failed ? 1 : 0;
}
