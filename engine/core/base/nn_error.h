/* nn_error: the one-line error message every core function fills on failure.
 * Core code never prints and never exits; it returns a status (or NULL) and
 * leaves a message here that the caller shows as it is. */
#ifndef NN_ERROR_H
#define NN_ERROR_H

#include <stddef.h>

#define NN_ERROR_MAX 512

typedef struct nn_error {
    char msg[NN_ERROR_MAX];
} nn_error;

#if defined(__GNUC__)
#define NN_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define NN_PRINTF(a, b)
#endif

/* Sets the message (printf-style). A NULL err is allowed and ignored. Returns -1
 * so that failing paths can `return nn_error_set(err, ...);`. */
int nn_error_set(nn_error *err, const char *fmt, ...) NN_PRINTF(2, 3);

/* "<path>: <where><message>": how a reader names the file and the place in it
 * ("node 3 'wing': "; where may be ""). Returns -1. */
int nn_error_at(nn_error *err, const char *path, const char *where, const char *fmt, ...) NN_PRINTF(4, 5);

#endif
