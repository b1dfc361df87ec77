/* nn_glb: the binary glTF 2.0 writer (and a reader of its own output).
 *
 * Owns: one glTF node and mesh per chunk, named after it; an empty node per
 * socket (nn_socket) after them, socket_KIND_N, its extras kind, size and
 * direction; a primitive per
 * material the chunk uses; a glTF material per material name, in first-seen
 * order (baseColorFactor the chunk's colour for it, nn_mesh_color, turned from
 * display values into glTF's linear ones; metallic 0, roughness 0.8). Per
 * primitive an interleaved vertex view of 32 bytes a corner — POSITION (with
 * min/max), NORMAL (the face's: faces are flat, so vertices are split per face
 * corner), TEXCOORD_0 — and a view of uint32 triangle indices (quads split
 * along their first diagonal, in a mirrored chunk along the mirror image of
 * its original's), every offset 4-byte aligned, little-endian.
 *
 * Streamed: the binary chunk goes to a spool beside the output as chunks
 * arrive (nn_spool.h); the JSON is assembled at commit and both are written to
 * a temporary renamed into place, so a failed run leaves nothing and never
 * touches an existing file. A glb cannot pass 4 GiB; past it the writer fails.
 *
 * Positions are world space, Y up as the frames are (and as glTF wants); no
 * node transforms. TEXCOORD_0 is (u, 1 - v) of nn_uv.h: glTF's v runs down the
 * image and OBJ's up, so one texture lands alike in both.
 *
 * With instancing on, each solid of a chunk (nn_mesh.h) is written as an
 * instance of its unit shape (nn_proto.h) through EXT_mesh_gpu_instancing:
 * a shape's geometry once, a mesh per shape and material ("cuboid:hull"),
 * and under each chunk's node a child node per mesh it uses, with the
 * TRANSLATION, ROTATION and SCALE of its instances in the order they were
 * placed. The chunk's node keeps a mesh of its other faces (plates, pipes,
 * faces of a style's own). The extension is then required: a viewer that
 * lacks it refuses the file instead of drawing each shape once at the origin.
 * The shapes' UVs are their unit cube's, so a texture spans each solid once.
 *
 * With compression on, each primitive's corners and triangles go through
 * nn_glb_pack.h (quantized, welded, reordered, meshopt-encoded) and the BIN
 * holds the encoded streams; the views lie in a fallback buffer without bytes
 * (EXT_meshopt_compression). A chunk's node carries its dequantisation as its
 * translation and uniform scale; a placement takes in its shape's and undoes
 * its parent's, so world positions are as without compression. */
#ifndef NN_GLB_H
#define NN_GLB_H

#include "nn_error.h"
#include "nn_mesh.h"
#include "nn_tris.h"

typedef struct nn_glb_writer nn_glb_writer;

/* Starts writing `path`. NULL with err set on failure. */
nn_glb_writer *nn_glb_open(const char *path, nn_error *err);

/* Solids as instances (on) or as their faces (off, the default). */
void nn_glb_set_instancing(nn_glb_writer *w, int on);

/* With levels > 0 (--lod), each chunk is written at levels 0 .. levels of
 * detail (nn_lod.h): a node per level named CHUNK_LODk, level 0's in the
 * scene with the others as its MSFT_lod ids (and MSFT_screencoverage in its
 * extras). nn_glb_keep_levels, before the commit, keeps levels 0 .. kept
 * alone (0: a plain file of level 0, still named CHUNK_LOD0). */
void nn_glb_set_levels(nn_glb_writer *w, int levels);
void nn_glb_keep_levels(nn_glb_writer *w, int kept);

/* Quantized, meshopt-compressed buffers (on) or plain floats (off, the
 * default); set before the first chunk. */
void nn_glb_set_compress(nn_glb_writer *w, int on);

/* Appends a chunk (one without faces is skipped). 0, or -1 with err set. */
int nn_glb_write_mesh(nn_glb_writer *w, const nn_mesh *m, nn_error *err);

/* Writes the file and renames it into place. Frees w whatever happens; on
 * failure nothing is left. */
int nn_glb_commit(nn_glb_writer *w, nn_error *err);

/* Drops everything written and frees w. */
void nn_glb_abort(nn_glb_writer *w);

/* Reads a glb as nurnie writes it (triangles, float or quantized VEC3
 * POSITION, uint32 indices, meshopt-compressed views or not, node
 * transforms, baseColorFactor) into t, for a preview. 0, or -1 with err set. */
int nn_glb_read(const char *path, nn_tris *t, nn_error *err);

/* The same for level of detail `level` of a file written with levels (the
 * level-0 nodes' MSFT_lod ids; nn_glb_read reads level 0). A level the file
 * does not have is refused. */
int nn_glb_read_level(const char *path, int level, nn_tris *t, nn_error *err);

/* The same with every instanced primitive kept as a shape of t and its
 * instances as placements of it (nn_tris.h), not expanded: what nurnie
 * render draws, in memory that grows with the shapes and the placements. */
int nn_glb_read_placed(const char *path, nn_tris *t, nn_error *err);

/* Chunk m's triangles as nn_glb_read will read them back from a glb written
 * without instances, appended to a (the row's keep; precision is unused).
 * 0, or -1 out of memory. */
int nn_glb_keep(nn_tris_acc *a, const nn_mesh *m, int precision);

#endif
