/* Check suite for nn_tube: pipes along polylines with mitred joints, and
 * collars. Positions are stored as floats, so geometric checks use a float
 * tolerance (coordinates here stay below ~20: float error ~ 2e-6). */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_tube.h"

#include "hand_node.h"

#define R 0.5
#define H 0.75
#define SEGS 8
#define TOL 1e-5
#define PI 3.14159265358979323846

/* ---- fixtures ------------------------------------------------------------ */

typedef struct path {
    const char *name;
    double pts[16];
    int npts;
    int rings; /* expected */
} path;

/* 160 degrees: the sharpest turn here, below the 170 degree limit. */
#define C160 (-0.93969262078590838)
#define S160 0.34202014332566873

static const path paths[] = {
    {"straight", {0, 0, 4, 0}, 2, 2},
    {"collinear", {0, 0, 1.5, 0, 4, 0}, 3, 2},
    {"duplicates", {0, 0, 0, 0, 4, 0, 4, 0, 4, 3}, 5, 3},
    {"L", {0, 0, 4, 0, 4, 3}, 3, 3},
    {"U", {0, 0, 4, 0, 4, 3, 0, 3}, 4, 4},
    {"Z", {0, 0, 3, 0, 3, 0.25, 6, 0.25}, 4, 4},
    {"oblique", {1, 1, 4, 2, 5, 5, 2, 7}, 4, 4},
    {"hairpin160", {0, 0, 10, 0, 10 + 10 * C160, 10 * S160}, 3, 3},
};
#define NPATHS ((int)(sizeof paths / sizeof paths[0]))

/* 0: identity; 1: rotated, off the origin; 2..4: that, mirrored across x, y, z. */
static nn_xform transform_variant(int t)
{
    nn_node a = make_node(nn_v3(0, 0, 0), nn_v3(1, 0, 0), nn_v3(0, 1, 0));
    nn_vec3 u = nn_v3_norm(nn_v3(1, 2, 3));
    nn_node r = make_node(nn_v3(3.5, -2.25, 7), u, nn_v3_norm(nn_v3_cross(nn_v3(-2, 0.5, 1), u)));
    if (t == 0) return nn_xform_node(&a, -1);
    if (t == 1) return nn_xform_node(&r, -1);
    return nn_xform_node(&r, t - 2);
}

static nn_mesh *new_mesh(nn_xform xf, int *mat)
{
    nn_mesh *m = nn_mesh_new("pipes");
    ck_assert_ptr_nonnull(m);
    nn_mesh_set_xform(m, xf);
    *mat = nn_mesh_material(m, "pipe");
    ck_assert_int_eq(*mat, 0);
    return m;
}

static nn_mesh *build_path(const path *p, nn_xform xf)
{
    int mat;
    nn_mesh *m = new_mesh(xf, &mat);
    nn_error err = {{0}};
    int rc = nn_mesh_tube(m, p->pts, p->npts, H, R, SEGS, mat, &err);
    if (rc != 0) ck_abort_msg("%s: tube failed: %s", p->name, err.msg);
    return m;
}

/* ---- geometry ------------------------------------------------------------ */

static nn_vec3 vert(const nn_mesh *m, size_t i)
{
    const float *p = m->pos + 3 * i;
    return nn_v3(p[0], p[1], p[2]);
}

static nn_vec3 to_local(nn_xform xf, nn_vec3 p)
{
    nn_vec3 d = nn_v3_sub(p, xf.o);
    return nn_v3(nn_v3_dot(d, xf.u), nn_v3_dot(d, xf.v), nn_v3_dot(d, xf.n));
}

static nn_vec3 local_vert(const nn_mesh *m, nn_xform xf, size_t i) { return to_local(xf, vert(m, i)); }

/* Newell's normal, read in the local basis: no sign change under a mirror,
 * since the re-wound face's normal and the basis are both reflected. */
