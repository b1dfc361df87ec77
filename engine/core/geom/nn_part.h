/* nn_part: kitbash parts — OBJ models loaded through tinyobjloader (behind a
 * small C++ adapter), normalised to the unit cube, and the run's library of
 * them, found through manifests and cached for the whole run.
 *
 * A part file is Y-up, as OBJ files usually are: its footprint lies in x and z,
 * its bottom at the smallest y. Normalised, a part's local coordinates are
 * s = x, t = -z, h = y, each scaled and shifted into [0, 1]; `aspect` keeps its
 * height over the larger footprint side, so it can be placed in proportion. */
#ifndef NN_PART_H
#define NN_PART_H

#include <stddef.h>
#include <stdint.h>

#include "nn_error.h"
#include "nn_mesh.h"
#include "nn_rect.h"

typedef struct nn_part_top {
    nn_rect r;       /* a flat region of the top, in the unit footprint */
    double h;        /* its height, in the unit cube's h */
} nn_part_top;

typedef struct nn_part {
    char *name;
    char **tags;
    int ntags;
    double aspect;   /* original height / larger original footprint side */
    nn_part_top *tops;
    int ntops;
    float *pos;      /* s, t, h per vertex, each in [0, 1] */
    size_t nverts;
    uint32_t *index; /* face corners */
    uint8_t *counts; /* corners per face: 3 or 4 */
    size_t nfaces;
    /* The original size `aspect` comes from: the x and z extents and the y
     * extent, or the manifest's "footprint" and "height" when it gives them.
     * Placing in proportion (the paper's copies in a row) needs width against
     * depth, which `aspect` alone does not tell. */
    double footprint[2];
    double height;
} nn_part;

typedef struct nn_kitbash nn_kitbash;

/* Loads one OBJ as a part (tags, tops none, aspect measured). NULL with err set:
 * "<path>: cannot read" / "has no faces" / "has a non-finite coordinate" /
 * "is flat: it has no height" / "has a face of N corners (parts take triangles
 * and quads)" / "has more than N vertices" / "the file is N bytes (...), larger
 * than the limit" (NN_PART_FILE_LIMIT, checked before reading). */
nn_part *nn_part_load(const char *path, const char *name, nn_error *err);
void nn_part_free(nn_part *p);

/* The library of every folder in order: a folder with manifest.json lists its
 * parts (see kitbash/manifest.json); a folder without one offers every *.obj in
 * it, named after the file. A later folder's part replaces an earlier one of
 * the same name. NULL with err set on the first part that cannot be loaded. */
nn_kitbash *nn_kitbash_load(const char *const *dirs, int ndirs, nn_error *err);
void nn_kitbash_free(nn_kitbash *kb);

int nn_kitbash_count(const nn_kitbash *kb);
const nn_part *nn_kitbash_get(const nn_kitbash *kb, int i);   /* in name order */
const nn_part *nn_kitbash_find(const nn_kitbash *kb, const char *name);
/* The part whose name is nearest `name` by edit distance (the first in
 * name order among equals), for "did you mean" messages; NULL when empty.
 * A NULL kb is an empty library for count, find and closest. */
const nn_part *nn_kitbash_closest(const nn_kitbash *kb, const char *name);

/* An instance of a part in a mesh: its unit cube stretched onto footprint r,
 * from height `base` to base + height. 0, or -1 with err set (nothing added). */
int nn_mesh_part(nn_mesh *m, const nn_part *p, nn_rect r, double base, double height, int material,
                 nn_error *err);

#endif
