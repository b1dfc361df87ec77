/* nn_planar: the DCEL of random tilings keeps its invariants (twins, cycles,
 * Euler, one face per panel with the panel's area and every T junction), bad
 * layouts are refused; the pipe tree's paths run over map edges from the
 * source to each destination, avoid excluded edges, form a tree, are shortest
 * without a bend penalty and bend less as the penalty grows (paper §3.5). */
#include <check.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "nn_planar.h"
#include "require.h"

#define NSEEDS 300
#define MAXP 2000

/* ---- a random tiling --------------------------------------------------------- */

static uint64_t rnd(uint64_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return *s;
}

static int rndi(uint64_t *s, int n) { return (int)(rnd(s) % (uint64_t)n); }

typedef struct tiling {
    nn_rect r[MAXP];
    int n;
    double scale, off;
} tiling;

static void emit(tiling *t, int x0, int y0, int x1, int y1)
{
    t->r[t->n++] = (nn_rect){t->off + x0 * t->scale, t->off + y0 * t->scale, t->off + x1 * t->scale,
                             t->off + y1 * t->scale};
}

/* Splits [x0,x1]x[y0,y1] into about k panels on an integer grid (so lines of
 * different subtrees often line up): guillotine splits make T junctions, and
 * a cross split (four quarters at once) makes four-way vertices. */
static void tile(tiling *t, uint64_t *s, int x0, int y0, int x1, int y1, int k)
{
    int w = x1 - x0, h = y1 - y0;
    if (k <= 1 || (w < 2 && h < 2)) {
        emit(t, x0, y0, x1, y1);
        return;
    }
    if (k >= 4 && w >= 2 && h >= 2 && rndi(s, 4) == 0) {
        int xm = x0 + 1 + rndi(s, w - 1), ym = y0 + 1 + rndi(s, h - 1), q = k / 4;
        tile(t, s, x0, y0, xm, ym, q);
        tile(t, s, xm, y0, x1, ym, q);
        tile(t, s, x0, ym, xm, y1, q);
        tile(t, s, xm, ym, x1, y1, k - 3 * q);
        return;
    }
    int k1 = 1 + rndi(s, k - 1);
    if (w >= 2 && (h < 2 || rndi(s, 2))) {
        int xm = x0 + 1 + rndi(s, w - 1);
        tile(t, s, x0, y0, xm, y1, k1);
        tile(t, s, xm, y0, x1, y1, k - k1);
    } else {
        int ym = y0 + 1 + rndi(s, h - 1);
        tile(t, s, x0, y0, x1, ym, k1);
        tile(t, s, x0, ym, x1, y1, k - k1);
    }
}

/* Seed 0..NSEEDS-1: 1 to 2000 panels, mostly small, in a rectangle of odd
 * scale and offset (so coordinates are not integers). */
static void random_tiling(tiling *t, int seed, int maxn)
{
    uint64_t s = 0x9E3779B97F4A7C15ull ^ (uint64_t)(seed + 1) * 0xBF58476D1CE4E5B9ull;
    rnd(&s);
    int k = seed % 10 == 9 ? maxn : 1 + rndi(&s, seed % 3 == 0 ? maxn : 60);
    t->n = 0;
    t->scale = 0.37 + rndi(&s, 100) * 0.01;
    t->off = rndi(&s, 3) == 0 ? 0 : -50.3;
    tile(t, &s, 0, 0, 400 + rndi(&s, 3000), 400 + rndi(&s, 3000), k);
}

static nn_planar *build(const tiling *t)
{
    nn_error err;
    nn_planar *m = nn_planar_build(t->r, t->n, &err);
    if (!m) ck_abort_msg("build failed: %s", err.msg);
    return m;
}

static int head(const nn_planar *m, int h) { return m->half[m->half[h].twin].origin; }

static double hlen(const nn_planar *m, int h)
{
    int u = m->half[h].origin, v = head(m, h);
    return fabs(m->vx[v] - m->vx[u]) + fabs(m->vy[v] - m->vy[u]);
}

