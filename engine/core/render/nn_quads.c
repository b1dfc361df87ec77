#include "nn_quads.h"

/* Triangles a and b as one quad (see nn_quads.h), or 0. The shared edge is
 * a's u -> v and b's v -> u; a = (u, v, w1), b = (v, u, w2) up to rotation,
 * so the quad is (w1, u, w2, v): Embree's (q0, q1, q3) = (w1, u, v) and
 * (q2, q3, q1) = (w2, v, u). */
static int pair(const uint32_t *a, const uint32_t *b, uint32_t q[4])
{
    for (int i = 0; i < 3; i++) {
        uint32_t u = a[i], v = a[(i + 1) % 3];
        for (int k = 0; k < 3; k++)
            if (b[k] == v && b[(k + 1) % 3] == u) {
                q[0] = a[(i + 2) % 3], q[1] = u, q[2] = b[(k + 2) % 3], q[3] = v;
                return 1;
            }
    }
    return 0;
}

/* Whether triangle i starts a pair with i + 1, and the quad. */
static int pairs_at(const uint32_t *tri, const uint16_t *mat, size_t ntris, size_t i, uint32_t q[4])
{
    if (i + 1 >= ntris || (mat && mat[i] != mat[i + 1])) return 0;
    return pair(tri + 3 * i, tri + 3 * (i + 1), q);
}

nn_quads nn_quads_count(const uint32_t *tri, const uint16_t *mat, size_t ntris)
{
    nn_quads n = {0};
    uint32_t q[4];
    for (size_t i = 0; i < ntris; i++)
        if (pairs_at(tri, mat, ntris, i, q)) n.nquads++, i++;
        else n.ntris++;
    return n;
}

void nn_quads_fill(const uint32_t *tri, const uint16_t *mat, size_t ntris, uint32_t *quad, uint16_t *quad_mat,
                   uint32_t *single, uint16_t *single_mat)
{
    size_t nq = 0, ns = 0;
    for (size_t i = 0; i < ntris; i++) {
        uint32_t q[4];
        if (pairs_at(tri, mat, ntris, i, q)) {
            for (int c = 0; c < 4; c++) quad[4 * nq + c] = q[c];
            if (mat && quad_mat) quad_mat[nq] = mat[i];
            nq++, i++;
            continue;
        }
        for (int c = 0; c < 3; c++) single[3 * ns + c] = tri[3 * i + c];
        if (mat && single_mat) single_mat[ns] = mat[i];
        ns++;
    }
}
