/* nn_rng: streams are reproducible, keyed by every part of (seed, node, phase),
 * uniform, and int() stays in its interval at the extremes. */
#include <check.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "nn_rng.h"

START_TEST(same_key_same_stream)
{
    nn_rng a, b;
    nn_rng_init(&a, 42, "hull", "cuboids");
    nn_rng_init(&b, 42, "hull", "cuboids");
    for (int i = 0; i < 1000; i++) ck_assert_uint_eq(nn_rng_u32(&a), nn_rng_u32(&b));
}
END_TEST

static int streams_differ(uint64_t s1, const char *n1, const char *p1, uint64_t s2, const char *n2, const char *p2)
{
    nn_rng a, b;
    nn_rng_init(&a, s1, n1, p1);
    nn_rng_init(&b, s2, n2, p2);
    int same = 0;
    for (int i = 0; i < 64; i++) same += nn_rng_u32(&a) == nn_rng_u32(&b);
    return same < 4;
}

START_TEST(every_part_of_the_key_counts)
{
    ck_assert(streams_differ(1, "hull", "x", 2, "hull", "x"));
    ck_assert(streams_differ(1, "hull", "x", 1, "wing", "x"));
    ck_assert(streams_differ(1, "hull", "x", 1, "hull", "y"));
    ck_assert(streams_differ(1, "ab", "c", 1, "a", "bc"));
    ck_assert(streams_differ(1, NULL, NULL, 1, "", "x"));
}
END_TEST

START_TEST(float_is_uniform_in_unit_interval)
{
    nn_rng r;
    nn_rng_init(&r, 7, "n", "p");
    int bins[10] = {0};
    const int n = 200000;
    for (int i = 0; i < n; i++) {
        double x = nn_rng_float(&r);
        ck_assert(x >= 0.0 && x < 1.0);
        bins[(int)(x * 10)]++;
    }
    for (int i = 0; i < 10; i++) ck_assert(fabs(bins[i] / (double)n - 0.1) < 0.005);
}
END_TEST

START_TEST(int_stays_in_interval)
{
    nn_rng r;
    nn_rng_init(&r, 9, "n", "p");
    int seen[5] = {0};
    for (int i = 0; i < 10000; i++) {
        int64_t k = nn_rng_int(&r, -2, 2);
        ck_assert(k >= -2 && k <= 2);
        seen[k + 2] = 1;
    }
    for (int i = 0; i < 5; i++) ck_assert(seen[i]);
    for (int i = 0; i < 1000; i++) {
        ck_assert_int_eq(nn_rng_int(&r, 5, 5), 5);
        int64_t big = nn_rng_int(&r, INT64_MIN, INT64_MAX);
        (void)big;
        int64_t top = nn_rng_int(&r, INT64_MAX - 1, INT64_MAX);
        ck_assert(top >= INT64_MAX - 1);
    }
}
END_TEST

int main(void)
{
    Suite *s = suite_create("rng");
    TCase *tc = tcase_create("streams");
    tcase_add_test(tc, same_key_same_stream);
    tcase_add_test(tc, every_part_of_the_key_counts);
    tcase_add_test(tc, float_is_uniform_in_unit_interval);
    tcase_add_test(tc, int_stays_in_interval);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