/* ---- DCEL ------------------------------------------------------------------------ */

static void check_halves(const nn_planar *m)
{
    int nh = 2 * m->nedges;
    for (int h = 0; h < nh; h++) {
        const nn_half *x = &m->half[h];
        REQUIRE(x->twin >= 0 && x->twin < nh && x->next >= 0 && x->next < nh && x->prev >= 0 && x->prev < nh);
        REQUIRE(m->half[x->twin].twin == h);
        REQUIRE(x->twin != h);
        REQUIRE(m->half[x->prev].next == h);
        REQUIRE(m->half[x->next].prev == h);
        REQUIRE(m->half[x->next].origin == m->half[x->twin].origin);
        REQUIRE(x->edge == h / 2);
        REQUIRE(x->face >= 0 && x->face < m->nfaces);
        int u = x->origin, v = head(m, h);
        REQUIRE((m->vx[u] == m->vx[v]) != (m->vy[u] == m->vy[v])); /* axis-aligned, not empty */
    }
}

/* Every cycle of next is closed and lies in one face; each face is exactly
 * one cycle. */
static void check_cycles(const nn_planar *m)
{
    int nh = 2 * m->nedges, ncycles = 0;
    unsigned char *seen = calloc((size_t)nh, 1);
    for (int h = 0; h < nh; h++) {
        if (seen[h]) continue;
        ncycles++;
        int c = h, k = 0;
        do {
            if (seen[c] || m->half[c].face != m->half[h].face) ck_abort_msg("face cycle through %d is broken", h);
            seen[c] = 1;
            c = m->half[c].next;
            if (++k > nh) ck_abort_msg("face cycle through %d does not close", h);
        } while (c != h);
    }
    free(seen);
    REQUIRE_EQ(ncycles, m->nfaces);
}

/* The shoelace area and the length of the face cycle through h. */
static void cycle_measure(const nn_planar *m, int h0, double *area, double *len)
{
    *area = *len = 0;
    int h = h0;
    do {
        int u = m->half[h].origin, v = head(m, h);
        *area += m->vx[u] * m->vy[v] - m->vx[v] * m->vy[u];
        *len += hlen(m, h);
        h = m->half[h].next;
    } while (h != h0);
    *area /= 2;
}

static void check_panels(const nn_planar *m, const tiling *t)
{
    REQUIRE_EQ(m->nfaces, t->n + 1);
    REQUIRE_EQ(m->nverts - m->nedges + m->nfaces, 2);
    unsigned char *used = calloc((size_t)m->nfaces, 1);
    double total = 0, sz = t->scale * 4000 + 60;
    for (int i = 0; i < t->n; i++) {
        int f = m->panel_face[i];
        REQUIRE(f >= 1 && f < m->nfaces && !used[f]);
        used[f] = 1;
        REQUIRE(m->half[m->face_half[f]].face == f);
        double a, l;
        cycle_measure(m, m->face_half[f], &a, &l);
        nn_rect r = t->r[i];
        if (fabs(a - nn_rect_area(r)) > 1e-9 * sz * sz) ck_abort_msg("panel %d: area %g, face %g", i, nn_rect_area(r), a);
        if (fabs(l - 2 * (nn_rect_w(r) + nn_rect_h(r))) > 1e-9 * sz) ck_abort_msg("panel %d: perimeter vs face", i);
        total += a;
    }
    double a, l;
    cycle_measure(m, m->face_half[0], &a, &l);
    REQUIRE(m->half[m->face_half[0]].face == 0);
    if (fabs(a + total) > 1e-9 * sz * sz) ck_abort_msg("outer face is not clockwise around all panels");
    free(used);
}

