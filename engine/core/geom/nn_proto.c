#include "nn_proto.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include "nn_part.h"

/* Axes further than this from orthonormal are no rotation: the frame checks
 * u.v to 1e-6, so only a transform of someone else's would miss it. */
#define ORTHO_TOL 1e-5

int nn_proto_same(const nn_solid *a, const nn_solid *b)
{
    return a->kind == b->kind && a->param == b->param && a->part == b->part;
}

unsigned nn_proto_hash(const nn_solid *s)
{
    uintptr_t p = (uintptr_t)s->part;
    uint64_t h = (uint64_t)p * 0x9E3779B97F4A7C15ull ^ ((uint64_t)s->kind << 16 | s->param);
    h ^= h >> 29;
    h *= 0xBF58476D1CE4E5B9ull;
    return (unsigned)(h ^ h >> 32);
}

void nn_proto_name(const nn_solid *s, char *buf, size_t n)
{
    static const char *const sides[] = {"u0", "u1", "v0", "v1"};
    switch (s->kind) {
    case NN_SOLID_CUBOID: snprintf(buf, n, "cuboid"); break;
    case NN_SOLID_WEDGE: snprintf(buf, n, "wedge_%s", sides[s->param & 3]); break;
    case NN_SOLID_CYLINDER: snprintf(buf, n, "cylinder_%u", s->param); break;
    case NN_SOLID_CONE: snprintf(buf, n, "cone_%u", s->param); break;
    case NN_SOLID_PYRAMID: snprintf(buf, n, "pyramid"); break;
    default: snprintf(buf, n, "part_%s", s->part ? s->part->name : "?"); break;
    }
}

int nn_proto_build(nn_mesh *m, const nn_solid *s, int material, nn_error *err)
{
    nn_rect unit = {0, 0, 1, 1};
    switch (s->kind) {
    case NN_SOLID_CUBOID: return nn_mesh_cuboid(m, unit, 0, 1, material, err);
    case NN_SOLID_WEDGE: return nn_mesh_wedge(m, unit, 0, 1, (enum nn_side)s->param, material, err);
    case NN_SOLID_CYLINDER: return nn_mesh_cylinder(m, unit, 0, 1, s->param, material, err);
    case NN_SOLID_CONE: return nn_mesh_cone(m, unit, 0, 1, s->param, material, err);
    case NN_SOLID_PYRAMID: return nn_mesh_pyramid(m, unit, 0, 1, material, err);
    case NN_SOLID_PART: return nn_mesh_part(m, s->part, unit, 0, 1, material, err);
    default: return nn_error_set(err, "solid of unknown kind %d", s->kind);
    }
}

/* The unit quaternion of the rotation whose columns are a, b, c (Shepperd's
 * method: the largest of the four candidates keeps the division well away
 * from zero). */
static void quat_of(nn_vec3 a, nn_vec3 b, nn_vec3 c, float q[4])
{
    double m00 = a.x, m10 = a.y, m20 = a.z, m01 = b.x, m11 = b.y, m21 = b.z, m02 = c.x, m12 = c.y, m22 = c.z;
    double tr = m00 + m11 + m22, x, y, z, w;
    if (tr > 0) {
        double k = 2 * sqrt(1 + tr);
        w = k / 4, x = (m21 - m12) / k, y = (m02 - m20) / k, z = (m10 - m01) / k;
    } else if (m00 > m11 && m00 > m22) {
        double k = 2 * sqrt(1 + m00 - m11 - m22);
        w = (m21 - m12) / k, x = k / 4, y = (m01 + m10) / k, z = (m02 + m20) / k;
    } else if (m11 > m22) {
        double k = 2 * sqrt(1 + m11 - m00 - m22);
        w = (m02 - m20) / k, x = (m01 + m10) / k, y = k / 4, z = (m12 + m21) / k;
    } else {
        double k = 2 * sqrt(1 + m22 - m00 - m11);
        w = (m10 - m01) / k, x = (m02 + m20) / k, y = (m12 + m21) / k, z = k / 4;
    }
    double len = sqrt(x * x + y * y + z * z + w * w);
    q[0] = (float)(x / len), q[1] = (float)(y / len), q[2] = (float)(z / len), q[3] = (float)(w / len);
}

int nn_proto_trs(const nn_mesh *m, const nn_solid *s, float t[3], float q[4], float scale[3])
{
    const nn_xform *xf = &m->xf;
    nn_vec3 e1 = xf->u, e2 = xf->v, e3 = nn_v3_cross(e1, e2);
    if (fabs(nn_v3_len(e1) - 1) > ORTHO_TOL || fabs(nn_v3_len(e2) - 1) > ORTHO_TOL ||
        fabs(nn_v3_len(xf->n) - 1) > ORTHO_TOL || fabs(nn_v3_dot(e1, e2)) > ORTHO_TOL ||
        fabs(nn_v3_dot(e1, xf->n)) > ORTHO_TOL || fabs(nn_v3_dot(e2, xf->n)) > ORTHO_TOL)
        return -1;
    /* A mirrored chunk's n is -(u x v): a proper rotation, and h scaled by -1. */
    double hs = nn_v3_dot(e3, xf->n) < 0 ? -1 : 1;
    nn_vec3 o = nn_v3_add(xf->o, nn_v3_add(nn_v3_scale(xf->u, s->r.u0), nn_v3_scale(xf->v, s->r.v0)));
    o = nn_v3_add(o, nn_v3_scale(xf->n, s->base));
    t[0] = (float)o.x, t[1] = (float)o.y, t[2] = (float)o.z;
    quat_of(e1, e2, e3, q);
    scale[0] = (float)nn_rect_w(s->r);
    scale[1] = (float)nn_rect_h(s->r);
    scale[2] = (float)(hs * s->height);
    return 0;
}
