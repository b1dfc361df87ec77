/* nn_part_obj: the C face of the engine's one C++ file, a small adapter over
 * tinyobjloader (Debian's float build). It reads an OBJ into raw arrays and
 * checks what tinyobjloader itself is lenient about: coordinates it cannot
 * parse (it reads "nan" as 0), faces of fewer than three corners (it drops
 * them), zero and out-of-range vertex indices. Normals, texture coordinates,
 * lines, points, groups and materials are ignored; every face of every shape
 * is kept, in file order. Used by nn_part only. */
#ifndef NN_PART_OBJ_H
#define NN_PART_OBJ_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct nn_part_obj {
    float *pos;        /* x, y, z per vertex, as in the file */
    size_t nverts;
    uint32_t *counts;  /* corners per face */
    size_t nfaces;
    uint32_t *index;   /* 0-based vertex indices, face after face */
    size_t nindex;
} nn_part_obj;

/* The largest part file read, in bytes: a part of MAX_VERTS vertices fits. */
#define NN_PART_FILE_LIMIT (64L << 20)

/* Reads `path` into *out. 0, or -1 with *out empty and `msg` holding a whole
 * one-line message that starts with the path ("<path>: cannot read (...)",
 * "<path>:12: has a face of 5 corners ..."). More than `max_verts` vertices is
 * refused before tinyobjloader parses, so a huge file fails early. */
int nn_part_obj_read(const char *path, size_t max_verts, nn_part_obj *out, char *msg, size_t msg_size);

/* Frees the arrays and empties *o; an empty one is allowed. */
void nn_part_obj_free(nn_part_obj *o);

#ifdef __cplusplus
}
#endif

#endif
