/* nn_hull_outline: a region's loops are its boundary (outer ring
 * counter-clockwise first, holes clockwise), its rectangle is the least-area
 * one along the region's own edges whichever way the region is turned, and
 * the outline check passes exactly what a frame accepts. */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hull_meshes.h"
#include "nn_hull_outline.h"
#include "require.h"

typedef struct one {
    nn_hull_mesh m;
    nn_hull_topo t;
    nn_hull_regions g;
} one;

static void setup(one *o, double angle)
{
    nn_error err = {{0}};
    ck_assert_int_eq(nn_hull_clean(&o->m, &o->t, &err), 0);
    ck_assert_int_eq(nn_hull_regions_find(&o->m, &o->t, angle, &o->g, &err), 0);
}

static void teardown(one *o)
{
    nn_hull_regions_free(&o->g);
    nn_hull_topo_free(&o->t);
    nn_hull_mesh_free(&o->m);
}

/* Unit squares of a grid in the plane z = 0 (x, y in cells), those with
 * keep[j * w + i] set. */
static void grid(nn_hull_mesh *m, int w, int h, const char *keep, double cell, double turn)
{
    double c = cos(turn), s = sin(turn);
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            if (!keep[j * w + i]) continue;
            int v[4];
            for (int k = 0; k < 4; k++) {
                double x = (i + (k == 1 || k == 2)) * cell, y = (j + (k >= 2)) * cell;
                v[k] = hm_vert(m, c * x - s * y, s * x + c * y, 0);
            }
            hm_tri(m, v[0], v[1], v[2]);
            hm_tri(m, v[0], v[2], v[3]);
        }
}

START_TEST(turned_rectangles_get_their_own_edges)
{
    hm_rng = 21;
    for (int round = 0; round < 200; round++) {
        one o = {.m = {.path = "r"}};
        double w = 1 + hm_unit() * 40, h = 1 + hm_unit() * 40, turn = hm_unit() * 2 * M_PI;
        int n = 1 + round % 4;
        char keep[16];
        memset(keep, 1, sizeof keep);
        grid(&o.m, n, n, keep, 1, 0);
        /* Stretch to w x h, then turn. */
        for (int i = 0; i < o.m.nverts; i++) {
            double x = o.m.pos[3 * i] * w / n, y = o.m.pos[3 * i + 1] * h / n;
            o.m.pos[3 * i] = cos(turn) * x - sin(turn) * y;
            o.m.pos[3 * i + 1] = sin(turn) * x + cos(turn) * y;
        }
        setup(&o, 1);
        REQUIRE_EQ(o.g.n, 1);
        nn_hull_loops l;
        REQUIRE(nn_hull_loops_find(&o.m, &o.t, &o.g, 0, &l) == 0);
        REQUIRE_EQ(l.n, 1);
        REQUIRE_EQ(l.nv, 4 * n);
        nn_hull_rect r;
        nn_hull_rect_find(&o.m, &o.g.r[0], &l, NULL, &r);
        double a = r.size[0] * r.size[1];
        REQUIRE_MSG(fabs(a - w * h) < 1e-9 * w * h, "round %d: %g x %g for %g x %g", round, r.size[0], r.size[1], w, h);
        /* u x v is the region's normal, +z. */
        double nz = r.u[0] * r.v[1] - r.u[1] * r.v[0];
        REQUIRE(fabs(nz - 1) < 1e-12);
        nn_poly p = {0};
        REQUIRE(nn_hull_loops_poly(&o.m, &l, &r, &p) == 0);
        REQUIRE(nn_hull_poly_ok(&p));
        REQUIRE(fabs(nn_poly_area(&p) - w * h) < 1e-9 * w * h);
        nn_poly_free(&p);
        nn_hull_loops_free(&l);
        teardown(&o);
    }
}
END_TEST

