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

/* The fraction is scaled in double arithmetic, rounded, then 0.5 added and
 * rounded again, so a double within an ulp of a tie can land on the other side
 * of it. The error then exceeds half a unit by about an ulp of x: within the
 * contract's float noise, and kept so output stays byte-identical with earlier
 * versions. Floats never get here: their scaled fraction is exact (24 + 21
 * bits), see exact_on_floats_at_every_precision. */
START_TEST(double_rounding_near_ties_is_kept)
{
    CK_FMT(0.33499999999999996, 2, "0.34"); /* exactly rounded: 0.33 */
    CK_FMT(-0.33499999999999996, 2, "-0.34");
    CK_FMT(0.00061580499999999998, 8, "0.00061581"); /* exactly rounded: 0.0006158 */
    CK_FMT(0.49999999999999994, 0, "1"); /* y + 0.5 rounds to 1: exactly rounded is 0 */
    CK_FMT(-0.49999999999999994, 0, "-1");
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

/* The implementation before the word-at-a-time rewrite, verbatim but for
 * names and comments: the rewrite must write the same bytes for every input. */
static const double old_pow10[10] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};

static char *old_digits_back(char *end, uint64_t v)
{
    do {
        *--end = (char)('0' + v % 10);
        v /= 10;
    } while (v);
    return end;
}

static int old_split(char *buf, double x, int prec)
{
    int neg = x < 0;
    double a = fabs(x);
    double ip = trunc(a);
    uint64_t scale = (uint64_t)old_pow10[prec];
    uint64_t ipart = (uint64_t)ip;
    uint64_t frac = (uint64_t)floor((a - ip) * old_pow10[prec] + 0.5);
    if (frac >= scale) {
        frac -= scale;
        ipart++;
    }
    int nfrac = prec;
    while (nfrac > 0 && frac % 10 == 0) {
        frac /= 10;
        nfrac--;
    }
    char tmp[48];
    char *end = tmp + sizeof tmp;
    char *p = end;
    if (nfrac > 0) {
        char *f = old_digits_back(p, frac);
        while (f > p - nfrac) *--f = '0';
        p = f;
        *--p = '.';
    }
    p = old_digits_back(p, ipart);
    if (neg && (ipart || nfrac)) *--p = '-';
    int len = (int)(end - p);
    for (int i = 0; i < len; i++) buf[i] = p[i];
    buf[len] = '\0';
    return len;
}

static int old_fmt_fixed(char *buf, double x, int prec)
{
    if (prec < 0) prec = 0;
    if (prec > 9) prec = 9;
    if (!isfinite(x) || fabs(x) >= 1e15) {
        int n = snprintf(buf, 32, "%.*g", 17, x);
        return n < 0 ? 0 : n > 31 ? 31 : n;
    }
    return old_split(buf, x, prec);
}

/* Same bytes and length as the old implementation, nothing written past the
 * 32 bytes. Plain tests with ck_abort_msg, like bad_shape, so that the loops
 * do not log hundreds of thousands of passed assertions. */
static void same_as_old(double x, int prec)
{
    char want[32], got[40];
    memset(got, 0x55, sizeof got);
    int nwant = old_fmt_fixed(want, x, prec), ngot = nn_fmt_fixed(got, x, prec);
    if (ngot != nwant || strcmp(got, want) != 0)
        ck_abort_msg("%.17g (%a) at %d decimals: %s (%d), was %s (%d)", x, x, prec, got, ngot, want,
                     nwant);
    for (size_t i = 32; i < sizeof got; i++)
        if (got[i] != 0x55) ck_abort_msg("%.17g at %d decimals: wrote past 32 bytes", x, prec);
}

static void same_both_signs(double x, int prec)
{
    same_as_old(x, prec);
    same_as_old(-x, prec);
}

