/* nn_proto: the unit shapes that solids are instances of.
 *
 * Owns: which solids share a shape (the same kind, parameter and part), the
 * shape's name, its mesh built once in the unit cube — footprint [0, 1]^2 in
 * (x, y) = (s, t), height [0, 1] in z = h, the identity transform — and a
 * solid's placement in its chunk as translation, rotation and scale, which
 * maps the unit shape onto the solid's faces. Mirror images get a negative
 * scale along h: a glTF viewer re-winds such instances itself.
 *
 * This is what lets a writer keep a ship of millions of solids as a few dozen
 * shapes and a list of placements (nn_glb with instances). */
#ifndef NN_PROTO_H
#define NN_PROTO_H

#include <stddef.h>

#include "nn_error.h"
#include "nn_mesh.h"

/* 1 when a and b are instances of the same unit shape. */
int nn_proto_same(const nn_solid *a, const nn_solid *b);

/* A hash of the shape, consistent with nn_proto_same. */
unsigned nn_proto_hash(const nn_solid *s);

/* The shape's name: "cuboid", "wedge_u0" (the high side), "cylinder_12" (the
 * segments), "cone_8", "pyramid", or "part_<name>". */
void nn_proto_name(const nn_solid *s, char *buf, size_t n);

/* Adds s's shape to m on the unit cube in material `material` of m. 0, or -1
 * with err set. */
int nn_proto_build(nn_mesh *m, const nn_solid *s, int material, nn_error *err);

/* The placement of solid s of chunk m: the prototype's point p lands at
 * t + R(q) (scale * p), q a unit quaternion (x, y, z, w). -1 when the chunk's
 * axes are not orthonormal enough for a rotation (then the solid is written as
 * its faces). */
int nn_proto_trs(const nn_mesh *m, const nn_solid *s, float t[3], float q[4], float scale[3]);

#endif
