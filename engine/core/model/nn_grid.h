/* nn_grid: a node's regular grid of cells (paper §3.1), pattern-cell stamping
 * and the neighbour classes of pattern cells (paper §3.2).
 *
 * Cells are as square as the node allows and fit it exactly: nu = max(1,
 * round(width / cell)) columns along u, nv likewise along v. Cell (i, j), 0-based,
 * covers [i du, (i+1) du] x [j dv, (j+1) dv]. Edge cells touch the node's border.
 *
 * Directions, for masks and rotations: 0 = +u, 1 = +v, 2 = -u, 3 = -v; bit d of
 * a mask is set when the neighbour in direction d is a pattern cell. */
#ifndef NN_GRID_H
#define NN_GRID_H

#include "nn_error.h"
#include "nn_rect.h"

#define NN_GRID_MAX_CELLS 50000000L

enum nn_pattern_class {
    NN_PCLASS_NONE = 0,     /* no pattern neighbour */
    NN_PCLASS_ONE = 1,      /* canonical: neighbour at +u */
    NN_PCLASS_OPPOSITE = 2, /* canonical: +u and -u */
    NN_PCLASS_ADJACENT = 3, /* canonical: +u and +v */
    NN_PCLASS_THREE = 4,    /* canonical: +u, +v, -u (open at -v) */
    NN_PCLASS_FOUR = 5,
};

/* How an outline covers a cell (nn_cover.h); a grid without one is all inside. */
enum nn_cover { NN_COVER_INSIDE = 0, NN_COVER_CROSSING = 1, NN_COVER_OUTSIDE = 2 };

struct nn_poly;

typedef struct nn_grid {
    int nu, nv;
    double du, dv;
    unsigned char *pattern; /* nu * nv, index j * nu + i: 1 for a pattern cell */
    double width, height;   /* the node's size: the last cells end exactly here, not at nu * du */
    /* Set by nn_cover_classify, NULL for a plain node: per cell an nn_cover,
     * and for a crossing cell the part of the outline in it (else NULL). */
    unsigned char *cover;
    struct nn_poly **piece;
    /* Bit d (0 +u, 1 +v, 2 -u, 3 -v) set when beyond the border in direction
     * d lies the grid's own mirror image (a half node's side on the mirror
     * plane; 0 by default): there a cell's neighbour is its image, a pattern
     * cell when it is one, for masks and the stamping rule alike. */
    int mirror;
} nn_grid;

/* NULL with err set for a non-positive or non-finite size or cell, or more than
 * NN_GRID_MAX_CELLS cells (the message says how many and names `cell`). */
nn_grid *nn_grid_new(double width, double height, double cell, nn_error *err);

/* How many cells nn_grid_new would make, as a double so that an absurd ratio
 * is counted rather than overflowed; 0 when a size or the cell is not a
 * positive finite number. Lets a caller apply a lower limit of its own first. */
double nn_grid_count(double width, double height, double cell);
void nn_grid_free(nn_grid *g);

nn_rect nn_grid_cell(const nn_grid *g, int i, int j);
/* On the node's border, or (with an outline) next to a cell not wholly inside it. */
int nn_grid_is_edge(const nn_grid *g, int i, int j);
/* enum nn_cover of cell (i, j); NN_COVER_OUTSIDE beyond the grid. */
int nn_grid_cover(const nn_grid *g, int i, int j);
int nn_grid_is_pattern(const nn_grid *g, int i, int j);

/* How a stamp may lie against the pattern cells already marked (paper §3.1
 * says only "at random locations"; the parameter pattern_touch chooses):
 *   APART  wholly inside the grid (and its outline), on free cells, and no
 *          cell touching (4-neighbour) a pattern cell: every cluster is one
 *          whole n-omino, so the classes "none" and "four" never occur (n > 1
 *          and n < 5);
 *   TOUCH  wholly inside, on free cells, but it may touch others: clusters
 *          join, so "four" occurs;
 *   FREE   anywhere that marks at least one new cell: it may overlap others
 *          and hang over the grid's border or outline, where it is clipped,
 *          so a lone cell ("none") occurs too. */
enum nn_stamp_rule { NN_STAMP_APART = 0, NN_STAMP_TOUCH = 1, NN_STAMP_FREE = 2 };

/* A shape is n cells given as 2n offsets (di, dj) from an anchor (i, j); the
 * anchor itself may lie outside the grid. Returns how many cells stamping it
 * there under `rule` would mark (1..n), or 0 when it does not fit. */
int nn_grid_can_stamp(const nn_grid *g, const int *offsets, int n, int i, int j, enum nn_stamp_rule rule);
/* Marks the shape's cells (those inside, under FREE) as pattern cells;
 * returns how many it marked, or -1 (marking nothing) when it does not fit. */
int nn_grid_stamp(nn_grid *g, const int *offsets, int n, int i, int j, enum nn_stamp_rule rule);
/* The rule named "apart", "touch" or "free"; -1 for any other name. */
int nn_stamp_rule_from_name(const char *name);

/* The neighbour mask of cell (i, j): bit d set when the neighbour in direction d
 * is a pattern cell (beyond a mirrored border: the cell's image, g->mirror). */
int nn_grid_mask(const nn_grid *g, int i, int j);

/* The class of a mask and the rotation r (0..3, the smallest) such that turning
 * the class's canonical arrangement by r quarter turns counter-clockwise
 * (direction d -> (d + r) mod 4) gives the mask. */
enum nn_pattern_class nn_pattern_classify(int mask, int *rotation);
const char *nn_pattern_class_name(enum nn_pattern_class t); /* "none", "one", "opposite", "adjacent", "three", "four" */

#endif
