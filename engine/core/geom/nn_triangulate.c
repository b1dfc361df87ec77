/* nn_triangulate: ear clipping with hole bridging (nn_triangulate.h). The
 * polygon is a doubly linked ring of vertices; a bridge to a hole duplicates
 * its two ends, so the ring runs out along the bridge, round the hole and
 * back. */
#include "nn_triangulate.h"

#include <math.h>
#include <stdlib.h>

typedef struct vert {
    unsigned id; /* the point's index in the nn_poly */
    double x, y;
    int prev, next;
} vert;

typedef struct ring {
    vert *v;
    int n, cap;
} ring;

static double area2(const vert *a, const vert *b, const vert *c)
{
    return (b->x - a->x) * (c->y - a->y) - (b->y - a->y) * (c->x - a->x);
}

static int add_vert(ring *r, unsigned id, const double *xy, int prev)
{
    if (r->n == r->cap) return -1;
    vert *v = &r->v[r->n];
    *v = (vert){id, xy[0], xy[1], prev, -1};
    if (prev >= 0) {
        v->next = r->v[prev].next;
        r->v[prev].next = r->n;
        if (v->next >= 0) r->v[v->next].prev = r->n;
    }
    return r->n++;
}

/* A ring of points a .. a + c - 1 of p, as a closed loop; the index of its first vertex. */
static int add_loop(ring *r, const nn_poly *p, size_t a, size_t c)
{
    int first = -1, last = -1;
    for (size_t i = 0; i < c; i++) {
        int k = add_vert(r, (unsigned)(a + i), p->xy + 2 * (a + i), last);
        if (k < 0) return -1;
        if (first < 0) first = k;
        last = k;
    }
    r->v[last].next = first;
    r->v[first].prev = last;
    return first;
}

static int point_in_triangle(const vert *a, const vert *b, const vert *c, const vert *p)
{
    return area2(a, b, p) >= 0 && area2(b, c, p) >= 0 && area2(c, a, p) >= 0;
}

/* The vertex of the outer loop that the hole's point h can see: the nearest
 * edge the ray to +x meets, its end with the larger x, unless a reflex vertex
 * lies in the triangle between, in which case the one at the least angle. */
static int bridge_target(const ring *r, int outer, const vert *h)
{
    int best = -1, k = outer;
    double qx = -INFINITY;
    do {
        const vert *a = &r->v[k], *b = &r->v[a->next];
        if (h->y <= fmax(a->y, b->y) && h->y >= fmin(a->y, b->y) && a->y != b->y) {
            double x = a->x + (h->y - a->y) * (b->x - a->x) / (b->y - a->y);
            if (x >= h->x && (qx == -INFINITY || x < qx)) {
                qx = x;
                best = a->x > b->x ? k : a->next;
                if (x == h->x) return best;
            }
        }
        k = a->next;
    } while (k != outer);
    if (best < 0) return -1;
    vert m = {0, qx, h->y, 0, 0};
    const vert *p = &r->v[best];
    double tan_min = INFINITY;
    int stop = best;
    k = best;
    do {
        const vert *v = &r->v[k];
        int in = h->y < p->y ? point_in_triangle(h, &m, p, v) : point_in_triangle(&m, h, p, v);
        if (h->x <= v->x && v->x <= qx && v->x != p->x && in) {
            double tan = fabs(h->y - v->y) / (v->x - h->x + 1e-300);
            if (tan < tan_min || (tan == tan_min && v->x > r->v[best].x)) {
                const vert *vp = &r->v[v->prev], *vn = &r->v[v->next];
                if (area2(vp, v, vn) < 0) { /* reflex */
                    best = k;
                    tan_min = tan;
                }
            }
        }
        k = v->next;
    } while (k != stop);
    return best;
}

/* Splices the hole in at the bridge o -> h: ... o, h, (hole), h', o', ... */
static int splice(ring *r, int o, int h)
{
    int o2 = add_vert(r, r->v[o].id, &r->v[o].x, -1), h2 = add_vert(r, r->v[h].id, &r->v[h].x, -1);
    if (o2 < 0 || h2 < 0) return -1;
    r->v[o2].x = r->v[o].x, r->v[o2].y = r->v[o].y;
    r->v[h2].x = r->v[h].x, r->v[h2].y = r->v[h].y;
    int on = r->v[o].next, hp = r->v[h].prev;
    r->v[o].next = h;
    r->v[h].prev = o;
    r->v[hp].next = h2;
    r->v[h2].prev = hp;
    r->v[h2].next = o2;
    r->v[o2].prev = h2;
    r->v[o2].next = on;
    r->v[on].prev = o2;
    return 0;
}

