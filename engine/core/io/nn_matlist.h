/* nn_matlist: the materials a writer has met, in first-seen order, each with
 * the colour of the chunk that first used it: what an MTL, a glb's materials
 * and a ply's material indices are written from. */
#ifndef NN_MATLIST_H
#define NN_MATLIST_H

#include "nn_mesh.h"

typedef struct nn_matlist {
    char **names;
    float (*rgb)[3];
    int n, cap;
} nn_matlist;

/* The list's index of material `id` of chunk m, added on first sight; -1
 * when out of memory. */
int nn_matlist_note(nn_matlist *l, const nn_mesh *m, int id);

void nn_matlist_free(nn_matlist *l);

#endif