/* No vertex lies inside an edge: T junctions all split their edges. */
static void check_no_vertex_inside_edge(const nn_planar *m)
{
    for (int e = 0; e < m->nedges; e++) {
        int u = m->half[2 * e].origin, v = m->half[2 * e + 1].origin;
        double x0 = fmin(m->vx[u], m->vx[v]), x1 = fmax(m->vx[u], m->vx[v]);
        double y0 = fmin(m->vy[u], m->vy[v]), y1 = fmax(m->vy[u], m->vy[v]);
        for (int w = 0; w < m->nverts; w++) {
            if (w == u || w == v) continue;
            if (m->vx[w] >= x0 && m->vx[w] <= x1 && m->vy[w] >= y0 && m->vy[w] <= y1)
                ck_abort_msg("vertex %d lies inside edge %d", w, e);
        }
    }
}

START_TEST(dcel_invariants_on_random_tilings)
{
    static tiling t;
    for (int seed = 0; seed < NSEEDS; seed++) {
        random_tiling(&t, seed, MAXP);
        nn_planar *m = build(&t);
        check_halves(m);
        check_cycles(m);
        check_panels(m, &t);
        if (m->nverts <= 400) check_no_vertex_inside_edge(m);
        nn_planar_free(m);
    }
}
END_TEST

START_TEST(a_cross_and_a_t_junction)
{
    /* Four quarters and a fifth panel along the top: the centre has four
     * edges; the top's T junction splits the top panel's bottom side. */
    static const nn_rect r[] = {{0, 0, 1, 1}, {1, 0, 2, 1}, {0, 1, 1, 2}, {1, 1, 2, 2}, {0, 2, 2, 3}};
    tiling t = {.n = 5, .scale = 1};
    memcpy(t.r, r, sizeof r);
    nn_planar *m = build(&t);
    ck_assert_int_eq(m->nverts, 11);
    ck_assert_int_eq(m->nedges, 15);
    ck_assert_int_eq(m->nfaces, 6);
    check_halves(m);
    check_panels(m, &t);
    nn_planar_free(m);
}
END_TEST

START_TEST(nearly_equal_coordinates_snap)
{
    static const nn_rect r[] = {{0, 0, 1, 1}, {1 + 1e-13, 0, 2, 1 - 1e-13}};
    nn_error err;
    nn_planar *m = nn_planar_build(r, 2, &err);
    ck_assert_msg(m != NULL, "%s", err.msg);
    ck_assert_int_eq(m->nverts, 6);
    ck_assert_int_eq(m->nedges, 7);
    nn_planar_free(m);
}
END_TEST

static void expect_refused(const nn_rect *r, int n, const char *why)
{
    nn_error err = {{0}};
    nn_planar *m = nn_planar_build(r, n, &err);
    if (m) {
        nn_planar_free(m);
        ck_abort_msg("accepted %s", why);
    }
    ck_assert_msg(err.msg[0] != 0, "no message for %s", why);
}

START_TEST(bad_layouts_are_refused)
{
    static const nn_rect same[] = {{0, 0, 1, 1}, {0, 0, 1, 1}};
    static const nn_rect part[] = {{0, 0, 2, 1}, {1, 0, 3, 1}};
    /* overlap and gap of equal area: the total area matches the bounding box */
    static const nn_rect cancel[] = {{0, 0, 2, 2}, {1, 0, 3, 1}};
    static const nn_rect cross[] = {{0, 1, 3, 2}, {1, 0, 2, 3}, {0, 0, 1, 1}, {2, 0, 3, 1}, {0, 2, 1, 3}, {2, 2, 3, 3}};
    static const nn_rect gap[] = {{0, 0, 1, 1}, {1, 1, 2, 2}};
    static const nn_rect inside[] = {{0, 0, 3, 3}, {1, 1, 2, 2}};
    static const nn_rect inverted[] = {{1, 0, 0, 1}};
    nn_rect nan_rect[] = {{0, 0, NAN, 1}};
    nn_rect inf_rect[] = {{0, 0, INFINITY, 1}};
    expect_refused(same, 2, "a panel twice");
    expect_refused(part, 2, "overlapping panels");
    expect_refused(cancel, 2, "an overlap cancelled by a gap");
    expect_refused(cross, 6, "crossing panels");
    expect_refused(gap, 2, "a gap");
    expect_refused(inside, 2, "a panel inside another");
    expect_refused(inverted, 1, "an inverted panel");
    expect_refused(nan_rect, 1, "NaN");
    expect_refused(inf_rect, 1, "infinity");
    expect_refused(same, 0, "no panels");
    expect_refused(NULL, 3, "NULL panels");
}
END_TEST

