/* nn_planar: the DCEL of a tiling by axis-aligned rectangles.
 *
 * Coordinates are snapped first (per axis, values within the tolerance become
 * one), so everything after works on exact integer coordinate indices: no
 * epsilon comparisons past that point. Edges come from merging the panel sides
 * on each line and splitting them at the vertices on it; the validity check
 * (a tiling without overlaps or gaps) counts the sides on either side of each
 * edge; faces are traced with the turn-left rule, one per panel. */
#include "nn_planar.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

enum { DIR_E, DIR_N, DIR_W, DIR_S };

#define SNAP_TOL 1e-9

/* One coordinate of one panel, to be snapped: slot is 2 * panel + (0 low, 1 high). */
typedef struct coord_ref {
    double value;
    int slot;
} coord_ref;

/* A panel side on a line: along [a, b], with the panel on the upper (or right)
 * side when upper is set. */
typedef struct side {
    int line, a, b, upper;
} side;

typedef struct build {
    int n;
    int *ir;          /* per panel: ix0, iy0, ix1, iy1 (snapped indices) */
    double *xs, *ys;  /* the snapped coordinate values */
    int nx, ny;
    int64_t *vkey;    /* sorted vertex keys ix * ny + iy; the vertex id is the position */
    int nv;
    int *vix, *viy;
    int *eu, *ev;     /* edge end vertices, lower end first */
    int *cnt;         /* per edge: sides with the panel below / left, and above / right */
    int ne;
    int *out;         /* per vertex and direction: the outgoing half-edge, or -1 */
} build;

static int cmp_coord(const void *a, const void *b)
{
    const coord_ref *p = a, *q = b;
    if (p->value != q->value) return p->value < q->value ? -1 : 1;
    return p->slot - q->slot;
}

static int cmp_key(const void *a, const void *b)
{
    int64_t p = *(const int64_t *)a, q = *(const int64_t *)b;
    return (p > q) - (p < q);
}

static int cmp_side(const void *a, const void *b)
{
    const side *p = a, *q = b;
    if (p->line != q->line) return p->line - q->line;
    if (p->a != q->a) return p->a - q->a;
    return p->upper - q->upper;
}

static int check_input(const nn_rect *r, int n, nn_error *err)
{
    if (!r || n < 1) return nn_error_set(err, "planar map: need at least one panel, got %d", n);
    for (int i = 0; i < n; i++) {
        if (!isfinite(r[i].u0) || !isfinite(r[i].v0) || !isfinite(r[i].u1) || !isfinite(r[i].v1))
            return nn_error_set(err, "planar map: panel %d has a non-finite coordinate", i + 1);
        if (!(r[i].u0 < r[i].u1 && r[i].v0 < r[i].v1))
            return nn_error_set(err, "planar map: panel %d is empty or inverted", i + 1);
    }
    return 0;
}

/* The snapping tolerance: relative to the layout's size and its distance from
 * the origin, so that it stays above the rounding of the coordinates. */
static double snap_tol(const nn_rect *r, int n)
{
    double lo = r[0].u0, hi = r[0].u1, m = 0;
    for (int i = 0; i < n; i++) {
        lo = fmin(lo, fmin(r[i].u0, r[i].v0));
        hi = fmax(hi, fmax(r[i].u1, r[i].v1));
        m = fmax(m, fmax(fmax(fabs(r[i].u0), fabs(r[i].u1)), fmax(fabs(r[i].v0), fabs(r[i].v1))));
    }
    return SNAP_TOL * fmax(hi - lo, m);
}

/* Snaps one axis: sorts the 2n values, starts a new coordinate wherever the
 * gap from the cluster's first value passes tol, and writes the indices into
 * ir (offset 0 for u, 1 for v). */
static int snap_axis(build *b, const nn_rect *r, int axis, double tol, double **vals, int *nvals)
{
    int n = b->n, k = 0;
    coord_ref *c = malloc(sizeof *c * 2 * (size_t)n);
    double *v = malloc(sizeof *v * 2 * (size_t)n);
    if (!c || !v) {
        free(c);
        free(v);
        return -1;
    }
    for (int i = 0; i < n; i++) {
        c[2 * i] = (coord_ref){axis ? r[i].v0 : r[i].u0, 2 * i};
        c[2 * i + 1] = (coord_ref){axis ? r[i].v1 : r[i].u1, 2 * i + 1};
    }
    qsort(c, 2 * (size_t)n, sizeof *c, cmp_coord);
    for (int j = 0; j < 2 * n; j++) {
        if (k == 0 || c[j].value - v[k - 1] > tol) v[k++] = c[j].value;
        int p = c[j].slot / 2, hi = c[j].slot % 2;
        b->ir[4 * p + axis + 2 * hi] = k - 1;
    }
    free(c);
    *vals = v;
    *nvals = k;
    return 0;
}

