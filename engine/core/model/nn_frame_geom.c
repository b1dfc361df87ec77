/* nn_frame_geom: a parsed frame's geometry — nodes cut by the symmetry plane
 * bisected into halves, halves paired with their mirror images, and the seams
 * where nodes meet (declared in nn_frame_geom.h; nn_frame.c calls them). */
#include "nn_frame_geom.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_clip.h"

#define PARALLEL_TOL 1e-9
#define REL_TOL 1e-6
#define PI 3.14159265358979323846
/* A frame whose nodes make more seams than this per node has nodes piled on top
 * of each other; refusing it keeps memory bounded. */
#define SEAMS_PER_NODE 64

typedef struct ctx {
    const char *path;
    nn_error *err;
} ctx;

#define fail(c, ...) nn_error_at((c)->err, (c)->path, "", __VA_ARGS__)

static int fail_oom(ctx *c) { return nn_error_set(c->err, "%s: out of memory", c->path); }

/* ---- geometry ---- */

static void corners(const nn_node *n, nn_vec3 c[4])
{
    nn_vec3 su = nn_v3_scale(n->u, n->size[0]), sv = nn_v3_scale(n->v, n->size[1]);
    c[0] = n->origin;
    c[1] = nn_v3_add(n->origin, su);
    c[2] = nn_v3_add(n->origin, sv);
    c[3] = nn_v3_add(c[1], sv);
}

static nn_vec3 centre(const nn_node *n)
{
    return nn_v3_add(n->origin, nn_v3_add(nn_v3_scale(n->u, 0.5 * n->size[0]), nn_v3_scale(n->v, 0.5 * n->size[1])));
}

static void axis_range(const nn_node *n, int axis, double *lo, double *hi)
{
    nn_vec3 c[4];
    corners(n, c);
    *lo = *hi = nn_v3_get(c[0], axis);
    for (int i = 1; i < 4; i++) {
        *lo = fmin(*lo, nn_v3_get(c[i], axis));
        *hi = fmax(*hi, nn_v3_get(c[i], axis));
    }
}

static double tolerance(const nn_frame *f)
{
    double m = 0;
    for (int i = 0; i < f->nnodes; i++) {
        nn_vec3 c[4];
        corners(&f->nodes[i], c);
        for (int k = 0; k < 4; k++) m = fmax(m, fmax(fabs(c[k].x), fmax(fabs(c[k].y), fabs(c[k].z))));
    }
    return REL_TOL * (1 + m);
}

/* ---- bisection ---- */

typedef struct cut {
    int edge;  /* 0: across u, 1: across v, -1: not cut */
    double at; /* distance along that edge */
} cut;

static cut find_cut(const nn_node *n, int axis, double tol)
{
    cut k = {-1, 0};
    double lo, hi;
    axis_range(n, axis, &lo, &hi);
    if (!(lo < -tol && hi > tol)) return k;
    nn_vec3 dirs[2] = {n->u, n->v};
    for (int e = 0; e < 2; e++) {
        double d = nn_v3_get(dirs[e], axis);
        if (fabs(d) <= 1 - PARALLEL_TOL) continue;
        nn_vec3 mid = nn_v3_add(n->origin, nn_v3_scale(dirs[1 - e], 0.5 * n->size[1 - e]));
        double at = -nn_v3_get(mid, axis) / d;
        if (at > 0 && at < n->size[e]) k = (cut){e, at};
        break;
    }
    return k;
}

static int copy_extras(const nn_node *src, nn_node *out)
{
    if (src->params && !(out->params = cJSON_Duplicate(src->params, 1))) return -1;
    if (!src->ntags) return 0;
    if (!(out->tags = calloc((size_t)src->ntags, sizeof *out->tags))) return -1;
    for (; out->ntags < src->ntags; out->ntags++)
        if (!(out->tags[out->ntags] = strdup(src->tags[out->ntags]))) return -1;
    return 0;
}

/* A half's outline: the node's outline on that side of the cut, in the
 * half's own (s, t). Left NULL when nothing of it is on that side. */
