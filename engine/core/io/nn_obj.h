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
#include "nn_file.h"
#include "nn_mesh.h"
#include "nn_relay.h"
#include "nn_tris.h"

typedef struct nn_obj_writer nn_obj_writer;

/* Starts writing `path` (the MTL goes beside it, same base name, ".mtl").
 * `precision` is the number of decimals (0..9). NULL with err set on failure. */
nn_obj_writer *nn_obj_open(const char *path, int precision, nn_error *err);

/* Appends a chunk. 0, or -1 with err set (I/O error). */
int nn_obj_write_mesh(nn_obj_writer *w, const nn_mesh *m, nn_error *err);

/* ---- Chunks formatted on the jobs' own threads, through an nn_relay on
 * nn_obj_file(w): the same bytes as nn_obj_write_mesh, made in parallel. ---- */

enum { NN_OBJ_COUNTS = NN_RELAY_COUNTS }; /* vertices, vt lines */

typedef struct nn_obj_chunk nn_obj_chunk;

/* Gets chunk m (which must outlive it) ready to format, on any thread, and
 * tells what it adds to the file's counts. NULL when out of memory. */
nn_obj_chunk *nn_obj_chunk_new(const nn_mesh *m, int precision, uint64_t counts[NN_OBJ_COUNTS]);

/* Its text, with indices after `before` (the counts of every chunk before it
 * in the file). 0, or -1 when the pen refused room. */
int nn_obj_chunk_format(nn_obj_chunk *c, const uint64_t before[NN_OBJ_COUNTS], nn_relay_pen *pen);
void nn_obj_chunk_free(nn_obj_chunk *c);

/* What nn_obj_write_mesh does besides the text, for a chunk formatted through
 * a relay: its materials for the MTL, and its counts. In file order, on the
 * writer's thread. 0, or -1 with err set (out of memory). */
int nn_obj_account(nn_obj_writer *w, const nn_mesh *m, const uint64_t counts[NN_OBJ_COUNTS], nn_error *err);

nn_file *nn_obj_file(nn_obj_writer *w);
int nn_obj_precision(const nn_obj_writer *w);

/* Writes the MTL for every material seen, flushes, and renames both temporary
 * files into place. Frees w whatever happens; on failure nothing is left. */
int nn_obj_commit(nn_obj_writer *w, nn_error *err);

/* Drops everything written and frees w. */
void nn_obj_abort(nn_obj_writer *w);

/* Reads an OBJ back into triangles (nn_obj_read.c): v and f lines, polygons as
 * fans, usemtl names matched to Kd in its mtllib, else light grey. Any OBJ, not
 * only nurnie's. An OBJ without faces is an error. 0, or -1 with err set. */
int nn_obj_read(const char *path, nn_tris *t, nn_error *err);

/* The same on `threads` threads (nn_obj_read uses every core): the file is
 * mapped and its ranges of lines parsed in parallel; the triangles are the
 * same whatever the count. A NUL byte, which a text file never has, is an
 * error. */
int nn_obj_read_threads(const char *path, int threads, nn_tris *t, nn_error *err);
/* ... with ranges of about `range_bytes` (the default is 8 MiB): tests cut a
 * small file into many. */
int nn_obj_read_split(const char *path, int threads, size_t range_bytes, nn_tris *t, nn_error *err);

/* Chunk m's triangles as nn_obj_read will read them back from an OBJ written
 * at `precision`, appended to a (the row's keep). 0, or -1 out of memory. */
int nn_obj_keep(nn_tris_acc *a, const nn_mesh *m, int precision);

#endif
