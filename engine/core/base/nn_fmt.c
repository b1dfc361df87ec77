#include "nn_fmt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static const double nn_pow10[10] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
static const uint32_t nn_pow10u[10] = {1,      10,      100,      1000,      10000,
                                       100000, 1000000, 10000000, 100000000, 1000000000};

/* "00" .. "99": one table load replaces a division per digit. */
static const char nn_pairs[200] = "00010203040506070809"
                                  "10111213141516171819"
                                  "20212223242526272829"
                                  "30313233343536373839"
                                  "40414243444546474849"
                                  "50515253545556575859"
                                  "60616263646566676869"
                                  "70717273747576777879"
                                  "80818283848586878889"
                                  "90919293949596979899";

/* Branch-free: the digit count of coordinates varies from call to call, and a
 * mispredicted branch costs more than the comparisons. */
static inline int count_digits(uint32_t v)
{
    return 1 + (v >= 10) + (v >= 100) + (v >= 1000) + (v >= 10000) + (v >= 100000) +
           (v >= 1000000) + (v >= 10000000) + (v >= 100000000) + (v >= 1000000000);
}

/* The output is not a pure function of x * 10^prec: the integer part is split
 * off exactly and only the fraction is scaled, its product rounded to a double,
 * then + 0.5, then floored. That is the format's defined output; keep it bit
 * for bit or OBJ files change. Splitting keeps the scaled value small (1e15 *
 * 1e9 would not fit 64 bits). The integer conversions are trunc and floor: the
 * values are non-negative and far below 2^63. */
static uint32_t round_split(double a, int prec, uint64_t *ipart)
{
    uint64_t ip = (uint64_t)(int64_t)a;
    double scaled = (a - (double)ip) * nn_pow10[prec];
    uint32_t frac = (uint32_t)(int64_t)(scaled + 0.5);
    if (frac >= nn_pow10u[prec]) { /* the fraction rounded up into the next unit */
        frac -= nn_pow10u[prec];
        ip++;
    }
    *ipart = ip;
    return frac;
}

/* --- The general path: any integer part, any precision. --- */

/* Writes exactly `n` digits of v (v < 10^n, leading zeros kept) backwards,
 * ending just before `end`. 32 bits so the divisions by 100 are cheap
 * multiplications. */
static void digits_back(char *end, uint32_t v, int n)
{
    for (; n >= 2; n -= 2) {
        end -= 2;
        memcpy(end, nn_pairs + 2 * (v % 100), 2);
        v /= 100;
    }
    if (n) end[-1] = (char)('0' + v);
}

/* Writes v without leading zeros at p; returns the end. v <= 1e15, so beyond
 * 32 bits it splits into a high part below 10^8 and eight low digits. */
static char *put_uint(char *p, uint64_t v)
{
    uint32_t hi = (uint32_t)v;
    int lo = 0;
    if (v > UINT32_MAX) {
        hi = (uint32_t)(v / 100000000);
        lo = 8;
    }
    int n = count_digits(hi);
    digits_back(p + n, hi, n);
    if (lo) digits_back(p + n + lo, (uint32_t)(v % 100000000), lo);
    return p + n + lo;
}

static int fmt_general(char *buf, int neg, uint64_t ipart, uint32_t frac, int prec)
{
    char *p = buf;
    if (neg) *p++ = '-';
    p = put_uint(p, ipart);
    if (frac) {
        *p++ = '.';
        digits_back(p + prec, frac, prec);
        p += prec;
        while (p[-1] == '0') p--; /* stops at frac's last non-zero digit */
    }
    *p = '\0';
    return (int)(p - buf);
}

/* --- The fast paths: no loops, no data-dependent branches. ---
 * Coordinates vary in sign, digit count and trailing zeros from call to call,
 * so the general path's branches mispredict often. Here the digits are looked
 * up in pairs into a word and stored whole, and the lengths are computed.
 * Stores run past the final length but stay within the first 19 bytes of buf,
 * no further than the general path's longest output for the same inputs. A
 * word's first byte in memory must be its lowest: little-endian only. */

static int little_endian(void)
{
    const uint16_t one = 1;
    unsigned char low;
    memcpy(&low, &one, 1);
    return low;
}

/* How many digits of a pair come before its trailing zeros: "00" 0, "50" 1,
 * "05" 2. */
static const unsigned char nn_pair_len[100] = {
    0, 2, 2, 2, 2, 2, 2, 2, 2, 2, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 1, 2, 2, 2, 2,
    2, 2, 2, 2, 2, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2,
    1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 1, 2, 2, 2, 2,
    2, 2, 2, 2, 2, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2};

