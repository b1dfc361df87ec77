/* nn_pattern_class: the six neighbour classes of pattern cells (paper §3.2), declared in nn_grid.h. */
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

enum nn_pattern_class nn_pattern_classify(int mask, int *rotation)
{
    mask &= 0xf;
    int n = popcount4(mask);
    enum nn_pattern_class t = n == 0   ? NN_PCLASS_NONE
                     : n == 1 ? NN_PCLASS_ONE
                     : n == 3 ? NN_PCLASS_THREE
                     : n == 4 ? NN_PCLASS_FOUR
                     : (mask == 0x5 || mask == 0xa) ? NN_PCLASS_OPPOSITE
                                                    : NN_PCLASS_ADJACENT;
    int r = 0;
    while (r < 4 && turn(canonical[t], r) != mask) r++;
    if (rotation) *rotation = r;
    return t;
}

const char *nn_pattern_class_name(enum nn_pattern_class t)
{
    static const char *const names[6] = {"none", "one", "opposite", "adjacent", "three", "four"};
    return (unsigned)t < 6 ? names[t] : "?";
}
