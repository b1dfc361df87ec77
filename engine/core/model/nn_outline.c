/* nn_outline: the checks on a node's outline (nn_outline.h). The edge test is
 * the Shamos-Hoey sweep: sorted along s, an edge can first meet another only
 * when the two are next to each other in the order along t, so each event
 * tests at most two pairs; a hostile outline of 16384 points costs 2n log n
 * comparisons, never n^2 intersection tests. */
#include "nn_outline.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct edge {
    double ax, ay, bx, by; /* a is the left end (smaller s, then smaller t) */
    int ring, index;       /* index: the edge from point `index` to the next, within its ring */
    int count;             /* points in its ring */
} edge;

typedef struct event {
    double x, y;
    int edge, remove; /* inserts come before removals at the same point, so edges meeting there overlap */
} event;

typedef struct sweep {
    const edge *e;
    int *status, n; /* edge ids ordered by t at the sweep line */
    double x;       /* the sweep line */
} sweep;

static double orient(double ax, double ay, double bx, double by, double cx, double cy)
{
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

static int sign(double x) { return (x > 0) - (x < 0); }

static int on_segment(double ax, double ay, double bx, double by, double cx, double cy)
{
    return fmin(ax, bx) <= cx && cx <= fmax(ax, bx) && fmin(ay, by) <= cy && cy <= fmax(ay, by);
}

/* Closed segments: crossing, or touching anywhere. */
static int segments_meet(const edge *p, const edge *q)
{
    int o1 = sign(orient(p->ax, p->ay, p->bx, p->by, q->ax, q->ay));
    int o2 = sign(orient(p->ax, p->ay, p->bx, p->by, q->bx, q->by));
    int o3 = sign(orient(q->ax, q->ay, q->bx, q->by, p->ax, p->ay));
    int o4 = sign(orient(q->ax, q->ay, q->bx, q->by, p->bx, p->by));
    if (o1 * o2 < 0 && o3 * o4 < 0) return 1;
    if (!o1 && on_segment(p->ax, p->ay, p->bx, p->by, q->ax, q->ay)) return 1;
    if (!o2 && on_segment(p->ax, p->ay, p->bx, p->by, q->bx, q->by)) return 1;
    if (!o3 && on_segment(q->ax, q->ay, q->bx, q->by, p->ax, p->ay)) return 1;
    if (!o4 && on_segment(q->ax, q->ay, q->bx, q->by, p->bx, p->by)) return 1;
    return 0;
}

/* Neighbours in a ring share a corner; that they meet no further is checked
 * once per corner (no_backtrack), not in the sweep. */
static int neighbours(const edge *p, const edge *q)
{
    if (p->ring != q->ring) return 0;
    int d = abs(p->index - q->index);
    return d == 1 || d == p->count - 1;
}

static double t_at(const edge *e, double x, double y)
{
    if (e->bx == e->ax) return fmin(fmax(y, e->ay), e->by);
    double t = e->ay + (x - e->ax) * (e->by - e->ay) / (e->bx - e->ax);
    return fmin(fmax(t, fmin(e->ay, e->by)), fmax(e->ay, e->by));
}

/* The order along t at the sweep point (x, y); ties by slope, vertical last. */
static int below(const sweep *w, int p, int q, double y)
{
    const edge *ep = &w->e[p], *eq = &w->e[q];
    double tp = t_at(ep, w->x, y), tq = t_at(eq, w->x, y);
    if (tp != tq) return tp < tq;
    double sp = ep->bx > ep->ax ? (ep->by - ep->ay) / (ep->bx - ep->ax) : INFINITY;
    double sq = eq->bx > eq->ax ? (eq->by - eq->ay) / (eq->bx - eq->ax) : INFINITY;
    if (sp != sq) return sp < sq;
    return p < q;
}

static int position(const sweep *w, int id, double y)
{
    int lo = 0, hi = w->n;
    while (lo < hi) {
        int mid = lo + (hi - lo) / 2;
        if (below(w, w->status[mid], id, y)) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

static int clash(const sweep *w, int a, int b, int *hit)
{
    if (a < 0 || b < 0 || neighbours(&w->e[a], &w->e[b]) || !segments_meet(&w->e[a], &w->e[b])) return 0;
    hit[0] = a < b ? a : b;
    hit[1] = a < b ? b : a;
    return 1;
}

static int at(const sweep *w, int k) { return k >= 0 && k < w->n ? w->status[k] : -1; }

static int find(const sweep *w, int id, double y)
{
    int k = position(w, id, y);
    for (int d = 0; d < w->n; d++) {
        if (at(w, k + d) == id) return k + d;
        if (at(w, k - d) == id) return k - d;
    }
    return -1;
}

static int event_cmp(const void *pa, const void *pb)
{
    const event *a = pa, *b = pb;
    if (a->x != b->x) return a->x < b->x ? -1 : 1;
    if (a->y != b->y) return a->y < b->y ? -1 : 1;
    if (a->remove != b->remove) return a->remove - b->remove;
    return a->edge - b->edge;
}

/* 1 and the pair in hit[] when two edges that are not neighbours meet, 0 when
 * none do, -1 out of memory. */
static int sweep_edges(const edge *e, int n, int *hit)
{
    event *ev = malloc(2 * (size_t)n * sizeof *ev);
    sweep w = {e, malloc((size_t)n * sizeof(int)), 0, 0};
    int r = -1;
    if (!ev || !w.status) goto done;
    for (int i = 0; i < n; i++) {
        ev[2 * i] = (event){e[i].ax, e[i].ay, i, 0};
        ev[2 * i + 1] = (event){e[i].bx, e[i].by, i, 1};
    }
    qsort(ev, 2 * (size_t)n, sizeof *ev, event_cmp);
    r = 0;
    for (int k = 0; k < 2 * n && !r; k++) {
        int id = ev[k].edge;
        w.x = ev[k].x;
        if (!ev[k].remove) {
            int pos = position(&w, id, ev[k].y);
            memmove(w.status + pos + 1, w.status + pos, (size_t)(w.n - pos) * sizeof(int));
            w.status[pos] = id;
            w.n++;
            r = clash(&w, id, at(&w, pos - 1), hit) || clash(&w, id, at(&w, pos + 1), hit);
        } else {
            int pos = find(&w, id, ev[k].y);
            if (pos < 0) continue;
            r = clash(&w, at(&w, pos - 1), at(&w, pos + 1), hit);
            memmove(w.status + pos, w.status + pos + 1, (size_t)(w.n - pos - 1) * sizeof(int));
            w.n--;
        }
    }
done:
    free(ev);
    free(w.status);
    return r;
}

static const double *pt(const nn_poly *p, int ring, size_t i)
{
    return p->xy + 2 * (nn_poly_ring_start(p, ring) + i % nn_poly_ring_count(p, ring));
}

static const char *ring_name(int ring, char *buf, size_t n)
{
    if (ring == 0) snprintf(buf, n, "outline");
    else snprintf(buf, n, "hole %d", ring - 1);
    return buf;
}

/* A corner where the edge turns straight back along itself (or a point
 * repeated) is two neighbours overlapping. */
static int check_corners(const nn_poly *p, char *why, size_t n)
{
    char b[24];
    for (int r = 0; r < p->nrings; r++) {
        size_t c = nn_poly_ring_count(p, r);
        for (size_t i = 0; i < c; i++) {
            const double *a = pt(p, r, i), *q = pt(p, r, i + 1), *z = pt(p, r, i + 2);
            if (a[0] == q[0] && a[1] == q[1]) {
                snprintf(why, n, "%s: point %zu repeats point %zu", ring_name(r, b, sizeof b), (i + 1) % c, i);
                return -1;
            }
            if (orient(a[0], a[1], q[0], q[1], z[0], z[1]) == 0 &&
                (a[0] - q[0]) * (z[0] - q[0]) + (a[1] - q[1]) * (z[1] - q[1]) > 0) {
                snprintf(why, n, "%s: the edges at point %zu fold back on each other", ring_name(r, b, sizeof b),
                         (i + 1) % c);
                return -1;
            }
        }
    }
    return 0;
}

static int check_edges(const nn_poly *p, char *why, size_t n)
{
    edge *e = malloc(p->npts * sizeof *e);
    int m = 0, hit[2] = {0, 0};
    if (!e) {
        snprintf(why, n, "out of memory");
        return -1;
    }
    for (int r = 0; r < p->nrings; r++) {
        int c = (int)nn_poly_ring_count(p, r);
        for (int i = 0; i < c; i++) {
            const double *a = pt(p, r, (size_t)i), *b = pt(p, r, (size_t)i + 1);
            int swap = b[0] < a[0] || (b[0] == a[0] && b[1] < a[1]);
            const double *l = swap ? b : a, *h = swap ? a : b;
            e[m++] = (edge){l[0], l[1], h[0], h[1], r, i, c};
        }
    }
    int r = sweep_edges(e, m, hit);
    if (r > 0) {
        const edge *x = &e[hit[0]], *y = &e[hit[1]];
        char bx[24], by[24];
        if (x->ring == y->ring)
            snprintf(why, n, "%s: edges %d and %d cross or touch (an outline must be a simple polygon)",
                     ring_name(x->ring, bx, sizeof bx), x->index, y->index);
        else
            snprintf(why, n, "%s edge %d and %s edge %d cross or touch", ring_name(x->ring, bx, sizeof bx), x->index,
                     ring_name(y->ring, by, sizeof by), y->index);
    } else if (r < 0) {
        snprintf(why, n, "out of memory");
    }
    free(e);
    return r ? -1 : 0;
}

static int check_bounds(nn_poly *p, double w, double h, double tol, char *why, size_t n)
{
    char b[24];
    for (int r = 0; r < p->nrings; r++) {
        size_t a = nn_poly_ring_start(p, r), c = nn_poly_ring_count(p, r);
        for (size_t i = 0; i < c; i++) {
            double *q = p->xy + 2 * (a + i);
            if (q[0] < -tol || q[0] > w + tol || q[1] < -tol || q[1] > h + tol) {
                snprintf(why, n, "%s: point %zu [%g, %g] is outside the node's size [%g, %g]",
                         ring_name(r, b, sizeof b), i, q[0], q[1], w, h);
                return -1;
            }
        }
    }
    return 0;
}

static void clamp_points(nn_poly *p, double w, double h)
{
    for (size_t i = 0; i < p->npts; i++) {
        p->xy[2 * i] = fmin(fmax(p->xy[2 * i], 0), w);
        p->xy[2 * i + 1] = fmin(fmax(p->xy[2 * i + 1], 0), h);
    }
}

/* With no edges meeting, a hole is wholly inside the outline or wholly out,
 * and wholly inside another hole or apart from it: areas tell which. */
static int check_holes(const nn_poly *p, double tol, char *why, size_t n)
{
    nn_poly outer = {0}, holes = {0}, in = {0}, merged = {0};
    int rc = -1;
    double q = fmax(tol * 1e-3, 1e-9);
    if (nn_poly_add_ring(&outer, p->xy, nn_poly_ring_count(p, 0))) goto oom;
    for (int r = 1; r < p->nrings; r++) {
        nn_poly one = {0};
        if (nn_poly_add_ring(&one, p->xy + 2 * nn_poly_ring_start(p, r), nn_poly_ring_count(p, r)) ||
            nn_clip(&one, &outer, NN_CLIP_AND, q, &in)) {
            nn_poly_free(&one);
            goto oom;
        }
        double want = fabs(nn_poly_ring_area(&one, 0)), got = nn_poly_area(&in);
        nn_poly_free(&one);
        if (got < 0.5 * want) {
            snprintf(why, n, "hole %d: is not inside the outline", r - 1);
            goto done;
        }
        if (nn_poly_add_ring(&holes, p->xy + 2 * nn_poly_ring_start(p, r), nn_poly_ring_count(p, r))) goto oom;
    }
    double sum = 0;
    for (int r = 0; r < holes.nrings; r++) {
        if (nn_poly_ring_area(&holes, r) < 0) nn_poly_reverse_ring(&holes, r);
        sum += nn_poly_ring_area(&holes, r);
    }
    if (holes.nrings > 1) {
        if (nn_clip(&holes, NULL, NN_CLIP_OR, q, &merged)) goto oom;
        if (nn_poly_area(&merged) < sum - 1e-6 * sum - tol * tol) {
            snprintf(why, n, "holes: one hole lies inside another (holes must be apart)");
            goto done;
        }
    }
    rc = 0;
    goto done;
oom:
    snprintf(why, n, "out of memory, or coordinates too large");
done:
    nn_poly_free(&outer);
    nn_poly_free(&holes);
    nn_poly_free(&in);
    nn_poly_free(&merged);
    return rc;
}

static void orient_rings(nn_poly *p)
{
    for (int r = 0; r < p->nrings; r++) {
        double a = nn_poly_ring_area(p, r);
        if ((r == 0 && a < 0) || (r > 0 && a > 0)) nn_poly_reverse_ring(p, r);
    }
}

int nn_outline_check(nn_poly *p, double width, double height, double tol, char *why, size_t n)
{
    char b[24];
    if (p->nrings < 1) {
        snprintf(why, n, "has no points");
        return -1;
    }
    if (p->npts > NN_OUTLINE_MAX_POINTS) {
        snprintf(why, n, "%zu points with its holes, more than the limit of %d", p->npts, NN_OUTLINE_MAX_POINTS);
        return -1;
    }
    for (int r = 0; r < p->nrings; r++) {
        size_t c = nn_poly_ring_count(p, r);
        if (c < 3) {
            snprintf(why, n, "%s: has %zu points, a polygon needs at least 3", ring_name(r, b, sizeof b), c);
            return -1;
        }
        double area = fabs(nn_poly_ring_area(p, r));
        if (!(area > tol * fmax(width, height))) {
            snprintf(why, n, "%s: has no area (%g)", ring_name(r, b, sizeof b), area);
            return -1;
        }
    }
    if (check_bounds(p, width, height, tol, why, n)) return -1;
    clamp_points(p, width, height);
    if (check_corners(p, why, n) || check_edges(p, why, n)) return -1;
    if (p->nrings > 1 && check_holes(p, tol, why, n)) return -1;
    orient_rings(p);
    return 0;
}

int nn_outline_contains(const nn_poly *p, double s, double t)
{
    int inside = 0;
    for (int r = 0; r < p->nrings; r++) {
        size_t a = nn_poly_ring_start(p, r), c = nn_poly_ring_count(p, r);
        for (size_t i = 0, j = c - 1; i < c; j = i++) {
            const double *pi = p->xy + 2 * (a + i), *pj = p->xy + 2 * (a + j);
            if ((pi[1] > t) != (pj[1] > t) && s < (pj[0] - pi[0]) * (t - pi[1]) / (pj[1] - pi[1]) + pi[0])
                inside = !inside;
        }
    }
    return inside;
}
