/* nn_hull_overlap: see nn_hull_overlap.h. */
#include "nn_hull_overlap.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

struct nn_hull_parts {
    const nn_hull_mesh *m;
    const nn_hull_topo *t;
    int n;         /* components */
    double *box;   /* 6 per component: lo, hi */
    int *start;    /* faces of component c: tris[start[c] .. start[c + 1]) */
    int *tris;
    /* The closed components by where their boxes are: a grid of G^3 cells
     * over the mesh's box, cell k's components cell_comp[cell_start[k] ..
     * cell_start[k + 1]); components too big for the grid (more than
     * MAX_SPAN cells) in `big`, tried for every region. So a hull of many
     * parts costs each region only the parts near it. */
    int G;
    double lo[3], cell[3];
    int *cell_start, *cell_comp, *big, nbig;
    int *stamp, *cand; /* per component: the last query that met it; the candidates of one query */
    int query;
};

#define MAX_SPAN 512

void nn_hull_parts_free(nn_hull_parts *p)
{
    if (!p) return;
    free(p->box);
    free(p->start);
    free(p->tris);
    free(p->cell_start);
    free(p->cell_comp);
    free(p->big);
    free(p->stamp);
    free(p->cand);
    free(p);
}

/* The cells box b covers (grown by `grow`), clamped to the grid. */
static long cell_range(const nn_hull_parts *p, const double *b, double grow, int *r)
{
    long n = 1;
    for (int k = 0; k < 3; k++) {
        double a0 = (b[k] - grow - p->lo[k]) / p->cell[k], a1 = (b[3 + k] + grow - p->lo[k]) / p->cell[k];
        r[k] = a0 < 0 ? 0 : a0 >= p->G ? p->G - 1 : (int)a0;
        r[3 + k] = a1 < 0 ? 0 : a1 >= p->G ? p->G - 1 : (int)a1;
        n *= r[3 + k] - r[k] + 1;
    }
    return n;
}

static int grid_build(nn_hull_parts *p)
{
    int nclosed = 0;
    for (int c = 0; c < p->n; c++) nclosed += p->t->closed[c] != 0;
    int G = (int)ceil(cbrt((double)nclosed) * 2);
    p->G = G < 1 ? 1 : G > 64 ? 64 : G;
    for (int k = 0; k < 3; k++) {
        p->lo[k] = p->t->lo[k];
        p->cell[k] = (p->t->hi[k] - p->t->lo[k]) / p->G;
        if (!(p->cell[k] > 0)) p->cell[k] = 1;
    }
    size_t ncell = (size_t)p->G * p->G * p->G;
    p->cell_start = calloc(ncell + 1, sizeof(int));
    p->big = malloc(((size_t)p->n + 1) * sizeof(int));
    p->stamp = calloc((size_t)p->n + 1, sizeof(int));
    p->cand = malloc(((size_t)p->n + 1) * sizeof(int));
    if (!p->cell_start || !p->big || !p->stamp || !p->cand) return -1;
    size_t total = 0;
    for (int pass = 0; pass < 2; pass++) {
        for (int c = 0; c < p->n; c++) {
            if (!p->t->closed[c]) continue;
            int r[6];
            long n = cell_range(p, p->box + 6 * c, 0, r);
            if (n > MAX_SPAN) {
                if (pass == 0) p->big[p->nbig++] = c;
                continue;
            }
            for (int i = r[0]; i <= r[3]; i++)
                for (int j = r[1]; j <= r[4]; j++)
                    for (int k = r[2]; k <= r[5]; k++) {
                        size_t cell = ((size_t)i * p->G + j) * p->G + k;
                        if (pass == 0) p->cell_start[cell + 1]++, total++;
                        else p->cell_comp[p->cell_start[cell]++] = c;
                    }
        }
        if (pass == 0) {
            for (size_t k = 0; k < ncell; k++) p->cell_start[k + 1] += p->cell_start[k];
            p->cell_comp = malloc((total + 1) * sizeof(int));
            if (!p->cell_comp) return -1;
        }
    }
    /* The second pass moved each start to the next cell's: shift back. */
    memmove(p->cell_start + 1, p->cell_start, ncell * sizeof(int));
    p->cell_start[0] = 0;
    return 0;
}

