#include "nn_matlist.h"

#include <stdlib.h>
#include <string.h>

static int grow(nn_matlist *l)
{
    int cap = l->cap ? 2 * l->cap : 16;
    char **names = realloc(l->names, (size_t)cap * sizeof *names);
    if (!names) return -1;
    l->names = names;
    float(*rgb)[3] = realloc(l->rgb, (size_t)cap * sizeof *rgb);
    if (!rgb) return -1;
    l->rgb = rgb;
    l->cap = cap;
    return 0;
}

int nn_matlist_note(nn_matlist *l, const nn_mesh *m, int id)
{
    const char *name = m->materials[id];
    for (int i = 0; i < l->n; i++)
        if (strcmp(l->names[i], name) == 0) return i;
    if (l->n == l->cap && grow(l) != 0) return -1;
    size_t len = strlen(name) + 1;
    if (!(l->names[l->n] = malloc(len))) return -1;
    memcpy(l->names[l->n], name, len);
    nn_mesh_color(m, id, l->rgb[l->n]);
    return l->n++;
}

void nn_matlist_free(nn_matlist *l)
{
    for (int i = 0; i < l->n; i++) free(l->names[i]);
    free(l->names);
    free(l->rgb);
    memset(l, 0, sizeof *l);
}