static nn_vec3 local_normal(const nn_mesh *m, nn_xform xf, const nn_face *f)
{
    nn_vec3 n = nn_v3(0, 0, 0);
    for (int k = 0; k < f->count; k++) {
        nn_vec3 a = vert(m, m->index[f->first + k]);
        nn_vec3 b = vert(m, m->index[f->first + (k + 1) % f->count]);
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return nn_v3(nn_v3_dot(n, xf.u), nn_v3_dot(n, xf.v), nn_v3_dot(n, xf.n));
}

static nn_vec3 local_centroid(const nn_mesh *m, nn_xform xf, const nn_face *f)
{
    nn_vec3 c = nn_v3(0, 0, 0);
    for (int k = 0; k < f->count; k++) c = nn_v3_add(c, local_vert(m, xf, m->index[f->first + k]));
    return nn_v3_scale(c, 1.0 / f->count);
}

static nn_vec3 path_point(const double *pts, int i, double h)
{
    return nn_v3(pts[2 * i], pts[2 * i + 1], h);
}

static nn_vec3 nearest_on_segment(nn_vec3 a, nn_vec3 b, nn_vec3 q)
{
    nn_vec3 d = nn_v3_sub(b, a);
    double x = nn_v3_dot(nn_v3_sub(q, a), d) / nn_v3_dot(d, d);
    x = fmin(1, fmax(0, x));
    return nn_v3_add(a, nn_v3_scale(d, x));
}

/* The nearest point to q on the axis polyline at height h, its two ends drawn
 * in by `trim`: a cap's centroid lies in the plane through the axis' end, so
 * against the untrimmed end its offset would be perpendicular to its normal. */
static nn_vec3 nearest_on_axis(const double *pts, int npts, double h, double trim, nn_vec3 q)
{
    nn_vec3 best = nn_v3(0, 0, 0);
    double bd = INFINITY;
    for (int i = 0; i + 1 < npts; i++) {
        nn_vec3 a = path_point(pts, i, h), b = path_point(pts, i + 1, h);
        double len = nn_v3_len(nn_v3_sub(b, a));
        if (len == 0) continue;
        nn_vec3 d = nn_v3_scale(nn_v3_sub(b, a), 1 / len);
        if (i == 0) a = nn_v3_add(a, nn_v3_scale(d, trim));
        if (i + 2 == npts) b = nn_v3_sub(b, nn_v3_scale(d, trim));
        nn_vec3 c = nearest_on_segment(a, b, q);
        double dist = nn_v3_len(nn_v3_sub(q, c));
        if (dist < bd) bd = dist, best = c;
    }
    return best;
}

static double axis_distance(const double *pts, int npts, double h, nn_vec3 q)
{
    return nn_v3_len(nn_v3_sub(q, nearest_on_axis(pts, npts, h, 0, q)));
}

/* The path without its repeated points: the axis the tube follows (the
 * fixtures with joints have no collinear points). */
static void distinct_points(const path *p, double *q, int *nq)
{
    *nq = 0;
    for (int i = 0; i < p->npts; i++) {
        if (*nq > 0 && q[2 * *nq - 2] == p->pts[2 * i] && q[2 * *nq - 1] == p->pts[2 * i + 1]) continue;
        q[2 * *nq] = p->pts[2 * i], q[2 * *nq + 1] = p->pts[2 * i + 1];
        (*nq)++;
    }
}

/* ---- shared checks ------------------------------------------------------- */

static void check_outward(const nn_mesh *m, nn_xform xf, const double *pts, int npts, double h,
                          double r, const char *what)
{
    for (size_t i = 0; i < m->nfaces; i++) {
        const nn_face *f = &m->faces[i];
        nn_vec3 c = local_centroid(m, xf, f);
        nn_vec3 out = nn_v3_sub(c, nearest_on_axis(pts, npts, h, 0.5 * r, c));
        double d = nn_v3_dot(local_normal(m, xf, f), out);
        if (!(d > 1e-6)) ck_abort_msg("%s: face %zu faces inward (dot %g)", what, i, d);
    }
}

/* Closed and consistently wound: every directed edge is used once and its
 * reverse once; and all vertices in one piece. */
static void check_closed(const nn_mesh *m, const char *what)
{
    size_t nv = m->nverts;
    int *dir = calloc(nv * nv, sizeof *dir);
    int *comp = malloc(nv * sizeof *comp);
    ck_assert_ptr_nonnull(dir);
    ck_assert_ptr_nonnull(comp);
    for (size_t i = 0; i < nv; i++) comp[i] = (int)i;
    for (size_t i = 0; i < m->nfaces; i++) {
        const nn_face *f = &m->faces[i];
        for (int k = 0; k < f->count; k++) {
            uint32_t a = m->index[f->first + k], b = m->index[f->first + (k + 1) % f->count];
            dir[a * nv + b]++;
            int ca = comp[a], cb = comp[b];
            for (size_t j = 0; j < nv; j++)
                if (comp[j] == cb) comp[j] = ca;
        }
    }
    for (size_t a = 0; a < nv; a++) {
        if (comp[a] != comp[0]) ck_abort_msg("%s: vertex %zu not connected", what, a);
        for (size_t b = 0; b < nv; b++)
            if (a != b && dir[a * nv + b] != dir[b * nv + a])
                ck_abort_msg("%s: edge %zu-%zu used %d times, reverse %d", what, a, b,
                             dir[a * nv + b], dir[b * nv + a]);
    }
    for (size_t e = 0; e < nv * nv; e++)
        if (dir[e] > 1) ck_abort_msg("%s: edge %zu-%zu wound the same way twice", what, e / nv, e % nv);
    free(dir);
    free(comp);
}

/* ---- tube: counts -------------------------------------------------------- */

START_TEST(tube_counts)
{
    const path *p = &paths[_i];
    nn_mesh *m = build_path(p, transform_variant(0));
    size_t rings = (size_t)p->rings, n = SEGS;
    ck_assert_uint_eq(m->nverts, rings * n + 2);
    ck_assert_uint_eq(m->nfaces, (rings - 1) * n + 2 * n);
    size_t quads = 0;
    for (size_t i = 0; i < m->nfaces; i++) quads += m->faces[i].count == 4;
    ck_assert_uint_eq(quads, (rings - 1) * n);
    nn_mesh_free(m);
}
END_TEST

/* After other geometry the indices must start at the mesh's count. */
START_TEST(tube_appends)
{
    int mat;
    nn_mesh *m = new_mesh(transform_variant(0), &mat);
    nn_error err = {{0}};
    nn_rect r = {0, 0, 1, 1};
    ck_assert_int_eq(nn_mesh_cuboid(m, r, 0, 1, mat, &err), 0);
    size_t v0 = m->nverts, f0 = m->nfaces;
    ck_assert_int_eq(nn_mesh_tube(m, paths[3].pts, 3, H, R, SEGS, mat, &err), 0);
    ck_assert_uint_eq(m->nverts - v0, 3 * SEGS + 2);
    ck_assert_uint_eq(m->nfaces - f0, 4 * SEGS);
    for (size_t i = m->faces[f0].first; i < m->nindex; i++)
        if (m->index[i] < v0) ck_abort_msg("tube face uses vertex %u of the cuboid", m->index[i]);
    nn_mesh_free(m);
}
END_TEST

/* ---- tube: winding ------------------------------------------------------- */

/* Every path under every transform, mirrors included: _i = path * 5 + transform. */
START_TEST(tube_faces_outward)
{
    const path *p = &paths[_i / 5];
    nn_xform xf = transform_variant(_i % 5);
    nn_mesh *m = build_path(p, xf);
    char what[64];
    snprintf(what, sizeof what, "%s, transform %d", p->name, _i % 5);
    double q[16];
    int nq;
    distinct_points(p, q, &nq);
    check_outward(m, xf, q, nq, H, R, what);
    check_closed(m, what);
    nn_mesh_free(m);
}
END_TEST

/* ---- tube: radius and mitres --------------------------------------------- */

START_TEST(tube_keeps_radius)
{
    const path *p = &paths[_i];
    nn_xform xf = transform_variant(0);
    nn_mesh *m = build_path(p, xf);
    size_t ring_verts = (size_t)p->rings * SEGS;
    for (size_t i = 0; i < ring_verts; i++) {
        double d = axis_distance(p->pts, p->npts, H, local_vert(m, xf, i));
        if (d < R - TOL)
            ck_abort_msg("%s: vertex %zu is %.9g from the axis, radius %g", p->name, i, d, R);
        /* The end rings sit on straight parts: exactly on the radius. */
        int end_ring = i < SEGS || i >= ring_verts - SEGS;
        if (end_ring && fabs(d - R) > TOL)
            ck_abort_msg("%s: end vertex %zu is %.9g from the axis, radius %g", p->name, i, d, R);
    }
    nn_mesh_free(m);
}
END_TEST

static nn_vec3 unit_dir(const double *q, int i)
{
    return nn_v3_norm(nn_v3(q[2 * i + 2] - q[2 * i], q[2 * i + 3] - q[2 * i + 1], 0));
}

/* Joint rings lie in the bisecting plane, and reach 1 / cos(turn / 2) radii
 * across it (vertex 0 of a ring is horizontal, straight across). */
START_TEST(tube_mitres_bisect)
{
    const path *p = &paths[_i];
    if (p->rings < 3) return;
    double q[16];
    int nq;
    distinct_points(p, q, &nq);
    ck_assert_int_eq(nq, p->rings);
    nn_xform xf = transform_variant(0);
    nn_mesh *m = build_path(p, xf);
    for (int j = 1; j + 1 < nq; j++) {
        nn_vec3 a = unit_dir(q, j - 1), b = unit_dir(q, j), c = path_point(q, j, H);
        nn_vec3 bis = nn_v3_norm(nn_v3_add(a, b));
        double half = 0.5 * acos(fmax(-1, fmin(1, nn_v3_dot(a, b))));
        for (size_t k = 0; k < SEGS; k++) {
            nn_vec3 v = nn_v3_sub(local_vert(m, xf, (size_t)j * SEGS + k), c);
            double off = nn_v3_dot(v, bis);
            if (fabs(off) > TOL)
                ck_abort_msg("%s: joint %d vertex %zu is %g off the bisecting plane", p->name, j, k, off);
        }
        nn_vec3 v0 = nn_v3_sub(local_vert(m, xf, (size_t)j * SEGS), c);
        double want = R / cos(half);
        if (fabs(nn_v3_len(v0) - want) > TOL)
            ck_abort_msg("%s: joint %d reaches %.9g across, want %.9g", p->name, j, nn_v3_len(v0), want);
    }
    nn_mesh_free(m);
}
END_TEST

/* ---- collars ------------------------------------------------------------- */

#define CS 2.0
#define CT -1.0
#define CLEN 0.4
#define CR 0.6

static nn_mesh *build_collar(nn_xform xf, double ds, double dt)
{
    int mat;
    nn_mesh *m = new_mesh(xf, &mat);
    nn_error err = {{0}};
    int rc = nn_mesh_collar(m, CS, CT, ds, dt, H, CR, CLEN, SEGS, mat, &err);
    if (rc != 0) ck_abort_msg("collar failed: %s", err.msg);
    return m;
}

START_TEST(collar_shape)
{
    nn_xform xf = transform_variant(_i);
    nn_mesh *m = build_collar(xf, 3, 4); /* normalised to (0.6, 0.8) */
    ck_assert_uint_eq(m->nverts, 2 * SEGS + 2);
    ck_assert_uint_eq(m->nfaces, 3 * SEGS);
    double ends[4] = {CS - 0.3 * CLEN, CT - 0.4 * CLEN, CS + 0.3 * CLEN, CT + 0.4 * CLEN};
    check_outward(m, xf, ends, 2, H, CR, "collar");
    check_closed(m, "collar");
    nn_vec3 d = nn_v3(0.6, 0.8, 0), c = nn_v3(CS, CT, H);
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < m->nverts; i++) {
        nn_vec3 v = nn_v3_sub(local_vert(m, xf, i), c);
        double x = nn_v3_dot(v, d);
        lo = fmin(lo, x), hi = fmax(hi, x);
        double radial = nn_v3_len(nn_v3_sub(v, nn_v3_scale(d, x)));
        double want = i < 2 * SEGS ? CR : 0; /* the two cap centres are on the axis */
        if (fabs(radial - want) > TOL)
            ck_abort_msg("collar: vertex %zu at radius %.9g, want %g", i, radial, want);
    }
    if (fabs(lo + 0.5 * CLEN) > TOL || fabs(hi - 0.5 * CLEN) > TOL)
        ck_abort_msg("collar: spans %g..%g along its axis, want +-%g", lo, hi, 0.5 * CLEN);
    nn_mesh_free(m);
}
END_TEST

