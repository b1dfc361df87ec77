/* nn_cover: which cells of a node's grid its outline covers (frame format
 * version 2), for the layout: a cell wholly inside the outline (and outside
 * its holes) is detailed as usual, a cell the outline crosses becomes a hull
 * plate clipped to it, a cell outside carries nothing.
 *
 * Owns: the classification of every cell, by halving blocks of cells: a
 * block the outline's part in which is nothing, or all of it, is outside or
 * inside as a whole; a single cell the outline crosses keeps its part of the
 * outline as its piece. Cost: about the outline's points times log2(cells),
 * plus a clip per cell near the outline: 10^6 cells of a 64-point circle in
 * 0.12 s, of a 16384-point one in 0.39 s. An outline that crosses most
 * cells (a star of thin spikes) costs a clip per cell crossed. */
#ifndef NN_COVER_H
#define NN_COVER_H

#include "nn_error.h"
#include "nn_grid.h"

struct nn_poly;

/* Fills g->cover and g->piece from `outline` (nn_clip.h form, in the node's
 * (s, t)); an area within rounding (the smaller of tol and a few clipping
 * quanta, along the block's sides) of a block's, or of nothing, counts as
 * whole, or none. 0, or -1 with err set (out of memory). */
int nn_cover_classify(nn_grid *g, const struct nn_poly *outline, double tol, nn_error *err);

/* The part of the outline in rectangle r (nn_clip AND), into out. 0 or -1. */
int nn_cover_clip_rect(const struct nn_poly *outline, nn_rect r, struct nn_poly *out);

#endif
