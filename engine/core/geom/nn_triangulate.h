/* nn_triangulate: triangles covering a polygon with holes, for flat faces
 * that are not rectangles (the hull plates of outlined nodes).
 *
 * Owns: ear clipping with hole bridging. Each hole, rightmost first, is
 * joined to the outer ring by a bridge from its rightmost point to a point of
 * the ring it can see; the one ring left is clipped ear by ear. A polygon of
 * n points gives n - 2 + 2 h triangles (h holes); O(n^2) at worst, meant for
 * the small pieces of a cell. Degenerate input (collinear runs, repeated
 * points) still ends: when no ear is left the remaining fan is cut as it is. */
#ifndef NN_TRIANGULATE_H
#define NN_TRIANGULATE_H

#include <stddef.h>

#include "nn_clip.h"

/* Triangulates the polygon of p made of ring `first` (counter-clockwise) and
 * its holes up to ring `end` (clockwise). Writes triangles as triples of
 * point indices of p (counter-clockwise) into *tri (malloc'd, 3 per
 * triangle) and their count into *ntri. 0, or -1 out of memory. */
int nn_triangulate(const nn_poly *p, int first, int end, unsigned **tri, size_t *ntri);

#endif
