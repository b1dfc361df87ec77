/* nn_fmt: fast fixed-precision decimal formatting of floats for text output.
 * Round-trips within its precision: |parse(fmt(x)) - x| <= 0.5 * 10^-prec. */
#ifndef NN_FMT_H
#define NN_FMT_H

#include <stddef.h>

/* Writes x with `prec` decimals (0..9), trailing zeros trimmed (and the point
 * when nothing follows it), "-0" written as "0". `buf` needs 32 bytes; values
 * beyond 1e15 in magnitude or non-finite fall back to "%.*g". Returns the length
 * (no terminating NUL is counted, one is written). */
int nn_fmt_fixed(char *buf, double x, int prec);

#endif
