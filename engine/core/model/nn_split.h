/* nn_split: the paper's split of grid cells into sub-panels (§3.1).
 *
 * One step splits a rectangle at a random point of its centred copy scaled by
 * `scale`: three of the four lines through the point (a T junction), or a single
 * line across when the aspect ratio exceeds `aspect` (producing squarer
 * children). A cell is split `splits` times, each time a panel picked at random
 * among the top `k` share by area, or until no panel can be split without a
 * child side shorter than `min_panel`.
 *
 * A mirror pair's cells are split together, both in the primary's coordinates:
 * with probability `symmetric` a split is carried out identically on the
 * partner, and the children of a mirrored split are candidates for mirrored
 * splitting in turn. */
#ifndef NN_SPLIT_H
#define NN_SPLIT_H

#include <stddef.h>

#include "nn_error.h"
#include "nn_rect.h"
#include "nn_rng.h"

typedef struct nn_split_params {
    double scale;          /* split_scale, in (0, 1] */
    double aspect;         /* split_aspect, >= 1 */
    double k;              /* split_k, in (0, 1] */
    int splits;            /* splits per cell, >= 0 */
    double min_panel;      /* min_panel, >= 0 */
    double symmetric;      /* symmetric_split, in [0, 1] */
    double symmetric_bias; /* symmetric_bias >= 0: p * (panel area / cell area)^bias */
} nn_split_params;

typedef struct nn_panels {
    nn_rect *r;
    size_t n, cap;
} nn_panels;

void nn_panels_free(nn_panels *p);

/* 0, or -1 with err set naming the parameter that is out of range (by its
 * public name: "split_scale must be in (0, 1], got 0"). */
int nn_split_check(const nn_split_params *p, nn_error *err);

/* Appends the sub-panels of cell to out. 0, or -1 (bad parameters, out of memory). */
int nn_split_cell(nn_rect cell, const nn_split_params *p, nn_rng *rng, nn_panels *out, nn_error *err);

/* Splits a cell and its mirror partner's (the same rectangle in the primary's
 * coordinates) together, appending to a and b. 0 or -1. */
int nn_split_pair(nn_rect cell, const nn_split_params *p, nn_rng *rng, nn_panels *a, nn_panels *b,
                  nn_error *err);

#endif
