#include "nn_fmt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>

static const double nn_pow10[10] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};

/* Writes the decimal digits of v backwards ending just before `end`; returns the
 * first digit's position. */
static char *digits_back(char *end, uint64_t v)
{
    do {
        *--end = (char)('0' + v % 10);
        v /= 10;
    } while (v);
    return end;
}

/* The integer and fraction parts are rounded separately so that the scaled
 * value never has to fit in 64 bits (1e15 * 1e9 would not). Splitting is exact:
 * x - trunc(x) has no rounding error for a double. */
static int fmt_split(char *buf, double x, int prec)
{
    int neg = x < 0;
    double a = fabs(x);
    double ip = trunc(a);
    uint64_t scale = (uint64_t)nn_pow10[prec];
    uint64_t ipart = (uint64_t)ip;
    uint64_t frac = (uint64_t)floor((a - ip) * nn_pow10[prec] + 0.5);
    if (frac >= scale) { /* the fraction rounded up into the next unit */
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
        char *f = digits_back(p, frac);
        while (f > p - nfrac) *--f = '0'; /* leading zeros of the fraction */
        p = f;
        *--p = '.';
    }
    p = digits_back(p, ipart);
    if (neg && (ipart || nfrac)) *--p = '-'; /* never "-0" */
    int len = (int)(end - p);
    for (int i = 0; i < len; i++) buf[i] = p[i];
    buf[len] = '\0';
    return len;
}

int nn_fmt_fixed(char *buf, double x, int prec)
{
    if (prec < 0) prec = 0;
    if (prec > 9) prec = 9;
    if (!isfinite(x) || fabs(x) >= 1e15) {
        /* 17 significant digits round-trip any double exactly. */
        int n = snprintf(buf, 32, "%.*g", 17, x);
        return n < 0 ? 0 : n > 31 ? 31 : n;
    }
    return fmt_split(buf, x, prec);
}