START_TEST(an_axis_aligned_face_keeps_world_axes)
{
    one o = {.m = {.path = "b"}};
    double lo[3] = {0, 0, 0}, hi[3] = {30, 10, 5};
    hm_box(&o.m, lo, hi, 2);
    setup(&o, 1);
    for (int ri = 0; ri < o.g.n; ri++) {
        nn_hull_loops l;
        ck_assert_int_eq(nn_hull_loops_find(&o.m, &o.t, &o.g, ri, &l), 0);
        nn_hull_rect r;
        nn_hull_rect_find(&o.m, &o.g.r[ri], &l, NULL, &r);
        /* u along +x where the face allows it, else +y. */
        if (fabs(o.g.r[ri].n[0]) < 0.5) ck_assert_double_eq_tol(r.u[0], 1, 1e-12);
        else ck_assert_double_eq_tol(r.u[1], 1, 1e-12);
        double want[3] = {0, 0, 1};
        if (fabs(o.g.r[ri].n[2]) < 0.5) {
            nn_hull_rect_find(&o.m, &o.g.r[ri], &l, want, &r);
            ck_assert(fabs(fabs(r.u[2]) - 1) < 1e-12 || fabs(fabs(r.v[2]) - 1) < 1e-12);
        }
        nn_hull_loops_free(&l);
    }
    teardown(&o);
}
END_TEST

START_TEST(holes_and_pinches)
{
    /* A 3 x 3 ring: one outer loop, one hole, and an outline a frame takes. */
    char ring[9] = {1, 1, 1, 1, 0, 1, 1, 1, 1};
    one o = {.m = {.path = "ring"}};
    grid(&o.m, 3, 3, ring, 2, 0.3);
    setup(&o, 1);
    ck_assert_int_eq(o.g.n, 1);
    nn_hull_loops l;
    ck_assert_int_eq(nn_hull_loops_find(&o.m, &o.t, &o.g, 0, &l), 0);
    ck_assert_int_eq(l.n, 2);
    nn_hull_rect r;
    nn_hull_rect_find(&o.m, &o.g.r[0], &l, NULL, &r);
    ck_assert_double_eq_tol(r.size[0], 6, 1e-9);
    ck_assert_double_eq_tol(r.size[1], 6, 1e-9);
    nn_poly p = {0};
    ck_assert_int_eq(nn_hull_loops_poly(&o.m, &l, &r, &p), 0);
    ck_assert_int_eq(p.nrings, 2);
    ck_assert(nn_poly_ring_area(&p, 0) > 0 && nn_poly_ring_area(&p, 1) < 0);
    ck_assert_double_eq_tol(nn_poly_area(&p), 32, 1e-9);
    ck_assert(nn_hull_poly_ok(&p));
    nn_hull_loops_free(&l);
    teardown(&o);
    /* Without a corner too, the hole touches the notch at a point: the
     * region's two wedges there join the notch to the hole, one loop through
     * the point twice, which no frame takes (edges touching). */
    char pinch[9] = {0, 1, 1, 1, 0, 1, 1, 1, 1};
    o = (one){.m = {.path = "pinch"}};
    grid(&o.m, 3, 3, pinch, 2, 0);
    setup(&o, 1);
    ck_assert_int_eq(nn_hull_loops_find(&o.m, &o.t, &o.g, 0, &l), 0);
    ck_assert_int_eq(l.n, 1);
    ck_assert_int_eq(l.nv, 16);
    nn_hull_rect_find(&o.m, &o.g.r[0], &l, NULL, &r);
    ck_assert_int_eq(nn_hull_loops_poly(&o.m, &l, &r, &p), 0);
    ck_assert_double_eq_tol(nn_poly_area(&p), 28, 1e-9);
    ck_assert(!nn_hull_poly_ok(&p));
    nn_poly_free(&p);
    nn_hull_loops_free(&l);
    teardown(&o);
}
END_TEST

static void ring_of(nn_poly *p, const double *xy, int n)
{
    ck_assert_int_eq(nn_poly_add_ring(p, xy, (size_t)n), 0);
}