/* ---- bad input ----------------------------------------------------------- */

typedef struct bad_tube {
    const char *name;
    double pts[8];
    int npts;
    double h, r;
    int segs, mat;
    const char *says; /* in the message, when set */
} bad_tube;

static const bad_tube bad_tubes[] = {
    {"one point", {1, 1}, 1, H, R, SEGS, 0, "at least 2"},
    {"no points", {0}, 0, H, R, SEGS, 0, "at least 2"},
    {"two equal points", {1, 1, 1, 1}, 2, H, R, SEGS, 0, "distinct"},
    {"NaN point", {0, 0, NAN, 1}, 2, H, R, SEGS, 0, "non-finite"},
    {"infinite point", {0, 0, 1, INFINITY}, 2, H, R, SEGS, 0, "non-finite"},
    {"NaN height", {0, 0, 4, 0}, 2, NAN, R, SEGS, 0, "height"},
    {"zero radius", {0, 0, 4, 0}, 2, H, 0, SEGS, 0, "radius"},
    {"negative radius", {0, 0, 4, 0}, 2, H, -1, SEGS, 0, "radius"},
    {"NaN radius", {0, 0, 4, 0}, 2, H, NAN, SEGS, 0, "radius"},
    {"2 segments", {0, 0, 4, 0}, 2, H, R, 2, 0, "segments"},
    {"100 segments", {0, 0, 4, 0}, 2, H, R, 100, 0, "segments"},
    /* 175 degrees: back along (cos 175, sin 175); legs long enough for the
     * mitre (22.9 radii), so that only the limit on the turn rejects it. */
    {"175 degree hairpin", {0, 0, 100, 0, 100 - 99.619469809174553, 8.7155742747658174}, 3, H, R,
     SEGS, 0, "turn"},
    {"reversal", {0, 0, 10, 0, 5, 0}, 3, H, R, SEGS, 0, "turn"},
    {"U too narrow", {0, 0, 4, 0, 4, 0.9, 0, 0.9}, 4, H, R, SEGS, 0, "mitres"},
    {"bad material", {0, 0, 4, 0}, 2, H, R, SEGS, 7, "material"},
    /* Fails at the second ring, after the first was added: the rollback. */
    {"beyond float range", {0, 0, 1e39, 0}, 2, H, R, SEGS, 0, "float range"},
};
#define NBAD_TUBES ((int)(sizeof bad_tubes / sizeof bad_tubes[0]))

