#include "nn_lod.h"

#include <stdlib.h>
#include <string.h>

int nn_lod_set_rank(nn_mesh *m, int rank)
{
    if (rank < 0 || rank >= NN_LOD_ALL_RANKS) return -1;
    if (!m->lod && !(m->lod = calloc(1, sizeof *m->lod))) return -1;
    nn_lod *l = m->lod;
    l->rank = (uint16_t)rank;
    /* A run that holds no face yet (or whose faces a failed primitive took
     * back) is replaced rather than followed: runs stay in face order. */
    while (l->nruns && l->runs[l->nruns - 1].first >= m->nfaces) l->nruns--;
    if (l->nruns && l->runs[l->nruns - 1].rank == rank) return 0;
    if (l->nruns == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 64;
        nn_lod_run *r = realloc(l->runs, cap * sizeof *r);
        if (!r) return -1;
        l->runs = r, l->cap = cap;
    }
    l->runs[l->nruns++] = (nn_lod_run){.first = m->nfaces, .rank = (uint16_t)rank};
    return 0;
}

/* Run i of m's faces, 0 .. nruns(m): faces [*a, *b) of one rank. Faces
 * before the first run (added before any rank was set) have rank
 * NN_LOD_KEEP: what a style draws of its own stays until the merged level. */
static size_t nruns(const nn_mesh *m) { return m->lod ? m->lod->nruns : 0; }

static unsigned run_at(const nn_mesh *m, size_t i, size_t *a, size_t *b)
{
    const nn_lod *l = m->lod;
    *a = i == 0 ? 0 : l->runs[i - 1].first;
    *b = i < nruns(m) ? l->runs[i].first : m->nfaces;
    if (*b > m->nfaces) *b = m->nfaces;
    if (*a > *b) *a = *b;
    return i == 0 ? NN_LOD_KEEP : l->runs[i - 1].rank;
}

void nn_lod_histogram(const nn_mesh *m, uint64_t tris[NN_LOD_ALL_RANKS])
{
    memset(tris, 0, NN_LOD_ALL_RANKS * sizeof *tris);
    for (size_t i = 0; i <= nruns(m); i++) {
        size_t a, b;
        unsigned rank = run_at(m, i, &a, &b);
        for (size_t f = a; f < b; f++) tris[rank] += (uint64_t)m->faces[f].count - 2;
    }
}

int nn_lod_set_cuts(nn_mesh *m, const int *cut, int n)
{
    if (n < 1 || n > NN_LOD_MAX) return -1;
    for (int k = 0; k < n; k++)
        if (cut[k] < 0 || cut[k] >= NN_LOD_RANKS || (k && cut[k] < cut[k - 1])) return -1;
    if (!m->lod && !(m->lod = calloc(1, sizeof *m->lod))) return -1;
    m->lod->levels = n;
    m->lod->cut[0] = 0;
    for (int k = 0; k < n; k++) m->lod->cut[k + 1] = (uint8_t)cut[k];
    return 0;
}

int nn_lod_keeps(const nn_mesh *m, int k, unsigned rank)
{
    const nn_lod *l = m->lod;
    if (!l) return 1;
    if (k <= 0 || !l->levels) return rank < NN_LOD_ONLY_LAST;
    unsigned cut = l->cut[k < l->levels ? k : l->levels];
    if (rank >= NN_LOD_STANDIN) return cut != NN_LOD_ONLY_LAST && rank - NN_LOD_STANDIN < cut;
    return cut == NN_LOD_ONLY_LAST ? rank == NN_LOD_ONLY_LAST : rank != NN_LOD_ONLY_LAST && rank >= cut;
}

uint64_t nn_lod_triangles(const nn_mesh *m, int k)
{
    uint64_t n = 0;
    for (size_t i = 0; i <= nruns(m); i++) {
        size_t a, b;
        unsigned rank = run_at(m, i, &a, &b);
        if (nn_lod_keeps(m, k, rank))
            for (size_t f = a; f < b; f++) n += (uint64_t)m->faces[f].count - 2;
    }
    return n;
}

int nn_lod_count(const nn_mesh *m, int k, uint64_t *faces, uint64_t *tris, uint64_t *verts)
{
    uint8_t *used = calloc(m->nverts ? m->nverts : 1, 1);
    if (!used) return -1;
    uint64_t nf = 0, nt = 0, nv = 0;
    for (size_t i = 0; i <= nruns(m); i++) {
        size_t a, b;
        unsigned rank = run_at(m, i, &a, &b);
        if (nn_lod_keeps(m, k, rank))
            for (size_t f = a; f < b; f++) {
                const nn_face *g = &m->faces[f];
                nf++, nt += (uint64_t)g->count - 2;
                for (int c = 0; c < g->count; c++) {
                    uint32_t v = m->index[g->first + c];
                    nv += !used[v];
                    used[v] = 1;
                }
            }
    }
    free(used);
    *faces = nf, *tris = nt, *verts = nv;
    return 0;
}

