/* nn_hull_region: flat parts of a hull are one region each however finely
 * they are cut into faces, curved ones split where their faces turn by more
 * than the angle, and regions follow the plane, not the drift of a gentle
 * curve. */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "hull_meshes.h"
#include "nn_hull_region.h"
#include "require.h"

static void regions_of(nn_hull_mesh *m, double angle, nn_hull_topo *t, nn_hull_regions *g)
{
    nn_error err = {{0}};
    ck_assert_int_eq(nn_hull_clean(m, t, &err), 0);
    ck_assert_int_eq(nn_hull_regions_find(m, t, angle, g, &err), 0);
}

START_TEST(a_box_is_six_regions_at_any_subdivision)
{
    hm_rng = 4;
    for (int n = 1; n <= 12; n++) {
        nn_hull_mesh m = {.path = "b"};
        double lo[3] = {-n, 0, 1}, hi[3] = {3, 2 * n, 7};
        hm_box(&m, lo, hi, n);
        hm_scramble(&m, 0.5);
        nn_hull_topo t;
        nn_hull_regions g;
        regions_of(&m, 1, &t, &g);
        REQUIRE_EQ(g.n, 6);
        double area = 0;
        int faces = 0;
        for (int r = 0; r < g.n; r++) {
            area += g.r[r].area;
            faces += g.r[r].count;
            /* Normals are axes, pointing away from the centre. */
            int axes = 0;
            for (int k = 0; k < 3; k++) axes += fabs(fabs(g.r[r].n[k]) - 1) < 1e-12;
            REQUIRE_EQ(axes, 1);
            double out = 0;
            for (int k = 0; k < 3; k++) out += g.r[r].n[k] * (g.r[r].c[k] - (lo[k] + hi[k]) / 2);
            REQUIRE(out > 0);
        }
        for (int f = 0; f < m.ntris; f++) REQUIRE(g.of[f] >= 0 && g.of[f] < 6);
        REQUIRE_EQ(faces, m.ntris);
        REQUIRE(fabs(area - hm_area(&m)) < 1e-9 * area);
        nn_hull_regions_free(&g);
        nn_hull_topo_free(&t);
        nn_hull_mesh_free(&m);
    }
}
END_TEST

START_TEST(a_cylinder_splits_by_the_angle)
{
    /* 24 strips are 15 degrees apart: one region each at 1 degree (and the
     * two caps); at 30 degrees the seed's neighbours join it. */
    nn_hull_mesh m = {.path = "c"};
    hm_cylinder(&m, 10, 30, 24);
    nn_hull_topo t;
    nn_hull_regions g;
    regions_of(&m, 1, &t, &g);
    ck_assert_int_eq(g.n, 26);
    nn_hull_regions_free(&g);
    nn_error err = {{0}};
    ck_assert_int_eq(nn_hull_regions_find(&m, &t, 30, &g, &err), 0);
    ck_assert_int_lt(g.n, 26);
    ck_assert_int_ge(g.n, 2 + 8);
    nn_hull_regions_free(&g);
    nn_hull_topo_free(&t);
    nn_hull_mesh_free(&m);
}
END_TEST

START_TEST(a_gentle_curve_does_not_drift_into_one_region)
{
    /* A strip bent by 0.5 degrees per face: within the angle of each
     * neighbour, but a region keeps to its seed's normal (5 quads at most),
     * so 200 faces (100 degrees of bend) are many regions. */
    nn_hull_mesh m = {.path = "s"};
    int prev0 = -1, prev1 = -1;
    double x = 0, y = 0, a = 0;
    for (int i = 0; i <= 200; i++) {
        int v0 = hm_vert(&m, x, y, 0), v1 = hm_vert(&m, x, y, 10);
        if (prev0 >= 0) hm_tri(&m, prev0, v0, v1), hm_tri(&m, prev0, v1, prev1);
        prev0 = v0, prev1 = v1;
        x += cos(a), y += sin(a);
        a += 0.5 * M_PI / 180;
    }
    nn_hull_topo t;
    nn_hull_regions g;
    regions_of(&m, 1, &t, &g);
    ck_assert_int_ge(g.n, 50);
    for (int r = 0; r < g.n; r++) ck_assert_int_le(g.r[r].count, 2 * 5);
    nn_hull_regions_free(&g);
    nn_hull_topo_free(&t);
    nn_hull_mesh_free(&m);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("hull_region");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, a_box_is_six_regions_at_any_subdivision);
    tcase_add_test(tc, a_cylinder_splits_by_the_angle);
    tcase_add_test(tc, a_gentle_curve_does_not_drift_into_one_region);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
