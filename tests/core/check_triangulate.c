/* check_triangulate: ear clipping with holes — the triangles cover the
 * polygon exactly (their areas sum to its area, each is counter-clockwise and
 * none reaches outside), for convex, concave and holed polygons, and for many
 * random star polygons. */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "nn_clip.h"
#include "nn_outline.h"
#include "nn_triangulate.h"

static double tri_area(const nn_poly *p, const unsigned *t)
{
    const double *a = p->xy + 2 * t[0], *b = p->xy + 2 * t[1], *c = p->xy + 2 * t[2];
    return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

/* Triangulates the whole of p (one outer ring and its holes) and checks it. */
static void check_cover(const nn_poly *p, size_t want_tris)
{
    unsigned *tri = NULL;
    size_t n = 0;
    ck_assert_int_eq(nn_triangulate(p, 0, p->nrings, &tri, &n), 0);
    if (want_tris) ck_assert_uint_eq(n, want_tris);
    double sum = 0;
    for (size_t k = 0; k < n; k++) {
        double a = tri_area(p, tri + 3 * k);
        ck_assert_msg(a > -1e-12, "triangle %zu is clockwise (%g)", k, a);
        sum += a;
        const unsigned *t = tri + 3 * k;
        double cx = 0, cy = 0;
        for (int i = 0; i < 3; i++) cx += p->xy[2 * t[i]] / 3, cy += p->xy[2 * t[i] + 1] / 3;
        if (a > 1e-9) ck_assert_msg(nn_outline_contains(p, cx, cy), "triangle %zu lies outside", k);
    }
    ck_assert_msg(fabs(sum - nn_poly_area(p)) < 1e-9 * (1 + fabs(nn_poly_area(p))), "areas %g, want %g", sum,
                  nn_poly_area(p));
    free(tri);
}

START_TEST(test_square)
{
    nn_poly p = {0};
    nn_poly_add_rect(&p, 0, 0, 2, 1);
    check_cover(&p, 2);
    nn_poly_free(&p);
}
END_TEST

START_TEST(test_concave_l)
{
    const double xy[] = {0, 0, 4, 0, 4, 1, 1, 1, 1, 4, 0, 4};
    nn_poly p = {0};
    nn_poly_add_ring(&p, xy, 6);
    check_cover(&p, 4);
    nn_poly_free(&p);
}
END_TEST

START_TEST(test_holes)
{
    const double h1[] = {1, 1, 1, 3, 3, 3, 3, 1}, h2[] = {5, 5, 5, 6, 6, 6, 6, 5};
    nn_poly p = {0};
    nn_poly_add_rect(&p, 0, 0, 8, 8);
    nn_poly_add_ring(&p, h1, 4);
    nn_poly_add_ring(&p, h2, 4);
    check_cover(&p, 4 - 2 + 8 + 2 * 2);
    nn_poly_free(&p);
}
END_TEST

/* Collinear points along the sides (what clipping a cell leaves) are kept. */
START_TEST(test_collinear)
{
    const double xy[] = {0, 0, 1, 0, 2, 0, 3, 0, 3, 1, 3, 2, 0, 2, 0, 1};
    nn_poly p = {0};
    nn_poly_add_ring(&p, xy, 8);
    check_cover(&p, 0);
    nn_poly_free(&p);
}
END_TEST

START_TEST(test_random_stars)
{
    srand(7);
    for (int trial = 0; trial < 300; trial++) {
        int n = 3 + rand() % 40;
        double *xy = malloc(2 * (size_t)n * sizeof *xy);
        for (int k = 0; k < n; k++) {
            double a = 2 * M_PI * (k + 0.3 * rand() / (double)RAND_MAX) / n, r = 2 + 8.0 * rand() / RAND_MAX;
            xy[2 * k] = 10 + r * cos(a);
            xy[2 * k + 1] = 10 + r * sin(a);
        }
        nn_poly p = {0};
        nn_poly_add_ring(&p, xy, (size_t)n);
        if (trial % 2) { /* a small square hole near the centre, inside every star */
            const double h[] = {9.5, 9.5, 9.5, 10.5, 10.5, 10.5, 10.5, 9.5};
            nn_poly_add_ring(&p, h, 4);
        }
        check_cover(&p, (size_t)n - 2 + (trial % 2 ? 6 : 0));
        nn_poly_free(&p);
        free(xy);
    }
}
END_TEST

int main(void)
{
    Suite *s = suite_create("triangulate");
    TCase *c = tcase_create("cover");
    tcase_add_test(c, test_square);
    tcase_add_test(c, test_concave_l);
    tcase_add_test(c, test_holes);
    tcase_add_test(c, test_collinear);
    tcase_add_test(c, test_random_stars);
    suite_add_tcase(s, c);
    SRunner *r = srunner_create(s);
    srunner_run_all(r, CK_NORMAL);
    int failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed ? 1 : 0;
}
