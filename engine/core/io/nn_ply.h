/* nn_ply: the binary little-endian PLY writer (and a reader of its own output).
 *
 * Owns: the layout — a vertex element (float x y z, float u v) with a vertex
 * per (vertex, UV projection) pair the faces use (nn_uv.h, as OBJ's vt), and a
 * face element (`list uchar int vertex_indices`, then `int material_index`),
 * quads kept as quads; the header names the materials in first-seen order as
 * `comment material N NAME R G B` (N the material_index, R G B the chunk's
 * colour for it, display values like an MTL's Kd). Chunks follow each other
 * with no boundary (PLY has no objects).
 *
 * Streamed: the header needs the counts, so vertices and faces are spooled
 * beside the output as chunks arrive (nn_spool.h) and copied after the header
 * at commit, into a temporary renamed into place: a failed run leaves nothing
 * and never touches an existing file. Indices are PLY ints: at most 2^31 - 1
 * vertices. */
#ifndef NN_PLY_H
#define NN_PLY_H

#include "nn_error.h"
#include "nn_mesh.h"
#include "nn_tris.h"

typedef struct nn_ply_writer nn_ply_writer;

/* Starts writing `path`. NULL with err set on failure. */
nn_ply_writer *nn_ply_open(const char *path, nn_error *err);

/* Appends a chunk. 0, or -1 with err set. */
int nn_ply_write_mesh(nn_ply_writer *w, const nn_mesh *m, nn_error *err);

/* Writes the header and the spooled elements, and renames the file into
 * place. Frees w whatever happens; on failure nothing is left. */
int nn_ply_commit(nn_ply_writer *w, nn_error *err);

/* Drops everything written and frees w. */
void nn_ply_abort(nn_ply_writer *w);

/* Reads a PLY as nurnie writes it (binary little-endian, float vertex
 * properties with x y z among them, faces of 3 or 4 int indices with an
 * optional int material_index) into t, polygons as fans, for a preview. 0, or
 * -1 with err set. */
int nn_ply_read(const char *path, nn_tris *t, nn_error *err);

#endif