/* A mesh with a cuboid in it, to see that a failure leaves it as it was. */
static nn_mesh *nonempty_mesh(size_t counts[3])
{
    int mat;
    nn_mesh *m = new_mesh(transform_variant(0), &mat);
    nn_rect r = {0, 0, 1, 1};
    ck_assert_int_eq(nn_mesh_cuboid(m, r, 0, 1, mat, NULL), 0);
    counts[0] = m->nverts, counts[1] = m->nindex, counts[2] = m->nfaces;
    return m;
}

static void check_unchanged(const nn_mesh *m, const size_t counts[3], int rc, const nn_error *err,
                            const char *prefix, const char *what)
{
    if (rc != -1) ck_abort_msg("%s: returned %d, want -1", what, rc);
    if (strncmp(err->msg, prefix, strlen(prefix)) != 0)
        ck_abort_msg("%s: message '%s' does not start with '%s'", what, err->msg, prefix);
    if (m->nverts != counts[0] || m->nindex != counts[1] || m->nfaces != counts[2])
        ck_abort_msg("%s: mesh changed (%zu vertices, %zu faces)", what, m->nverts, m->nfaces);
}

START_TEST(bad_tube_input)
{
    const bad_tube *c = &bad_tubes[_i];
    size_t counts[3];
    nn_mesh *m = nonempty_mesh(counts);
    nn_error err = {{0}};
    int rc = nn_mesh_tube(m, c->npts ? c->pts : NULL, c->npts, c->h, c->r, c->segs, c->mat, &err);
    check_unchanged(m, counts, rc, &err, "tube: ", c->name);
    if (c->says && !strstr(err.msg, c->says))
        ck_abort_msg("%s: message '%s' does not say '%s'", c->name, err.msg, c->says);
    nn_mesh_free(m);
}
END_TEST

