#include "nn_uv.h"

#include <stdlib.h>

void nn_uv_local(const nn_mesh *m, uint32_t vertex, double sth[3])
{
    const float *p = m->pos + 3 * (size_t)vertex;
    const nn_xform *x = &m->xf;
    /* The basis is orthonormal (mirrored or not): its transpose inverts it. */
    nn_vec3 d = nn_v3((double)p[0] - x->o.x, (double)p[1] - x->o.y, (double)p[2] - x->o.z);
    sth[0] = nn_v3_dot(d, x->u);
    sth[1] = nn_v3_dot(d, x->v);
    sth[2] = nn_v3_dot(d, x->n);
}

void nn_uv_of(const nn_mesh *m, uint32_t vertex, int proj, float uv[2])
{
    double sth[3];
    nn_uv_local(m, vertex, sth);
    nn_uv_map(sth, proj, uv);
}

void nn_uv_map(const double sth[3], int proj, float uv[2])
{
    double s = sth[0], t = sth[1], h = sth[2];
    double a, b;
    switch (proj) {
    case NN_UV_POS_S: a = t, b = h; break;
    case NN_UV_NEG_S: a = -t, b = h; break;
    case NN_UV_POS_T: a = -s, b = h; break;
    case NN_UV_NEG_T: a = s, b = h; break;
    case NN_UV_NEG_H: a = -s, b = t; break;
    default: a = s, b = t; break;
    }
    uv[0] = (float)(a / NN_UV_UNIT);
    uv[1] = (float)(b / NN_UV_UNIT);
}

int nn_uv_table_build(nn_uv_table *t, const nn_mesh *m)
{
    t->count = 0;
    t->used = calloc(m->nverts ? m->nverts : 1, 1);
    t->first = malloc((m->nverts ? m->nverts : 1) * sizeof *t->first);
    if (!t->used || !t->first) {
        nn_uv_table_free(t);
        return -1;
    }
    for (size_t i = 0; i < m->nfaces; i++) {
        const nn_face *f = &m->faces[i];
        for (int k = 0; k < f->count; k++) t->used[m->index[f->first + k]] |= (uint8_t)(1u << f->uv);
    }
    size_t n = 0;
    for (size_t v = 0; v < m->nverts; v++) {
        t->first[v] = (uint32_t)n;
        for (unsigned bits = t->used[v]; bits; bits &= bits - 1) n++;
        if (n > UINT32_MAX) {
            nn_uv_table_free(t);
            return -1;
        }
    }
    t->count = n;
    return 0;
}

void nn_uv_table_free(nn_uv_table *t)
{
    free(t->used);
    free(t->first);
    t->used = NULL;
    t->first = NULL;
    t->count = 0;
}