/* x and the k doubles on each side of it. */
static void same_near(double x, int prec, int k)
{
    double lo = x, hi = x;
    same_both_signs(x, prec);
    for (int i = 0; i < k; i++) {
        lo = nextafter(lo, -INFINITY);
        hi = nextafter(hi, INFINITY);
        same_both_signs(lo, prec);
        same_both_signs(hi, prec);
    }
}

static double log_uniform(uint64_t *s, double lo, double hi)
{
    return pow(10.0, lo + (hi - lo) * uniform(s));
}

START_TEST(same_as_before_on_random_doubles)
{
    uint64_t seed = 0x243f6a8885a308d3u;
    for (int i = 0; i < 60000; i++) {
        int prec = (int)(xorshift(&seed) % 10);
        same_both_signs(log_uniform(&seed, -6, 15), prec);
    }
    /* Any bit pattern: NaNs, infinities, subnormals, huge values. */
    for (int i = 0; i < 20000; i++) {
        uint64_t bits = xorshift(&seed);
        double x;
        memcpy(&x, &bits, sizeof x);
        same_as_old(x, (int)(xorshift(&seed) % 10));
    }
}
END_TEST

START_TEST(same_as_before_on_floats)
{
    uint64_t seed = 0x13198a2e03707344u;
    for (int i = 0; i < 25000; i++) {
        int prec = i % 2 ? 4 : (int)(xorshift(&seed) % 10); /* 4 is the default */
        same_both_signs((float)((2 * uniform(&seed) - 1) * 1e4), prec);
        same_both_signs((float)uniform(&seed), prec);
        same_both_signs((float)log_uniform(&seed, -6, 15), prec);
    }
}
END_TEST

/* Just below, at and above the values that round up to the next unit, and the
 * exact multiples where the trailing zeros begin. */
START_TEST(same_as_before_near_rounding_boundaries)
{
    uint64_t seed = 0xa4093822299f31d0u;
    for (int i = 0; i < 6000; i++) {
        int prec = (int)(xorshift(&seed) % 10);
        double u = pow(10.0, -prec);
        double n = floor(log_uniform(&seed, 0, 15 + prec) * 0.999); /* n * u < 1e15 */
        same_near((n + 0.5) * u, prec, 3);
        same_near((n + 0.5) / pow(10.0, prec), prec, 1);
        same_near(n * u, prec, 1);
        same_near((float)((n + 0.5) * u), prec, 1);
    }
}
END_TEST

/* Where the implementation switches between its paths (integer parts of 10^4
 * and 10^8, 32 bits), the fallback at 1e15, and small integers, zero and values
 * too small to show, at every precision. */
START_TEST(same_as_before_at_thresholds)
{
    const double at[] = {0,   1,   10,  100, 1000,         1e4,  1e5, 1e6,
                         1e7, 1e8, 1e9, 4294967296.0, 1e10, 1e14, 1e15};
    uint64_t seed = 0x082efa98ec4e6c89u;
    for (int prec = -1; prec <= 10; prec++) {
        double u = pow(10.0, -(prec < 0 ? 0 : prec > 9 ? 9 : prec));
        for (size_t t = 0; t < sizeof at / sizeof at[0]; t++) {
            same_near(at[t], prec, 20);
            same_near(at[t] - 0.5 * u, prec, 20);
            for (int i = 0; i < 100; i++) same_both_signs(at[t] - 2 * u * uniform(&seed), prec);
        }
        for (int i = 0; i < 1000; i++) {
            same_both_signs((double)i, prec);
            same_both_signs(i / 1024.0, prec);
            same_both_signs(u * uniform(&seed), prec); /* tiny negatives round to "0" */
        }
        same_both_signs(5e-324, prec);
        same_both_signs(NAN, prec);
        same_both_signs(INFINITY, prec);
    }
}
END_TEST

