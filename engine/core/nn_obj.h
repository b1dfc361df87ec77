/* nn_obj: the OBJ + MTL writer.
 *
 * Owns: streaming mesh chunks to a temporary file beside the output, one `o`
 * per chunk, `usemtl` where the material changes, quads kept as quads, a `vt`
 * per (vertex, UV projection) pair the faces use with `f v/vt` corners
 * (nn_uv.h), and the
 * commit that writes the MTL and renames both into place, so that a failed run
 * never leaves a partial file nor touches an existing one. */
#ifndef NN_OBJ_H
#define NN_OBJ_H

#include <stdint.h>

#include "nn_error.h"
#include "nn_mesh.h"

typedef struct nn_obj_writer nn_obj_writer;

/* Starts writing `path` (the MTL goes beside it, same base name, ".mtl").
 * `precision` is the number of decimals (0..9). NULL with err set on failure. */
nn_obj_writer *nn_obj_open(const char *path, int precision, nn_error *err);

/* Appends a chunk. 0, or -1 with err set (I/O error). */
int nn_obj_write_mesh(nn_obj_writer *w, const nn_mesh *m, nn_error *err);

/* Writes the MTL for every material seen, flushes, and renames both temporary
 * files into place. Frees w whatever happens; on failure nothing is left. */
int nn_obj_commit(nn_obj_writer *w, nn_error *err);

/* Drops everything written and frees w. */
void nn_obj_abort(nn_obj_writer *w);

#endif
