/* nn_hull_clean: the weld joins what exporters split (and nothing farther
 * apart than its tolerance), faces with no area go, every closed part ends
 * up facing out whatever order and winding its faces came in, open parts
 * keep the winding most of their area had, and non-manifold edges are
 * tolerated. */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hull_meshes.h"
#include "nn_hull_clean.h"
#include "require.h"

static void box_at(nn_hull_mesh *m, double x0, double y0, double z0, double x1, double y1, double z1, int n)
{
    double lo[3] = {x0, y0, z0}, hi[3] = {x1, y1, z1};
    hm_box(m, lo, hi, n);
}

START_TEST(scrambled_boxes_come_out_welded_and_outward)
{
    hm_rng = 11;
    for (int round = 0; round < 60; round++) {
        int n = 1 + round % 6;
        double flip = (round % 5) / 4.0;
        nn_hull_mesh m = {.path = "box"};
        double sx = 1 + hm_unit() * 50, sy = 1 + hm_unit() * 50, sz = 1 + hm_unit() * 50, ox = hm_unit() * 100 - 50;
        box_at(&m, ox, -sy, 3, ox + sx, 0, 3 + sz, n);
        hm_scramble(&m, flip);
        nn_hull_topo t;
        nn_error err = {{0}};
        REQUIRE(nn_hull_clean(&m, &t, &err) == 0);
        REQUIRE_EQ(m.nverts, 6 * n * n + 2); /* Euler: a box's surface grid */
        REQUIRE_EQ(m.ntris, 12 * n * n);
        REQUIRE_EQ(t.ncomp, 1);
        REQUIRE(t.closed[0]);
        for (int i = 0; i < 3 * m.ntris; i++) REQUIRE(t.adj[i] >= 0);
        REQUIRE_MSG(fabs(hm_volume(&m) - sx * sy * sz) < 1e-9 * sx * sy * sz, "round %d: volume %g", round, hm_volume(&m));
        nn_hull_topo_free(&t);
        nn_hull_mesh_free(&m);
    }
}
END_TEST

START_TEST(spheres_and_cylinders_face_out)
{
    hm_rng = 5;
    for (int round = 0; round < 20; round++) {
        nn_hull_mesh m = {.path = "round"};
        if (round % 2) hm_sphere(&m, 3 + round, 6 + round, 4 + round / 2);
        else hm_cylinder(&m, 2 + round, 10, 5 + round);
        double v = fabs(hm_volume(&m));
        hm_scramble(&m, 0.5);
        nn_hull_topo t;
        nn_error err = {{0}};
        REQUIRE(nn_hull_clean(&m, &t, &err) == 0);
        REQUIRE_EQ(t.ncomp, 1);
        REQUIRE(t.closed[0]);
        REQUIRE(fabs(hm_volume(&m) - v) < 1e-9 * v);
        nn_hull_topo_free(&t);
        nn_hull_mesh_free(&m);
    }
}
END_TEST

START_TEST(parts_are_components)
{
    nn_hull_mesh m = {.path = "parts"};
    box_at(&m, 0, 0, 0, 4, 4, 4, 2);
    box_at(&m, 2, 2, 2, 8, 5, 6, 1); /* overlapping, not joined: its own part */
    box_at(&m, 20, 0, 0, 21, 1, 1, 3);
    hm_scramble(&m, 0.3);
    nn_hull_topo t;
    nn_error err = {{0}};
    ck_assert_int_eq(nn_hull_clean(&m, &t, &err), 0);
    ck_assert_int_eq(t.ncomp, 3);
    for (int c = 0; c < 3; c++) ck_assert(t.closed[c]);
    ck_assert_double_eq_tol(hm_volume(&m), 64 + 72 + 1, 1e-9);
    nn_hull_topo_free(&t);
    nn_hull_mesh_free(&m);
}
END_TEST

/* An open box (no top) keeps the winding most of its area had. */
START_TEST(open_parts_keep_their_winding)
{
    for (int inward = 0; inward < 2; inward++) {
        nn_hull_mesh m = {.path = "open"};
        box_at(&m, 0, 0, 0, 10, 10, 10, 3);
        /* Drop the top face (its triangles have every corner at z = 10). */
        int nt = 0;
        for (int i = 0; i < m.ntris; i++) {
            int top = 1;
            for (int k = 0; k < 3; k++) top &= m.pos[3 * m.tri[3 * i + k] + 2] == 10;
            if (!top) memmove(m.tri + 3 * nt++, m.tri + 3 * i, 3 * sizeof(int));
        }
        m.ntris = nt;
        hm_rng = 3;
        hm_scramble(&m, inward ? 0.8 : 0.2);
        nn_hull_topo t;
        nn_error err = {{0}};
        ck_assert_int_eq(nn_hull_clean(&m, &t, &err), 0);
        ck_assert_int_eq(t.ncomp, 1);
        ck_assert(!t.closed[0]);
        for (int i = 0; i < m.ntris; i++) {
            const double *a = m.pos + 3 * m.tri[3 * i], *b = m.pos + 3 * m.tri[3 * i + 1], *c = m.pos + 3 * m.tri[3 * i + 2];
            double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
            double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
            double out = 0;
            for (int k = 0; k < 3; k++) out += n[k] * ((a[k] + b[k] + c[k]) / 3 - 5);
            REQUIRE_MSG(inward ? out < 0 : out > 0, "triangle %d faces %s", i, out > 0 ? "out" : "in");
        }
        nn_hull_topo_free(&t);
        nn_hull_mesh_free(&m);
    }
}
END_TEST