static int cmp_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return x < y ? -1 : x > y;
}

/* The closed components whose boxes may meet box b (grown by grow), in
 * increasing order, into p->cand. Their count. */
static int near(nn_hull_parts *p, const double *b, double grow)
{
    int r[6], n = 0;
    p->query++;
    long cells = cell_range(p, b, grow, r);
    if (cells > MAX_SPAN * 8) {
        for (int c = 0; c < p->n; c++)
            if (p->t->closed[c]) p->cand[n++] = c;
        return n;
    }
    for (int i = 0; i < p->nbig; i++) p->stamp[p->big[i]] = p->query, p->cand[n++] = p->big[i];
    for (int i = r[0]; i <= r[3]; i++)
        for (int j = r[1]; j <= r[4]; j++)
            for (int k = r[2]; k <= r[5]; k++) {
                size_t cell = ((size_t)i * p->G + j) * p->G + k;
                for (int e = p->cell_start[cell]; e < p->cell_start[cell + 1]; e++) {
                    int c = p->cell_comp[e];
                    if (p->stamp[c] != p->query) p->stamp[c] = p->query, p->cand[n++] = c;
                }
            }
    qsort(p->cand, (size_t)n, sizeof(int), cmp_int);
    return n;
}

nn_hull_parts *nn_hull_parts_new(const nn_hull_mesh *m, const nn_hull_topo *t)
{
    nn_hull_parts *p = calloc(1, sizeof *p);
    if (!p) return NULL;
    p->m = m;
    p->t = t;
    p->n = t->ncomp;
    p->box = malloc(6 * (size_t)p->n * sizeof(double));
    p->start = calloc((size_t)p->n + 1, sizeof(int));
    p->tris = malloc(((size_t)m->ntris + 1) * sizeof(int));
    if (!p->box || !p->start || !p->tris) {
        nn_hull_parts_free(p);
        return NULL;
    }
    for (int c = 0; c < p->n; c++)
        for (int k = 0; k < 3; k++) p->box[6 * c + k] = INFINITY, p->box[6 * c + 3 + k] = -INFINITY;
    for (int f = 0; f < m->ntris; f++) {
        int c = t->comp[f];
        p->start[c + 1]++;
        for (int j = 0; j < 3; j++) {
            const double *q = m->pos + 3 * (size_t)m->tri[3 * (size_t)f + j];
            for (int k = 0; k < 3; k++) {
                if (q[k] < p->box[6 * c + k]) p->box[6 * c + k] = q[k];
                if (q[k] > p->box[6 * c + 3 + k]) p->box[6 * c + 3 + k] = q[k];
            }
        }
    }
    for (int c = 0; c < p->n; c++) p->start[c + 1] += p->start[c];
    int *fill = malloc(((size_t)p->n + 1) * sizeof(int));
    if (!fill) {
        nn_hull_parts_free(p);
        return NULL;
    }
    memcpy(fill, p->start, ((size_t)p->n + 1) * sizeof(int));
    for (int f = 0; f < m->ntris; f++) p->tris[fill[t->comp[f]]++] = f;
    free(fill);
    if (grid_build(p)) {
        nn_hull_parts_free(p);
        return NULL;
    }
    return p;
}

typedef struct seg {
    uint64_t from, to; /* the edges (lower vertex << 32 | upper) it starts and ends on */
    double a[2], b[2];
    int used;
} seg;

static int cmp_seg(const void *x, const void *y)
{
    const seg *p = x, *q = y;
    return p->from < q->from ? -1 : p->from > q->from;
}

