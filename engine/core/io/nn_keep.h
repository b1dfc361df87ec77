/* nn_keep: what a preview (or a contact sheet) keeps of a chunk.
 *
 * Owns: splitting a chunk into its plain faces (plates, pipes, tiles: kept as
 * triangles by the format's own keep, as its reader would get them back, an
 * OBJ's as the fans of nn_keep_fans; or, for a contact sheet, which reads no
 * file back, as they are in memory, nn_keep_faces) and its solids (boxes,
 * wedges, cylinders, cones, pyramids, kitbash parts: kept as placements of
 * their unit shapes, each shape built once, nn_proto.h), so that the memory
 * grows with the number of distinct shapes and of solids, not with the
 * solids' triangles; and the affine map of a solid. */
#ifndef NN_KEEP_H
#define NN_KEEP_H

#include "nn_mesh.h"
#include "nn_tris.h"

/* A format's keep of a chunk's triangles (nn_format.keep). */
typedef int (*nn_keep_fn)(nn_tris_acc *a, const nn_mesh *m, int precision);

/* Appends chunk m to a: its solids as placements (with `places`; else as
 * their faces), its other faces through `plain` (NULL: as nn_glb_keep keeps
 * them, the positions as they are). 0, or -1 when out of memory. */
int nn_keep_chunk(nn_tris_acc *a, const nn_mesh *m, nn_keep_fn plain, int precision, int places);

/* How a reader gets a number of the chunk back: a position's coordinate at
 * `precision`, or a colour's channel. */
typedef float (*nn_keep_round_fn)(float x, int precision);

/* Appends chunk m's faces as fans in face order, each material noted (by
 * name, with the chunk's colour) on its first use, the positions and the
 * colours' channels through `pos` and `rgb` (NULL: as they are): the keep of
 * formats whose reader splits faces so (OBJ). 0, or -1 when out of memory. */
int nn_keep_fans(nn_tris_acc *a, const nn_mesh *m, int precision, nn_keep_round_fn pos, nn_keep_round_fn rgb);

/* nn_keep_fans with nothing rounded: the faces as they are in memory, for a
 * render that reads no file back (the contact sheet). */
int nn_keep_faces(nn_tris_acc *a, const nn_mesh *m, int precision);

/* The affine map (nn_tris_place.xf) that takes solid s's unit shape onto its
 * faces in chunk m; -1 when there is none (a flat or non-finite solid). */
int nn_keep_xf(const nn_mesh *m, const nn_solid *s, float xf[12]);

#endif
