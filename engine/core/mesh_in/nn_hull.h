/* nn_hull: a hull mesh (OBJ, glb or ply, as artists' tools write them) made
 * into a version-2 frame (docs/frames.md): planar regions become nodes,
 * rectangles or outlines on a grid aligned with the region's own lines;
 * curved and tiny parts are carried as the plain `surface`; symmetry, seams
 * and overlapping parts come from the mesh.
 *
 * The result is frame JSON text, which nn_frame_parse reads like any frame
 * file, so that `nurnie frame HULL -o frame.json` and `nurnie run STYLE HULL`
 * are the same frame. */
#ifndef NN_HULL_H
#define NN_HULL_H

#include <stddef.h>

#include "nn_error.h"

enum nn_hull_symmetry {
    NN_HULL_SYM_AUTO = 0, /* the best of x, y, z through the bounding box centre, if one matches */
    NN_HULL_SYM_X = 1,
    NN_HULL_SYM_Y = 2,
    NN_HULL_SYM_Z = 3,
    NN_HULL_SYM_NONE = 4,
};

/* Zero means default for every field. */
typedef struct nn_hull_opts {
    double angle;  /* degrees within which neighbouring faces merge into one region; 0: 1 */
    int symmetry;  /* enum nn_hull_symmetry; 0: auto */
    double scale;  /* every coordinate multiplied by it first; 0: 1 */
} nn_hull_opts;

/* 1 when `path` names a mesh this module reads (by its extension: .obj, .glb,
 * .ply, any case), else 0. */
int nn_hull_is_mesh(const char *path);

/* Reads the mesh at `path` and builds its frame: JSON text, malloc'd and
 * NUL-terminated, *len bytes. 0, or -1 with err set to one line naming the
 * file and what is wrong (and nothing allocated). */
int nn_hull_frame(const char *path, const nn_hull_opts *opts, char **json, size_t *len, nn_error *err);

#endif
