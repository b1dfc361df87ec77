/* nn_hull_mesh: see nn_hull_mesh.h. */
#include "nn_hull_mesh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void nn_hull_mesh_free(nn_hull_mesh *m)
{
    free(m->pos);
    free(m->tri);
    m->pos = NULL;
    m->tri = NULL;
    m->nverts = m->cap_verts = m->ntris = m->cap_tris = 0;
}

static int grow(void **p, int *cap, int need, size_t elem)
{
    if (need <= *cap) return 0;
    int c = *cap ? *cap : 256;
    while (c < need) c = c > (1 << 29) ? need : c * 2;
    void *q = realloc(*p, (size_t)c * elem);
    if (!q) return -1;
    *p = q;
    *cap = c;
    return 0;
}

int nn_hull_mesh_vert(nn_hull_mesh *m, double x, double y, double z, nn_error *err)
{
    if (!isfinite(x) || !isfinite(y) || !isfinite(z))
        return nn_error_at(err, m->path, "", "vertex %d: coordinate is not a finite number", m->nverts + 1);
    if (m->nverts >= NN_HULL_MAX_VERTS)
        return nn_error_at(err, m->path, "", "more than %d vertices", NN_HULL_MAX_VERTS);
    if (grow((void **)&m->pos, &m->cap_verts, m->nverts + 1, 3 * sizeof(double)))
        return nn_error_at(err, m->path, "", "out of memory");
    double *p = m->pos + 3 * (size_t)m->nverts++;
    p[0] = x;
    p[1] = y;
    p[2] = z;
    return 0;
}

static int add_tri(nn_hull_mesh *m, int a, int b, int c, nn_error *err)
{
    if (m->ntris >= NN_HULL_MAX_TRIS)
        return nn_error_at(err, m->path, "", "more than %d triangles", NN_HULL_MAX_TRIS);
    if (grow((void **)&m->tri, &m->cap_tris, m->ntris + 1, 3 * sizeof(int)))
        return nn_error_at(err, m->path, "", "out of memory");
    int *t = m->tri + 3 * (size_t)m->ntris++;
    t[0] = a;
    t[1] = b;
    t[2] = c;
    return 0;
}

static int in_range(const nn_hull_mesh *m, int i) { return i >= 0 && i < m->nverts; }

/* Ear clipping in the plane of the polygon's Newell normal; corners that are
 * not yet read (or out of range) make it fall back to a fan, which the final
 * check then refuses anyway. */
static int ear_clip(nn_hull_mesh *m, const int *idx, int n, nn_error *err)
{
    double nx = 0, ny = 0, nz = 0;
    for (int i = 0; i < n; i++) {
        const double *a = m->pos + 3 * (size_t)idx[i], *b = m->pos + 3 * (size_t)idx[(i + 1) % n];
        nx += (a[1] - b[1]) * (a[2] + b[2]);
        ny += (a[2] - b[2]) * (a[0] + b[0]);
        nz += (a[0] - b[0]) * (a[1] + b[1]);
    }
    /* Project along the normal's largest axis, keeping orientation. */
    int ax = fabs(nx) >= fabs(ny) && fabs(nx) >= fabs(nz) ? 0 : fabs(ny) >= fabs(nz) ? 1 : 2;
    double sgn = (ax == 0 ? nx : ax == 1 ? ny : nz) >= 0 ? 1 : -1;
    int i0 = (ax + 1) % 3, i1 = (ax + 2) % 3;
    double xy[2 * NN_HULL_EAR_MAX];
    int ring[NN_HULL_EAR_MAX];
    for (int i = 0; i < n; i++) {
        const double *p = m->pos + 3 * (size_t)idx[i];
        xy[2 * i] = p[i0];
        xy[2 * i + 1] = sgn * p[i1];
        ring[i] = i;
    }
    int left = n, guard = 0;
    while (left > 3 && guard < 2 * n * n) {
        int found = 0;
        for (int k = 0; k < left && !found; k++, guard++) {
            int ia = ring[(k + left - 1) % left], ib = ring[k], ic = ring[(k + 1) % left];
            double ax0 = xy[2 * ia], ay0 = xy[2 * ia + 1], bx = xy[2 * ib], by = xy[2 * ib + 1];
            double cx = xy[2 * ic], cy = xy[2 * ic + 1];
            double cr = (bx - ax0) * (cy - ay0) - (by - ay0) * (cx - ax0);
            if (cr <= 0) continue;
            int inside = 0;
            for (int j = 0; j < left && !inside; j++) {
                int ip = ring[j];
                if (ip == ia || ip == ib || ip == ic) continue;
                double px = xy[2 * ip], py = xy[2 * ip + 1];
                double d1 = (bx - ax0) * (py - ay0) - (by - ay0) * (px - ax0);
                double d2 = (cx - bx) * (py - by) - (cy - by) * (px - bx);
                double d3 = (ax0 - cx) * (py - cy) - (ay0 - cy) * (px - cx);
                inside = d1 >= 0 && d2 >= 0 && d3 >= 0;
            }
            if (inside) continue;
            if (add_tri(m, idx[ia], idx[ib], idx[ic], err)) return -1;
            memmove(ring + k, ring + k + 1, (size_t)(left - k - 1) * sizeof(int));
            left--;
            found = 1;
        }
        if (!found) break;
    }
    /* What no ear could be cut from (a degenerate or self-crossing polygon) is fanned. */
    for (int k = 1; k + 1 < left; k++)
        if (add_tri(m, idx[ring[0]], idx[ring[k]], idx[ring[k + 1]], err)) return -1;
    return 0;
}

int nn_hull_mesh_face(nn_hull_mesh *m, const int *idx, int n, nn_error *err)
{
    if (n < 3) return nn_error_at(err, m->path, "", "a face with %d corners (at least 3 needed)", n);
    if (n == 3) return add_tri(m, idx[0], idx[1], idx[2], err);
    int known = n <= NN_HULL_EAR_MAX;
    for (int i = 0; i < n && known; i++) known = in_range(m, idx[i]);
    if (known) return ear_clip(m, idx, n, err);
    for (int k = 1; k + 1 < n; k++)
        if (add_tri(m, idx[0], idx[k], idx[k + 1], err)) return -1;
    return 0;
}

int nn_hull_mesh_check(const nn_hull_mesh *m, nn_error *err)
{
    if (m->ntris == 0) return nn_error_at(err, m->path, "", "no faces: not a mesh");
    for (size_t i = 0; i < 3 * (size_t)m->ntris; i++)
        if (!in_range(m, m->tri[i]))
            return nn_error_at(err, m->path, "", "face %zu: vertex index %lld out of range (%d vertices)", i / 3 + 1,
                               (long long)m->tri[i] + 1, m->nverts);
    for (size_t i = 0; i < 3 * (size_t)m->nverts; i++)
        if (!isfinite(m->pos[i]))
            return nn_error_at(err, m->path, "", "vertex %zu: coordinate is not a finite number", i / 3 + 1);
    return 0;
}

int nn_hull_mesh_scale(nn_hull_mesh *m, double s, nn_error *err)
{
    for (size_t i = 0; i < 3 * (size_t)m->nverts; i++) m->pos[i] *= s;
    for (size_t i = 0; i < 3 * (size_t)m->nverts; i++)
        if (!isfinite(m->pos[i]))
            return nn_error_at(err, m->path, "", "vertex %zu: not a finite number once scaled by %g", i / 3 + 1, s);
    return 0;
}
