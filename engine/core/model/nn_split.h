/* nn_split: the paper's split of grid cells into sub-panels (§3.1).
 *
 * One step splits a rectangle at a random point of its centred copy scaled by
 * `scale`: three of the four lines through the point (a T junction), or a single
 * line across when the aspect ratio exceeds `aspect` (producing squarer
 * children). A cell is split `splits` times, each time a panel picked at random
 * among the splittable ones (`pick`: the paper's, all but the smallest `k`
 * share by area; or only the largest `k` share), or until no panel can be split
 * without a child side shorter than `min_panel`.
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

/* Which panels a split picks among, ranked by area among those that can still
 * be split. Percentile is zero so that a params struct left unset has the
 * paper's reading. */
typedef enum nn_split_pick {
    NN_SPLIT_PERCENTILE = 0, /* "percentile": at or above the k-th percentile of area,
                                i.e. all but the smallest k share (§3.1, the paper's) */
    NN_SPLIT_TOP = 1,        /* "top": among the largest k share */
} nn_split_pick;

typedef struct nn_split_params {
    double scale;          /* split_scale, in (0, 1] */
    double aspect;         /* split_aspect, >= 1 */
    double k;              /* split_k, in (0, 1] */
    int splits;            /* splits per cell, >= 0 */
    double min_panel;      /* min_panel, >= 0 */
    double symmetric;      /* symmetric_split, in [0, 1] */
    double symmetric_bias; /* symmetric_bias >= 0: p * (panel area / cell area)^bias */
    nn_split_pick pick;    /* split_pick */
} nn_split_params;

typedef struct nn_panels {
    nn_rect *r;
    size_t n, cap;
} nn_panels;

void nn_panels_free(nn_panels *p);

/* The pick named by its public name ("percentile", "top"); 0, or -1 with err
 * naming split_pick and the allowed values. */
int nn_split_pick_parse(const char *name, nn_split_pick *out, nn_error *err);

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