START_TEST(weld_tolerance_scales_with_the_mesh)
{
    for (int big = 0; big < 2; big++) {
        double s = big ? 1e4 : 1e-2;
        nn_hull_mesh m = {.path = "w"};
        box_at(&m, 0, 0, 0, s, s, s, 2);
        /* Jitter far below the tolerance (1e-6 of the diagonal). */
        hm_rng = 17;
        for (int i = 0; i < 3 * m.nverts; i++) m.pos[i] += (hm_unit() - 0.5) * s * 1e-9;
        nn_hull_topo t;
        nn_error err = {{0}};
        ck_assert_int_eq(nn_hull_clean(&m, &t, &err), 0);
        ck_assert_int_eq(m.nverts, 6 * 4 + 2);
        ck_assert(t.closed[0]);
        nn_hull_topo_free(&t);
        nn_hull_mesh_free(&m);
    }
    /* Two triangles a thousandth of the size apart stay apart. */
    nn_hull_mesh m = {.path = "w"};
    int a = hm_vert(&m, 0, 0, 0), b = hm_vert(&m, 1, 0, 0), c = hm_vert(&m, 0, 1, 0);
    int d = hm_vert(&m, 1.001, 0, 0), e = hm_vert(&m, 1, 1, 0);
    hm_tri(&m, a, b, c), hm_tri(&m, d, e, c);
    nn_hull_topo t;
    nn_error err = {{0}};
    ck_assert_int_eq(nn_hull_clean(&m, &t, &err), 0);
    ck_assert_int_eq(m.nverts, 5);
    ck_assert_int_eq(t.ncomp, 2);
    nn_hull_topo_free(&t);
    nn_hull_mesh_free(&m);
}
END_TEST

START_TEST(degenerate_faces_go_and_nonmanifold_edges_stay)
{
    nn_hull_mesh m = {.path = "d"};
    box_at(&m, 0, 0, 0, 1, 1, 1, 1);
    int a = hm_vert(&m, 0, 0, 0), b = hm_vert(&m, 1, 0, 0), c = hm_vert(&m, 0.5, 0, 0);
    hm_tri(&m, a, b, c); /* collinear */
    hm_tri(&m, a, a, b); /* a repeated corner */
    /* Three fins on one edge: non-manifold. */
    int p = hm_vert(&m, 5, 0, 0), q = hm_vert(&m, 5, 0, 1);
    for (int k = 0; k < 3; k++) {
        double an = 2 * M_PI * k / 3;
        int r = hm_vert(&m, 5 + cos(an), sin(an), 0.5);
        hm_tri(&m, p, q, r);
    }
    nn_hull_topo t;
    nn_error err = {{0}};
    ck_assert_int_eq(nn_hull_clean(&m, &t, &err), 0);
    ck_assert_int_eq(m.ntris, 12 + 3);
    ck_assert_int_eq(t.ncomp, 1 + 3);
    nn_hull_topo_free(&t);
    nn_hull_mesh_free(&m);
    /* Nothing but degenerate faces: refused. */
    nn_hull_mesh z = {.path = "z.obj"};
    a = hm_vert(&z, 0, 0, 0), b = hm_vert(&z, 1, 0, 0), c = hm_vert(&z, 2, 0, 0);
    hm_tri(&z, a, b, c);
    ck_assert_int_eq(nn_hull_clean(&z, &t, &err), -1);
    ck_assert_msg(strstr(err.msg, "z.obj: ") == err.msg, "%s", err.msg);
    nn_hull_mesh_free(&z);
}
END_TEST

START_TEST(a_vertex_on_many_faces_is_not_quadratic)
{
    /* A fan of 200000 triangles round one vertex (a cone): each edge from the
     * apex on two faces. */
    nn_hull_mesh m = {.path = "fan"};
    int n = 200000, apex = hm_vert(&m, 0, 0, 1), b = m.nverts;
    for (int i = 0; i < n; i++) hm_vert(&m, cos(2 * M_PI * i / n) * 1000, sin(2 * M_PI * i / n) * 1000, 0);
    for (int i = 0; i < n; i++) hm_tri(&m, apex, b + i, b + (i + 1) % n);
    nn_hull_topo t;
    nn_error err = {{0}};
    ck_assert_int_eq(nn_hull_clean(&m, &t, &err), 0);
    ck_assert_int_eq(t.ncomp, 1);
    ck_assert(!t.closed[0]);
    for (int i = 0; i < m.ntris; i++) REQUIRE(t.adj[3 * i] >= 0 && t.adj[3 * i + 2] >= 0 && t.adj[3 * i + 1] < 0);
    nn_hull_topo_free(&t);
    nn_hull_mesh_free(&m);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("hull_clean");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, scrambled_boxes_come_out_welded_and_outward);
    tcase_add_test(tc, spheres_and_cylinders_face_out);
    tcase_add_test(tc, parts_are_components);
    tcase_add_test(tc, open_parts_keep_their_winding);
    tcase_add_test(tc, weld_tolerance_scales_with_the_mesh);
    tcase_add_test(tc, degenerate_faces_go_and_nonmanifold_edges_stay);
    tcase_add_test(tc, a_vertex_on_many_faces_is_not_quadratic);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
