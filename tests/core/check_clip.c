/* nn_clip: booleans and offsets over Clipper keep area, orientation and the
 * grouping of outer rings with their holes; coordinates beyond the quantum's
 * range are refused, not wrapped. */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "nn_clip.h"

static nn_poly rect(double s0, double t0, double s1, double t1)
{
    nn_poly p = {0};
    ck_assert_int_eq(nn_poly_add_rect(&p, s0, t0, s1, t1), 0);
    return p;
}

START_TEST(areas_are_signed_by_winding)
{
    nn_poly p = rect(0, 0, 4, 3);
    ck_assert_double_eq_tol(nn_poly_area(&p), 12, 1e-12);
    nn_poly_reverse_ring(&p, 0);
    ck_assert_double_eq_tol(nn_poly_area(&p), -12, 1e-12);
    nn_poly_free(&p);
}
END_TEST

START_TEST(intersection_union_difference)
{
    nn_poly a = rect(0, 0, 4, 4), b = rect(2, 2, 6, 6), out = {0};
    ck_assert_int_eq(nn_clip(&a, &b, NN_CLIP_AND, 0, &out), 0);
    ck_assert_int_eq(out.nrings, 1);
    ck_assert_double_eq_tol(nn_poly_area(&out), 4, 1e-9);
    ck_assert_int_eq(nn_clip(&a, &b, NN_CLIP_OR, 0, &out), 0);
    ck_assert_double_eq_tol(nn_poly_area(&out), 28, 1e-9);
    ck_assert_int_eq(nn_clip(&a, &b, NN_CLIP_MINUS, 0, &out), 0);
    ck_assert_double_eq_tol(nn_poly_area(&out), 12, 1e-9);
    ck_assert_int_eq(nn_clip(&a, &b, NN_CLIP_XOR, 0, &out), 0);
    ck_assert_double_eq_tol(nn_poly_area(&out), 24, 1e-9);
    nn_poly_free(&a);
    nn_poly_free(&b);
    nn_poly_free(&out);
}
END_TEST

/* A square with a square cut from its middle: one outer ring, counter-clockwise,
 * followed by its hole, clockwise; then an island inside the hole comes after. */
START_TEST(holes_follow_their_outer_ring)
{
    nn_poly a = rect(0, 0, 10, 10), b = rect(3, 3, 7, 7), ring = {0}, island = rect(4, 4, 6, 6), out = {0};
    ck_assert_int_eq(nn_clip(&a, &b, NN_CLIP_MINUS, 0, &ring), 0);
    ck_assert_int_eq(ring.nrings, 2);
    ck_assert(nn_poly_ring_area(&ring, 0) > 0);
    ck_assert(nn_poly_ring_area(&ring, 1) < 0);
    ck_assert_int_eq(nn_poly_group_end(&ring, 0), 2);
    ck_assert_int_eq(nn_clip(&ring, &island, NN_CLIP_OR, 0, &out), 0);
    ck_assert_int_eq(out.nrings, 3);
    ck_assert_int_eq(nn_poly_group_end(&out, 0), 2);
    ck_assert(nn_poly_ring_area(&out, 2) > 0);
    ck_assert_double_eq_tol(nn_poly_area(&out), 100 - 16 + 4, 1e-9);
    nn_poly_free(&a);
    nn_poly_free(&b);
    nn_poly_free(&ring);
    nn_poly_free(&island);
    nn_poly_free(&out);
}
END_TEST

/* A clockwise input is filled all the same (non-zero), and comes out counter-clockwise. */
START_TEST(results_are_counter_clockwise)
{
    nn_poly a = rect(0, 0, 2, 2), b = rect(-1, -1, 3, 3), out = {0};
    nn_poly_reverse_ring(&a, 0);
    ck_assert_int_eq(nn_clip(&a, &b, NN_CLIP_AND, 0, &out), 0);
    ck_assert_int_eq(out.nrings, 1);
    ck_assert_double_eq_tol(nn_poly_ring_area(&out, 0), 4, 1e-9);
    nn_poly_free(&a);
    nn_poly_free(&b);
    nn_poly_free(&out);
}
END_TEST

START_TEST(offsets_grow_and_shrink)
{
    nn_poly a = rect(0, 0, 10, 4), out = {0};
    ck_assert_int_eq(nn_clip_offset(&a, -1, 0, &out), 0);
    ck_assert_double_eq_tol(nn_poly_area(&out), 8 * 2, 1e-6);
    ck_assert_int_eq(nn_clip_offset(&a, 1, 0, &out), 0);
    ck_assert_double_eq_tol(nn_poly_area(&out), 12 * 6, 1e-6); /* mitred corners stay square */
    ck_assert_int_eq(nn_clip_offset(&a, -3, 0, &out), 0);
    ck_assert_int_eq(out.nrings, 0); /* shrunk to nothing */
    nn_poly_free(&a);
    nn_poly_free(&out);
}
END_TEST

START_TEST(coordinates_beyond_the_range_are_refused)
{
    nn_poly a = rect(0, 0, 1e13, 1), b = rect(0, 0, 1, 1), out = {0};
    ck_assert_int_eq(nn_clip(&a, &b, NN_CLIP_AND, 0, &out), -1);
    ck_assert_int_eq(nn_clip(&a, &b, NN_CLIP_AND, 1e-3, &out), 0);
    ck_assert_double_eq_tol(nn_poly_area(&out), 1, 1e-6);
    nn_poly nan = rect(0, 0, NAN, 1);
    ck_assert_int_eq(nn_clip(&nan, &b, NN_CLIP_OR, 0, &out), -1);
    nn_poly_free(&a);
    nn_poly_free(&b);
    nn_poly_free(&nan);
    nn_poly_free(&out);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("clip");
    TCase *tc = tcase_create("clip");
    tcase_add_test(tc, areas_are_signed_by_winding);
    tcase_add_test(tc, intersection_union_difference);
    tcase_add_test(tc, holes_follow_their_outer_ring);
    tcase_add_test(tc, results_are_counter_clockwise);
    tcase_add_test(tc, offsets_grow_and_shrink);
    tcase_add_test(tc, coordinates_beyond_the_range_are_refused);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
