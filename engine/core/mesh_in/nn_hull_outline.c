/* nn_hull_outline: see nn_hull_outline.h. */
#include "nn_hull_outline.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

void nn_hull_loops_free(nn_hull_loops *l)
{
    free(l->v);
    free(l->end);
    memset(l, 0, sizeof *l);
}

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void cross3(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}
static void unit3(double *a)
{
    double l = sqrt(dot3(a, a));
    if (l > 0) a[0] /= l, a[1] /= l, a[2] /= l;
}

void nn_hull_plane_basis(const double *n, double *e0, double *e1)
{
    /* The world axis least along n, made perpendicular. */
    double ax[3] = {0, 0, 0};
    int k = fabs(n[0]) <= fabs(n[1]) && fabs(n[0]) <= fabs(n[2]) ? 0 : fabs(n[1]) <= fabs(n[2]) ? 1 : 2;
    ax[k] = 1;
    double d = dot3(ax, n);
    for (int i = 0; i < 3; i++) e0[i] = ax[i] - d * n[i];
    unit3(e0);
    cross3(n, e0, e1);
}

typedef struct he {
    int a, b;
} he;

static int cmp_he(const void *x, const void *y)
{
    const he *p = x, *q = y;
    if (p->a != q->a) return p->a < q->a ? -1 : 1;
    return p->b < q->b ? -1 : p->b > q->b;
}