static uint64_t edge_key(int a, int b) { return a < b ? (uint64_t)a << 32 | (uint32_t)b : (uint64_t)b << 32 | (uint32_t)a; }

/* Where the plane (signed distances da, db) crosses the edge a-b, computed
 * from the lower-numbered end so that both faces on the edge get the same
 * point. */
static void cross_point(const double *pa, const double *pb, double da, double db, int ia, int ib, double *out)
{
    if (ia > ib) {
        const double *t = pa;
        pa = pb, pb = t;
        double s = da;
        da = db, db = s;
    }
    double w = da / (da - db);
    for (int k = 0; k < 3; k++) out[k] = pa[k] + w * (pb[k] - pa[k]);
}

/* Component c sliced by the plane n . p = d + h, into rect's (s, t). */
static int slice(const nn_hull_parts *P, int c, const double *n, double d, const nn_hull_rect *rect, nn_poly *out)
{
    const nn_hull_mesh *m = P->m;
    int nf = P->start[c + 1] - P->start[c];
    seg *s = malloc(((size_t)nf + 1) * sizeof *s);
    if (!s) return -1;
    int ns = 0;
    for (int i = P->start[c]; i < P->start[c + 1]; i++) {
        int f = P->tris[i];
        const int *v = m->tri + 3 * (size_t)f;
        double dist[3];
        const double *q[3];
        for (int k = 0; k < 3; k++) {
            q[k] = m->pos + 3 * (size_t)v[k];
            dist[k] = n[0] * q[k][0] + n[1] * q[k][1] + n[2] * q[k][2] - d;
            /* A corner exactly on the plane counts as above it: no segment
             * ever ends at a corner. */
            if (dist[k] == 0) dist[k] = 1e-300;
        }
        int pos = (dist[0] > 0) + (dist[1] > 0) + (dist[2] > 0);
        if (pos == 0 || pos == 3) continue;
        /* The lone corner k; the segment crosses edges (k, k+1) and (k+2, k). */
        int k = 0;
        for (int j = 0; j < 3; j++)
            if ((dist[j] > 0) == (pos == 1)) k = j;
        int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        double p1[3], p2[3];
        cross_point(q[k], q[k1], dist[k], dist[k1], v[k], v[k1], p1);
        cross_point(q[k2], q[k], dist[k2], dist[k], v[k2], v[k], p2);
        /* Solid on the left: the face's normal points out of the solid, so
         * the segment runs along n x face normal. */
        double fn[3], e1[3] = {q[k1][0] - q[k][0], q[k1][1] - q[k][1], q[k1][2] - q[k][2]},
                      e2[3] = {q[k2][0] - q[k][0], q[k2][1] - q[k][1], q[k2][2] - q[k][2]};
        fn[0] = e1[1] * e2[2] - e1[2] * e2[1];
        fn[1] = e1[2] * e2[0] - e1[0] * e2[2];
        fn[2] = e1[0] * e2[1] - e1[1] * e2[0];
        double dir[3] = {n[1] * fn[2] - n[2] * fn[1], n[2] * fn[0] - n[0] * fn[2], n[0] * fn[1] - n[1] * fn[0]};
        double go = (p2[0] - p1[0]) * dir[0] + (p2[1] - p1[1]) * dir[1] + (p2[2] - p1[2]) * dir[2];
        seg *g = &s[ns++];
        uint64_t ka = edge_key(v[k], v[k1]), kb = edge_key(v[k2], v[k]);
        const double *from = go >= 0 ? p1 : p2, *to = go >= 0 ? p2 : p1;
        g->from = go >= 0 ? ka : kb;
        g->to = go >= 0 ? kb : ka;
        for (int j = 0; j < 2; j++) {
            const double *ax = j ? rect->v : rect->u;
            g->a[j] = (from[0] - rect->o[0]) * ax[0] + (from[1] - rect->o[1]) * ax[1] + (from[2] - rect->o[2]) * ax[2];
            g->b[j] = (to[0] - rect->o[0]) * ax[0] + (to[1] - rect->o[1]) * ax[1] + (to[2] - rect->o[2]) * ax[2];
        }
        g->used = 0;
    }
    qsort(s, (size_t)ns, sizeof *s, cmp_seg);
    double *xy = malloc(2 * ((size_t)ns + 1) * sizeof(double));
    if (!xy) {
        free(s);
        return -1;
    }
    for (int i = 0; i < ns; i++) {
        if (s[i].used) continue;
        int n2 = 0, cur = i;
        while (cur >= 0 && !s[cur].used) {
            s[cur].used = 1;
            xy[2 * n2] = s[cur].a[0], xy[2 * n2 + 1] = s[cur].a[1], n2++;
            int lo = 0, hi = ns;
            while (lo < hi) {
                int mid = (lo + hi) / 2;
                if (s[mid].from < s[cur].to) lo = mid + 1;
                else hi = mid;
            }
            cur = lo < ns && s[lo].from == s[cur].to ? lo : -1;
        }
        if (n2 >= 3 && nn_poly_add_ring(out, xy, (size_t)n2)) {
            free(xy), free(s);
            return -1;
        }
    }
    free(xy);
    free(s);
    return 0;
}