typedef struct bad_collar {
    const char *name;
    double s, t, ds, dt, h, r, len;
    int segs;
} bad_collar;

static const bad_collar bad_collars[] = {
    {"NaN centre", NAN, 0, 1, 0, H, CR, CLEN, SEGS},
    {"zero direction", 0, 0, 0, 0, H, CR, CLEN, SEGS},
    {"NaN direction", 0, 0, NAN, 1, H, CR, CLEN, SEGS},
    {"zero radius", 0, 0, 1, 0, H, 0, CLEN, SEGS},
    {"zero length", 0, 0, 1, 0, H, CR, 0, SEGS},
    {"negative length", 0, 0, 1, 0, H, CR, -1, SEGS},
    {"infinite height", 0, 0, 1, 0, INFINITY, CR, CLEN, SEGS},
    {"2 segments", 0, 0, 1, 0, H, CR, CLEN, 2},
    {"100 segments", 0, 0, 1, 0, H, CR, CLEN, 100},
    {"beyond float range", 1e39, 0, 1, 0, H, CR, CLEN, SEGS},
};
#define NBAD_COLLARS ((int)(sizeof bad_collars / sizeof bad_collars[0]))

START_TEST(bad_collar_input)
{
    const bad_collar *c = &bad_collars[_i];
    size_t counts[3];
    nn_mesh *m = nonempty_mesh(counts);
    nn_error err = {{0}};
    int rc = nn_mesh_collar(m, c->s, c->t, c->ds, c->dt, c->h, c->r, c->len, c->segs, 0, &err);
    check_unchanged(m, counts, rc, &err, "collar: ", c->name);
    nn_mesh_free(m);
}
END_TEST

