/* nn_hull_read: a hull mesh file (OBJ, glb, ply, chosen by its extension) read
 * into one nn_hull_mesh.
 *
 * Owns: the choice of reader, reading a file whole with a cap on its size, and
 * the readers' entry points (each in its own file: nn_hull_obj.c,
 * nn_hull_glb.c, nn_hull_ply.c). Every reader parses bytes from memory, so the
 * Check suites and the fuzz harness feed them buffers. */
#ifndef NN_HULL_READ_H
#define NN_HULL_READ_H

#include <stddef.h>

#include "nn_error.h"
#include "nn_hull_mesh.h"

/* A mesh file is at most this big (2^24 faces as binary ply or glb fit). */
#define NN_HULL_MAX_FILE ((size_t)1 << 30)

enum nn_hull_kind { NN_HULL_NOT_MESH = 0, NN_HULL_OBJ, NN_HULL_GLB, NN_HULL_PLY };

/* The kind by the path's extension (any case). */
int nn_hull_kind_of(const char *path);

/* Reads `path` into m (zeroed by the caller; m->path set to path). 0, or -1
 * with err "<path>: ..." and m freed. */
int nn_hull_read(const char *path, nn_hull_mesh *m, nn_error *err);

/* The readers over bytes in memory; m->path names the file in messages. Each
 * ends with nn_hull_mesh_check. On failure m may hold a part: free it. */
int nn_hull_read_obj(const char *data, size_t len, nn_hull_mesh *m, nn_error *err);
int nn_hull_read_glb(const unsigned char *data, size_t len, nn_hull_mesh *m, nn_error *err);
int nn_hull_read_ply(const unsigned char *data, size_t len, nn_hull_mesh *m, nn_error *err);

#endif