static int half_outline(const nn_node *src, cut k, int upper, double tol, nn_node *out)
{
    nn_poly rect = {0}, part = {0};
    double lo[2] = {0, 0}, hi[2] = {src->size[0], src->size[1]};
    if (upper) lo[k.edge] = k.at;
    else hi[k.edge] = k.at;
    int rc = nn_poly_add_rect(&rect, lo[0], lo[1], hi[0], hi[1]) || nn_clip(src->outline, &rect, NN_CLIP_AND, 0, &part)
                 ? -1 : 0;
    nn_poly_free(&rect);
    if (!rc && nn_poly_area(&part) > tol * fmax(src->size[0], src->size[1])) {
        for (size_t i = 0; upper && i < part.npts; i++) part.xy[2 * i + k.edge] -= k.at;
        if (!(out->outline = malloc(sizeof *out->outline))) rc = -1;
        else *out->outline = part, part = (nn_poly){0};
    }
    nn_poly_free(&part);
    return rc;
}

/* The part of `src` beyond the cut (`upper`) or before it, with the same u, v, n. */
static int make_half(const nn_node *src, cut k, int upper, int axis, nn_node *out)
{
    nn_vec3 dir = k.edge ? src->v : src->u;
    *out = *src;
    out->name = NULL;
    out->tags = NULL;
    out->ntags = 0;
    out->params = NULL;
    out->outline = NULL;
    out->half = (nn_v3_get(dir, axis) > 0) == upper ? 1 : -1;
    if (upper) {
        out->origin = nn_v3_add(src->origin, nn_v3_scale(dir, k.at));
        out->size[k.edge] = src->size[k.edge] - k.at;
    } else {
        out->size[k.edge] = k.at;
    }
    size_t len = strlen(src->name) + 3;
    if (!(out->name = malloc(len))) return -1;
    snprintf(out->name, len, "%s%c%c", src->name, out->half > 0 ? '+' : '-', "xyz"[axis]);
    return copy_extras(src, out);
}

static int check_half_names(ctx *c, const nn_frame *f, int axis, double tol)
{
    for (int i = 0; i < f->nnodes; i++) {
        const nn_node *n = &f->nodes[i];
        size_t len = strlen(n->name) + 2;
        if (len > NN_FRAME_NAME_MAX && find_cut(n, axis, tol).edge >= 0)
            return nn_error_set(c->err, "%s: node %d '%s': name: too long for its halves ('%s+%c' would be "
                                "%zu bytes; the limit is %d)", c->path, n->src_index, n->name, n->name,
                                "xyz"[axis], len, NN_FRAME_NAME_MAX);
    }
    return 0;
}

/* Writes the halves (the positive one first) of a node, or the node itself.
 * An outlined node's half with nothing of the outline on it is dropped. */
static int split_into(const nn_node *n, int axis, double tol, nn_node *out, int *m)
{
    cut k = find_cut(n, axis, tol);
    if (k.edge < 0) {
        out[(*m)++] = *n;
        return 0;
    }
    int upper_first = nn_v3_get(k.edge ? n->v : n->u, axis) > 0;
    for (int h = 0; h < 2; h++) {
        int upper = h ? !upper_first : upper_first;
        if (make_half(n, k, upper, axis, &out[*m])) return -1;
        ++*m;
        if (!n->outline) continue;
        if (half_outline(n, k, upper, tol, &out[*m - 1])) {
            --*m; /* the caller clears out[*m] */
            return -1;
        }
        if (!out[*m - 1].outline) {
            nn_frame_node_clear(&out[--*m]);
            memset(&out[*m], 0, sizeof out[*m]);
        }
    }
    return 0;
}

static int bisect(ctx *c, nn_frame *f, double tol)
{
    int axis = f->symmetry, extra = 0, m = 0;
    for (int i = 0; i < f->nnodes; i++) extra += find_cut(&f->nodes[i], axis, tol).edge >= 0;
    if (!extra) return 0;
    if (check_half_names(c, f, axis, tol)) return -1;
    nn_node *out = calloc((size_t)(f->nnodes + extra), sizeof *out);
    if (!out) return fail_oom(c);
    for (int i = 0; i < f->nnodes; i++) {
        if (split_into(&f->nodes[i], axis, tol, out, &m)) {
            /* Unsplit nodes in `out` still belong to f; only the halves are new. */
            for (int j = 0; j <= m; j++)
                if (out[j].half) nn_frame_node_clear(&out[j]);
            free(out);
            return fail_oom(c);
        }
    }
    for (int i = 0; i < f->nnodes; i++)
        if (find_cut(&f->nodes[i], axis, tol).edge >= 0) nn_frame_node_clear(&f->nodes[i]);
    free(f->nodes);
    f->nodes = out;
    f->nnodes = m;
    return 0;
}

