/* Check suite for nn_numscan: every float is strtof's, bit for bit, and
 * every integer strtoll's, with the same end of what was read. */
#include <check.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_fmt.h"
#include "nn_numscan.h"

/* text read by nn_scan_float beside strtof: the same bits and the same end. */
static void expect_float(const char *text)
{
    size_t n = strlen(text);
    char *copy = malloc(n + 1); /* no NUL after the end: a mapped file has none */
    ck_assert_ptr_nonnull(copy);
    memcpy(copy, text, n);
    char *e;
    float want = strtof(text, &e);
    float got = 12345.0f;
    const char *end = nn_scan_float(copy, copy + n, &got);
    if (e == text) {
        ck_assert_msg(end == NULL, "'%s': read, strtof reads nothing", text);
    } else {
        ck_assert_msg(end != NULL, "'%s': nothing read, strtof reads %g", text, want);
        ck_assert_msg(end - copy == e - text, "'%s': %td bytes read, strtof %td", text, end - copy, e - text);
        uint32_t a, b;
        memcpy(&a, &got, 4), memcpy(&b, &want, 4);
        ck_assert_msg(a == b || (isnan(got) && isnan(want)), "'%s': %.9g (%08x), strtof %.9g (%08x)", text, got, a, want,
                      b);
    }
    free(copy);
}

START_TEST(edge_cases)
{
    static const char *const cases[] = {
        "0", "-0", "+0", "0.0", "-0.0e5", "1", "-1", "+1.5", ".5", "-.25", "5.", "5.e3", ".", "-", "+", "e5", "-e",
        "1e", "1e+", "1e-", "1E3", "1e-3x", "2.5E-2", "0x1p3", "0X10", "-0x1.8p1", "inf", "-INF", "nan", "infinity",
        "1e39", "-1e39", "1e-40", "1e-46", "3.4028234e38", "3.4028236e38", "1.17549435e-38", "1.4e-45",
        "123456789012345678901234", "0.1000000000000000055511151231257827", "0.000000000000000000000000000001",
        "16777216", "16777217", "16777218.5", "9007199254740993", "1e22", "1e23", "4.9406564584124654e-324",
        "0.30000001192092896", "0.3000000119209289551", "1.00000005960464477539", "1.0000000596046447753906250001",
        "1.000000059604644775390625", "3.14159265358979323846", "1e10", "1e11", "1e-10", "1e-11", "12345678e-15",
        "00000000000000000000001.5", "0.00000000000000000000000000000000000000000000000000001e60", "1e100000000",
        "1e-100000000", "7.038531e-26", "8.589973e9", "1 2", "1\t", "1#", "1/2", "-12.3456,7", "1..2", "1.2.3",
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) expect_float(cases[i]);
}
END_TEST

/* What the writer writes: nn_fmt_fixed of floats over a wide range, at every
 * precision; and decimals of random digits, exponents and lengths. */
START_TEST(written_and_random)
{
    uint64_t x = 88172645463325252u;
    char buf[64];
    for (int i = 0; i < 400000; i++) {
        x ^= x << 13, x ^= x >> 7, x ^= x << 17;
        uint32_t bits = (uint32_t)x;
        float f;
        memcpy(&f, &bits, 4);
        if (!isfinite(f)) continue;
        if (i & 1) f = (float)((double)(x >> 40) / (double)(1u << (x % 24)) - 3000.0); /* coordinate-like */
        nn_fmt_fixed(buf, f, (int)((x >> 59) % 10));
        expect_float(buf);
    }
    for (int i = 0; i < 300000; i++) {
        int n = 0;
        x ^= x << 13, x ^= x >> 7, x ^= x << 17;
        if (x & 1) buf[n++] = '-';
        int digits = 1 + (int)((x >> 8) % 22), point = (int)((x >> 16) % (uint64_t)(digits + 1));
        for (int k = 0; k < digits; k++) {
            x ^= x << 13, x ^= x >> 7, x ^= x << 17;
            if (k == point) buf[n++] = '.';
            buf[n++] = (char)('0' + x % 10);
        }
        if ((x >> 20) % 3 == 0) n += snprintf(buf + n, sizeof buf - (size_t)n, "e%d", (int)((x >> 24) % 90) - 45);
        buf[n] = 0;
        expect_float(buf);
    }
}
END_TEST

static void expect_llong(const char *text)
{
    size_t n = strlen(text);
    char *copy = malloc(n + 1);
    ck_assert_ptr_nonnull(copy);
    memcpy(copy, text, n);
    char *e;
    errno = 0;
    long long want = strtoll(text, &e, 10), got = 0;
    const char *end = nn_scan_llong(copy, copy + n, &got);
    if (e == text) ck_assert_msg(end == NULL, "'%s': read, strtoll reads nothing", text);
    else {
        ck_assert_msg(end && end - copy == e - text, "'%s': other end", text);
        ck_assert_msg(got == want, "'%s': %lld, strtoll %lld", text, got, want);
    }
    free(copy);
}

START_TEST(integers)
{
    static const char *const cases[] = {
        "0", "1", "-1", "+7", "12/3/4", "-12//3", "9223372036854775807", "9223372036854775808", "-9223372036854775808",
        "-9223372036854775809", "99999999999999999999999", "-99999999999999999999999", "", "-", "+", "/1", "x", "4294967296",
        "00012", "1 2"};
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) expect_llong(cases[i]);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("numscan");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, edge_cases);
    tcase_add_test(tc, written_and_random);
    tcase_add_test(tc, integers);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
