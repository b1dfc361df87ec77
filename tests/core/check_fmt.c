/* Check suite for nn_fmt: fixed-precision formatting that round-trips. */
#include <check.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_fmt.h"

static const char *fmt(char *buf, double x, int prec)
{
    int n = nn_fmt_fixed(buf, x, prec);
    ck_assert_int_eq(n, (int)strlen(buf));
    return buf;
}

#define CK_FMT(x, prec, want)                                                                    \
    do {                                                                                         \
        char b_[32];                                                                             \
        ck_assert_str_eq(fmt(b_, (x), (prec)), (want));                                          \
    } while (0)

START_TEST(trims_trailing_zeros)
{
    CK_FMT(1.5, 6, "1.5");
    CK_FMT(2.0, 6, "2");
    CK_FMT(-0.25, 6, "-0.25");
    CK_FMT(100.0, 3, "100");
    CK_FMT(10.5, 4, "10.5");
    CK_FMT(0.1, 1, "0.1");
    CK_FMT(0.05, 6, "0.05");
    CK_FMT(1.000001, 6, "1.000001");
    CK_FMT(1.0000001, 6, "1");
    CK_FMT(123456.0, 0, "123456");
}
END_TEST

START_TEST(rounds_half_away_from_zero)
{
    CK_FMT(0.125, 2, "0.13"); /* exact in binary: a true tie */
    CK_FMT(-0.125, 2, "-0.13");
    CK_FMT(2.5, 0, "3");
    CK_FMT(-2.5, 0, "-3");
    CK_FMT(0.5, 0, "1");
    CK_FMT(1.23456789, 3, "1.235");
    CK_FMT(2.675, 2, "2.67"); /* 2.675 is 2.67499999... as a double */
}
END_TEST

START_TEST(carries_into_integer_part)
{
    CK_FMT(0.9999999, 3, "1");
    CK_FMT(9.9996, 3, "10");
    CK_FMT(-19.99999, 2, "-20");
    CK_FMT(999.9999999999, 9, "1000");
    CK_FMT(0.0009, 3, "0.001");
    CK_FMT(0.0104, 3, "0.01");
}
END_TEST

START_TEST(negative_zero_is_zero)
{
    CK_FMT(-0.0, 3, "0");
    CK_FMT(0.0, 3, "0");
    CK_FMT(-0.0001, 2, "0");
    CK_FMT(-0.4, 0, "0");
    CK_FMT(-0.00000000049, 9, "0");
    CK_FMT(-0.0000000005, 9, "-0.000000001");
}
END_TEST

START_TEST(large_and_non_finite_fall_back)
{
    char b[32];
    double vals[] = {1e15, -1e15, 1e20, -3.4028234663852886e38, 123456789012345678.0, 1.5e300};
    for (size_t i = 0; i < sizeof vals / sizeof vals[0]; i++) {
        fmt(b, vals[i], 3);
        ck_assert_msg(strtod(b, NULL) == vals[i], "%.17g written as %s", vals[i], b);
    }
    CK_FMT(1e15, 3, "1000000000000000");
    fmt(b, NAN, 3);
    ck_assert_msg(strstr(b, "nan") != NULL, "NaN written as %s", b);
    CK_FMT(INFINITY, 3, "inf");
    CK_FMT(-INFINITY, 3, "-inf");
    /* Just below the fallback, the fast path must not overflow its integers. */
    fmt(b, 999999999999999.875, 9);
    ck_assert_double_eq(strtod(b, NULL), 999999999999999.875);
    fmt(b, -987654321098765.4, 9);
    ck_assert_double_eq_tol(strtod(b, NULL), -987654321098765.4, 1e-9);
}
END_TEST