/* printf's "%.*f" rounds the exact value, ties to even; trimmed like ours. */
static void printf_fixed(char *out, size_t size, double x, int prec)
{
    snprintf(out, size, "%.*f", prec, x);
    size_t n = strlen(out);
    if (strchr(out, '.')) {
        while (out[n - 1] == '0') out[--n] = '\0';
        if (out[n - 1] == '.') out[--n] = '\0';
    }
    if (strcmp(out, "-0") == 0) strcpy(out, "0");
}

/* Indices: every digit count, 0, the edges of 32 bits and UINT64_MAX, as
 * printf writes them; nothing written past the digits beyond buf's first 8
 * bytes. */
START_TEST(uint_as_printf)
{
    uint64_t v[200];
    int n = 0;
    v[n++] = 0, v[n++] = UINT32_MAX, v[n++] = (uint64_t)UINT32_MAX + 1, v[n++] = UINT64_MAX;
    for (uint64_t p = 1; n < 190 && p <= UINT64_MAX / 10; p *= 10) v[n++] = p - 1, v[n++] = p, v[n++] = p * 7 + 3;
    uint64_t seed = 99;
    while (n < 200) v[n++] = xorshift(&seed) >> (seed % 64);
    for (int i = 0; i < n; i++) {
        char got[32], want[32];
        memset(got, 'x', sizeof got);
        int len = nn_fmt_uint(got, v[i]);
        snprintf(want, sizeof want, "%llu", (unsigned long long)v[i]);
        ck_assert_int_eq(len, (int)strlen(want));
        ck_assert_msg(!memcmp(got, want, (size_t)len), "%s: '%.*s'", want, len, got);
        for (int k = len > 8 ? len : 8; k < 32; k++) ck_assert_msg(got[k] == 'x', "%s: byte %d written", want, k);
    }
}
END_TEST

START_TEST(exact_on_floats_at_every_precision)
{
    /* A float's fraction times 10^prec is exact in a double, so the output is
     * the exactly rounded decimal, ties away from zero: printf's, with a tie
     * moved one ulp away from zero so that it rounds the same way. */
    uint64_t seed = 0x452821e638d01377u;
    char b[32], ref[64];
    for (int i = 0; i < 50000; i++) {
        int prec = i % 10;
        float f = i % 3 ? (float)((2 * uniform(&seed) - 1) * 5000.0)
                        : (float)((2 * uniform(&seed) - 1) * log_uniform(&seed, -6, 7));
        double y = fabs((double)f) * pow(10.0, prec);
        double x = y - floor(y) == 0.5 ? nextafter(f, copysign(INFINITY, f)) : f;
        nn_fmt_fixed(b, f, prec);
        printf_fixed(ref, sizeof ref, x, prec);
        if (strcmp(b, ref) != 0)
            ck_abort_msg("%.9g at %d decimals: %s, exactly %s", (double)f, prec, b, ref);
    }
}
END_TEST

static Suite *fmt_suite(void)
{
    Suite *s = suite_create("fmt");
    TCase *tc = tcase_create("fixed");
    tcase_add_test(tc, trims_trailing_zeros);
    tcase_add_test(tc, uint_as_printf);
    tcase_add_test(tc, rounds_half_away_from_zero);
    tcase_add_test(tc, carries_into_integer_part);
    tcase_add_test(tc, negative_zero_is_zero);
    tcase_add_test(tc, large_and_non_finite_fall_back);
    tcase_add_test(tc, every_precision);
    tcase_add_test(tc, round_trips_a_million_values);
    tcase_add_test(tc, agrees_with_printf_on_floats);
    tcase_add_test(tc, double_rounding_near_ties_is_kept);
    tcase_add_test(tc, same_as_before_on_random_doubles);
    tcase_add_test(tc, same_as_before_on_floats);
    tcase_add_test(tc, same_as_before_near_rounding_boundaries);
    tcase_add_test(tc, same_as_before_at_thresholds);
    tcase_add_test(tc, exact_on_floats_at_every_precision);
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
