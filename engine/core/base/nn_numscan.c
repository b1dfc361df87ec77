#include "nn_numscan.h"

#include <limits.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static const float pow10f[11] = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f, 1e10f};
static const double pow10d[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                  1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

static int is_digit(char c) { return (unsigned)(c - '0') < 10u; }

/* strtof itself, on a terminated copy of the rest of the line: a number never
 * spans a newline, so the copy stops at one. */
static const char *slow_float(const char *s, const char *end, float *out)
{
    const char *nl = memchr(s, '\n', (size_t)(end - s));
    size_t n = (size_t)((nl ? nl : end) - s);
    char small[128], *buf = n < sizeof small ? small : malloc(n + 1);
    if (!buf) return NULL;
    memcpy(buf, s, n);
    buf[n] = 0;
    char *e;
    *out = strtof(buf, &e);
    size_t used = (size_t)(e - buf);
    if (buf != small) free(buf);
    return used ? s + used : NULL;
}

/* m * 10^e10 rounded once to a float, when that can be had from exact
 * operands: 0, else -1 for the slow path.
 *
 * m < 2^24 and |e10| <= 10: m and 10^|e10| are exact floats, and IEEE
 * division and multiplication round their exact result once.
 * m < 2^53 and |e10| <= 22: the same in double, then to float. Rounding twice
 * can differ from rounding once only when the double lands exactly on a
 * midpoint between two floats (a midpoint lying strictly between the exact
 * value and its nearest double would be a nearer double), so that case goes
 * to strtof. The results here are all normal floats. */
static int exact_float(uint64_t m, int e10, float *out)
{
    if (m < (1u << 24) && e10 >= -10 && e10 <= 10) {
        float f = (float)m;
        *out = e10 < 0 ? f / pow10f[-e10] : f * pow10f[e10];
        return 0;
    }
    if (m < (UINT64_C(1) << 53) && e10 >= -22 && e10 <= 22) {
        double d = (double)m;
        d = e10 < 0 ? d / pow10d[-e10] : d * pow10d[e10];
        uint64_t bits;
        memcpy(&bits, &d, sizeof bits);
        const uint64_t low = (UINT64_C(1) << 29) - 1; /* the 29 bits a float drops */
        if ((bits & low) == (UINT64_C(1) << 28)) return -1;
        *out = (float)d;
        return 0;
    }
    return -1;
}

const char *nn_scan_float(const char *s, const char *end, float *out)
{
    const char *p = s;
    int neg = 0;
    if (p < end && (*p == '-' || *p == '+')) neg = *p++ == '-';
    uint64_t m = 0;
    int nd = 0, e10 = 0, any = 0;
    for (; p < end && is_digit(*p); p++, any = 1) {
        unsigned d = (unsigned)(*p - '0');
        if (!m && !d) continue; /* leading zeros count for nothing */
        if (++nd > 19) return slow_float(s, end, out);
        m = 10 * m + d;
    }
    if (p < end && *p == '.') {
        for (p++; p < end && is_digit(*p); p++, any = 1) {
            unsigned d = (unsigned)(*p - '0');
            e10--;
            if (!m && !d) continue;
            if (++nd > 19) return slow_float(s, end, out);
            m = 10 * m + d;
        }
    }
    /* No digit ("inf", "nan", "."), or a hex float after its "0". */
    if (!any || (p < end && (*p == 'x' || *p == 'X'))) return slow_float(s, end, out);
    if (p < end && (*p == 'e' || *p == 'E')) {
        const char *q = p + 1;
        int eneg = 0;
        if (q < end && (*q == '-' || *q == '+')) eneg = *q++ == '-';
        if (q < end && is_digit(*q)) { /* else the 'e' is not part of the number */
            int x = 0;
            for (; q < end && is_digit(*q); q++)
                if (x < 100000) x = 10 * x + (*q - '0');
            e10 += eneg ? -x : x;
            p = q;
        }
    }
    float f;
    if (!m) f = 0.0f;
    else if (exact_float(m, e10, &f)) return slow_float(s, end, out);
    *out = neg ? -f : f;
    return p;
}

const char *nn_scan_llong(const char *s, const char *end, long long *out)
{
    const char *p = s;
    int neg = 0;
    if (p < end && (*p == '-' || *p == '+')) neg = *p++ == '-';
    if (p >= end || !is_digit(*p)) return NULL;
    /* Accumulated negative: LLONG_MIN has no positive twin. */
    long long v = 0;
    int over = 0;
    for (; p < end && is_digit(*p); p++) {
        int d = *p - '0';
        if (v < (LLONG_MIN + d) / 10) over = 1;
        else v = 10 * v - d;
    }
    if (over) *out = neg ? LLONG_MIN : LLONG_MAX;
    else if (neg) *out = v;
    else *out = v == LLONG_MIN ? LLONG_MAX : -v;
    return p;
}
