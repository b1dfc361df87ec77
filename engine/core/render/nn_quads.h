/* nn_quads: a triangle list's consecutive pairs that are one quad.
 *
 * Mesh files keep a quad face as two triangles one after the other (an OBJ
 * `f a b c d` reads back as a fan, a glb holds it as two triangles); a box is
 * six such pairs. The renderer hands each pair to Embree as one quad, whose
 * two triangles are exactly the pair's: half the primitives for the BVH to
 * sort and the rays to visit, and the same surface. Two triangles pair when
 * they are next to each other, share an edge in opposite directions (their
 * windings agree) and, when materials are given, have the same one.
 *
 * A quad (q0, q1, q2, q3) is Embree's: the triangles (q0, q1, q3) and
 * (q2, q3, q1), each a rotation of one of the pair's, in the pair's order. */
#ifndef NN_QUADS_H
#define NN_QUADS_H

#include <stddef.h>
#include <stdint.h>

typedef struct nn_quads {
    size_t nquads, ntris; /* the pairs, and the triangles left single */
} nn_quads;

/* Counts the pairs of ntris triangles (3 indices each); mat may be NULL. */
nn_quads nn_quads_count(const uint32_t *tri, const uint16_t *mat, size_t ntris);

/* Writes them, in the triangles' order: 4 indices per quad into quad, 3 per
 * single triangle into single, and (when mat and the out arrays are given)
 * each one's material. The arrays hold what nn_quads_count counted. */
void nn_quads_fill(const uint32_t *tri, const uint16_t *mat, size_t ntris, uint32_t *quad, uint16_t *quad_mat,
                   uint32_t *single, uint16_t *single_mat);

#endif
