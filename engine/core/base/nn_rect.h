/* nn_rect: an axis-aligned rectangle in a node's local (u, v) coordinates. */
#ifndef NN_RECT_H
#define NN_RECT_H

typedef struct nn_rect {
    double u0, v0, u1, v1; /* u0 < u1, v0 < v1 */
} nn_rect;

static inline double nn_rect_w(nn_rect r) { return r.u1 - r.u0; }
static inline double nn_rect_h(nn_rect r) { return r.v1 - r.v0; }
static inline double nn_rect_area(nn_rect r) { return (r.u1 - r.u0) * (r.v1 - r.v0); }

#endif