static int snap(build *b, const nn_rect *r, nn_error *err)
{
    double tol = snap_tol(r, b->n);
    if (snap_axis(b, r, 0, tol, &b->xs, &b->nx) || snap_axis(b, r, 1, tol, &b->ys, &b->ny))
        return nn_error_set(err, "planar map: out of memory");
    for (int i = 0; i < b->n; i++)
        if (b->ir[4 * i] == b->ir[4 * i + 2] || b->ir[4 * i + 1] == b->ir[4 * i + 3])
            return nn_error_set(err, "planar map: panel %d is thinner than the tolerance", i + 1);
    return 0;
}

static int64_t vkey(const build *b, int ix, int iy) { return (int64_t)ix * b->ny + iy; }

static int find_vertex(const build *b, int ix, int iy)
{
    int64_t k = vkey(b, ix, iy);
    const int64_t *p = bsearch(&k, b->vkey, (size_t)b->nv, sizeof k, cmp_key);
    return p ? (int)(p - b->vkey) : -1;
}

/* The vertices: every panel corner, deduplicated. Every point where map
 * segments meet in a tiling is a corner of a panel, T junctions included. */
static int make_vertices(build *b)
{
    b->vkey = malloc(sizeof *b->vkey * 4 * (size_t)b->n);
    if (!b->vkey) return -1;
    for (int i = 0; i < b->n; i++)
        for (int c = 0; c < 4; c++) b->vkey[4 * i + c] = vkey(b, b->ir[4 * i + 2 * (c & 1)], b->ir[4 * i + 1 + (c & 2)]);
    qsort(b->vkey, 4 * (size_t)b->n, sizeof *b->vkey, cmp_key);
    int nv = 0;
    for (int j = 0; j < 4 * b->n; j++)
        if (nv == 0 || b->vkey[j] != b->vkey[nv - 1]) b->vkey[nv++] = b->vkey[j];
    b->nv = nv;
    b->vix = malloc(sizeof *b->vix * (size_t)nv);
    b->viy = malloc(sizeof *b->viy * (size_t)nv);
    if (!b->vix || !b->viy) return -1;
    for (int v = 0; v < nv; v++) {
        b->vix[v] = (int)(b->vkey[v] / b->ny);
        b->viy[v] = (int)(b->vkey[v] % b->ny);
    }
    return 0;
}

/* Position along the line, and line index, of vertex v for an axis (0:
 * horizontal lines, where the line is y and along is x). */
static int v_line(const build *b, int axis, int v) { return axis ? b->vix[v] : b->viy[v]; }
static int v_along(const build *b, int axis, int v) { return axis ? b->viy[v] : b->vix[v]; }

/* The vertex ids in (y, x) order, the order along horizontal lines: sorts the
 * keys iy * nx + ix and looks each vertex up again (no context for qsort, and
 * no global either, since jobs build maps on several threads). */
static int *hvert_order(const build *b)
{
    int64_t *k = malloc(sizeof *k * (size_t)b->nv);
    int *ord = malloc(sizeof *ord * (size_t)b->nv);
    if (!k || !ord) {
        free(k);
        free(ord);
        return NULL;
    }
    for (int v = 0; v < b->nv; v++) k[v] = (int64_t)b->viy[v] * b->nx + b->vix[v];
    qsort(k, (size_t)b->nv, sizeof *k, cmp_key);
    for (int v = 0; v < b->nv; v++) ord[v] = find_vertex(b, (int)(k[v] % b->nx), (int)(k[v] / b->nx));
    free(k);
    return ord;
}

/* The sides of the panels on the lines of one axis, sorted by line then start. */
static side *collect_sides(const build *b, int axis)
{
    side *s = malloc(sizeof *s * 2 * (size_t)b->n);
    if (!s) return NULL;
    for (int i = 0; i < b->n; i++) {
        const int *r = b->ir + 4 * i;
        int a = axis ? r[1] : r[0], c = axis ? r[3] : r[2];
        int lo = axis ? r[0] : r[1], hi = axis ? r[2] : r[3];
        s[2 * i] = (side){lo, a, c, 1}; /* the panel lies above (right of) its low side */
        s[2 * i + 1] = (side){hi, a, c, 0};
    }
    qsort(s, 2 * (size_t)b->n, sizeof *s, cmp_side);
    return s;
}

/* The first edge of [first, last) on the line that starts at along position a. */
static int find_edge(const build *b, int axis, int first, int last, int a)
{
    while (first < last) {
        int mid = first + (last - first) / 2;
        if (v_along(b, axis, b->eu[mid]) < a) first = mid + 1;
        else last = mid;
    }
    return first;
}

