/* nn_poly_plate: the hull plate of a piece that is not a rectangle — a grid
 * cell clipped to a node's outline (frame format version 2).
 *
 * Owns: the plate's shape. Its top, the piece inset by `inset` (nn_clip
 * offset, mitred), lies flat at height `depth`; a wall drops from the top's
 * edge to the hull, and the groove between the top's edge and the piece's
 * (the panel line) lies at height 0, so that the plates of neighbouring
 * cells leave the same line between them as rectangular plates do, and the
 * whole piece is covered. Faces are triangles (nn_triangulate) with the
 * plate's planar UVs (NN_UV_POS_H); a piece too thin for its inset is laid
 * flat at height 0. */
#ifndef NN_POLY_PLATE_H
#define NN_POLY_PLATE_H

#include "nn_clip.h"
#include "nn_error.h"
#include "nn_mesh.h"

/* 0, or -1 with err set (a negative or non-finite inset or depth, out of
 * memory); on -1 nothing was added. An empty piece adds nothing. */
int nn_mesh_poly_plate(nn_mesh *m, const nn_poly *piece, double inset, double depth, int material, nn_error *err);

#endif