/* p without its rings of (next to) no area, which Clipper drops, into out. */
static int solid_rings(const nn_poly *p, nn_poly *out)
{
    nn_poly_clear(out);
    for (int r = 0; r < p->nrings; r++)
        if (fabs(nn_poly_ring_area(p, r)) > 1e-10 &&
            nn_poly_add_ring(out, p->xy + 2 * nn_poly_ring_start(p, r), nn_poly_ring_count(p, r)))
            return -1;
    return 0;
}

/* nn_clip, which Clipper fails when it is left with no subject (none given,
 * or only rings of no area, as a slice through an edge gives): such operands
 * answered here. */
static int clip(const nn_poly *a0, const nn_poly *b0, enum nn_clip_op op, nn_poly *out)
{
    nn_poly a = {0}, b = {0};
    int rc = solid_rings(a0, &a) || solid_rings(b0, &b) ? -1 : 0;
    if (!rc && a.nrings == 0) {
        nn_poly_clear(out);
        nn_poly none = {0};
        if (op != NN_CLIP_AND && op != NN_CLIP_MINUS && b.nrings) rc = nn_clip(&b, &none, NN_CLIP_OR, 0, out);
    } else if (!rc) {
        rc = nn_clip(&a, &b, op, 0, out);
    }
    nn_poly_free(&a);
    nn_poly_free(&b);
    return rc;
}

/* a op b into a (b unchanged). */
static int apply(nn_poly *a, const nn_poly *b, enum nn_clip_op op)
{
    nn_poly out = {0};
    if (clip(a, b, op, &out)) {
        nn_poly_free(&out);
        return -1;
    }
    nn_poly_free(a);
    *a = out;
    return 0;
}

/* Moves every point of p by (ds, dt). */
static void shift(nn_poly *p, double ds, double dt)
{
    for (size_t i = 0; i < p->npts; i++) p->xy[2 * i] += ds, p->xy[2 * i + 1] += dt;
}

/* Clipper's results tidied: points within eps of the line through their
 * neighbours dropped (the quantum leaves near-collinear points where two
 * cuts meet, and where they fall depends on the sweep, so mirror images
 * would differ), rings left with no area dropped. In place. */
