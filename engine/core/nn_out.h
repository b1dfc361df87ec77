/* nn_out: the mesh output front — one writer API over the formats.
 *
 * Owns: the formats' names and extensions, choosing a format by a path's
 * extension, dispatching open / write_mesh / commit / abort to nn_obj, nn_glb
 * or nn_ply, and rendering a written file for a preview whatever its format.
 * Every format is atomic (a temporary beside the output, renamed on commit,
 * nothing left on failure or abort) and carries UVs on every face (nn_uv.h).
 * `precision` is the decimals of OBJ's text; glb and ply write raw floats. */
#ifndef NN_OUT_H
#define NN_OUT_H

#include "nn_error.h"
#include "nn_mesh.h"
#include "nn_obj.h"
#include "nn_render.h"

enum nn_format { NN_FORMAT_OBJ = 0, NN_FORMAT_GLB = 1, NN_FORMAT_PLY = 2, NN_FORMATS = 3 };

/* The format named "obj", "glb" or "ply", or -1. */
int nn_out_format_by_name(const char *name);

/* The format of a path by its extension (".obj", ".glb", ".ply", lower case),
 * or -1 when it has none of them. */
int nn_out_format_by_path(const char *path);

/* "obj", ".obj" and so on; "obj|glb|ply" for messages and usage. */
const char *nn_out_format_name(int format);
const char *nn_out_format_ext(int format);
const char *nn_out_format_names(void);

typedef struct nn_out_writer nn_out_writer;

/* Starts writing `path` in `format` (an nn_format; OBJ also writes its MTL
 * beside it). precision: 0..9. NULL with err set on failure. */
nn_out_writer *nn_out_open(const char *path, int format, int precision, nn_error *err);

/* Keeps solids as instances of their shapes (nn_glb.h); -1 with err set for
 * a format other than glb. */
int nn_out_instances(nn_out_writer *w, const char *path, nn_error *err);

/* Appends a chunk. 0, or -1 with err set. */
int nn_out_write_mesh(nn_out_writer *w, const nn_mesh *m, nn_error *err);

/* The OBJ writer inside, for formatting chunks on many threads (nn_obj.h), or
 * NULL for the formats that are written on one. */
nn_obj_writer *nn_out_obj(nn_out_writer *w);

/* Finishes and renames into place. Frees w whatever happens; on failure
 * nothing is left. */
int nn_out_commit(nn_out_writer *w, nn_error *err);

/* Drops everything written and frees w; NULL is allowed. */
void nn_out_abort(nn_out_writer *w);

/* Renders the file `path` written in `format` (as nurnie render does an OBJ).
 * 0, or -1 with err set. */
int nn_out_render(const char *path, int format, const char *png, const nn_render_opts *o, nn_error *err);

#endif
