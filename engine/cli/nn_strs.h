/* nn_strs: a growable list of owned strings — the pack commands' common
 * currency (folders, file names, report lines read back from Lua). */
#ifndef NN_STRS_H
#define NN_STRS_H

#include "nn_error.h"

typedef struct nn_strs {
    char **v;
    int n, cap;
} nn_strs;

/* Appends a copy of s (or the formatted text). 0, or -1 out of memory. */
int nn_strs_add(nn_strs *s, const char *x);
int nn_strs_addf(nn_strs *s, const char *fmt, ...) NN_PRINTF(2, 3);
/* Appends every string of other. */
int nn_strs_extend(nn_strs *s, const nn_strs *other);
/* 1 when x is in the list. */
int nn_strs_has(const nn_strs *s, const char *x);
/* Sorts the list by strcmp. */
void nn_strs_sort(nn_strs *s);
/* Frees every string and the list; the list is empty and usable after. */
void nn_strs_free(nn_strs *s);

#endif
