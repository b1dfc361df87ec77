/* nn_hull_sym: a symmetric hull's regions all find their mirror images
 * across the plane through its box's centre (wherever the hull sits), an
 * asymmetric one's do not reach 95%, and `auto` takes the best plane, x on a
 * tie. */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "hull_meshes.h"
#include "nn_hull.h"
#include "nn_hull_sym.h"
#include "require.h"

static void setup(nn_hull_mesh *m, nn_hull_topo *t, nn_hull_regions *g)
{
    nn_error err = {{0}};
    ck_assert_int_eq(nn_hull_clean(m, t, &err), 0);
    ck_assert_int_eq(nn_hull_regions_find(m, t, 1, g, &err), 0);
}

START_TEST(a_box_anywhere_matches_every_plane)
{
    hm_rng = 9;
    for (int round = 0; round < 20; round++) {
        nn_hull_mesh m = {.path = "b"};
        double c[3] = {hm_unit() * 100 - 50, hm_unit() * 100 - 50, hm_unit() * 100 - 50};
        double lo[3] = {c[0] - 3, c[1] - 7, c[2] - 11}, hi[3] = {c[0] + 3, c[1] + 7, c[2] + 11};
        hm_box(&m, lo, hi, 1 + round % 3);
        nn_hull_topo t;
        nn_hull_regions g;
        setup(&m, &t, &g);
        int *mate = malloc((size_t)g.n * sizeof(int));
        for (int a = 0; a < 3; a++) {
            REQUIRE(fabs(nn_hull_sym_match(&g, &t, a, c[a], mate) - 1) < 1e-12);
            for (int i = 0; i < g.n; i++) {
                REQUIRE(mate[i] >= 0 && mate[mate[i]] == i);
                /* A face across the plane is its own image; the two facing
                 * along the axis are each other's. */
                REQUIRE((mate[i] == i) == (fabs(g.r[i].n[a]) < 0.5));
            }
        }
        int axis;
        double at;
        ck_assert_int_eq(nn_hull_sym_choose(&g, &t, NN_HULL_SYM_AUTO, &axis, &at, mate), 0);
        REQUIRE_EQ(axis, 0); /* a tie: x */
        REQUIRE(fabs(at - c[0]) < 1e-9);
        ck_assert_int_eq(nn_hull_sym_choose(&g, &t, NN_HULL_SYM_Z, &axis, &at, mate), 0);
        REQUIRE_EQ(axis, 2);
        ck_assert_int_eq(nn_hull_sym_choose(&g, &t, NN_HULL_SYM_NONE, &axis, &at, mate), 0);
        REQUIRE_EQ(axis, -1);
        free(mate);
        nn_hull_regions_free(&g);
        nn_hull_topo_free(&t);
        nn_hull_mesh_free(&m);
    }
}
END_TEST

START_TEST(a_pod_on_one_side_breaks_the_plane_through_it)
{
    /* A 20-cube with a pod sticking out along +x: x no longer matches; y and
     * z do when the pod is centred on them, and not when it is off-centre. */
    for (int off = 0; off < 2; off++) {
        nn_hull_mesh m = {.path = "p"};
        double lo[3] = {-10, -10, -10}, hi[3] = {10, 10, 10};
        double plo[3] = {10, off ? 1 : -4, -4}, phi[3] = {22, off ? 9 : 4, 4};
        hm_box(&m, lo, hi, 1);
        hm_box(&m, plo, phi, 1);
        nn_hull_topo t;
        nn_hull_regions g;
        setup(&m, &t, &g);
        int *mate = malloc((size_t)g.n * sizeof(int)), axis;
        double at;
        double cx = (t.lo[0] + t.hi[0]) / 2;
        ck_assert_double_lt(nn_hull_sym_match(&g, &t, 0, cx, mate), 0.95);
        ck_assert_int_eq(nn_hull_sym_choose(&g, &t, NN_HULL_SYM_AUTO, &axis, &at, mate), 0);
        if (off) ck_assert_int_eq(axis, 2);
        else ck_assert_int_eq(axis, 1);
        ck_assert_int_eq(nn_hull_sym_choose(&g, &t, NN_HULL_SYM_X, &axis, &at, mate), 0);
        ck_assert_int_eq(axis, -1); /* asked to choose x: it does not match */
        free(mate);
        nn_hull_regions_free(&g);
        nn_hull_topo_free(&t);
        nn_hull_mesh_free(&m);
    }
}
END_TEST

int main(void)
{
    Suite *s = suite_create("hull_sym");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, a_box_anywhere_matches_every_plane);
    tcase_add_test(tc, a_pod_on_one_side_breaks_the_plane_through_it);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
