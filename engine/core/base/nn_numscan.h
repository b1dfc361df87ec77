/* nn_numscan: decimal numbers read from text that need not end in a NUL (a
 * mapped file), with the values strtof and strtoll give.
 *
 * Owns: the fast path for plain decimals ("-12.3456", "5.", ".5", "1e-3"),
 * which covers every number nurnie writes, and the hand-over to strtof on a
 * terminated copy for anything else (hex, inf, nan, very long mantissas, big
 * exponents), so that every float is the one strtof reads, bit for bit. */
#ifndef NN_NUMSCAN_H
#define NN_NUMSCAN_H

#include <stddef.h>

/* The number at s (s < end; blanks already skipped), as strtof(s) reads it
 * when the text ends at `end`: *out set and the end of what was read
 * returned, or NULL when strtof would read nothing. The result may be
 * infinite or NaN, as strtof's may. */
const char *nn_scan_float(const char *s, const char *end, float *out);

/* The integer at s, as strtoll(s, .., 10) reads it: an optional sign, then
 * digits; a value past the range of long long saturates as strtoll's does.
 * NULL when there is no digit. */
const char *nn_scan_llong(const char *s, const char *end, long long *out);

#endif
