/* nn_fmt: fast fixed-precision decimal formatting of floats for text output.
 * Round-trips within its precision: |parse(fmt(x)) - x| <= 0.5 * 10^-prec. */
#ifndef NN_FMT_H
#define NN_FMT_H

#include <stddef.h>
#include <stdint.h>

/* Writes x with `prec` decimals (0..9), trailing zeros trimmed (and the point
 * when nothing follows it), "-0" written as "0". `buf` needs 32 bytes; values
 * beyond 1e15 in magnitude or non-finite fall back to "%.*g". Returns the length
 * (no terminating NUL is counted, one is written). Bytes of `buf` after the NUL
 * may be overwritten too (never past the 32): the fast paths store whole words.
 *
 * Rounding is half away from zero of the fraction x - trunc(x) scaled by
 * 10^prec in double arithmetic. For floats converted to double that product is
 * exact, so the result is the exactly rounded decimal; for other doubles within
 * an ulp of a tie it may land on the other side of it (0.33499999999999996 at
 * 2 decimals gives 0.34), still within the round-trip bound plus float noise. */
int nn_fmt_fixed(char *buf, double x, int prec);

/* v in decimal, with no NUL: face lines are mostly indices. `buf` needs 20
 * bytes, and bytes after the digits may be overwritten (at most 8 from buf's
 * start in all): the fast path stores a whole word. Returns the length. */
int nn_fmt_uint(char *buf, uint64_t v);

#endif
