#include "nn_seeds.h"

#include <ctype.h>
#include <errno.h>
#include <stdlib.h>

enum { BAD_SYNTAX = -1, TOO_MANY = -2 };

/* A seed is a decimal number that fits 64 bits: no sign, no spaces. */
static int parse_seed(const char **s, uint64_t *out)
{
    if (!isdigit((unsigned char)**s)) return -1;
    errno = 0;
    char *end;
    unsigned long long v = strtoull(*s, &end, 10);
    if (errno == ERANGE) return -1;
    *out = v;
    *s = end;
    return 0;
}

/* Walks the list: the count of seeds (written to out unless it is NULL), or
 * BAD_SYNTAX, or TOO_MANY as soon as the count would pass max. */
static long walk(const char *text, size_t max, uint64_t *out)
{
    size_t n = 0;
    for (const char *s = text;;) {
        uint64_t a, b;
        if (parse_seed(&s, &a) != 0) return BAD_SYNTAX;
        b = a;
        if (*s == '-' && (s++, parse_seed(&s, &b) != 0)) return BAD_SYNTAX;
        if (b < a) return BAD_SYNTAX;
        if (b - a >= max || n + (b - a) >= max) return TOO_MANY;
        for (uint64_t k = a;; k++) {
            if (out) out[n] = k;
            n++;
            if (k == b) break;
        }
        if (*s == '\0') return (long)n;
        if (*s++ != ',') return BAD_SYNTAX;
    }
}

long nn_seeds_parse(const char *text, size_t max, uint64_t **seeds, nn_error *err)
{
    if (!max) max = NN_SEEDS_MAX;
    *seeds = NULL;
    /* Counted first, so that "1-999999999999" is refused before any memory. */
    long n = walk(text, max, NULL);
    if (n == TOO_MANY) return nn_error_set(err, "--seeds: '%s' gives more than %zu seeds", text, max);
    if (n < 0) return nn_error_set(err, "--seeds: '%s' is not a list of seeds such as 1-16, 3,7,9 or 42", text);
    if (!(*seeds = malloc((size_t)n * sizeof **seeds))) return nn_error_set(err, "--seeds: out of memory");
    return walk(text, max, *seeds);
}
