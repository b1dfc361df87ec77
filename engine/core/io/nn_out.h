/* nn_out: the mesh output front — one writer over whichever format's row
 * (nn_format.h) the output names.
 *
 * Owns: opening a row's writer with the run's options (refusing what the row
 * cannot do, such as instances), passing chunks on, the commit and abort, and
 * handing out the row's parallel chunk formatter when it has one; and, when
 * asked, keeping every chunk for a preview rendered from memory: its solids
 * as placements of unit shapes, its other faces as the file will give them
 * back (the row's keep; nn_keep.h). */
#ifndef NN_OUT_H
#define NN_OUT_H

#include "nn_error.h"
#include "nn_format.h"
#include "nn_mesh.h"

typedef struct nn_out_writer nn_out_writer;

/* Starts writing `path` in format f. NULL with err set on failure (a bad
 * option for f among them). */
nn_out_writer *nn_out_open(const char *path, const nn_format *f, const nn_format_opts *o, nn_error *err);

/* Levels of detail in files of their own (--lod-files, --budget): n
 * writers, level k of every chunk into paths[k] (nn_lod_view), on the
 * writer's thread; the paths may be one (each writer has a temporary of its
 * own). NULL with err set. */
nn_out_writer *nn_out_open_levels(const char *const *paths, int n, const nn_format *f, const nn_format_opts *o,
                                  nn_error *err);

/* Before the commit: only levels from .. to are committed (levels apart),
 * or kept in the one file (levels in one glb: from is 0). */
void nn_out_keep_levels(nn_out_writer *w, int from, int to);

/* Seconds spent so far writing level k apart (its views included); 0 for
 * levels in one file. */
double nn_out_level_seconds(const nn_out_writer *w, int k);

/* Appends a chunk. 0, or -1 with err set. */
int nn_out_write_mesh(nn_out_writer *w, const nn_mesh *m, nn_error *err);

/* The format's parallel chunk formatter and the writer it works on, or NULL
 * for a format that is written on one thread. */
const nn_format_chunks *nn_out_chunks(nn_out_writer *w, void **writer);

/* From now on every chunk written (or accounted for) is also kept in a
 * (nn_keep_chunk), whatever the format and with instances or not. 0. */
int nn_out_keep_tris(nn_out_writer *w, nn_tris_acc *a);

/* What a chunk formatted by the jobs (nn_out_chunks) adds besides its bytes,
 * in file order: the row's account, and the kept triangles. */
int nn_out_account(nn_out_writer *w, const nn_mesh *m, const uint64_t counts[NN_RELAY_COUNTS], nn_error *err);

/* Finishes and renames into place. Frees w whatever happens; on failure
 * nothing is left. */
int nn_out_commit(nn_out_writer *w, nn_error *err);

/* Drops everything written and frees w; NULL is allowed. */
void nn_out_abort(nn_out_writer *w);

#endif
