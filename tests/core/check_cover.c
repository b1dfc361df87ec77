/* check_cover: a grid's cells against an outline — the cells inside and the
 * pieces of the cells crossed cover exactly the outline less its holes, no
 * cell said to be inside reaches outside, a hole smaller than a cell is not
 * swallowed by the blocks round it, stamps keep to inside cells, and 10^6
 * cells are classified in well under two seconds. */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <time.h>

#include "nn_clip.h"
#include "nn_cover.h"
#include "nn_grid.h"
#include "nn_outline.h"

static nn_grid *classified(const nn_poly *p, double w, double h, double cell)
{
    nn_error err = {{0}};
    nn_grid *g = nn_grid_new(w, h, cell, &err);
    ck_assert_ptr_nonnull(g);
    ck_assert_int_eq(nn_cover_classify(g, p, 1e-6, &err), 0);
    return g;
}

/* Inside cells plus pieces, against the outline's area; every inside cell's
 * centre inside and every outside cell's centre outside. */
static void check_covers(const nn_grid *g, const nn_poly *p, int stride)
{
    long k = 0;
    double area = 0;
    for (int j = 0; j < g->nv; j++)
        for (int i = 0; i < g->nu; i++) {
            nn_rect r = nn_grid_cell(g, i, j);
            double cs = 0.5 * (r.u0 + r.u1), ct = 0.5 * (r.v0 + r.v1);
            int c = nn_grid_cover(g, i, j), look = k++ % stride == 0; /* parity costs the outline's points */
            if (c == NN_COVER_INSIDE) {
                area += (r.u1 - r.u0) * (r.v1 - r.v0);
                if (look) ck_assert_msg(nn_outline_contains(p, cs, ct), "cell %d %d inside, its centre not", i, j);
            } else if (c == NN_COVER_CROSSING) {
                const nn_poly *piece = g->piece[(size_t)j * (size_t)g->nu + (size_t)i];
                ck_assert_ptr_nonnull(piece);
                area += nn_poly_area(piece);
            } else {
                if (look) ck_assert_msg(!nn_outline_contains(p, cs, ct), "cell %d %d outside, its centre not", i, j);
            }
        }
    ck_assert_msg(fabs(area - nn_poly_area(p)) < 1e-6 * nn_poly_area(p), "covered %.9g of %.9g", area, nn_poly_area(p));
}

START_TEST(test_triangle)
{
    const double xy[] = {0, 0, 40, 0, 20, 30};
    nn_poly p = {0};
    nn_poly_add_ring(&p, xy, 3);
    nn_grid *g = classified(&p, 40, 30, 3);
    check_covers(g, &p, 1);
    /* the top corners are outside, the middle of the base inside */
    ck_assert_int_eq(nn_grid_cover(g, 0, g->nv - 1), NN_COVER_OUTSIDE);
    ck_assert_int_eq(nn_grid_cover(g, g->nu / 2, 0), NN_COVER_INSIDE);
    /* an inside cell next to a crossing one is an edge cell */
    ck_assert(nn_grid_is_edge(g, 3, 1) || nn_grid_cover(g, 2, 1) == NN_COVER_INSIDE);
    nn_grid_free(g);
    nn_poly_free(&p);
}
END_TEST

/* A hole of 0.5 x 0.5 in a 1000 x 1000 node of cells 10: it must make a
 * crossing cell, not vanish in a block classified whole. */
START_TEST(test_small_hole)
{
    const double hole[] = {503.1, 503.1, 503.1, 503.6, 503.6, 503.6, 503.6, 503.1};
    nn_poly p = {0};
    nn_poly_add_rect(&p, 0, 0, 1000, 1000);
    nn_poly_add_ring(&p, hole, 4);
    nn_grid *g = classified(&p, 1000, 1000, 10);
    ck_assert_int_eq(nn_grid_cover(g, 50, 50), NN_COVER_CROSSING);
    check_covers(g, &p, 1);
    nn_grid_free(g);
    nn_poly_free(&p);
}
END_TEST

/* An outline along cell boundaries crosses no cell. */
START_TEST(test_on_grid_lines)
{
    const double xy[] = {0, 0, 40, 0, 40, 20, 20, 20, 20, 40, 0, 40};
    nn_poly p = {0};
    nn_poly_add_ring(&p, xy, 6);
    nn_grid *g = classified(&p, 40, 40, 10);
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++)
            ck_assert_int_eq(nn_grid_cover(g, i, j), i >= 2 && j >= 2 ? NN_COVER_OUTSIDE : NN_COVER_INSIDE);
    ck_assert(nn_grid_is_edge(g, 1, 2));  /* beside an outside cell */
    ck_assert(!nn_grid_is_edge(g, 1, 1)); /* only a corner meets one */
    static const int one[2] = {0, 0};
    ck_assert_int_eq(nn_grid_can_stamp(g, one, 1, 3, 3, NN_STAMP_APART), 0);
    ck_assert_int_eq(nn_grid_can_stamp(g, one, 1, 1, 1, NN_STAMP_APART), 1);
    /* A free stamp is clipped by the outline: a domino over (1,3) (inside)
     * and (2,3) (outside) marks only (1,3); one wholly outside marks nothing. */
    static const int domino[4] = {0, 0, 1, 0};
    ck_assert_int_eq(nn_grid_stamp(g, domino, 2, 1, 3, NN_STAMP_FREE), 1);
    ck_assert(nn_grid_is_pattern(g, 1, 3) && !nn_grid_is_pattern(g, 2, 3));
    ck_assert_int_eq(nn_grid_stamp(g, domino, 2, 2, 3, NN_STAMP_FREE), -1);
    nn_grid_free(g);
    nn_poly_free(&p);
}
END_TEST

START_TEST(test_million_cells_fast)
{
    int n = 16384;
    double *xy = malloc(2 * (size_t)n * sizeof *xy);
    for (int k = 0; k < n; k++) {
        double a = 2 * M_PI * k / n;
        xy[2 * k] = 500 + 490 * cos(a);
        xy[2 * k + 1] = 500 + 490 * sin(a);
    }
    nn_poly p = {0};
    nn_poly_add_ring(&p, xy, (size_t)n);
    clock_t t0 = clock();
    nn_grid *g = classified(&p, 1000, 1000, 1);
    double secs = (double)(clock() - t0) / CLOCKS_PER_SEC;
    ck_assert_int_eq(g->nu * g->nv, 1000000);
    ck_assert_msg(secs < 2.0, "10^6 cells took %.2f s", secs);
    check_covers(g, &p, 997);
    nn_grid_free(g);
    nn_poly_free(&p);
    free(xy);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("cover");
    TCase *c = tcase_create("cover");
    tcase_add_test(c, test_triangle);
    tcase_add_test(c, test_small_hole);
    tcase_add_test(c, test_on_grid_lines);
    tcase_add_test(c, test_million_cells_fast);
    tcase_set_timeout(c, 120);
    suite_add_tcase(s, c);
    SRunner *r = srunner_create(s);
    srunner_run_all(r, CK_NORMAL);
    int failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed ? 1 : 0;
}