/* Emits the edges of one line: merges its sides [s, t) into maximal
 * intervals and splits each at the vertices on it (ord from *k on, sorted by
 * line then along), then counts each side on the edges it covers. */
static void line_edges(build *b, int axis, const side *sd, int s, int t, const int *ord, int *k)
{
    int line = sd[s].line, first = b->ne;
    for (int i = s; i < t;) {
        int a = sd[i].a, c = sd[i].b;
        for (i++; i < t && sd[i].a <= c; i++)
            if (sd[i].b > c) c = sd[i].b;
        while (v_line(b, axis, ord[*k]) < line || (v_line(b, axis, ord[*k]) == line && v_along(b, axis, ord[*k]) < a))
            (*k)++;
        for (; v_along(b, axis, ord[*k]) < c; (*k)++) {
            b->eu[b->ne] = ord[*k];
            b->ev[b->ne] = ord[*k + 1];
            b->cnt[2 * b->ne] = b->cnt[2 * b->ne + 1] = 0;
            b->ne++;
        }
    }
    for (int i = s; i < t; i++)
        for (int e = find_edge(b, axis, first, b->ne, sd[i].a); e < b->ne && v_along(b, axis, b->eu[e]) < sd[i].b; e++)
            b->cnt[2 * e + sd[i].upper]++;
}

static int axis_edges(build *b, int axis)
{
    /* Vertex ids are already in (x, y) order, which is the order along the
     * vertical lines; horizontal lines need (y, x). */
    side *sd = collect_sides(b, axis);
    int *ord = axis ? malloc(sizeof *ord * (size_t)b->nv) : hvert_order(b);
    if (!sd || !ord) {
        free(sd);
        free(ord);
        return -1;
    }
    if (axis)
        for (int v = 0; v < b->nv; v++) ord[v] = v;
    int k = 0;
    for (int s = 0, t; s < 2 * b->n; s = t) {
        for (t = s + 1; t < 2 * b->n && sd[t].line == sd[s].line; t++) {}
        line_edges(b, axis, sd, s, t, ord, &k);
    }
    free(sd);
    free(ord);
    return 0;
}

/* A tiling iff crossing any edge keeps the number of covering panels: equal
 * counts on both sides inside, one panel inside and none outside on the
 * bounding rectangle. Then the cover is exactly 1 everywhere. */
static int check_cover(const build *b, nn_error *err)
{
    for (int e = 0; e < b->ne; e++) {
        int u = b->eu[e], horiz = b->viy[u] == b->viy[b->ev[e]];
        int line = horiz ? b->viy[u] : b->vix[u], last = horiz ? b->ny - 1 : b->nx - 1;
        int lo = b->cnt[2 * e], hi = b->cnt[2 * e + 1];
        int ok = line == 0 ? (lo == 0 && hi == 1) : line == last ? (lo == 1 && hi == 0) : lo == hi;
        if (!ok)
            return nn_error_set(err,
                                "planar map: the panels overlap or leave a gap in their bounding rectangle "
                                "(at the edge from (%g, %g))",
                                b->xs[b->vix[u]], b->ys[b->viy[u]]);
    }
    return 0;
}

static int make_edges(build *b, nn_error *err)
{
    /* Each edge has a lower end with a distinct direction (E or N) from it. */
    size_t cap = 2 * (size_t)b->nv;
    b->eu = malloc(sizeof *b->eu * cap);
    b->ev = malloc(sizeof *b->ev * cap);
    b->cnt = malloc(sizeof *b->cnt * 2 * cap);
    if (!b->eu || !b->ev || !b->cnt || axis_edges(b, 0) || axis_edges(b, 1))
        return nn_error_set(err, "planar map: out of memory");
    return check_cover(b, err);
}

static int half_dir(const build *b, int h)
{
    int e = h / 2, horiz = b->viy[b->eu[e]] == b->viy[b->ev[e]];
    return (horiz ? DIR_E : DIR_N) + 2 * (h & 1);
}

/* Half-edges 2e (lower end to upper) and 2e + 1; next(h) is the first
 * outgoing half-edge of h's head clockwise after h's twin, i.e. the sharpest
 * left turn, which walks every inner face counter-clockwise. */
static void link_halves(const build *b, nn_half *hs)
{
    for (int h = 0; h < 2 * b->ne; h++) {
        int e = h / 2;
        hs[h] = (nn_half){(h & 1) ? b->ev[e] : b->eu[e], h ^ 1, -1, -1, -1, e};
        b->out[4 * hs[h].origin + half_dir(b, h)] = h;
    }
    for (int h = 0; h < 2 * b->ne; h++) {
        int head = hs[h ^ 1].origin, t = half_dir(b, h ^ 1), nx = h ^ 1;
        for (int k = 1; k <= 3; k++) {
            int c = b->out[4 * head + (t - k + 4) % 4];
            if (c >= 0) {
                nx = c;
                break;
            }
        }
        hs[h].next = nx;
        hs[nx].prev = h;
    }
}