START_TEST(every_precision)
{
    const char *third[10] = {"0",      "0.3",      "0.33",      "0.333",      "0.3333",
                             "0.33333", "0.333333", "0.3333333", "0.33333333", "0.333333333"};
    const char *neg[10] = {"-2",        "-1.7",       "-1.67",      "-1.667",        "-1.6667",
                           "-1.66667", "-1.666667", "-1.6666667", "-1.66666667", "-1.666666667"};
    for (int p = 0; p <= 9; p++) {
        CK_FMT(1.0 / 3.0, p, third[p]);
        CK_FMT(-5.0 / 3.0, p, neg[p]);
        CK_FMT(7.0, p, "7");
    }
}
END_TEST

static uint64_t xorshift(uint64_t *s)
{
    uint64_t x = *s;
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return *s = x;
}

static double uniform(uint64_t *s) { return (double)(xorshift(s) >> 11) * 0x1p-53; }

/* Shape of the text: no trailing zeros, no "-0", at most prec decimals.
 * Plain tests rather than ck_assert: Check logs every assertion it passes,
 * which would dominate a million-iteration loop. */
static int bad_shape(const char *b, int n, int prec)
{
    const char *dot = strchr(b, '.');
    if (n != (int)strlen(b) || strcmp(b, "-0") == 0) return 1;
    return dot && ((int)strlen(dot + 1) > prec || b[n - 1] == '0' || b[n - 1] == '.');
}

START_TEST(round_trips_a_million_values)
{
    uint64_t seed = 0x9e3779b97f4a7c15u;
    char b[32];
    for (int i = 0; i < 1000000; i++) {
        int prec = (int)(xorshift(&seed) % 10);
        double mag = pow(10.0, -10.0 + 25.0 * uniform(&seed)); /* 1e-10 .. 1e15 */
        double x = (2 * uniform(&seed) - 1) * mag;
        if (fabs(x) >= 1e15) continue;
        int n = nn_fmt_fixed(b, x, prec);
        double back = strtod(b, NULL);
        /* Half a unit of the last place, plus the rounding of the double
         * arithmetic and of strtod itself. */
        double tol = 0.5 * pow(10.0, -prec) * (1 + 1e-6) + 2 * fabs(nextafter(x, INFINITY) - x);
        if (!(fabs(back - x) <= tol))
            ck_abort_msg("%.17g at %d decimals written as %s", x, prec, b);
        if (bad_shape(b, n, prec)) ck_abort_msg("%.17g at %d decimals: badly shaped %s", x, prec, b);
    }
}
END_TEST

START_TEST(agrees_with_printf_on_floats)
{
    /* Vertices are floats: f * 1e6 is exact in a double (24 + 14 bits), so the
     * result must match printf's exact rounding, except on exact ties where
     * printf rounds to even and we round away from zero. */
    uint64_t seed = 12345;
    char b[32], ref[64];
    for (int i = 0; i < 100000; i++) {
        float f = (float)((2 * uniform(&seed) - 1) * 5000.0);
        int prec = 6;
        nn_fmt_fixed(b, f, prec);
        snprintf(ref, sizeof ref, "%.*f", prec, (double)f);
        double y = fabs((double)f) * 1e6;
        if (y - floor(y) == 0.5) {
            if (!(fabs(strtod(b, NULL)) > fabs((double)f)))
                ck_abort_msg("tie %.9g not rounded away from zero: %s", (double)f, b);
            continue;
        }
        if (strtod(b, NULL) != strtod(ref, NULL)) ck_abort_msg("%.9g: %s vs %s", (double)f, b, ref);
    }
}
END_TEST

static Suite *fmt_suite(void)
{
    Suite *s = suite_create("fmt");
    TCase *tc = tcase_create("fixed");
    tcase_add_test(tc, trims_trailing_zeros);
    tcase_add_test(tc, rounds_half_away_from_zero);
    tcase_add_test(tc, carries_into_integer_part);
    tcase_add_test(tc, negative_zero_is_zero);
    tcase_add_test(tc, large_and_non_finite_fall_back);
    tcase_add_test(tc, every_precision);
    tcase_add_test(tc, round_trips_a_million_values);
    tcase_add_test(tc, agrees_with_printf_on_floats);
    tcase_set_timeout(tc, 60);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(fmt_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