/* ---- mirror pairing ---- */

typedef struct keyed {
    double key;
    int index;
} keyed;

static int keyed_cmp(const void *pa, const void *pb)
{
    const keyed *a = pa, *b = pb;
    if (a->key != b->key) return a->key < b->key ? -1 : 1;
    return (a->index > b->index) - (a->index < b->index);
}

/* A direction no axis-aligned lattice of centres is perpendicular to, so that
 * sorting centres along it separates them. */
static double sort_key(nn_vec3 p) { return 0.4472135955 * p.x + 0.5477225575 * p.y + 0.7071067812 * p.z; }

static int lower_bound(const keyed *k, int n, double key)
{
    int lo = 0, hi = n;
    while (lo < hi) {
        int mid = lo + (hi - lo) / 2;
        if (k[mid].key < key) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

/* Not a node in the plane, nor one crossing it (halves end at the plane). */
static int pairable(const nn_node *n, int axis, double tol)
{
    double lo, hi;
    axis_range(n, axis, &lo, &hi);
    if (lo >= -tol && hi <= tol) return 0;
    return !(lo < -tol && hi > tol);
}

static int near(nn_vec3 a, nn_vec3 b, double tol)
{
    return fabs(a.x - b.x) <= tol && fabs(a.y - b.y) <= tol && fabs(a.z - b.z) <= tol;
}

static int is_mirror(const nn_node *a, const nn_node *b, int axis, double tol)
{
    nn_vec3 ca[4], cb[4];
    unsigned used = 0;
    if (nn_v3_dot(nn_v3_reflect(a->n, axis), b->n) <= 0) return 0;
    corners(a, ca);
    corners(b, cb);
    for (int i = 0; i < 4; i++) {
        nn_vec3 r = nn_v3_reflect(ca[i], axis);
        int k = 0;
        while (k < 4 && ((used >> k & 1u) || !near(r, cb[k], tol))) k++;
        if (k == 4) return 0;
        used |= 1u << k;
    }
    return 1;
}

static void mirror_map(const nn_node *a, const nn_node *b, int axis, double m[6]);

/* An outline, or the node's rectangle when it has none. */
static int outline_or_rect(const nn_node *n, nn_poly *out)
{
    if (n->outline) return nn_poly_copy(out, n->outline);
    return nn_poly_add_rect(out, 0, 0, n->size[0], n->size[1]);
}

/* Outlined nodes pair only when a's outline mapped into b's (s, t) covers b's:
 * what lies in one and not the other has no area to speak of. */
static int outlines_mirror(const nn_node *a, const nn_node *b, int axis, double tol)
{
    if (!a->outline && !b->outline) return 1;
    nn_poly pa = {0}, pb = {0}, x = {0};
    double m[6];
    int same = 0;
    mirror_map(a, b, axis, m);
    if (!outline_or_rect(a, &pa) && !outline_or_rect(b, &pb)) {
        for (size_t i = 0; i < pa.npts; i++) {
            double s = pa.xy[2 * i], t = pa.xy[2 * i + 1];
            pa.xy[2 * i] = m[0] * s + m[1] * t + m[2];
            pa.xy[2 * i + 1] = m[3] * s + m[4] * t + m[5];
        }
        /* A mirror turns a ring round; Clipper's non-zero rule needs it the right way. */
        for (int r = 0; r < pa.nrings; r++) nn_poly_reverse_ring(&pa, r);
        if (!nn_clip(&pa, &pb, NN_CLIP_XOR, 0, &x))
            same = fabs(nn_poly_area(&x)) <= 4 * tol * (b->size[0] + b->size[1]);
    }
    nn_poly_free(&pa);
    nn_poly_free(&pb);
    nn_poly_free(&x);
    return same;
}

static int find_mirror(const nn_frame *f, const keyed *k, int nk, int a, double tol)
{
    const nn_node *na = &f->nodes[a];
    double target = sort_key(nn_v3_reflect(centre(na), f->symmetry));
    int best = -1;
    for (int i = lower_bound(k, nk, target - 2 * tol); i < nk && k[i].key <= target + 2 * tol; i++) {
        int b = k[i].index;
        if (b == a || f->nodes[b].partner >= 0 || (best >= 0 && b > best)) continue;
        if (is_mirror(na, &f->nodes[b], f->symmetry, tol) && outlines_mirror(na, &f->nodes[b], f->symmetry, tol))
            best = b;
    }
    return best;
}

static double snap_unit(double x) { return x > 0.5 ? 1 : x < -0.5 ? -1 : 0; }

/* a-local -> b-local for a mirror pair: a signed permutation (the dot products
 * of the reflected axes, snapped) plus the offset that keeps the rectangle. */
static void mirror_map(const nn_node *a, const nn_node *b, int axis, double m[6])
{
    nn_vec3 ru = nn_v3_reflect(a->u, axis), rv = nn_v3_reflect(a->v, axis);
    m[0] = snap_unit(nn_v3_dot(ru, b->u));
    m[1] = snap_unit(nn_v3_dot(rv, b->u));
    m[3] = snap_unit(nn_v3_dot(ru, b->v));
    m[4] = snap_unit(nn_v3_dot(rv, b->v));
    m[2] = m[0] < 0 || m[1] < 0 ? b->size[0] : 0;
    m[5] = m[3] < 0 || m[4] < 0 ? b->size[1] : 0;
}

/* Exact: the linear part is a signed permutation, its inverse its transpose. */
static void invert_map(const double m[6], double r[6])
{
    r[0] = m[0];
    r[1] = m[3];
    r[3] = m[1];
    r[4] = m[4];
    r[2] = 0.0 - (m[0] * m[2] + m[3] * m[5]);
    r[5] = 0.0 - (m[1] * m[2] + m[4] * m[5]);
}

static void link_pair(nn_frame *f, int a, int b)
{
    int lo = a < b ? a : b, hi = a < b ? b : a;
    nn_node *p = &f->nodes[lo], *q = &f->nodes[hi];
    p->partner = hi;
    q->partner = lo;
    p->primary = 1;
    q->primary = 0;
    mirror_map(p, q, f->symmetry, p->mirror_map);
    invert_map(p->mirror_map, q->mirror_map);
}

static int pair_nodes(ctx *c, nn_frame *f, double tol)
{
    int nk = 0;
    keyed *k = malloc((size_t)f->nnodes * sizeof *k);
    if (!k) return fail_oom(c);
    for (int i = 0; i < f->nnodes; i++)
        if (pairable(&f->nodes[i], f->symmetry, tol)) k[nk++] = (keyed){sort_key(centre(&f->nodes[i])), i};
    if (nk) qsort(k, (size_t)nk, sizeof *k, keyed_cmp);
    for (int a = 0; a < f->nnodes; a++) {
        if (f->nodes[a].partner >= 0 || !pairable(&f->nodes[a], f->symmetry, tol)) continue;
        int b = find_mirror(f, k, nk, a, tol);
        if (b >= 0) link_pair(f, a, b);
    }
    free(k);
    return 0;
}

/* ---- seams ---- */

typedef struct side {
    nn_vec3 p0, dir, in; /* start, unit direction, into the node */
    double len;
    int k;               /* a rectangle's side 0..3, or -1 for an outline's edge */
    double l0[2], ld[2]; /* an outline edge's start and unit direction in (s, t) */
} side;

/* Sides: 0 is t = 0, 1 is s = size[0], 2 is t = size[1], 3 is s = 0; each runs
 * in the direction of increasing s or t. */
static side node_side(const nn_node *n, int k)
{
    side e;
    e.dir = k % 2 ? n->v : n->u;
    e.len = n->size[k % 2];
    e.p0 = k == 1 ? nn_v3_add(n->origin, nn_v3_scale(n->u, n->size[0]))
         : k == 2 ? nn_v3_add(n->origin, nn_v3_scale(n->v, n->size[1]))
                  : n->origin;
    e.in = k == 0 ? n->v : k == 1 ? nn_v3_scale(n->u, -1) : k == 2 ? nn_v3_scale(n->v, -1) : n->u;
    e.k = k;
    return e;
}

/* An outline's edge from point i to the next of its ring; the filled side is
 * to its left (outer rings counter-clockwise, holes clockwise). */
static side outline_side(const nn_node *n, int ring, size_t i)
{
    const nn_poly *p = n->outline;
    size_t a = nn_poly_ring_start(p, ring), c = nn_poly_ring_count(p, ring);
    const double *q0 = p->xy + 2 * (a + i), *q1 = p->xy + 2 * (a + (i + 1) % c);
    double ds = q1[0] - q0[0], dt = q1[1] - q0[1], len = hypot(ds, dt);
    side e = {.len = len, .k = -1, .l0 = {q0[0], q0[1]}, .ld = {len > 0 ? ds / len : 1, len > 0 ? dt / len : 0}};
    e.p0 = nn_node_point(n, q0[0], q0[1], 0);
    e.dir = nn_v3_add(nn_v3_scale(n->u, e.ld[0]), nn_v3_scale(n->v, e.ld[1]));
    e.in = nn_v3_add(nn_v3_scale(n->u, -e.ld[1]), nn_v3_scale(n->v, e.ld[0]));
    return e;
}

static void side_local(const nn_node *n, const side *e, double x, double st[2])
{
    int k = e->k;
    if (k < 0) {
        x = fmin(fmax(x, 0), e->len);
        st[0] = e->l0[0] + e->ld[0] * x;
        st[1] = e->l0[1] + e->ld[1] * x;
        return;
    }
    double len = n->size[k % 2];
    x = fmin(fmax(x, 0), len);
    st[0] = k == 1 ? n->size[0] : k == 3 ? 0 : x;
    st[1] = k == 2 ? n->size[1] : k == 0 ? 0 : x;
}

static double line_dist(nn_vec3 p, const side *e)
{
    nn_vec3 d = nn_v3_sub(p, e->p0);
    return nn_v3_len(nn_v3_sub(d, nn_v3_scale(e->dir, nn_v3_dot(d, e->dir))));
}

/* The other side lies on the line of the longer one: a short side's own
 * direction is too uncertain to extend far. */
static int collinear(const side *a, const side *b, double tol)
{
    const side *ref = a->len >= b->len ? a : b, *other = ref == a ? b : a;
    nn_vec3 end = nn_v3_add(other->p0, nn_v3_scale(other->dir, other->len));
    return line_dist(other->p0, ref) <= tol && line_dist(end, ref) <= tol;
}

static double dihedral(nn_vec3 a_in, nn_vec3 b_in, nn_vec3 a_n)
{
    double theta = atan2(nn_v3_len(nn_v3_cross(a_in, b_in)), nn_v3_dot(a_in, b_in)) * 180 / PI;
    return nn_v3_dot(b_in, a_n) > 0 ? theta : 360 - theta;
}

static int side_seam(const nn_frame *f, int ia, const side *ea, int ib, const side *eb, double tol, nn_seam *s)
{
    const nn_node *a = &f->nodes[ia], *b = &f->nodes[ib];
    if (!collinear(ea, eb, tol)) return 0;
    double b0 = nn_v3_dot(nn_v3_sub(eb->p0, ea->p0), ea->dir);
    double b1 = b0 + nn_v3_dot(eb->dir, ea->dir) * eb->len;
    double lo = fmax(0, fmin(b0, b1)), hi = fmin(ea->len, fmax(b0, b1));
    if (hi - lo <= tol) return 0;
    s->a = ia;
    s->b = ib;
    s->p0 = nn_v3_add(ea->p0, nn_v3_scale(ea->dir, lo));
    s->p1 = nn_v3_add(ea->p0, nn_v3_scale(ea->dir, hi));
    side_local(a, ea, lo, s->a_seg);
    side_local(a, ea, hi, s->a_seg + 2);
    side_local(b, eb, nn_v3_dot(nn_v3_sub(s->p0, eb->p0), eb->dir), s->b_seg);
    side_local(b, eb, nn_v3_dot(nn_v3_sub(s->p1, eb->p0), eb->dir), s->b_seg + 2);
    s->angle = dihedral(ea->in, eb->in, a->n);
    return 1;
}

typedef struct box {
    double lo[3], hi[3];
} box;

static box node_box(const nn_node *n, double tol)
{
    box b;
    for (int axis = 0; axis < 3; axis++) {
        axis_range(n, axis, &b.lo[axis], &b.hi[axis]);
        b.lo[axis] -= tol;
        b.hi[axis] += tol;
    }
    return b;
}

static int boxes_meet(const box *a, const box *b)
{
    for (int axis = 0; axis < 3; axis++)
        if (a->lo[axis] > b->hi[axis] || b->lo[axis] > a->hi[axis]) return 0;
    return 1;
}

/* The axis along which the boxes spread most, for the sweep. */
static int sweep_axis(const box *bx, int n)
{
    int best = 0;
    double best_spread = -1;
    for (int axis = 0; axis < 3; axis++) {
        double lo = INFINITY, hi = -INFINITY;
        for (int i = 0; i < n; i++) {
            lo = fmin(lo, bx[i].lo[axis] + bx[i].hi[axis]);
            hi = fmax(hi, bx[i].lo[axis] + bx[i].hi[axis]);
        }
        if (hi - lo > best_spread) {
            best_spread = hi - lo;
            best = axis;
        }
    }
    return best;
}

typedef struct seams {
    nn_seam *v;
    int n, cap, limit;
} seams;

static int room_for_seam(seams *out)
{
    if (out->n < out->cap) return 0;
    if (out->n >= out->limit) return -2;
    int cap = out->cap ? 2 * out->cap : 64;
    nn_seam *v = realloc(out->v, (size_t)cap * sizeof *v);
    if (!v) return -1;
    out->v = v;
    out->cap = cap;
    return 0;
}

/* A node's sides: its rectangle's four, or its outline's edges. */
static side *node_sides(const nn_node *n, side four[4], int *count)
{
    if (!n->outline) {
        for (int k = 0; k < 4; k++) four[k] = node_side(n, k);
        *count = 4;
        return four;
    }
    side *e = malloc((n->outline->npts ? n->outline->npts : 1) * sizeof *e);
    if (!e) return NULL;
    int m = 0;
    for (int r = 0; r < n->outline->nrings; r++)
        for (size_t i = 0; i < nn_poly_ring_count(n->outline, r); i++) e[m++] = outline_side(n, r, i);
    *count = m;
    return e;
}

typedef struct ranged {
    double lo, hi;
    int index;
} ranged;

static int ranged_cmp(const void *pa, const void *pb)
{
    const ranged *a = pa, *b = pb;
    if (a->lo != b->lo) return a->lo < b->lo ? -1 : 1;
    return (a->index > b->index) - (a->index < b->index);
}

static void side_range(const side *e, int axis, double tol, ranged *r, int index)
{
    double x0 = nn_v3_get(e->p0, axis), x1 = x0 + nn_v3_get(e->dir, axis) * e->len;
    *r = (ranged){fmin(x0, x1) - tol, fmax(x0, x1) + tol, index};
}

/* Many edges against many: sorted along one axis, an edge meets only the
 * edges whose ranges overlap its own; the pairs keep a's order, then b's, as
 * the nested loops do, so that the seams come out the same. */
static int edge_pairs(const nn_frame *f, int a, const side *sa, int na, int b, const side *sb, int nb, double tol,
                      seams *out)
{
    ranged *rb = malloc((size_t)nb * sizeof *rb);
    int *hits = malloc((size_t)nb * sizeof *hits), rc = 0;
    if (!rb || !hits) rc = -1;
    for (int j = 0; !rc && j < nb; j++) side_range(&sb[j], 0, tol, &rb[j], j);
    if (!rc) qsort(rb, (size_t)nb, sizeof *rb, ranged_cmp);
    for (int i = 0; !rc && i < na; i++) {
        ranged ra;
        side_range(&sa[i], 0, tol, &ra, i);
        int lo = 0, hi = nb, nh = 0;
        while (lo < hi) {
            int mid = lo + (hi - lo) / 2;
            if (rb[mid].lo <= ra.hi) lo = mid + 1;
            else hi = mid;
        }
        /* rb[0 .. lo) start before a's edge ends; those that end after it starts meet it. */
        for (int j = 0; j < lo; j++)
            if (rb[j].hi >= ra.lo) hits[nh++] = rb[j].index;
        for (int h = 0; !rc && h < nh; h++) {
            if ((rc = room_for_seam(out))) break;
            out->n += side_seam(f, a, &sa[i], b, &sb[hits[h]], tol, &out->v[out->n]);
        }
    }
    free(rb);
    free(hits);
    return rc;
}

static int push_seams(const nn_frame *f, int a, int b, double tol, seams *out)
{
    side fa[4], fb[4];
    int na = 0, nb = 0, rc = 0;
    if (a > b) {
        int t = a;
        a = b;
        b = t;
    }
    side *sa = node_sides(&f->nodes[a], fa, &na), *sb = node_sides(&f->nodes[b], fb, &nb);
    if (!sa || !sb) rc = -1;
    else if ((long)na * nb > 256) rc = edge_pairs(f, a, sa, na, b, sb, nb, tol, out);
    for (int ka = 0; !rc && (long)na * nb <= 256 && ka < na; ka++)
        for (int kb = 0; kb < nb; kb++) {
            if ((rc = room_for_seam(out))) break;
            out->n += side_seam(f, a, &sa[ka], b, &sb[kb], tol, &out->v[out->n]);
        }
    if (sa != fa) free(sa);
    if (sb != fb) free(sb);
    return rc;
}

static int seam_cmp(const void *pa, const void *pb)
{
    const nn_seam *a = pa, *b = pb;
    if (a->a != b->a) return a->a < b->a ? -1 : 1;
    if (a->b != b->b) return a->b < b->b ? -1 : 1;
    for (int i = 0; i < 4; i++)
        if (a->a_seg[i] != b->a_seg[i]) return a->a_seg[i] < b->a_seg[i] ? -1 : 1;
    return 0;
}

/* Sweep and prune: sorted by the low end along one axis, a node meets only the
 * nodes that start before it ends. */
static int sweep(const nn_frame *f, const box *bx, const keyed *order, int axis, double tol, seams *out)
{
    int n = f->nnodes, r = 0;
    for (int i = 0; !r && i < n; i++) {
        int a = order[i].index;
        for (int j = i + 1; !r && j < n && order[j].key <= bx[a].hi[axis]; j++)
            if (boxes_meet(&bx[a], &bx[order[j].index])) r = push_seams(f, a, order[j].index, tol, out);
    }
    return r;
}

static int find_seams(ctx *c, nn_frame *f, double tol)
{
    int n = f->nnodes, r = -1;
    box *bx = malloc((size_t)n * sizeof *bx);
    keyed *order = malloc((size_t)n * sizeof *order);
    seams out = {NULL, 0, 0, SEAMS_PER_NODE * n + 1024};
    if (bx && order) {
        for (int i = 0; i < n; i++) bx[i] = node_box(&f->nodes[i], tol);
        int axis = sweep_axis(bx, n);
        for (int i = 0; i < n; i++) order[i] = (keyed){bx[i].lo[axis], i};
        qsort(order, (size_t)n, sizeof *order, keyed_cmp);
        r = sweep(f, bx, order, axis, tol, &out);
    }
    free(bx);
    free(order);
    if (r) {
        free(out.v);
        return r == -2 ? fail(c, "more than %d seams: are many nodes lying on top of each other?", out.limit)
                       : fail_oom(c);
    }
    if (out.n) qsort(out.v, (size_t)out.n, sizeof *out.v, seam_cmp);
    f->seams = out.v;
    f->nseams = out.n;
    return 0;
}

/* ---- the steps nn_frame.c takes ---- */

double nn_frame_tolerance(const nn_frame *f) { return tolerance(f); }

/* Bisection and pairing work about the plane through the origin: with
 * symmetry_at the frame is moved onto it for them, and back. */
static void shift(nn_frame *f, double by)
{
    if (by == 0 || f->symmetry == NN_SYM_NONE) return;
    for (int i = 0; i < f->nnodes; i++) {
        nn_vec3 *o = &f->nodes[i].origin;
        if (f->symmetry == NN_SYM_X) o->x += by;
        else if (f->symmetry == NN_SYM_Y) o->y += by;
        else o->z += by;
    }
}

int nn_frame_bisect(nn_frame *f, double tol, const char *path, nn_error *err)
{
    ctx c = {path, err};
    shift(f, -f->symmetry_at);
    int rc = bisect(&c, f, tol);
    shift(f, f->symmetry_at);
    return rc;
}

int nn_frame_pair(nn_frame *f, double tol, const char *path, nn_error *err)
{
    ctx c = {path, err};
    shift(f, -f->symmetry_at);
    int rc = pair_nodes(&c, f, tol);
    shift(f, f->symmetry_at);
    return rc;
}

int nn_frame_find_seams(nn_frame *f, double tol, const char *path, nn_error *err)
{
    ctx c = {path, err};
    return find_seams(&c, f, tol);
}
