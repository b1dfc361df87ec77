/* nn_format: the table of output formats — the one place that knows which
 * formats there are.
 *
 * Owns: each format's row (its name, extension, a line for --help, and the
 * functions that open, write a chunk, commit, abort and read a file back into
 * triangles, plus an optional parallel chunk formatter), the lookups by name
 * and by a path's extension, and every list of formats a user is shown.
 * A format is one file that defines its row (nn_obj.c's nn_format_obj, ...)
 * and one line in nn_format.c's table. Writers are atomic: a temporary beside
 * the output, renamed on commit, nothing left on failure or abort. */
#ifndef NN_FORMAT_H
#define NN_FORMAT_H

#include <stddef.h>
#include <stdint.h>

#include "nn_error.h"
#include "nn_file.h"
#include "nn_mesh.h"
#include "nn_relay.h"
#include "nn_tris.h"

/* How a writer is opened. Zero is the default of every field. */
typedef struct nn_format_opts {
    int precision; /* decimals of a text format's coordinates, 0..9 */
    int instances; /* keep solids as instances of their shapes (nn_proto.h) */
    int levels;    /* coarser levels of detail in the same file (nn_lod.h); 0: none */
    int compress;  /* quantized, compressed buffers (nn_glb_pack.h) */
} nn_format_opts;

/* A format whose jobs format their own chunks on many threads, through an
 * nn_relay on the writer's file, into the same bytes as write_mesh. */
typedef struct nn_format_chunks {
    /* Gets chunk m (which must outlive it) ready, on any thread, and tells
     * what it adds to the file's running counts. NULL when out of memory. */
    void *(*chunk_new)(void *writer, const nn_mesh *m, uint64_t counts[NN_RELAY_COUNTS]);
    /* Its bytes, after `before` (the counts of every chunk before it). 0, or
     * -1 when the pen refused room. */
    int (*chunk_format)(void *chunk, const uint64_t before[NN_RELAY_COUNTS], nn_relay_pen *pen);
    void (*chunk_free)(void *chunk);
    /* What write_mesh does besides the bytes, in file order on the writer's
     * thread. 0, or -1 with err set. */
    int (*account)(void *writer, const nn_mesh *m, const uint64_t counts[NN_RELAY_COUNTS], nn_error *err);
    nn_file *(*file)(void *writer);
} nn_format_chunks;

typedef struct nn_format {
    const char *name; /* "obj": --format's word */
    const char *ext;  /* ".obj", lower case */
    const char *help; /* what the file holds, for --help */
    void *(*open)(const char *path, const nn_format_opts *o, nn_error *err);
    int (*write_mesh)(void *writer, const nn_mesh *m, nn_error *err);
    int (*commit)(void *writer, nn_error *err); /* frees the writer whatever happens */
    void (*abort)(void *writer);                /* drops everything, frees the writer */
    /* Triangles back from a file (for previews); NULL: not readable. */
    int (*read)(const char *path, nn_tris *t, nn_error *err);
    /* ... at a level of detail of a file that holds them (NULL: levels are files apart). */
    int (*read_level)(const char *path, int level, nn_tris *t, nn_error *err);
    /* The same with instances kept as shapes and placements (nn_tris.h), for
     * the renderer; NULL: read expands them (or there are none). */
    int (*read_placed)(const char *path, nn_tris *t, nn_error *err);
    /* Chunk m's triangles as `read` will get them back from the file written
     * at `precision` (without instances), appended to a: what --preview
     * renders of the faces other than solids (nn_keep.h), so that it need not
     * read the file. NULL: the positions as they are (nn_glb_keep). 0, or -1
     * when out of memory. */
    int (*keep)(nn_tris_acc *a, const nn_mesh *m, int precision);
    const nn_format_chunks *chunks; /* NULL: written on one thread */
    int instances;                  /* 1: honours nn_format_opts.instances */
    int levels;                     /* 1: honours nn_format_opts.levels (one file, every level) */
    void (*keep_levels)(void *writer, int kept); /* ... and keeps levels 0 .. kept alone */
    int compress;                   /* 1: honours nn_format_opts.compress */
} nn_format;

/* The rows, in the order every list shows them. */
int nn_format_count(void);
const nn_format *nn_format_at(int i);

/* The format named `name`, or by the extension of `path` (".obj" and so on,
 * after a name); NULL for none. */
const nn_format *nn_format_by_name(const char *name);
const nn_format *nn_format_by_path(const char *path);

/* Lists for messages, into buf (always terminated):
 *   NN_LIST_BAR   "obj|glb|ply"
 *   NN_LIST_OR    "obj, glb or ply"
 *   NN_LIST_EXTS  ".obj, .glb or .ply"
 * `instances_only` keeps the rows that keep instances. */
enum nn_format_list { NN_LIST_BAR, NN_LIST_OR, NN_LIST_EXTS };
const char *nn_format_list(char *buf, size_t n, enum nn_format_list how, int instances_only);

/* The same, of the rows that compress. */
const char *nn_format_list_compress(char *buf, size_t n, enum nn_format_list how);

extern const nn_format nn_format_obj, nn_format_glb, nn_format_ply;

#endif