/* Labels the cycle through h with face f; -1 if it runs into a labelled one. */
static int trace_face(nn_half *hs, int nh, int h, int f)
{
    for (int k = 0, c = h; k <= nh; k++, c = hs[c].next) {
        if (c == h && k > 0) return 0;
        if (hs[c].face >= 0) return -1;
        hs[c].face = f;
    }
    return -1;
}

/* Panel i's face is the cycle through the half-edge leaving its lower-left
 * corner eastwards; what remains is the outer face. */
static int make_faces(const build *b, nn_planar *m, nn_error *err)
{
    int nh = 2 * m->nedges;
    for (int i = 0; i < b->n; i++) {
        int v = find_vertex(b, b->ir[4 * i], b->ir[4 * i + 1]);
        int h = v >= 0 ? b->out[4 * v + DIR_E] : -1;
        if (h < 0 || trace_face(m->half, nh, h, i + 1)) return nn_error_set(err, "planar map: panel %d has no face of its own", i + 1);
        m->panel_face[i] = i + 1;
        m->face_half[i + 1] = h;
    }
    m->face_half[0] = -1;
    for (int h = 0; h < nh; h++) {
        if (m->half[h].face >= 0) continue;
        if (m->face_half[0] >= 0 || trace_face(m->half, nh, h, 0))
            return nn_error_set(err, "planar map: the outer boundary is not one cycle");
        m->face_half[0] = h;
    }
    m->nfaces = b->n + 1;
    return 0;
}

static void free_build(build *b)
{
    free(b->ir);
    free(b->xs);
    free(b->ys);
    free(b->vkey);
    free(b->vix);
    free(b->viy);
    free(b->eu);
    free(b->ev);
    free(b->cnt);
    free(b->out);
}

static int fill_map(build *b, nn_planar *m, nn_error *err)
{
    m->nverts = b->nv;
    m->nedges = b->ne;
    m->vx = malloc(sizeof *m->vx * (size_t)b->nv);
    m->vy = malloc(sizeof *m->vy * (size_t)b->nv);
    m->half = malloc(sizeof *m->half * 2 * (size_t)b->ne);
    m->panel_face = malloc(sizeof *m->panel_face * (size_t)b->n);
    m->face_half = malloc(sizeof *m->face_half * ((size_t)b->n + 1));
    m->excluded = calloc((size_t)b->ne, 1);
    b->out = malloc(sizeof *b->out * 4 * (size_t)b->nv);
    if (!m->vx || !m->vy || !m->half || !m->panel_face || !m->face_half || !m->excluded || !b->out)
        return nn_error_set(err, "planar map: out of memory");
    for (int v = 0; v < b->nv; v++) {
        m->vx[v] = b->xs[b->vix[v]];
        m->vy[v] = b->ys[b->viy[v]];
    }
    for (int k = 0; k < 4 * b->nv; k++) b->out[k] = -1;
    link_halves(b, m->half);
    return make_faces(b, m, err);
}

nn_planar *nn_planar_build(const nn_rect *panels, int n, nn_error *err)
{
    if (check_input(panels, n, err)) return NULL;
    build b = {.n = n};
    nn_planar *m = calloc(1, sizeof *m);
    b.ir = malloc(sizeof *b.ir * 4 * (size_t)n);
    int rc = (!m || !b.ir) ? nn_error_set(err, "planar map: out of memory") : snap(&b, panels, err);
    if (!rc && make_vertices(&b)) rc = nn_error_set(err, "planar map: out of memory");
    if (!rc) rc = make_edges(&b, err);
    if (!rc) rc = fill_map(&b, m, err);
    free_build(&b);
    if (rc) {
        nn_planar_free(m);
        return NULL;
    }
    return m;
}

void nn_planar_free(nn_planar *m)
{
    if (!m) return;
    free(m->vx);
    free(m->vy);
    free(m->half);
    free(m->panel_face);
    free(m->face_half);
    free(m->excluded);
    free(m);
}

void nn_planar_exclude_between(nn_planar *m, const nn_rect *panels, int a, int b)
{
    (void)panels; /* the faces already say which edges two panels share */
    int np = m->nfaces - 1;
    if (a < 0 || b < 0 || a >= np || b >= np || a == b) return;
    int fa = m->panel_face[a], fb = m->panel_face[b], h = m->face_half[fa];
    do {
        if (m->half[m->half[h].twin].face == fb) m->excluded[m->half[h].edge] = 1;
        h = m->half[h].next;
    } while (h != m->face_half[fa]);
}