static int find_first(const he *e, int n, int a)
{
    int lo = 0, hi = n;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        if (e[mid].a < a) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

int nn_hull_loops_find(const nn_hull_mesh *m, const nn_hull_topo *t, const nn_hull_regions *g, int ri, nn_hull_loops *out)
{
    memset(out, 0, sizeof *out);
    const nn_hull_region *r = &g->r[ri];
    size_t cap = 3 * (size_t)r->count;
    he *e = malloc(cap * sizeof *e);
    if (!e) return -1;
    int n = 0;
    for (int i = r->first; i < r->first + r->count; i++) {
        int f = g->tris[i];
        for (int k = 0; k < 3; k++) {
            int h = t->adj[3 * (size_t)f + k];
            if (h >= 0 && g->of[h] == ri) continue;
            e[n].a = m->tri[3 * (size_t)f + k];
            e[n].b = m->tri[3 * (size_t)f + (k + 1) % 3];
            n++;
        }
    }
    qsort(e, (size_t)n, sizeof *e, cmp_he);
    /* An edge the region has both ways (faces either side of a non-manifold
     * edge, a fin standing on a deck) is inside it, not a boundary. */
    unsigned char *used = calloc((size_t)n + 1, 1);
    out->v = malloc(((size_t)n + 1) * sizeof(int));
    out->end = malloc(((size_t)n + 1) * sizeof(int));
    if (!used || !out->v || !out->end) {
        free(e), free(used);
        nn_hull_loops_free(out);
        return -1;
    }
    for (int i = 0; i < n; i++) {
        int j = find_first(e, n, e[i].b);
        for (; j < n && e[j].a == e[i].b; j++)
            if (e[j].b == e[i].a && !used[j] && !used[i] && j != i) {
                used[i] = used[j] = 1;
                break;
            }
    }
    double e0[3], e1[3];
    nn_hull_plane_basis(r->n, e0, e1);
    for (int s = 0; s < n; s++) {
        if (used[s]) continue;
        int cur = s;
        for (;;) {
            used[cur] = 1;
            out->v[out->nv++] = e[cur].a;
            int b = e[cur].b, best = -1;
            double best_ang = 10;
            const double *pb = m->pos + 3 * (size_t)b, *pa = m->pos + 3 * (size_t)e[cur].a;
            double rd[3] = {pa[0] - pb[0], pa[1] - pb[1], pa[2] - pb[2]};
            double rx = dot3(rd, e0), ry = dot3(rd, e1);
            for (int j = find_first(e, n, b); j < n && e[j].a == b; j++) {
                if (used[j] && j != s) continue;
                const double *pc = m->pos + 3 * (size_t)e[j].b;
                double dd[3] = {pc[0] - pb[0], pc[1] - pb[1], pc[2] - pb[2]};
                double dx = dot3(dd, e0), dy = dot3(dd, e1);
                /* Clockwise from the way back: keeps the region's wedges apart. */
                double ang = -atan2(rx * dy - ry * dx, rx * dx + ry * dy);
                if (ang <= 0) ang += 2 * M_PI;
                if (ang < best_ang) best_ang = ang, best = j;
            }
            if (best < 0 || best == s) break;
            cur = best;
        }
        out->end[out->n++] = out->nv;
    }
    free(e);
    free(used);
    return 0;
}

/* Points of all loops in the temporary plane basis. */
static double *loop_xy(const nn_hull_mesh *m, const nn_hull_loops *l, const double *e0, const double *e1)
{
    double *xy = malloc(2 * ((size_t)l->nv + 1) * sizeof(double));
    if (!xy) return NULL;
    for (int i = 0; i < l->nv; i++) {
        const double *p = m->pos + 3 * (size_t)l->v[i];
        xy[2 * i] = dot3(p, e0);
        xy[2 * i + 1] = dot3(p, e1);
    }
    return xy;
}

static int cmp_pt(const void *x, const void *y)
{
    const double *p = x, *q = y;
    if (p[0] != q[0]) return p[0] < q[0] ? -1 : 1;
    return p[1] < q[1] ? -1 : p[1] > q[1];
}

static double cr2(const double *o, const double *a, const double *b)
{
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

/* Monotone chain; the hull is written over pts' first h points. */
static int convex_hull(double *pts, int n, double *hull)
{
    qsort(pts, (size_t)n, 2 * sizeof(double), cmp_pt);
    int k = 0;
    for (int i = 0; i < n; i++) {
        while (k >= 2 && cr2(hull + 2 * (k - 2), hull + 2 * (k - 1), pts + 2 * i) <= 0) k--;
        hull[2 * k] = pts[2 * i], hull[2 * k + 1] = pts[2 * i + 1], k++;
    }
    for (int i = n - 2, lo = k + 1; i >= 0; i--) {
        while (k >= lo && cr2(hull + 2 * (k - 2), hull + 2 * (k - 1), pts + 2 * i) <= 0) k--;
        hull[2 * k] = pts[2 * i], hull[2 * k + 1] = pts[2 * i + 1], k++;
    }
    return k > 1 ? k - 1 : k;
}

/* Of u's four quarter turns in the plane, the one pointing most along +x,
 * then +y, then +z: a stable choice that keeps grids world-aligned where the
 * hull is. */
static void canonical(const double *n, const double *w, double *u, double *v)
{
    double c[4][3], nw[3];
    cross3(n, w, nw);
    for (int i = 0; i < 3; i++) c[0][i] = w[i], c[1][i] = nw[i], c[2][i] = -w[i], c[3][i] = -nw[i];
    int best = 0;
    for (int k = 1; k < 4; k++) {
        for (int i = 0; i < 3; i++) {
            double d = c[k][i] - c[best][i];
            if (d > 1e-9) {
                best = k;
                break;
            }
            if (d < -1e-9) break;
        }
    }
    memcpy(u, c[best], 3 * sizeof(double));
    cross3(n, u, v);
}

void nn_hull_rect_fit(const nn_hull_mesh *m, const nn_hull_region *r, const nn_hull_loops *l, const double *u, const double *v,
                      nn_hull_rect *out)
{
    double smin = INFINITY, smax = -INFINITY, tmin = INFINITY, tmax = -INFINITY;
    for (int i = 0; i < l->nv; i++) {
        const double *p = m->pos + 3 * (size_t)l->v[i];
        double d[3] = {p[0] - r->c[0], p[1] - r->c[1], p[2] - r->c[2]};
        double s = dot3(d, u), t = dot3(d, v);
        if (s < smin) smin = s;
        if (s > smax) smax = s;
        if (t < tmin) tmin = t;
        if (t > tmax) tmax = t;
    }
    memcpy(out->u, u, 3 * sizeof(double));
    memcpy(out->v, v, 3 * sizeof(double));
    for (int i = 0; i < 3; i++) out->o[i] = r->c[i] + smin * u[i] + tmin * v[i];
    out->size[0] = smax - smin;
    out->size[1] = tmax - tmin;
}

void nn_hull_rect_find(const nn_hull_mesh *m, const nn_hull_region *r, const nn_hull_loops *l, const double *want_u,
                       nn_hull_rect *out)
{
    double e0[3], e1[3], w[3], u[3], v[3];
    nn_hull_plane_basis(r->n, e0, e1);
    if (want_u) {
        double d = dot3(want_u, r->n);
        for (int i = 0; i < 3; i++) w[i] = want_u[i] - d * r->n[i];
        unit3(w);
    } else {
        memcpy(w, e0, sizeof w);
        double *pts = loop_xy(m, l, e0, e1), *hull = pts ? malloc(2 * ((size_t)l->nv + 2) * sizeof(double)) : NULL;
        if (pts && hull && l->nv >= 3) {
            int h = convex_hull(pts, l->nv, hull);
            /* Each hull edge's direction is a candidate side (a least-area
             * rectangle has a side along one); very large hulls are sampled. */
            int step = h > 512 ? h / 512 : 1;
            double best = INFINITY;
            for (int i = 0; i < h; i += step) {
                const double *a = hull + 2 * i, *b = hull + 2 * ((i + 1) % h);
                double dx = b[0] - a[0], dy = b[1] - a[1], len = sqrt(dx * dx + dy * dy);
                if (!(len > 0)) continue;
                dx /= len, dy /= len;
                double s0 = INFINITY, s1 = -INFINITY, t0 = INFINITY, t1 = -INFINITY;
                for (int j = 0; j < h; j++) {
                    double s = hull[2 * j] * dx + hull[2 * j + 1] * dy, t = -hull[2 * j] * dy + hull[2 * j + 1] * dx;
                    if (s < s0) s0 = s;
                    if (s > s1) s1 = s;
                    if (t < t0) t0 = t;
                    if (t > t1) t1 = t;
                }
                double area = (s1 - s0) * (t1 - t0);
                /* Ties (a square's four sides) go to the first: stable. */
                if (area < best * (1 - 1e-9)) {
                    best = area;
                    for (int k = 0; k < 3; k++) w[k] = dx * e0[k] + dy * e1[k];
                }
            }
        }
        free(pts);
        free(hull);
        unit3(w);
    }
    canonical(r->n, w, u, v);
    nn_hull_rect_fit(m, r, l, u, v, out);
}

int nn_hull_loops_poly(const nn_hull_mesh *m, const nn_hull_loops *l, const nn_hull_rect *b, nn_poly *out)
{
    nn_poly_clear(out);
    double *xy = malloc(2 * ((size_t)l->nv + 1) * sizeof(double));
    if (!xy) return -1;
    /* Outer loops first, then the holes, as a frame lists them. */
    for (int pass = 0; pass < 2; pass++)
        for (int k = 0, at = 0; k < l->n; at = l->end[k++]) {
            int n = l->end[k] - at;
            double a = 0;
            for (int i = 0; i < n; i++) {
                const double *p = m->pos + 3 * (size_t)l->v[at + i];
                double d[3] = {p[0] - b->o[0], p[1] - b->o[1], p[2] - b->o[2]};
                double s = dot3(d, b->u), t = dot3(d, b->v);
                xy[2 * i] = s < 0 ? 0 : s > b->size[0] ? b->size[0] : s;
                xy[2 * i + 1] = t < 0 ? 0 : t > b->size[1] ? b->size[1] : t;
            }
            for (int i = 0; i < n; i++) a += xy[2 * i] * xy[2 * ((i + 1) % n) + 1] - xy[2 * ((i + 1) % n)] * xy[2 * i + 1];
            if ((pass == 0) != (a > 0)) continue;
            if (nn_poly_add_ring(out, xy, (size_t)n)) {
                free(xy);
                return -1;
            }
        }
    free(xy);
    return 0;
}

int nn_hull_ear_clip(const double *xy, int n, int *tri)
{
    if (n < 3 || n > NN_HULL_EAR2D_MAX) return -1;
    int *ring = malloc((size_t)n * sizeof(int));
    if (!ring) return -1;
    for (int i = 0; i < n; i++) ring[i] = i;
    int left = n, nt = 0;
    while (left > 3) {
        int found = 0;
        for (int k = 0; k < left && !found; k++) {
            int ia = ring[(k + left - 1) % left], ib = ring[k], ic = ring[(k + 1) % left];
            const double *a = xy + 2 * ia, *b = xy + 2 * ib, *c = xy + 2 * ic;
            if (cr2(a, b, c) <= 0) continue;
            int inside = 0;
            for (int j = 0; j < left && !inside; j++) {
                int ip = ring[j];
                if (ip == ia || ip == ib || ip == ic) continue;
                const double *q = xy + 2 * ip;
                inside = cr2(a, b, q) >= 0 && cr2(b, c, q) >= 0 && cr2(c, a, q) >= 0;
            }
            if (inside) continue;
            tri[3 * nt] = ia, tri[3 * nt + 1] = ib, tri[3 * nt + 2] = ic, nt++;
            memmove(ring + k, ring + k + 1, (size_t)(left - k - 1) * sizeof(int));
            left--;
            found = 1;
        }
        /* No ear (collinear leftovers): a fan of what remains. */
        if (!found) break;
    }
    for (int k = 1; k + 1 < left; k++) tri[3 * nt] = ring[0], tri[3 * nt + 1] = ring[k], tri[3 * nt + 2] = ring[k + 1], nt++;
    free(ring);
    return nt;
}

/* ---- the check ---- */

static double orient(const double *a, const double *b, const double *c) { return cr2(a, b, c); }

static int on_seg(const double *a, const double *b, const double *p)
{
    return fmin(a[0], b[0]) <= p[0] && p[0] <= fmax(a[0], b[0]) && fmin(a[1], b[1]) <= p[1] && p[1] <= fmax(a[1], b[1]);
}

/* Do the closed segments ab and cd meet? */
static int meet(const double *a, const double *b, const double *c, const double *d)
{
    double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return 1;
    if (o1 == 0 && on_seg(a, b, c)) return 1;
    if (o2 == 0 && on_seg(a, b, d)) return 1;
    if (o3 == 0 && on_seg(c, d, a)) return 1;
    if (o4 == 0 && on_seg(c, d, b)) return 1;
    return 0;
}

static int inside_ring(const nn_poly *p, int ring, const double *q)
{
    size_t s = nn_poly_ring_start(p, ring), n = nn_poly_ring_count(p, ring);
    int in = 0;
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
        const double *a = p->xy + 2 * (s + i), *b = p->xy + 2 * (s + j);
        if ((a[1] > q[1]) != (b[1] > q[1]) && q[0] < (b[0] - a[0]) * (q[1] - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
    }
    return in;
}

int nn_hull_poly_ok(const nn_poly *p)
{
    if (p->nrings < 1 || p->npts > NN_HULL_OUTLINE_MAX) return 0;
    if (!(nn_poly_ring_area(p, 0) > 0)) return 0;
    for (int r = 0; r < p->nrings; r++) {
        if (nn_poly_ring_count(p, r) < 3) return 0;
        if (r > 0 && !(nn_poly_ring_area(p, r) < 0)) return 0;
    }
    size_t ne = p->npts;
    /* Edge e runs from point e to the next point of its ring. */
    int *ring_of = malloc(ne * sizeof(int));
    if (!ring_of) return 0;
    for (int r = 0; r < p->nrings; r++)
        for (size_t i = nn_poly_ring_start(p, r); i < p->ring_end[r]; i++) ring_of[i] = r;
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (size_t i = 0; i < ne; i++) {
        x0 = fmin(x0, p->xy[2 * i]), x1 = fmax(x1, p->xy[2 * i]);
        y0 = fmin(y0, p->xy[2 * i + 1]), y1 = fmax(y1, p->xy[2 * i + 1]);
    }
    int G = (int)ceil(sqrt((double)ne));
    if (G < 1) G = 1;
    double cw = (x1 - x0) / G, ch = (y1 - y0) / G;
    if (!(cw > 0) || !(ch > 0)) {
        free(ring_of);
        return 0;
    }
    /* Edges filed in every grid cell their bounding box covers. */
    size_t ncell = (size_t)G * G, nent = 0, cap = 4 * ne + 16;
    int *cnt = calloc(ncell + 1, sizeof(int)), *ent = malloc(cap * sizeof(int)), *ecell = malloc(cap * sizeof(int));
    int ok = cnt && ent && ecell;
    for (size_t e = 0; ok && e < ne; e++) {
        int r = ring_of[e];
        size_t nx = e + 1 == p->ring_end[r] ? nn_poly_ring_start(p, r) : e + 1;
        const double *a = p->xy + 2 * e, *b = p->xy + 2 * nx;
        if (a[0] == b[0] && a[1] == b[1]) ok = 0;
        int i0 = (int)((fmin(a[0], b[0]) - x0) / cw), i1 = (int)((fmax(a[0], b[0]) - x0) / cw);
        int j0 = (int)((fmin(a[1], b[1]) - y0) / ch), j1 = (int)((fmax(a[1], b[1]) - y0) / ch);
        if (i1 >= G) i1 = G - 1;
        if (j1 >= G) j1 = G - 1;
        for (int i = i0; ok && i <= i1; i++)
            for (int j = j0; ok && j <= j1; j++) {
                if (nent == cap) {
                    cap *= 2;
                    int *q1 = realloc(ent, cap * sizeof(int)), *q2 = q1 ? realloc(ecell, cap * sizeof(int)) : NULL;
                    if (q1) ent = q1;
                    if (q2) ecell = q2;
                    if (!q1 || !q2) {
                        ok = 0;
                        break;
                    }
                }
                ent[nent] = (int)e;
                ecell[nent++] = i * G + j;
                cnt[i * G + j + 1]++;
            }
    }
    int *sorted = ok ? malloc((nent + 1) * sizeof(int)) : NULL;
    if (!sorted) ok = 0;
    if (ok) {
        for (size_t c = 0; c < ncell; c++) cnt[c + 1] += cnt[c];
        int *fill = malloc((ncell + 1) * sizeof(int));
        if (!fill) ok = 0;
        else {
            memcpy(fill, cnt, (ncell + 1) * sizeof(int));
            for (size_t k = 0; k < nent; k++) sorted[fill[ecell[k]]++] = ent[k];
            free(fill);
        }
    }
    for (size_t c = 0; ok && c < ncell; c++)
        for (int i = cnt[c]; ok && i < cnt[c + 1]; i++)
            for (int j = i + 1; ok && j < cnt[c + 1]; j++) {
                size_t e = (size_t)sorted[i], f = (size_t)sorted[j];
                int re = ring_of[e], rf = ring_of[f];
                size_t en = e + 1 == p->ring_end[re] ? nn_poly_ring_start(p, re) : e + 1;
                size_t fn = f + 1 == p->ring_end[rf] ? nn_poly_ring_start(p, rf) : f + 1;
                const double *a = p->xy + 2 * e, *b = p->xy + 2 * en, *c2 = p->xy + 2 * f, *d = p->xy + 2 * fn;
                if (en == f) {
                    /* Neighbours: only the shared corner, no fold back. */
                    if (orient(a, b, d) == 0 && on_seg(a, b, d)) ok = 0;
                    if (orient(c2, d, a) == 0 && on_seg(c2, d, a)) ok = 0;
                } else if (fn == e) {
                    if (orient(c2, d, b) == 0 && on_seg(c2, d, b)) ok = 0;
                    if (orient(a, b, c2) == 0 && on_seg(a, b, c2)) ok = 0;
                } else if (meet(a, b, c2, d)) {
                    ok = 0;
                }
            }
    /* With nothing crossing, one point tells where a whole ring is; a hole
     * is tested only against holes whose boxes hold that point. */
    double *rb = ok ? malloc(4 * (size_t)p->nrings * sizeof(double)) : NULL;
    if (ok && !rb) ok = 0;
    for (int r = 0; ok && r < p->nrings; r++) {
        double *b = rb + 4 * r;
        b[0] = b[1] = INFINITY, b[2] = b[3] = -INFINITY;
        for (size_t i = nn_poly_ring_start(p, r); i < p->ring_end[r]; i++) {
            b[0] = fmin(b[0], p->xy[2 * i]), b[2] = fmax(b[2], p->xy[2 * i]);
            b[1] = fmin(b[1], p->xy[2 * i + 1]), b[3] = fmax(b[3], p->xy[2 * i + 1]);
        }
    }
    for (int r = 1; ok && r < p->nrings; r++) {
        const double *q = p->xy + 2 * nn_poly_ring_start(p, r);
        if (!inside_ring(p, 0, q)) ok = 0;
        for (int k = 1; ok && k < p->nrings; k++) {
            const double *b = rb + 4 * k;
            if (k != r && q[0] >= b[0] && q[0] <= b[2] && q[1] >= b[1] && q[1] <= b[3] && inside_ring(p, k, q)) ok = 0;
        }
    }
    free(rb);
    free(ring_of), free(cnt), free(ent), free(ecell), free(sorted);
    return ok;
}
