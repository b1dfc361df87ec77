#include "nn_strs.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int take(nn_strs *s, char *x)
{
    if (!x) return -1;
    if (s->n == s->cap) {
        int cap = s->cap ? s->cap * 2 : 8;
        char **v = realloc(s->v, sizeof *v * (size_t)cap);
        if (!v) {
            free(x);
            return -1;
        }
        s->v = v;
        s->cap = cap;
    }
    s->v[s->n++] = x;
    return 0;
}

int nn_strs_add(nn_strs *s, const char *x)
{
    return take(s, strdup(x));
}

int nn_strs_addf(nn_strs *s, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int len = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (len < 0) return -1;
    char *x = malloc((size_t)len + 1);
    if (!x) return -1;
    va_start(ap, fmt);
    vsnprintf(x, (size_t)len + 1, fmt, ap);
    va_end(ap);
    return take(s, x);
}

int nn_strs_extend(nn_strs *s, const nn_strs *other)
{
    for (int i = 0; i < other->n; i++)
        if (nn_strs_add(s, other->v[i]) != 0) return -1;
    return 0;
}

int nn_strs_has(const nn_strs *s, const char *x)
{
    for (int i = 0; i < s->n; i++)
        if (strcmp(s->v[i], x) == 0) return 1;
    return 0;
}

static int compare(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

void nn_strs_sort(nn_strs *s)
{
    if (s->n > 1) qsort(s->v, (size_t)s->n, sizeof *s->v, compare);
}

void nn_strs_free(nn_strs *s)
{
    for (int i = 0; i < s->n; i++) free(s->v[i]);
    free(s->v);
    s->v = NULL;
    s->n = s->cap = 0;
}
