/* nn_part_place: a kitbash part placed in a mesh chunk (nn_mesh_part in
 * nn_part.h). The part's unit cube is stretched onto a footprint rectangle and
 * a height range; scales are positive, so the part's outward winding holds,
 * and nn_mesh_face re-winds it under a mirroring transform like any face. */
#include <math.h>
#include <stdint.h>

#include "nn_part.h"

static int check_args(const nn_mesh *m, const nn_part *p, nn_rect r, double base, double height,
                      int material, nn_error *err)
{
    const char *what = "part";
    if (!p || p->nverts == 0 || p->nfaces == 0) return nn_error_set(err, "%s: no part given", what);
    int finite = isfinite(r.u0) && isfinite(r.v0) && isfinite(r.u1) && isfinite(r.v1);
    if (!finite || !(r.u0 < r.u1 && r.v0 < r.v1))
        return nn_error_set(err,
                            "%s: footprint must be a non-empty finite rectangle, got [%g, %g] x [%g, %g]",
                            what, r.u0, r.u1, r.v0, r.v1);
    if (!isfinite(base)) return nn_error_set(err, "%s: base must be a finite number, got %g", what, base);
    if (!isfinite(height) || height <= 0)
        return nn_error_set(err, "%s: height must be a positive finite number, got %g", what, height);
    if (material < 0 || material >= m->nmaterials)
        return nn_error_set(err, "%s: material %d is not one of this mesh's %d materials", what, material,
                            m->nmaterials);
    /* Face indices are 32 bits: the whole part must fit, or none of it. */
    if (m->nverts > UINT32_MAX - p->nverts)
        return nn_error_set(err, "%s: the mesh is full (%zu vertices)", what, m->nverts);
    return 0;
}

/* The part's vertices, consecutive from the index returned; -1 on failure. */
static long add_vertices(nn_mesh *m, const nn_part *p, nn_rect r, double base, double height)
{
    double w = nn_rect_w(r), d = nn_rect_h(r);
    long first = -1;
    for (size_t i = 0; i < p->nverts; i++) {
        const float *q = p->pos + 3 * i;
        long k = nn_mesh_vertex(m, r.u0 + q[0] * w, r.v0 + q[1] * d, base + q[2] * height);
        if (k < 0) return -1;
        if (i == 0) first = k;
    }
    return first;
}

static int add_faces(nn_mesh *m, const nn_part *p, long first, int material)
{
    size_t k = 0;
    for (size_t f = 0; f < p->nfaces; f++) {
        long idx[4];
        int n = p->counts[f];
        for (int j = 0; j < n; j++) idx[j] = first + (long)p->index[k++];
        if (nn_mesh_face(m, material, n, idx)) return -1;
    }
    return 0;
}

int nn_mesh_part(nn_mesh *m, const nn_part *p, nn_rect r, double base, double height, int material,
                 nn_error *err)
{
    if (check_args(m, p, r, base, height, material, err)) return -1;
    if (nn_mesh_reserve_solid(m)) return nn_error_set(err, "part '%s': out of memory", p->name);
    size_t nverts = m->nverts, nindex = m->nindex, nfaces = m->nfaces;
    long first = add_vertices(m, p, r, base, height);
    if (first >= 0 && add_faces(m, p, first, material) == 0) {
        nn_solid s = {p, r, base, height, (uint32_t)nfaces, (uint32_t)(m->nfaces - nfaces), (uint16_t)material, 0,
                      NN_SOLID_PART};
        nn_mesh_note_solid(m, &s);
        return 0;
    }
    /* Rolled back whole: a chunk never holds part of a part. */
    m->nverts = nverts;
    m->nindex = nindex;
    m->nfaces = nfaces;
    return nn_error_set(err, "part '%s': a vertex is beyond float range or out of memory", p->name);
}