START_TEST(exclude_between_marks_the_shared_segment)
{
    /* Panel 0 spans the bottom; 1 and 2 sit on it; 3 is to the right of 2. */
    static const nn_rect r[] = {{0, 0, 3, 1}, {0, 1, 1, 2}, {1, 1, 2, 2}, {2, 1, 3, 2}};
    nn_error err;
    nn_planar *m = nn_planar_build(r, 4, &err);
    ck_assert_ptr_nonnull(m);
    nn_planar_exclude_between(m, r, 0, 2);
    nn_planar_exclude_between(m, r, 1, 3); /* they do not touch */
    int n = 0;
    for (int e = 0; e < m->nedges; e++) {
        if (!m->excluded[e]) continue;
        n++;
        int u = m->half[2 * e].origin, v = m->half[2 * e + 1].origin;
        ck_assert(m->vy[u] == 1 && m->vy[v] == 1 && m->vx[u] == 1 && m->vx[v] == 2);
    }
    ck_assert_int_eq(n, 1);
    nn_planar_exclude_between(m, r, 2, 3);
    n = 0;
    for (int e = 0; e < m->nedges; e++) n += m->excluded[e];
    ck_assert_int_eq(n, 2);
    nn_planar_free(m);
}
END_TEST

/* ---- pipe tree ----------------------------------------------------------------------- */

/* The edge joining vertices a and b, or -1. */
static int edge_between(const nn_planar *m, int a, int b)
{
    int h0 = -1;
    for (int h = 0; h < 2 * m->nedges && h0 < 0; h++)
        if (m->half[h].origin == a) h0 = h;
    if (h0 < 0) return -1;
    int h = h0;
    do { /* around a: twin then next gives the next outgoing half-edge */
        if (head(m, h) == b) return m->half[h].edge;
        h = m->half[m->half[h].twin].next;
    } while (h != h0);
    return -1;
}

static int find_root(int *p, int x)
{
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
}

/* Path shape: ends, edges, exclusions; and the union of the paths is a forest. */
static void check_tree(const nn_planar *m, const nn_pipe_tree *t, int src, const int *dest, int nd)
{
    int *uf = malloc(sizeof *uf * (size_t)m->nverts);
    unsigned char *used = calloc((size_t)m->nedges, 1);
    for (int v = 0; v < m->nverts; v++) uf[v] = v;
    REQUIRE_EQ(t->npaths, nd);
    int s0 = m->half[2 * src].origin, s1 = m->half[2 * src + 1].origin;
    for (int i = 0; i < nd; i++) {
        const nn_pipe_path *p = &t->paths[i];
        int d0 = m->half[2 * dest[i]].origin, d1 = m->half[2 * dest[i] + 1].origin;
        if (p->n == 0) {
            REQUIRE(isinf(t->cost[d0]) && isinf(t->cost[d1]));
            continue;
        }
        REQUIRE(p->verts[0] == s0 || p->verts[0] == s1);
        REQUIRE(p->verts[p->n - 1] == d0 || p->verts[p->n - 1] == d1);
        for (int k = 0; k + 1 < p->n; k++) {
            int e = edge_between(m, p->verts[k], p->verts[k + 1]);
            if (e < 0) ck_abort_msg("path %d: vertices %d, %d are not joined", i, p->verts[k], p->verts[k + 1]);
            if (m->excluded[e]) ck_abort_msg("path %d uses excluded edge %d", i, e);
            if (used[e]) continue;
            used[e] = 1;
            int a = find_root(uf, p->verts[k]), b = find_root(uf, p->verts[k + 1]);
            if (a == b) ck_abort_msg("path %d closes a cycle at edge %d", i, e);
            uf[a] = b;
        }
    }
    free(uf);
    free(used);
}