static int copy_materials(nn_mesh *v, const nn_mesh *m)
{
    int n = m->nmaterials;
    v->materials = calloc((size_t)(n ? n : 1), sizeof *v->materials);
    v->shapes = calloc((size_t)(n ? n : 1), sizeof *v->shapes);
    if (!v->materials || !v->shapes) return -1;
    for (int i = 0; i < n; i++) {
        if (!(v->materials[i] = strdup(m->materials[i]))) return -1;
        v->nmaterials = i + 1;
        v->shapes[i] = m->shapes ? m->shapes[i] : 0;
    }
    if (m->ncolors) {
        if (!(v->colors = malloc((size_t)m->ncolors * sizeof *v->colors))) return -1;
        memcpy(v->colors, m->colors, (size_t)m->ncolors * sizeof *v->colors);
        v->ncolors = m->ncolors;
    }
    return 0;
}

/* The faces kept, their corners renumbered over the vertices they use;
 * at[f] is face f's number in v, or SIZE_MAX when it is left out. */
static int copy_faces(nn_mesh *v, const nn_mesh *m, int k, size_t *at)
{
    size_t nf = 0, ni = 0;
    for (size_t i = 0; i <= nruns(m); i++) {
        size_t a, b;
        unsigned rank = run_at(m, i, &a, &b);
        int keep = nn_lod_keeps(m, k, rank);
        for (size_t f = a; f < b; f++) {
            at[f] = keep ? nf++ : SIZE_MAX;
            if (keep) ni += m->faces[f].count;
        }
    }
    uint32_t *vmap = malloc((m->nverts ? m->nverts : 1) * sizeof *vmap);
    v->faces = malloc((nf ? nf : 1) * sizeof *v->faces);
    v->index = malloc((ni ? ni : 1) * sizeof *v->index);
    if (!vmap || !v->faces || !v->index) return free(vmap), -1;
    /* The vertices used keep their order: a view that keeps every face is
     * the chunk, and writes the same bytes. */
    memset(vmap, 0xff, (m->nverts ? m->nverts : 1) * sizeof *vmap);
    for (size_t f = 0; f < m->nfaces; f++)
        for (int c = 0; at[f] != SIZE_MAX && c < m->faces[f].count; c++) vmap[m->index[m->faces[f].first + c]] = 0;
    size_t nv = 0;
    for (size_t i = 0; i < m->nverts; i++)
        if (vmap[i] != UINT32_MAX) vmap[i] = (uint32_t)nv++;
    for (size_t f = 0; f < m->nfaces; f++) {
        if (at[f] == SIZE_MAX) continue;
        nn_face g = m->faces[f];
        for (int c = 0; c < g.count; c++) v->index[v->nindex + (size_t)c] = vmap[m->index[g.first + c]];
        g.first = (uint32_t)v->nindex;
        v->nindex += g.count;
        v->faces[v->nfaces++] = g;
    }
    v->pos = malloc((nv ? nv : 1) * 3 * sizeof *v->pos);
    if (!v->pos) return free(vmap), -1;
    for (size_t i = 0; i < m->nverts; i++)
        if (vmap[i] != UINT32_MAX) memcpy(v->pos + 3 * (size_t)vmap[i], m->pos + 3 * i, 3 * sizeof *v->pos);
    v->nverts = v->cap_verts = nv;
    v->cap_faces = v->nfaces, v->cap_index = v->nindex;
    free(vmap);
    return 0;
}

/* A solid stays a solid where its faces all stay (they are one shape's, of one rank). */
static int copy_solids(nn_mesh *v, const nn_mesh *m, const size_t *at)
{
    if (!m->nsolids) return 0;
    if (!(v->solids = malloc(m->nsolids * sizeof *v->solids))) return -1;
    for (size_t i = 0; i < m->nsolids; i++) {
        nn_solid s = m->solids[i];
        if (!s.nfaces || s.first_face >= m->nfaces || at[s.first_face] == SIZE_MAX) continue;
        s.first_face = (uint32_t)at[s.first_face];
        v->solids[v->nsolids++] = s;
    }
    v->cap_solids = m->nsolids;
    return 0;
}

/* Sockets are where a game attaches things, whatever the level it draws. */
static int copy_sockets(nn_mesh *v, const nn_mesh *m)
{
    if (!m->nsockets) return 0;
    if (!(v->sockets = malloc(m->nsockets * sizeof *v->sockets))) return -1;
    memcpy(v->sockets, m->sockets, m->nsockets * sizeof *v->sockets);
    v->nsockets = v->cap_sockets = m->nsockets;
    return 0;
}

nn_mesh *nn_lod_view(const nn_mesh *m, int k, const char *name)
{
    nn_mesh *v = nn_mesh_new(name ? name : m->name);
    size_t *at = malloc((m->nfaces ? m->nfaces : 1) * sizeof *at);
    int rc = !v || !at ? -1 : 0;
    if (!rc) {
        v->xf = m->xf;
        rc = copy_materials(v, m);
    }
    if (!rc) rc = copy_faces(v, m, k, at);
    if (!rc) rc = copy_solids(v, m, at);
    if (!rc) rc = copy_sockets(v, m);
    free(at);
    if (rc) return nn_mesh_free(v), NULL;
    return v;
}

void nn_lod_free(nn_lod *l)
{
    if (!l) return;
    free(l->runs);
    free(l);
}
