#include "nn_keep.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nn_glb.h"
#include "nn_proto.h"

int nn_keep_xf(const nn_mesh *m, const nn_solid *s, float xf[12])
{
    const nn_xform *x = &m->xf;
    double w = nn_rect_w(s->r), h = nn_rect_h(s->r);
    if (!(w > 0) || !(h > 0) || !(s->height > 0)) return -1; /* flat: no inverse for the rays */
    nn_vec3 c[4] = {nn_v3_scale(x->u, w), nn_v3_scale(x->v, h), nn_v3_scale(x->n, s->height),
                    nn_v3_add(nn_v3_add(x->o, nn_v3_scale(x->u, s->r.u0)),
                              nn_v3_add(nn_v3_scale(x->v, s->r.v0), nn_v3_scale(x->n, s->base)))};
    for (int i = 0; i < 4; i++) {
        xf[3 * i] = (float)c[i].x, xf[3 * i + 1] = (float)c[i].y, xf[3 * i + 2] = (float)c[i].z;
        if (!isfinite(xf[3 * i]) || !isfinite(xf[3 * i + 1]) || !isfinite(xf[3 * i + 2])) return -1;
    }
    return 0;
}

/* Solid s's unit shape as triangles (fans, as the readers split faces); -1
 * when out of memory or the shape cannot be built. */
static int build_shape(const nn_solid *s, nn_tris_shape *sh)
{
    memset(sh, 0, sizeof *sh);
    nn_mesh *u = nn_mesh_new("shape");
    nn_error err = {{0}};
    if (!u || nn_mesh_material(u, "solid") != 0 || nn_proto_build(u, s, 0, &err) || u->nverts > UINT32_MAX / 2) {
        nn_mesh_free(u);
        return -1;
    }
    size_t ntris = 0;
    for (size_t i = 0; i < u->nfaces; i++) ntris += u->faces[i].count - 2u;
    sh->pos = malloc(12 * (u->nverts ? u->nverts : 1));
    sh->tri = malloc(12 * (ntris ? ntris : 1));
    if (!sh->pos || !sh->tri || ntris == 0 || ntris > UINT32_MAX) {
        free(sh->pos), free(sh->tri);
        nn_mesh_free(u);
        return -1;
    }
    memcpy(sh->pos, u->pos, 12 * u->nverts);
    uint32_t *t = sh->tri;
    for (size_t i = 0; i < u->nfaces; i++) {
        const uint32_t *ix = u->index + u->faces[i].first;
        for (int k = 2; k < u->faces[i].count; k++, t += 3) t[0] = ix[0], t[1] = ix[k - 1], t[2] = ix[k];
    }
    sh->nverts = (uint32_t)u->nverts;
    sh->ntris = (uint32_t)ntris;
    nn_mesh_free(u);
    return 0;
}

int nn_keep_fans(nn_tris_acc *a, const nn_mesh *m, int precision, nn_keep_round_fn pos, nn_keep_round_fn rgb)
{
    size_t ntris = 0;
    for (size_t i = 0; i < m->nfaces; i++) ntris += m->faces[i].count - 2u;
    int *ids = malloc(sizeof *ids * (size_t)(m->nmaterials ? m->nmaterials : 1)); /* the chunk's in a's list */
    uint32_t base;
    float *p = ids ? nn_tris_acc_verts(a, m->nverts, &base) : NULL;
    uint16_t *mat;
    uint32_t *tri = p ? nn_tris_acc_tris(a, ntris, &mat) : NULL;
    int rc = tri ? 0 : -1;
    if (!rc && !pos) memcpy(p, m->pos, 12 * m->nverts);
    for (size_t i = 0; !rc && pos && i < 3 * m->nverts; i++) p[i] = pos(m->pos[i], precision);
    for (int k = 0; !rc && k < m->nmaterials; k++) ids[k] = -1;
    for (size_t i = 0; !rc && i < m->nfaces; i++) {
        const nn_face *f = &m->faces[i];
        if (ids[f->material] < 0) {
            float c[3];
            nn_mesh_color(m, f->material, c);
            for (int k = 0; rgb && k < 3; k++) c[k] = rgb(c[k], precision);
            if ((ids[f->material] = nn_tris_acc_material(a, m->materials[f->material], c)) < 0) rc = -1;
        }
        const uint32_t *ix = m->index + f->first;
        for (int k = 2; !rc && k < f->count; k++, tri += 3) {
            tri[0] = base + ix[0], tri[1] = base + ix[k - 1], tri[2] = base + ix[k];
            *mat++ = (uint16_t)ids[f->material];
        }
    }
    free(ids);
    return rc;
}

int nn_keep_faces(nn_tris_acc *a, const nn_mesh *m, int precision)
{
    return nn_keep_fans(a, m, precision, NULL, NULL);
}