static int tidy(nn_poly *p, double eps)
{
    nn_poly out = {0};
    double *xy = malloc(2 * (p->npts + 1) * sizeof(double));
    if (!xy) return -1;
    for (int r = 0; r < p->nrings; r++) {
        size_t s0 = nn_poly_ring_start(p, r), n = nn_poly_ring_count(p, r), k = 0;
        for (size_t i = 0; i < n + 2; i++) {
            const double *q = p->xy + 2 * (s0 + i % n);
            if (i >= n && k < 3) break;
            for (;;) {
                if (k < 2) break;
                const double *a = xy + 2 * (k - 2), *b = xy + 2 * (k - 1);
                double dx = q[0] - a[0], dy = q[1] - a[1], len = sqrt(dx * dx + dy * dy);
                double d = len > 0 ? fabs((b[0] - a[0]) * dy - (b[1] - a[1]) * dx) / len
                                   : sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]));
                if (d >= eps) break;
                k--;
            }
            if (i < n) xy[2 * k] = q[0], xy[2 * k + 1] = q[1], k++;
            else {
                /* Wrapping round: the first points are tested against the last. */
                if (k >= 3) {
                    const double *a = xy + 2 * (k - 1), *b = xy, *c = xy + 2;
                    double dx = c[0] - a[0], dy = c[1] - a[1], len = sqrt(dx * dx + dy * dy);
                    double d = len > 0 ? fabs((b[0] - a[0]) * dy - (b[1] - a[1]) * dx) / len : 0;
                    if (d < eps) memmove(xy, xy + 2, 2 * (k - 1) * sizeof(double)), k--;
                }
            }
        }
        nn_poly one = {0};
        if (k >= 3 && nn_poly_add_ring(&one, xy, k)) {
            free(xy);
            nn_poly_free(&out);
            return -1;
        }
        if (k >= 3 && fabs(nn_poly_ring_area(&one, 0)) > eps * eps && nn_poly_add_ring(&out, xy, k)) {
            nn_poly_free(&one);
            free(xy);
            nn_poly_free(&out);
            return -1;
        }
        nn_poly_free(&one);
    }
    free(xy);
    nn_poly_free(p);
    *p = out;
    return 0;
}

/* Drops the pieces (outer ring and holes) of p thinner than `thin` (twice
 * the area over the perimeter): slivers where a wall is sliced at two
 * heights carry nothing. */
static int drop_thin(nn_poly *p, double thin)
{
    nn_poly out = {0};
    for (int g0 = 0; g0 < p->nrings; g0 = nn_poly_group_end(p, g0)) {
        size_t s0 = nn_poly_ring_start(p, g0), n = nn_poly_ring_count(p, g0);
        double per = 0;
        for (size_t i = 0; i < n; i++) {
            const double *a = p->xy + 2 * (s0 + i), *b = p->xy + 2 * (s0 + (i + 1) % n);
            per += sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]));
        }
        double area = 0;
        for (int r = g0; r < nn_poly_group_end(p, g0); r++) area += nn_poly_ring_area(p, r);
        if (per > 0 && 2 * area / per < thin) continue;
        for (int r = g0; r < nn_poly_group_end(p, g0); r++)
            if (nn_poly_add_ring(&out, p->xy + 2 * nn_poly_ring_start(p, r), nn_poly_ring_count(p, r))) {
                nn_poly_free(&out);
                return -1;
            }
    }
    nn_poly_free(p);
    *p = out;
    return 0;
}

