/* hand_node.h: a frame node built by hand, for the suites of the geometry
 * modules that need a node transform without loading a frame. */
#ifndef NN_TEST_HAND_NODE_H
#define NN_TEST_HAND_NODE_H

#include <string.h>

#include "nn_frame.h"

/* A 10 x 10 unpaired node at `origin` with edges along u and v (normalised). */
static inline nn_node make_node(nn_vec3 origin, nn_vec3 u, nn_vec3 v)
{
    nn_node nd;
    memset(&nd, 0, sizeof nd);
    nd.name = "test";
    nd.origin = origin;
    nd.u = nn_v3_norm(u);
    nd.v = nn_v3_norm(v);
    nd.n = nn_v3_cross(nd.u, nd.v);
    nd.size[0] = nd.size[1] = 10;
    nd.partner = -1;
    nd.primary = 1;
    return nd;
}

#endif