static nn_pipe_tree *tree(const nn_planar *m, int src, const int *dest, int nd, double pen)
{
    nn_error err;
    nn_pipe_tree *t = nn_planar_pipe_tree(m, src, dest, nd, pen, &err);
    if (!t) ck_abort_msg("pipe tree failed: %s", err.msg);
    return t;
}

static void same_trees(const nn_pipe_tree *a, const nn_pipe_tree *b)
{
    REQUIRE_EQ(a->npaths, b->npaths);
    for (int i = 0; i < a->npaths; i++) {
        REQUIRE_EQ(a->paths[i].n, b->paths[i].n);
        for (int k = 0; k < a->paths[i].n; k++) REQUIRE_EQ(a->paths[i].verts[k], b->paths[i].verts[k]);
    }
}

/* Excludes the edges between some random pairs of neighbouring panels. */
static void random_exclusions(nn_planar *m, uint64_t *s)
{
    int k = rndi(s, 4) * m->nedges / 8;
    for (int j = 0; j < k; j++) {
        int h = 2 * rndi(s, m->nedges) + rndi(s, 2);
        int a = m->half[h].face, b = m->half[m->half[h].twin].face;
        if (a > 0 && b > 0) nn_planar_exclude_between(m, NULL, a - 1, b - 1);
    }
}

START_TEST(pipe_trees_on_random_tilings)
{
    static tiling t;
    for (int seed = 0; seed < NSEEDS; seed++) {
        random_tiling(&t, seed, 400);
        nn_planar *m = build(&t);
        uint64_t s = (uint64_t)seed * 7919 + 17;
        rnd(&s);
        random_exclusions(m, &s);
        int dest[12], nd = 1 + rndi(&s, 12), src = rndi(&s, m->nedges);
        for (int i = 0; i < nd; i++) dest[i] = rndi(&s, m->nedges);
        double pen = (double[]){0, 1, 5, 50}[seed % 4] * t.scale;
        nn_pipe_tree *a = tree(m, src, dest, nd, pen), *b = tree(m, src, dest, nd, pen);
        check_tree(m, a, src, dest, nd);
        same_trees(a, b);
        nn_pipe_tree_free(a);
        nn_pipe_tree_free(b);
        nn_planar_free(m);
    }
}
END_TEST

static double path_len(const nn_planar *m, const nn_pipe_path *p)
{
    double l = 0;
    for (int k = 0; k + 1 < p->n; k++)
        l += fabs(m->vx[p->verts[k + 1]] - m->vx[p->verts[k]]) + fabs(m->vy[p->verts[k + 1]] - m->vy[p->verts[k]]);
    return l;
}

/* Floyd–Warshall over the edges pipes may use. */
static double *all_pairs(const nn_planar *m)
{
    int n = m->nverts;
    double *d = malloc(sizeof *d * (size_t)n * (size_t)n);
    for (int i = 0; i < n * n; i++) d[i] = i % (n + 1) == 0 ? 0 : INFINITY;
    for (int e = 0; e < m->nedges; e++) {
        if (m->excluded[e]) continue;
        int u = m->half[2 * e].origin, v = m->half[2 * e + 1].origin;
        d[u * n + v] = d[v * n + u] = hlen(m, 2 * e);
    }
    for (int k = 0; k < n; k++)
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
                if (d[i * n + k] + d[k * n + j] < d[i * n + j]) d[i * n + j] = d[i * n + k] + d[k * n + j];
    return d;
}