/* The four digits of v < 10^4, leading zeros kept, as the bytes of a word. */
static inline uint64_t ascii4(uint32_t v)
{
    uint16_t hi, lo;
    memcpy(&hi, nn_pairs + 2 * (v / 100), 2);
    memcpy(&lo, nn_pairs + 2 * (v % 100), 2);
    return hi | (uint64_t)lo << 16;
}

/* How many of the four digits of v < 10^4 come before its trailing zeros. */
static inline int len4(uint32_t v)
{
    uint32_t lo = v % 100;
    return lo ? 2 + nn_pair_len[lo] : nn_pair_len[v / 100];
}

/* Writes the sign and the integer digits: the word `w` holds them after
 * `lead` leading zeros, which are shifted out. Returns the end. */
static inline char *put_int(char *buf, int neg, uint64_t w, int lead, int n)
{
    buf[0] = '-'; /* kept only when neg */
    char *p = buf + neg;
    w >>= 8 * lead;
    memcpy(p, &w, 8);
    return p + n;
}

/* Writes the point and the first `nfrac` fraction digits from the word `f` at
 * p, or nothing when nfrac is 0; then the NUL. The fraction is left-aligned in
 * f, so the padding only adds trailing zeros. Returns the length. */
static inline int put_frac(char *buf, char *p, uint64_t f, int nfrac)
{
    p[0] = '.';
    memcpy(p + 1, &f, 8);
    p += nfrac + (nfrac > 0);
    *p = '\0';
    return (int)(p - buf);
}

/* ipart < 10^4, prec <= 4: coordinates at the default precision, and UVs. */
static int fmt_fast4(char *buf, int neg, uint32_t ipart, uint32_t frac, int prec)
{
    int n = 1 + (ipart >= 10) + (ipart >= 100) + (ipart >= 1000);
    char *p = put_int(buf, neg, ascii4(ipart), 4 - n, n);
    frac *= nn_pow10u[4 - prec];
    return put_frac(buf, p, ascii4(frac), len4(frac));
}

/* ipart < 10^8, prec <= 8: the same with eight digits a part. */
static int fmt_fast8(char *buf, int neg, uint32_t ipart, uint32_t frac, int prec)
{
    int n = count_digits(ipart);
    uint64_t w = ascii4(ipart / 10000) | ascii4(ipart % 10000) << 32;
    char *p = put_int(buf, neg, w, 8 - n, n);
    frac *= nn_pow10u[8 - prec];
    uint32_t hi = frac / 10000, lo = frac % 10000;
    int nfrac = lo ? 4 + len4(lo) : len4(hi);
    return put_frac(buf, p, ascii4(hi) | ascii4(lo) << 32, nfrac);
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
    uint64_t ipart;
    uint32_t frac = round_split(fabs(x), prec, &ipart);
    int neg = (x < 0) & ((ipart | frac) != 0); /* never "-0"; & so no branch */
    if (little_endian() && prec <= 8 && ipart < 100000000) {
        if (prec <= 4 && ipart < 10000) return fmt_fast4(buf, neg, (uint32_t)ipart, frac, prec);
        return fmt_fast8(buf, neg, (uint32_t)ipart, frac, prec);
    }
    return fmt_general(buf, neg, ipart, frac, prec);
}

/* w in decimal at buf; returns the length. */
static int fmt_uint32(char *buf, uint32_t w)
{
    int n = count_digits(w);
    char *p = buf + n;
    while (w >= 100) {
        p -= 2;
        memcpy(p, nn_pairs + 2 * (w % 100), 2);
        w /= 100;
    }
    if (w >= 10) memcpy(p - 2, nn_pairs + 2 * w, 2);
    else p[-1] = (char)('0' + w);
    return n;
}

/* Below 10^8 (any OBJ of fewer vertices), as the float fast paths do: the
 * digits looked up in pairs into a word, its leading zeros shifted out, and
 * the word stored whole; else two digits per division, written in place from
 * the end (a copy of a length known only at run time is a call to memmove). */
int nn_fmt_uint(char *buf, uint64_t v)
{
    if (v < 100000000 && little_endian()) {
        uint32_t w = (uint32_t)v;
        int n = count_digits(w);
        uint64_t word = (ascii4(w / 10000) | ascii4(w % 10000) << 32) >> 8 * (8 - n);
        memcpy(buf, &word, 8);
        return n;
    }
    if (v <= UINT32_MAX) return fmt_uint32(buf, (uint32_t)v);
    /* Past 32 bits: the digits above the last eight, then those eight. */
    int n = nn_fmt_uint(buf, v / 100000000);
    digits_back(buf + n + 8, (uint32_t)(v % 100000000), 8);
    return n + 8;
}