static int shape_of(nn_tris_acc *a, const nn_solid *s)
{
    nn_tris_key key = {s->part, (uint64_t)s->kind << 16 | s->param};
    int id = nn_tris_acc_find_shape(a, key);
    if (id >= 0) return id;
    nn_tris_shape sh;
    if (build_shape(s, &sh)) return -1;
    return nn_tris_acc_add_shape(a, key, &sh);
}

/* The chunk's faces but the solids' (solid[f] set), as a chunk of its own:
 * the same transform and materials, its vertices those the faces use. */
static int plain_view(const nn_mesh *m, const unsigned char *solid, nn_mesh *v)
{
    *v = *m;
    v->solids = NULL, v->nsolids = 0;
    size_t nf = 0, ni = 0;
    for (size_t i = 0; i < m->nfaces; i++)
        if (!solid[i]) nf++, ni += m->faces[i].count;
    v->faces = malloc(sizeof *v->faces * (nf ? nf : 1));
    v->index = malloc(sizeof *v->index * (ni ? ni : 1));
    uint32_t *remap = malloc(sizeof *remap * (m->nverts ? m->nverts : 1));
    v->pos = malloc(12 * (m->nverts ? m->nverts : 1));
    if (!v->faces || !v->index || !remap || !v->pos) {
        free(v->faces), free(v->index), free(remap), free(v->pos);
        return -1;
    }
    memset(remap, 0xff, sizeof *remap * m->nverts);
    size_t nv = 0;
    v->nfaces = v->nindex = 0;
    for (size_t i = 0; i < m->nfaces; i++) {
        if (solid[i]) continue;
        nn_face f = m->faces[i];
        const uint32_t *ix = m->index + f.first;
        f.first = (uint32_t)v->nindex;
        for (int k = 0; k < f.count; k++) {
            if (remap[ix[k]] == UINT32_MAX) {
                memcpy(v->pos + 3 * nv, m->pos + 3 * (size_t)ix[k], 12);
                remap[ix[k]] = (uint32_t)nv++;
            }
            v->index[v->nindex++] = remap[ix[k]];
        }
        v->faces[v->nfaces++] = f;
    }
    v->nverts = nv;
    free(remap);
    return 0;
}

int nn_keep_chunk(nn_tris_acc *a, const nn_mesh *m, nn_keep_fn plain, int precision, int places)
{
    if (!plain) plain = nn_glb_keep;
    if (m->nsolids == 0 || !places) return plain(a, m, precision);
    unsigned char *solid = calloc(m->nfaces ? m->nfaces : 1, 1);
    int *mat = malloc(sizeof *mat * (size_t)(m->nmaterials ? m->nmaterials : 1));
    int rc = solid && mat ? 0 : -1;
    size_t placed = 0;
    for (size_t i = 0; !rc && i < m->nsolids; i++) {
        const nn_solid *s = &m->solids[i];
        float xf[12];
        if (s->first_face + (size_t)s->nfaces > m->nfaces || s->material >= m->nmaterials || nn_keep_xf(m, s, xf))
            continue; /* kept as its faces */
        memset(solid + s->first_face, 1, s->nfaces);
        placed += s->nfaces; /* solids do not share faces */
    }
    if (!rc && placed < m->nfaces) { /* the plain faces first: their materials get the format's colours */
        nn_mesh v;
        if (plain_view(m, solid, &v)) rc = -1;
        else {
            if (v.nfaces) rc = plain(a, &v, precision);
            free(v.faces), free(v.index), free(v.pos);
        }
    }
    for (int k = 0; !rc && k < m->nmaterials; k++) mat[k] = -1;
    int last = -1;
    const nn_solid *last_s = NULL;
    for (size_t i = 0; !rc && i < m->nsolids; i++) {
        const nn_solid *s = &m->solids[i];
        float xf[12];
        if (s->first_face + (size_t)s->nfaces > m->nfaces || s->material >= m->nmaterials || nn_keep_xf(m, s, xf))
            continue;
        if (mat[s->material] < 0) {
            float rgb[3];
            nn_mesh_color(m, s->material, rgb);
            if ((mat[s->material] = nn_tris_acc_material(a, m->materials[s->material], rgb)) < 0) rc = -1;
        }
        int shape = last_s && nn_proto_same(last_s, s) ? last : shape_of(a, s);
        nn_tris_place *p = shape >= 0 ? nn_tris_acc_place(a) : NULL;
        if (!p) rc = -1;
        else {
            memcpy(p->xf, xf, sizeof xf);
            p->shape = (uint32_t)shape;
            p->mat = (uint16_t)mat[s->material];
            last = shape, last_s = s;
        }
    }
    free(solid);
    free(mat);
    return rc;
}