START_TEST(the_check_takes_what_a_frame_takes)
{
    hm_rng = 8;
    /* Star-shaped polygons (angles sorted) are simple. */
    for (int round = 0; round < 300; round++) {
        int n = 8 + (int)(hm_rand() % 60); /* gaps under 90 degrees: the centre square is inside */
        double *xy = malloc(2 * (size_t)n * sizeof(double)), *ang = malloc((size_t)n * sizeof(double));
        for (int i = 0; i < n; i++) ang[i] = 2 * M_PI * (i + 0.1 + 0.8 * hm_unit()) / n;
        for (int i = 0; i < n; i++) {
            double r = 5 + 5 * hm_unit();
            xy[2 * i] = 20 + r * cos(ang[i]);
            xy[2 * i + 1] = 20 + r * sin(ang[i]);
        }
        nn_poly p = {0};
        ring_of(&p, xy, n);
        REQUIRE(nn_hull_poly_ok(&p));
        /* A small square hole round the centre: still fine; then one that
         * reaches outside: refused. */
        double hole[8] = {19, 19, 19, 21, 21, 21, 21, 19};
        ring_of(&p, hole, 4);
        REQUIRE(nn_hull_poly_ok(&p));
        nn_poly q = {0};
        ring_of(&q, xy, n);
        double out[8] = {19, 19, 19, 40, 21, 40, 21, 19};
        ring_of(&q, out, 4);
        REQUIRE(!nn_hull_poly_ok(&q));
        /* Two opposite corners swapped: the chords to them cross. */
        if (n >= 6) {
            nn_poly c = {0};
            int k = n / 2;
            double t0 = xy[0], t1 = xy[1];
            xy[0] = xy[2 * k], xy[1] = xy[2 * k + 1], xy[2 * k] = t0, xy[2 * k + 1] = t1;
            ring_of(&c, xy, n);
            REQUIRE(!nn_hull_poly_ok(&c));
            nn_poly_free(&c);
        }
        nn_poly_free(&p);
        nn_poly_free(&q);
        free(xy);
        free(ang);
    }
    /* Clockwise outer ring, a repeated point, a fold back, holes touching. */
    double cw[8] = {0, 0, 0, 4, 4, 4, 4, 0}, dup[10] = {0, 0, 4, 0, 4, 0, 4, 4, 0, 4};
    double fold[8] = {0, 0, 4, 0, 2, 0, 2, 3};
    nn_poly p = {0};
    ring_of(&p, cw, 4);
    ck_assert(!nn_hull_poly_ok(&p));
    nn_poly_clear(&p);
    ring_of(&p, dup, 5);
    ck_assert(!nn_hull_poly_ok(&p));
    nn_poly_clear(&p);
    ring_of(&p, fold, 4);
    ck_assert(!nn_hull_poly_ok(&p));
    nn_poly_clear(&p);
    double sq[8] = {0, 0, 10, 0, 10, 10, 0, 10}, h1[8] = {1, 1, 1, 5, 5, 5, 5, 1}, h2[8] = {5, 5, 5, 8, 8, 8, 8, 5};
    ring_of(&p, sq, 4);
    ring_of(&p, h1, 4);
    ck_assert(nn_hull_poly_ok(&p));
    ring_of(&p, h2, 4);
    ck_assert(!nn_hull_poly_ok(&p));
    nn_poly_free(&p);
    /* More points than a frame takes. */
    int n = NN_HULL_OUTLINE_MAX + 1;
    double *xy = malloc(2 * (size_t)n * sizeof(double));
    for (int i = 0; i < n; i++) xy[2 * i] = 100 * cos(2 * M_PI * i / n), xy[2 * i + 1] = 100 * sin(2 * M_PI * i / n);
    ring_of(&p, xy, n);
    ck_assert(!nn_hull_poly_ok(&p));
    nn_poly_clear(&p);
    ring_of(&p, xy, n - 1);
    ck_assert(nn_hull_poly_ok(&p));
    nn_poly_free(&p);
    free(xy);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("hull_outline");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, turned_rectangles_get_their_own_edges);
    tcase_add_test(tc, an_axis_aligned_face_keeps_world_axes);
    tcase_add_test(tc, holes_and_pinches);
    tcase_add_test(tc, the_check_takes_what_a_frame_takes);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