typedef struct hole_ref {
    int start;  /* its rightmost vertex */
    double x;
} hole_ref;

static int hole_cmp(const void *pa, const void *pb)
{
    const hole_ref *a = pa, *b = pb;
    return (a->x < b->x) - (a->x > b->x);
}

static int rightmost(const ring *r, int start)
{
    int best = start, k = r->v[start].next;
    while (k != start) {
        if (r->v[k].x > r->v[best].x || (r->v[k].x == r->v[best].x && r->v[k].y < r->v[best].y)) best = k;
        k = r->v[k].next;
    }
    return best;
}

static int is_ear(const ring *r, int k)
{
    const vert *a = &r->v[r->v[k].prev], *b = &r->v[k], *c = &r->v[b->next];
    if (area2(a, b, c) <= 0) return 0;
    for (int m = c->next; m != a - r->v; m = r->v[m].next) {
        const vert *p = &r->v[m];
        if ((p->x == a->x && p->y == a->y) || (p->x == b->x && p->y == b->y) || (p->x == c->x && p->y == c->y))
            continue;
        if (point_in_triangle(a, b, c, p) && area2(&r->v[p->prev], p, &r->v[p->next]) <= 0) return 0;
    }
    return 1;
}

static void clip_ears(ring *r, int start, int left, unsigned *out, size_t *nt)
{
    int k = start, stall = 0;
    while (left > 3) {
        int prev = r->v[k].prev, next = r->v[k].next;
        /* With no ear found in a whole turn, cut the vertex anyway: degenerate
         * input still ends, with a sliver where it was degenerate. */
        if (is_ear(r, k) || stall > left) {
            if (area2(&r->v[prev], &r->v[k], &r->v[next]) > 0 || stall > left) {
                out[3 * *nt] = r->v[prev].id, out[3 * *nt + 1] = r->v[k].id, out[3 * *nt + 2] = r->v[next].id;
                ++*nt;
            }
            r->v[prev].next = next;
            r->v[next].prev = prev;
            left--;
            stall = 0;
            k = next;
            continue;
        }
        stall++;
        k = next;
    }
    int a = r->v[k].prev, c = r->v[k].next;
    if (area2(&r->v[a], &r->v[k], &r->v[c]) > 0) {
        out[3 * *nt] = r->v[a].id, out[3 * *nt + 1] = r->v[k].id, out[3 * *nt + 2] = r->v[c].id;
        ++*nt;
    }
}

int nn_triangulate(const nn_poly *p, int first, int end, unsigned **tri, size_t *ntri)
{
    *tri = NULL;
    *ntri = 0;
    size_t total = 0;
    for (int g = first; g < end; g++) total += nn_poly_ring_count(p, g);
    int holes = end - first - 1;
    ring r = {malloc((total + 2 * (size_t)holes + 1) * sizeof *r.v), 0, (int)(total + 2 * (size_t)holes + 1)};
    hole_ref *hr = malloc(((size_t)holes + 1) * sizeof *hr);
    unsigned *out = malloc((3 * (total + 2 * (size_t)holes) + 3) * sizeof *out);
    int rc = -1;
    if (!r.v || !hr || !out) goto done;
    int outer = add_loop(&r, p, nn_poly_ring_start(p, first), nn_poly_ring_count(p, first));
    for (int g = first + 1; g < end; g++) {
        int h = add_loop(&r, p, nn_poly_ring_start(p, g), nn_poly_ring_count(p, g));
        hr[g - first - 1] = (hole_ref){rightmost(&r, h), 0};
        hr[g - first - 1].x = r.v[hr[g - first - 1].start].x;
    }
    if (holes > 0) qsort(hr, (size_t)holes, sizeof *hr, hole_cmp);
    for (int k = 0; k < holes; k++) {
        int o = bridge_target(&r, outer, &r.v[hr[k].start]);
        if (o >= 0 && splice(&r, o, hr[k].start)) goto done;
    }
    if (nn_poly_ring_count(p, first) >= 3) {
        int left = 1;
        for (int k = r.v[outer].next; k != outer; k = r.v[k].next) left++;
        clip_ears(&r, outer, left, out, ntri);
    }
    *tri = out;
    out = NULL;
    rc = 0;
done:
    free(r.v);
    free(hr);
    free(out);
    return rc;
}