int nn_hull_overlap_cut(nn_hull_parts *P, const nn_hull_regions *g, int ri, const nn_hull_rect *rect, nn_poly *poly,
                        nn_poly *quiet, int *cut)
{
    static const double slab[NN_HULL_SLAB_CUTS] = NN_HULL_SLAB;
    *cut = 0;
    if (quiet) nn_poly_clear(quiet);
    const nn_hull_region *r = &g->r[ri];
    double eps = P->t->diag * 1e-5, reach = quiet ? slab[NN_HULL_SLAB_CUTS - 1] : 0;
    /* The region's own box (and the slab over it), to skip parts nowhere near it. */
    double lo[3], hi[3];
    for (int k = 0; k < 3; k++) {
        double c[4] = {rect->o[k], rect->o[k] + rect->size[0] * rect->u[k], rect->o[k] + rect->size[1] * rect->v[k],
                       rect->o[k] + rect->size[0] * rect->u[k] + rect->size[1] * rect->v[k]};
        lo[k] = fmin(fmin(c[0], c[1]), fmin(c[2], c[3])) - eps - reach;
        hi[k] = fmax(fmax(c[0], c[1]), fmax(c[2], c[3])) + eps + reach;
    }
    /* Clipping is done about the rectangle's centre: rounding to the quantum
     * is then the same on both sides of a region the mirror plane cuts, so
     * its two halves stay mirror images. */
    double hs = rect->size[0] / 2, ht = rect->size[1] / 2;
    nn_hull_rect cr = *rect;
    for (int k = 0; k < 3; k++) cr.o[k] += hs * rect->u[k] + ht * rect->v[k];
    nn_poly sec = {0}, hid = {0}, over = {0}, none = {0}, work = {0}, q = {0};
    int rc = nn_poly_copy(&work, poly);
    shift(&work, -hs, -ht);
    double box[6] = {lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]};
    int ncand = rc ? 0 : near(P, box, 0);
    for (int ci = 0; ci < ncand && !rc; ci++) {
        int c = P->cand[ci];
        /* The region's own part may lean over it too (a wall at an acute
         * angle to its deck), but there the two regions share an edge, whose
         * seam the engine finds and keeps detail apart along: cutting a bare
         * strip would lose the seam. */
        if (c == r->comp || !P->t->closed[c]) continue;
        const double *b = P->box + 6 * c;
        int apart = 0;
        for (int k = 0; k < 3; k++) apart |= b[k] > hi[k] || b[3 + k] < lo[k];
        if (apart) continue;
        /* Just above the plane: where the part covers the face. Just below
         * too when the part is the lower-numbered: a face flush with one of
         * its own is the part's to keep. */
        nn_poly_clear(&sec);
        if (slice(P, c, r->n, r->d + eps, &cr, &sec) || (c < r->comp && slice(P, c, r->n, r->d - eps, &cr, &sec)) ||
            clip(&sec, &none, NN_CLIP_OR, &over) || apply(&hid, &over, NN_CLIP_OR)) {
            rc = -1;
            break;
        }
        if (!quiet) continue;
        for (int h = 0; h < NN_HULL_SLAB_CUTS && !rc; h++) {
            nn_poly_clear(&sec);
            if (slice(P, c, r->n, r->d + slab[h], &cr, &sec) || clip(&sec, &none, NN_CLIP_OR, &over) ||
                apply(&q, &over, NN_CLIP_OR))
                rc = -1;
        }
    }
    double before = nn_poly_area(&work), tol = 1e-9 * (before > 1 ? before : 1);
    double teps = 1e-5 * fmax(1, fmax(rect->size[0], rect->size[1]));
    if (!rc && hid.nrings) {
        if (apply(&work, &hid, NN_CLIP_MINUS) || tidy(&work, teps)) rc = -1;
        else if (fabs(nn_poly_area(&work) - before) > tol) *cut = 1;
    }
    if (!rc && q.nrings) {
        /* What is left under the slab's cross-sections: plates only. */
        if (apply(&q, &work, NN_CLIP_AND) || tidy(&q, teps) || drop_thin(&q, 0.05)) rc = -1;
        else if (nn_poly_area(&q) > tol) {
            if (apply(&work, &q, NN_CLIP_MINUS) || tidy(&work, teps)) rc = -1;
            *cut = 1;
        } else {
            nn_poly_clear(&q);
        }
    }
    if (!rc && *cut) {
        shift(&work, hs, ht);
        shift(&q, hs, ht);
        nn_poly_free(poly);
        *poly = work;
        work = (nn_poly){0};
        if (quiet) {
            nn_poly_free(quiet);
            *quiet = q;
            q = (nn_poly){0};
        }
    }
    nn_poly_free(&work);
    nn_poly_free(&q);
    nn_poly_free(&sec);
    nn_poly_free(&hid);
    nn_poly_free(&over);
    return rc;
}