START_TEST(without_penalty_paths_are_shortest)
{
    static tiling t;
    int checked = 0;
    for (int seed = 0; seed < NSEEDS; seed++) {
        random_tiling(&t, seed, 20);
        nn_planar *m = build(&t);
        if (m->nverts > 60) {
            nn_planar_free(m);
            continue;
        }
        uint64_t s = (uint64_t)seed * 104729 + 3;
        rnd(&s);
        random_exclusions(m, &s);
        int dest[8], nd = 1 + rndi(&s, 8), src = rndi(&s, m->nedges), n = m->nverts;
        for (int i = 0; i < nd; i++) dest[i] = rndi(&s, m->nedges);
        nn_pipe_tree *tr = tree(m, src, dest, nd, 0);
        double *d = all_pairs(m);
        int s0 = m->half[2 * src].origin, s1 = m->half[2 * src + 1].origin;
        for (int i = 0; i < nd; i++) {
            int d0 = m->half[2 * dest[i]].origin, d1 = m->half[2 * dest[i] + 1].origin;
            double best = fmin(fmin(d[s0 * n + d0], d[s1 * n + d0]), fmin(d[s0 * n + d1], d[s1 * n + d1]));
            if (isinf(best)) {
                REQUIRE_EQ(tr->paths[i].n, 0);
                continue;
            }
            REQUIRE(tr->paths[i].n > 0);
            double l = path_len(m, &tr->paths[i]);
            if (fabs(l - best) > 1e-9 * (1 + best)) ck_abort_msg("seed %d path %d: %g, shortest %g", seed, i, l, best);
            checked++;
        }
        free(d);
        nn_pipe_tree_free(tr);
        nn_planar_free(m);
    }
    ck_assert_int_gt(checked, 500);
}
END_TEST

static int same_dir(const nn_planar *m, int a, int b, int c, int d)
{
    return copysign(1, m->vx[b] - m->vx[a]) == copysign(1, m->vx[d] - m->vx[c]) && (m->vx[b] == m->vx[a]) == (m->vx[d] == m->vx[c]) &&
           copysign(1, m->vy[b] - m->vy[a]) == copysign(1, m->vy[d] - m->vy[c]) && (m->vy[b] == m->vy[a]) == (m->vy[d] == m->vy[c]);
}

/* The bends the cost counts: turns along the path, and leaving the source
 * edge other than straight on (the pipe comes out of it). */
static int bends(const nn_planar *m, const nn_pipe_path *p, int src)
{
    if (p->n < 2) return 0;
    int s0 = m->half[2 * src].origin, s1 = m->half[2 * src + 1].origin, other = p->verts[0] == s0 ? s1 : s0;
    int b = !same_dir(m, other, p->verts[0], p->verts[0], p->verts[1]);
    for (int k = 1; k + 1 < p->n; k++) b += !same_dir(m, p->verts[k - 1], p->verts[k], p->verts[k], p->verts[k + 1]);
    return b;
}

/* A 6 x 6 grid of squares, and a few random tilings. */
static void fixed_layout(tiling *t, int which)
{
    if (which > 0) {
        random_tiling(t, 40 + which, 300);
        return;
    }
    t->n = 0;
    t->scale = 1;
    t->off = 0;
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++) emit(t, i, j, i + 1, j + 1);
}

START_TEST(a_larger_penalty_never_adds_bends)
{
    static tiling t;
    static const double pens[] = {0, 1, 5, 50};
    for (int layout = 0; layout < 6; layout++) {
        fixed_layout(&t, layout);
        nn_planar *m = build(&t);
        for (int src = 0; src < m->nedges; src += 1 + m->nedges / 20)
            for (int dst = 0; dst < m->nedges; dst += 1 + m->nedges / 25) {
                int prev = INT32_MAX;
                for (int k = 0; k < 4; k++) {
                    /* one destination per tree: the path is exactly the cheapest */
                    nn_pipe_tree *tr = tree(m, src, &dst, 1, pens[k] * t.scale);
                    int b = bends(m, &tr->paths[0], src);
                    if (b > prev) ck_abort_msg("layout %d %d->%d: penalty %g gives %d bends, less gave %d", layout, src, dst, pens[k], b, prev);
                    prev = b;
                    nn_pipe_tree_free(tr);
                }
            }
        nn_planar_free(m);
    }
}
END_TEST

