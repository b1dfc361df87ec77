/* nn_outline: the checks a node's outline passes before the frame accepts it
 * (frame format version 2), and the tests on outlines the later steps share.
 *
 * Owns: the validity of a polygon with holes in a node's (s, t) — enough
 * points, an area, no two edges crossing or touching but neighbours at their
 * shared corner (a sweep over the edges, O(n log n) comparisons), inside the
 * node's rectangle, holes inside the outline and apart — and its
 * normalisation: the outer ring counter-clockwise, the holes clockwise (the
 * form nn_clip.h keeps). Also point-in-polygon by parity. */
#ifndef NN_OUTLINE_H
#define NN_OUTLINE_H

#include <stddef.h>

#include "nn_clip.h"

/* Points in an outline and its holes together, at most. */
#define NN_OUTLINE_MAX_POINTS 16384

/* Checks p (ring 0 the outline, the rest its holes, as given in the file)
 * against the rectangle [0, width] x [0, height], lengths compared within
 * tol. On success turns the rings round as needed (outline counter-clockwise,
 * holes clockwise), pulls points within tol outside the rectangle onto it, and
 * returns 0. Otherwise returns -1 with `why` (n bytes) saying what is wrong,
 * e.g. "edges 3 and 7 cross" or "hole 1: is not inside the outline", without
 * the field's name. */
int nn_outline_check(nn_poly *p, double width, double height, double tol, char *why, size_t n);

/* 1 when (s, t) is inside the filled area of p by the even-odd rule (its
 * outer rings less their holes), 0 outside; a point on an edge may go
 * either way. O(points). */
int nn_outline_contains(const nn_poly *p, double s, double t);

#endif
