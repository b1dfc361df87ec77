/* nn_cover: which cells of a node's grid its outline covers (frame format
 * version 2), for the layout: a cell wholly inside the outline (and outside
 * its holes) is detailed as usual, a cell the outline crosses becomes a hull
 * plate clipped to it, a cell outside carries nothing.
 *
 * Owns: the classification of every cell, row by row: the outline is clipped
 * once to each row's strip; only the cells an edge of the strip passes over
 * are clipped again (and keep their part of the outline, as the crossing
 * cell's piece); each run of cells between them lies wholly on one side of
 * the outline and is classified by parity at one cell's centre. Cost: one
 * clip per row and per cell near the outline; 10^6 cells in well under a
 * second for a simple outline. */
#ifndef NN_COVER_H
#define NN_COVER_H

#include "nn_error.h"
#include "nn_grid.h"

struct nn_poly;

/* Fills g->cover and g->piece from `outline` (nn_clip.h form, in the node's
 * (s, t)); areas within tol of a cell's (or of nothing) count as whole (or
 * none). 0, or -1 with err set (out of memory). */
int nn_cover_classify(nn_grid *g, const struct nn_poly *outline, double tol, nn_error *err);

/* The part of the outline in rectangle r (nn_clip AND), into out. 0 or -1. */
int nn_cover_clip_rect(const struct nn_poly *outline, nn_rect r, struct nn_poly *out);

#endif
