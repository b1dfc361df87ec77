/* nn_vec: small 3D vector arithmetic in double precision, header only. */
#ifndef NN_VEC_H
#define NN_VEC_H

#include <math.h>

typedef struct nn_vec3 {
    double x, y, z;
} nn_vec3;

static inline nn_vec3 nn_v3(double x, double y, double z) { nn_vec3 r = {x, y, z}; return r; }
static inline nn_vec3 nn_v3_add(nn_vec3 a, nn_vec3 b) { return nn_v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline nn_vec3 nn_v3_sub(nn_vec3 a, nn_vec3 b) { return nn_v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline nn_vec3 nn_v3_scale(nn_vec3 a, double s) { return nn_v3(a.x * s, a.y * s, a.z * s); }
static inline double nn_v3_dot(nn_vec3 a, nn_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline nn_vec3 nn_v3_cross(nn_vec3 a, nn_vec3 b)
{
    return nn_v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline double nn_v3_len(nn_vec3 a) { return sqrt(nn_v3_dot(a, a)); }
static inline nn_vec3 nn_v3_norm(nn_vec3 a)
{
    double l = nn_v3_len(a);
    return l > 0 ? nn_v3_scale(a, 1.0 / l) : a;
}
/* Component `axis` (0 = x, 1 = y, 2 = z). */
static inline double nn_v3_get(nn_vec3 a, int axis) { return axis == 0 ? a.x : axis == 1 ? a.y : a.z; }
/* Mirror image across the plane through the origin whose normal is `axis`. */
static inline nn_vec3 nn_v3_reflect(nn_vec3 a, int axis)
{
    if (axis == 0) a.x = -a.x;
    else if (axis == 1) a.y = -a.y;
    else if (axis == 2) a.z = -a.z;
    return a;
}

#endif