/* 64 segments is allowed; the limits are inclusive. */
START_TEST(segment_limits)
{
    int mat;
    nn_mesh *m = new_mesh(transform_variant(0), &mat);
    nn_error err = {{0}};
    ck_assert_int_eq(nn_mesh_tube(m, paths[0].pts, 2, H, R, NN_TUBE_SEGMENTS_MAX, mat, &err), 0);
    ck_assert_int_eq(nn_mesh_tube(m, paths[0].pts, 2, H, R, NN_TUBE_SEGMENTS_MIN, mat, &err), 0);
    ck_assert_uint_eq(m->nverts, 64 + 64 + 2 + 3 + 3 + 2);
    nn_mesh_free(m);
}
END_TEST

static Suite *tube_suite(void)
{
    Suite *s = suite_create("tube");
    TCase *tc = tcase_create("tube");
    tcase_add_loop_test(tc, tube_counts, 0, NPATHS);
    tcase_add_test(tc, tube_appends);
    tcase_add_loop_test(tc, tube_faces_outward, 0, NPATHS * 5);
    tcase_add_loop_test(tc, tube_keeps_radius, 0, NPATHS);
    tcase_add_loop_test(tc, tube_mitres_bisect, 0, NPATHS);
    tcase_add_test(tc, segment_limits);
    suite_add_tcase(s, tc);
    tc = tcase_create("collar");
    tcase_add_loop_test(tc, collar_shape, 0, 5);
    suite_add_tcase(s, tc);
    tc = tcase_create("bad input");
    tcase_add_loop_test(tc, bad_tube_input, 0, NBAD_TUBES);
    tcase_add_loop_test(tc, bad_collar_input, 0, NBAD_COLLARS);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(tube_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
