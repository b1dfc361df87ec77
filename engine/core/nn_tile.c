/* The six neighbour classes of pattern cells (declared in nn_grid.h). */
#include "nn_grid.h"

/* Canonical masks, by class: bit 0 = +u, 1 = +v, 2 = -u, 3 = -v. */
static const int canonical[6] = {0x0, 0x1, 0x5, 0x3, 0x7, 0xf};

static int turn(int mask, int r)
{
    return ((mask << r) | (mask >> (4 - r))) & 0xf;
}

static int popcount4(int mask)
{
    return (mask & 1) + (mask >> 1 & 1) + (mask >> 2 & 1) + (mask >> 3 & 1);
}

enum nn_tile nn_tile_classify(int mask, int *rotation)
{
    mask &= 0xf;
    int n = popcount4(mask);
    enum nn_tile t = n == 0   ? NN_TILE_NONE
                     : n == 1 ? NN_TILE_ONE
                     : n == 3 ? NN_TILE_THREE
                     : n == 4 ? NN_TILE_FOUR
                     : (mask == 0x5 || mask == 0xa) ? NN_TILE_OPPOSITE
                                                    : NN_TILE_ADJACENT;
    int r = 0;
    while (r < 4 && turn(canonical[t], r) != mask) r++;
    if (rotation) *rotation = r;
    return t;
}

const char *nn_tile_name(enum nn_tile t)
{
    static const char *const names[6] = {"none", "one", "opposite", "adjacent", "three", "four"};
    return (unsigned)t < 6 ? names[t] : "?";
}
