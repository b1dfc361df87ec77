#include "nn_format.h"

#include <stdio.h>
#include <string.h>

/* The table. A new format: its file defines its row; one line here. */
static const nn_format *const FORMATS[] = {
    &nn_format_obj,
    &nn_format_glb,
    &nn_format_ply,
};
enum { NFORMATS = sizeof FORMATS / sizeof FORMATS[0] };

int nn_format_count(void) { return NFORMATS; }
const nn_format *nn_format_at(int i) { return i >= 0 && i < NFORMATS ? FORMATS[i] : NULL; }

const nn_format *nn_format_by_name(const char *name)
{
    for (int i = 0; name && i < NFORMATS; i++)
        if (strcmp(name, FORMATS[i]->name) == 0) return FORMATS[i];
    return NULL;
}

const nn_format *nn_format_by_path(const char *path)
{
    if (!path) return NULL;
    size_t n = strlen(path);
    const char *slash = strrchr(path, '/');
    size_t base = slash ? (size_t)(slash - path) + 1 : 0;
    for (int i = 0; i < NFORMATS; i++) {
        size_t e = strlen(FORMATS[i]->ext);
        if (n > base + e && strcmp(path + n - e, FORMATS[i]->ext) == 0) return FORMATS[i]; /* a name before it */
    }
    return NULL;
}

/* The rows kept: all (0), those that keep instances (1), those that compress (2). */
static const char *list_of(char *buf, size_t n, enum nn_format_list how, int only)
{
    const nn_format *rows[NFORMATS];
    int k = 0;
    for (int i = 0; i < NFORMATS; i++)
        if (!only || (only == 1 ? FORMATS[i]->instances : FORMATS[i]->compress)) rows[k++] = FORMATS[i];
    size_t len = 0;
    if (n) buf[0] = 0;
    for (int i = 0; i < k && len < n; i++) {
        const char *sep = i == 0 ? "" : how == NN_LIST_BAR ? "|" : i == k - 1 ? " or " : ", ";
        int w = snprintf(buf + len, n - len, "%s%s", sep, how == NN_LIST_EXTS ? rows[i]->ext : rows[i]->name);
        if (w < 0) break;
        len += (size_t)w;
    }
    return buf;
}

const char *nn_format_list(char *buf, size_t n, enum nn_format_list how, int instances_only)
{
    return list_of(buf, n, how, instances_only ? 1 : 0);
}

const char *nn_format_list_compress(char *buf, size_t n, enum nn_format_list how) { return list_of(buf, n, how, 2); }
