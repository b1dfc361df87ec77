/* nn_hull_overlap: a region loses exactly the cross-section of another part
 * that covers it, flush faces are kept once (by the part listed first), a
 * part of its own never hides it, and a part bulging over it in the slab
 * makes that stretch bare. */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "hull_meshes.h"
#include "nn_hull_overlap.h"
#include "require.h"

typedef struct world {
    nn_hull_mesh m;
    nn_hull_topo t;
    nn_hull_regions g;
    nn_hull_parts *p;
} world;

static void setup(world *w)
{
    nn_error err = {{0}};
    ck_assert_int_eq(nn_hull_clean(&w->m, &w->t, &err), 0);
    ck_assert_int_eq(nn_hull_regions_find(&w->m, &w->t, 1, &w->g, &err), 0);
    w->p = nn_hull_parts_new(&w->m, &w->t);
    ck_assert_ptr_nonnull(w->p);
}

static void teardown(world *w)
{
    nn_hull_parts_free(w->p);
    nn_hull_regions_free(&w->g);
    nn_hull_topo_free(&w->t);
    nn_hull_mesh_free(&w->m);
}

/* The region with that normal whose centroid has coordinate `at` on `axis`
 * within its component comp. */
static int region_at(const world *w, int comp, int axis, double nsign, double at)
{
    for (int i = 0; i < w->g.n; i++)
        if (w->g.r[i].comp == comp && fabs(w->g.r[i].n[axis] - nsign) < 1e-9 && fabs(w->g.r[i].c[axis] - at) < 1e-9) return i;
    ck_abort_msg("no region at %g", at);
    return -1;
}

/* Region ri's outline less the other parts: its area, and whether it was cut. */
static double left_of(world *w, int ri, int *cut, double *bare)
{
    nn_hull_loops l;
    ck_assert_int_eq(nn_hull_loops_find(&w->m, &w->t, &w->g, ri, &l), 0);
    nn_hull_rect r;
    nn_hull_rect_find(&w->m, &w->g.r[ri], &l, NULL, &r);
    nn_poly p = {0}, q = {0};
    ck_assert_int_eq(nn_hull_loops_poly(&w->m, &l, &r, &p), 0);
    ck_assert_int_eq(nn_hull_overlap_cut(w->p, &w->g, ri, &r, &p, &q, cut), 0);
    double a = nn_poly_area(&p);
    if (bare) *bare = nn_poly_area(&q);
    nn_poly_free(&p);
    nn_poly_free(&q);
    nn_hull_loops_free(&l);
    return a;
}

START_TEST(a_tower_cuts_its_footprint)
{
    hm_rng = 2;
    for (int round = 0; round < 20; round++) {
        world w = {.m = {.path = "t"}};
        double x0 = -8 + hm_unit() * 4, y0 = -8 + hm_unit() * 4, sx = 2 + hm_unit() * 6, sy = 2 + hm_unit() * 6;
        double lo[3] = {-20, -20, -5}, hi[3] = {20, 20, 0}, tlo[3] = {x0, y0, -1}, thi[3] = {x0 + sx, y0 + sy, 6};
        hm_box(&w.m, lo, hi, 1 + round % 2);
        hm_box(&w.m, tlo, thi, 1);
        setup(&w);
        int cut;
        double bare;
        double a = left_of(&w, region_at(&w, 0, 2, 1, 0), &cut, &bare);
        REQUIRE(cut);
        REQUIRE_MSG(fabs(a - (1600 - sx * sy)) < 1e-4, /* Clipper's quantum: 1e-6 a coordinate */ "round %d: %g left of the deck, tower %g x %g, bare %g", round, a, sx, sy, bare);
        REQUIRE(bare < 1e-6); /* straight walls: nothing bare */
        /* The tower's bottom is inside the deck: all of it hidden. */
        a = left_of(&w, region_at(&w, 1, 2, -1, -1), &cut, NULL);
        REQUIRE(cut && a < 1e-9);
        /* The deck's sides meet nothing. */
        a = left_of(&w, region_at(&w, 0, 0, 1, 20), &cut, NULL);
        REQUIRE(!cut && fabs(a - 200) < 1e-9);
        teardown(&w);
    }
}
END_TEST

START_TEST(flush_faces_are_kept_once)
{
    world w = {.m = {.path = "f"}};
    double alo[3] = {0, 0, 0}, ahi[3] = {20, 20, 10}, blo[3] = {10, 5, 0}, bhi[3] = {30, 15, 10};
    hm_box(&w.m, alo, ahi, 1);
    hm_box(&w.m, blo, bhi, 1);
    setup(&w);
    int cut;
    double a0 = left_of(&w, region_at(&w, 0, 2, 1, 10), &cut, NULL);
    ck_assert(!cut);
    ck_assert_double_eq_tol(a0, 400, 1e-9);
    double a1 = left_of(&w, region_at(&w, 1, 2, 1, 10), &cut, NULL);
    ck_assert(cut);
    ck_assert_double_eq_tol(a1, 100, 1e-4);
    teardown(&w);
}
END_TEST

START_TEST(a_pod_over_the_deck_leaves_it_bare)
{
    /* A box pod floating 1 above the deck: no footprint, but the slab
     * (up to 4) meets it, so the stretch under it is bare. */
    world w = {.m = {.path = "p"}};
    double lo[3] = {-20, -20, -5}, hi[3] = {20, 20, 0}, plo[3] = {-2, -3, 1}, phi[3] = {2, 3, 4};
    hm_box(&w.m, lo, hi, 1);
    hm_box(&w.m, plo, phi, 1);
    setup(&w);
    int cut;
    double bare, a = left_of(&w, region_at(&w, 0, 2, 1, 0), &cut, &bare);
    ck_assert(cut);
    ck_assert_double_eq_tol(bare, 24, 1e-4);
    ck_assert_double_eq_tol(a, 1600 - 24, 1e-4);
    teardown(&w);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("hull_overlap");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, a_tower_cuts_its_footprint);
    tcase_add_test(tc, flush_faces_are_kept_once);
    tcase_add_test(tc, a_pod_over_the_deck_leaves_it_bare);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