START_TEST(the_penalty_straightens_pipes)
{
    /* Corner to corner across the 6 x 6 grid: a large penalty leaves one bend,
     * or none past the source edge's own direction. */
    static tiling t;
    fixed_layout(&t, 0);
    nn_planar *m = build(&t);
    int src = -1, dst = -1;
    for (int e = 0; e < m->nedges; e++) {
        int u = m->half[2 * e].origin, v = m->half[2 * e + 1].origin;
        if (m->vx[u] == 0 && m->vy[u] == 0 && m->vx[v] == 1) src = e;               /* bottom-left, along x */
        if (m->vx[u] == 6 && m->vy[u] == 5 && m->vy[v] == 6) dst = e;               /* top-right, along y */
    }
    ck_assert(src >= 0 && dst >= 0);
    nn_pipe_tree *tr = tree(m, src, &dst, 1, 50);
    ck_assert_int_eq(bends(m, &tr->paths[0], src), 1);
    ck_assert_double_eq_tol(path_len(m, &tr->paths[0]), 10, 1e-12);
    nn_pipe_tree_free(tr);
    nn_planar_free(m);
}
END_TEST

START_TEST(nearby_destinations_share_a_trunk)
{
    static tiling t;
    fixed_layout(&t, 0);
    nn_planar *m = build(&t);
    int dest[2] = {-1, -1}, src = -1;
    for (int e = 0; e < m->nedges; e++) {
        int u = m->half[2 * e].origin, v = m->half[2 * e + 1].origin;
        if (m->vx[u] == 0 && m->vy[u] == 0 && m->vy[v] == 0) src = e;
        if (m->vx[u] == 5 && m->vy[u] == 6 && m->vy[v] == 6) dest[0] = e;
        if (m->vx[u] == 6 && m->vy[u] == 5 && m->vy[v] == 6) dest[1] = e;
    }
    nn_pipe_tree *tr = tree(m, src, dest, 2, 0.5);
    check_tree(m, tr, src, dest, 2);
    int shared = 0;
    while (shared < tr->paths[0].n && shared < tr->paths[1].n && tr->paths[0].verts[shared] == tr->paths[1].verts[shared]) shared++;
    ck_assert_int_ge(shared, 5);
    nn_pipe_tree_free(tr);
    nn_planar_free(m);
}
END_TEST

START_TEST(bad_tree_arguments_are_refused)
{
    static const nn_rect r[] = {{0, 0, 1, 1}, {1, 0, 2, 1}};
    nn_error err = {{0}};
    nn_planar *m = nn_planar_build(r, 2, &err);
    int d = 0, bad = 99;
    ck_assert_ptr_null(nn_planar_pipe_tree(m, -1, &d, 1, 0, &err));
    ck_assert_ptr_null(nn_planar_pipe_tree(m, 0, &bad, 1, 0, &err));
    ck_assert_ptr_null(nn_planar_pipe_tree(m, 0, &d, 1, -1, &err));
    ck_assert_ptr_null(nn_planar_pipe_tree(m, 0, &d, 1, NAN, &err));
    ck_assert(err.msg[0] != 0);
    nn_pipe_tree *t = nn_planar_pipe_tree(m, 0, NULL, 0, 0, &err);
    ck_assert_ptr_nonnull(t);
    ck_assert_int_eq(t->npaths, 0);
    nn_pipe_tree_free(t);
    nn_planar_free(m);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("planar");
    TCase *tc = tcase_create("planar");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, dcel_invariants_on_random_tilings);
    tcase_add_test(tc, a_cross_and_a_t_junction);
    tcase_add_test(tc, nearly_equal_coordinates_snap);
    tcase_add_test(tc, bad_layouts_are_refused);
    tcase_add_test(tc, exclude_between_marks_the_shared_segment);
    tcase_add_test(tc, pipe_trees_on_random_tilings);
    tcase_add_test(tc, without_penalty_paths_are_shortest);
    tcase_add_test(tc, a_larger_penalty_never_adds_bends);
    tcase_add_test(tc, the_penalty_straightens_pipes);
    tcase_add_test(tc, nearby_destinations_share_a_trunk);
    tcase_add_test(tc, bad_tree_arguments_are_refused);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
