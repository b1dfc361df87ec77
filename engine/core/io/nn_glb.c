#include "nn_glb.h"

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_file.h"
#include "nn_format.h"
#include "nn_glb_defs.h"
#include "nn_glb_pack.h"
#include "nn_lod.h"
#include "nn_matlist.h"
#include "nn_proto.h"
#include "nn_spool.h"
#include "nn_uv.h"

#define CORNER_FLOATS 8 /* position, normal, uv */
#define CORNER_BYTES (4 * CORNER_FLOATS)
#define ROUGHNESS 0.8

/* One glTF primitive: the faces of one material of one chunk. */
typedef struct prim {
    int material;      /* into the writer's materials */
    uint32_t ncorners; /* vertices */
    uint64_t nindex;   /* 3 per triangle */
    uint64_t voff, ioff;
    float lo[3], hi[3];
    nn_glb_packed pk; /* --compress: its layout and lengths (the streams freed once spooled) */
} prim;

typedef struct mesh_rec {
    char *name;
    size_t first, nprims; /* into prims */
    int material;         /* >= 0: a prototype's, one primitive of prims[first]'s geometry in it */
    long proto;           /* then its proto, else -1 */
} mesh_rec;

/* A chunk's node, followed in the nodes by its nchildren instanced nodes. */
typedef struct node_rec {
    char *name;
    long mesh;        /* -1: none */
    long inst;        /* into insts, or -1 */
    size_t nchildren;
    int level;        /* of detail: 0, or a coarser level's node (not in the scene; MSFT_lod) */
    long lods;        /* a level-0 node's coarser levels: into lodsets, or -1 */
    int quant;        /* --compress, with a mesh: dequantised by its translation and scale */
    nn_glb_quant q;
} node_rec;

/* A chunk's node at each level of detail (--lod), finest first. */
typedef struct lodset {
    size_t node[NN_LOD_MAX + 1];
} lodset;

/* One instanced node's placements: count translations, then rotations, then
 * scales, back to back in the BIN from `off`. */
typedef struct inst_rec {
    uint64_t off;
    uint32_t count;
    uint64_t eoff[3], elen[3]; /* --compress: each stream's encoded bytes */
} inst_rec;

/* A unit shape whose geometry is in the BIN, and the meshes made of it. */
typedef struct proto_rec {
    nn_solid key;
    size_t prim;
    nn_glb_quant q; /* --compress: its positions', folded into each placement */
} proto_rec;

typedef struct shape_rec {
    size_t proto;
    int material; /* the writer's */
    size_t mesh;
} shape_rec;

typedef struct socket_kind {
    char kind[NN_SOCKET_KIND];
    uint32_t count;
} socket_kind;

/* Open addressing, grown to stay half empty. A slot holds an entry's hash
 * (high 32 bits) and its index + 1 (low; 0: empty), so that growing needs
 * no entry and a probe compares hashes before keys. */
typedef struct table {
    uint64_t *slot;
    size_t cap, n;
} table;

struct nn_glb_writer {
    char *path;
    nn_file *out;   /* opened at once, so a bad path fails before any work */
    nn_spool *bin;
    prim *prims;
    size_t nprims, cap_prims;
    mesh_rec *meshes;
    size_t nmeshes, cap_meshes;
    node_rec *nodes;
    size_t nnodes, cap_nodes;
    nn_matlist mats;       /* first-seen order, with their colours */
    int instancing;        /* solids as instances of their shapes */
    int compress;          /* quantized, meshopt-encoded buffers (nn_glb_pack.h) */
    inst_rec *insts;
    size_t ninsts, cap_insts;
    proto_rec *protos;
    size_t nprotos, cap_protos;
    shape_rec *shapes;
    size_t nshapes, cap_shapes;
    table proto_at, shape_at;
    int levels, kept;      /* coarser levels of detail written, and kept at commit */
    int level;             /* of the nodes being added */
    lodset *lodsets;
    size_t nlodsets, cap_lodsets;
    nn_socket *sockets;    /* the chunks', in file order */
    uint32_t *socket_no;   /* each one's number among those of its kind */
    size_t nsockets, cap_sockets, cap_socket_no;
    socket_kind *kinds;    /* the kinds seen, each with its count so far */
    size_t nkinds, cap_kinds;
};

/* ---- small helpers ------------------------------------------------------- */

/* ---- the writer ---------------------------------------------------------- */

static void writer_free(nn_glb_writer *w)
{
    nn_file_abort(w->out);
    nn_spool_free(w->bin);
    for (size_t i = 0; i < w->nmeshes; i++) free(w->meshes[i].name);
    free(w->meshes);
    for (size_t i = 0; i < w->nnodes; i++) free(w->nodes[i].name);
    free(w->nodes);
    free(w->insts);
    free(w->lodsets);
    free(w->protos);
    free(w->shapes);
    free(w->sockets);
    free(w->socket_no);
    free(w->kinds);
    free(w->proto_at.slot);
    free(w->shape_at.slot);
    free(w->prims);
    nn_matlist_free(&w->mats);
    free(w->path);
    free(w);
}

nn_glb_writer *nn_glb_open(const char *path, nn_error *err)
{
    if (!path || !*path) return nn_error_set(err, "glb output: the path is empty"), NULL;
    nn_glb_writer *w = calloc(1, sizeof *w);
    if (!w || !(w->path = strdup(path))) {
        free(w);
        return nn_error_set(err, "%s: out of memory", path), NULL;
    }
    if (!(w->out = nn_file_open(path, err)) || !(w->bin = nn_spool_open(path, err))) {
        writer_free(w);
        return NULL;
    }
    return w;
}

/* The writer's index of material `id` of chunk m, recorded with its colour on
 * first sight; -1 when out of memory. */
static int note_material(nn_glb_writer *w, const nn_mesh *m, int id)
{
    return nn_matlist_note(&w->mats, m, id);
}

/* The unit outward normal of a face (Newell's); the node's normal for a face
 * without area, as glTF wants unit normals everywhere. */
static void face_normal(const nn_mesh *m, const nn_face *f, float out[3])
{
    double n[3] = {0, 0, 0};
    for (int k = 0; k < f->count; k++) {
        const float *a = m->pos + 3 * (size_t)m->index[f->first + k];
        const float *b = m->pos + 3 * (size_t)m->index[f->first + (k + 1) % f->count];
        n[0] += ((double)a[1] - b[1]) * ((double)a[2] + b[2]);
        n[1] += ((double)a[2] - b[2]) * ((double)a[0] + b[0]);
        n[2] += ((double)a[0] - b[0]) * ((double)a[1] + b[1]);
    }
    double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 1e-200) || !isfinite(len)) {
        n[0] = m->xf.n.x, n[1] = m->xf.n.y, n[2] = m->xf.n.z;
        len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    }
    for (int k = 0; k < 3; k++) out[k] = (float)(n[k] / len);
}

/* One corner of face f as put_prim writes it: position, normal, (u, 1 - v). */
static void put_corner(const nn_mesh *m, const nn_face *f, int k, const float nrm[3], float *c)
{
    uint32_t vi = m->index[f->first + k];
    memcpy(c, m->pos + 3 * (size_t)vi, 3 * sizeof *c);
    memcpy(c + 3, nrm, 3 * sizeof *c);
    nn_uv_of(m, vi, f->uv, c + 6);
    c[7] = 1.0f - c[7];
}

/* A mirrored chunk's quads are stored backwards (nn_mesh_face): split along
 * the other diagonal, they are split as the mirror image of the original, and
 * as an instance of their shape would be. Face f's triangles from corner base
 * into t; their index count. */
static int face_tris(const nn_mesh *m, const nn_face *f, uint32_t base, uint32_t *t)
{
    uint32_t d = f->count == 4 && m->xf.flip;
    const uint32_t c[6] = {base, base + 1, base + 2 + d, base + d, base + 2, base + 3};
    int n = f->count == 4 ? 6 : 3;
    memcpy(t, c, (size_t)n * sizeof *t);
    return n;
}

/* put_prim under --compress: the corners and triangles gathered, packed
 * (nn_glb_pack.h) and spooled, each stream padded to 4 bytes. */
static void spool_padded(nn_spool *s, const unsigned char *p, size_t n)
{
    static const unsigned char zero[4] = {0};
    nn_spool_put(s, p, n);
    if (n % 4) nn_spool_put(s, zero, 4 - n % 4);
}

static int put_packed(nn_glb_writer *w, const nn_mesh *m, const uint32_t *order, size_t n, const nn_glb_quant *q,
                      prim *p)
{
    size_t nc = 0, ni = 0;
    for (size_t i = 0; i < n; i++) nc += m->faces[order[i]].count, ni += m->faces[order[i]].count == 4 ? 6 : 3;
    float *c = malloc((nc ? nc : 1) * CORNER_BYTES);
    uint32_t *t = malloc((ni ? ni : 1) * sizeof *t);
    int rc = -1;
    if (c && t) {
        uint32_t base = 0;
        size_t at = 0;
        for (size_t i = 0; i < n; i++) {
            const nn_face *f = &m->faces[order[i]];
            float nrm[3];
            face_normal(m, f, nrm);
            for (int k = 0; k < f->count; k++) put_corner(m, f, k, nrm, c + CORNER_FLOATS * (base + (uint32_t)k));
            at += (size_t)face_tris(m, f, base, t + at);
            base += f->count;
        }
        rc = nn_glb_pack_prim(c, nc, t, ni, q, &p->pk);
    }
    free(c);
    free(t);
    if (rc) return -1;
    p->voff = nn_spool_size(w->bin);
    spool_padded(w->bin, p->pk.vdata, p->pk.vbytes);
    p->ioff = nn_spool_size(w->bin);
    spool_padded(w->bin, p->pk.idata, p->pk.ibytes);
    free(p->pk.vdata), free(p->pk.idata);
    p->pk.vdata = p->pk.idata = NULL;
    p->ncorners = p->pk.nverts;
    p->nindex = p->pk.nindex;
    return 0;
}

/* The corners of the faces in `order` (one material's), then their triangles;
 * under --compress packed, positions quantized by q. 0, or -1 out of memory. */
static int put_prim(nn_glb_writer *w, const nn_mesh *m, const uint32_t *order, size_t n, const nn_glb_quant *q,
                    prim *p)
{
    if (w->compress) return put_packed(w, m, order, n, q, p);
    float v[4 * CORNER_FLOATS];
    for (int k = 0; k < 3; k++) p->lo[k] = INFINITY, p->hi[k] = -INFINITY;
    p->voff = nn_spool_size(w->bin);
    for (size_t i = 0; i < n; i++) {
        const nn_face *f = &m->faces[order[i]];
        float nrm[3];
        face_normal(m, f, nrm);
        for (int k = 0; k < f->count; k++) {
            float *c = v + CORNER_FLOATS * k;
            put_corner(m, f, k, nrm, c);
            for (int a = 0; a < 3; a++) p->lo[a] = fminf(p->lo[a], c[a]), p->hi[a] = fmaxf(p->hi[a], c[a]);
        }
        nn_spool_f32s(w->bin, v, (size_t)CORNER_FLOATS * f->count);
    }
    p->ioff = nn_spool_size(w->bin);
    uint32_t base = 0;
    for (size_t i = 0; i < n; i++) {
        const nn_face *f = &m->faces[order[i]];
        uint32_t t[6];
        nn_spool_u32s(w->bin, t, (size_t)face_tris(m, f, base, t));
        base += f->count;
    }
    p->ncorners = base;
    p->nindex = (nn_spool_size(w->bin) - p->ioff) / 4;
    return 0;
}

/* Face numbers grouped by material, in face order within each, leaving out
 * the faces marked in skip (NULL: none): a counting sort. start[k] ..
 * start[k + 1] is material k's run. */
static int group_faces(const nn_mesh *m, const uint8_t *skip, uint32_t **order, size_t **start)
{
    *order = malloc((m->nfaces ? m->nfaces : 1) * sizeof **order);
    *start = calloc((size_t)m->nmaterials + 1, sizeof **start);
    if (!*order || !*start) return -1;
    for (size_t i = 0; i < m->nfaces; i++)
        if (!skip || !skip[i]) (*start)[m->faces[i].material + 1]++;
    for (int k = 0; k < m->nmaterials; k++) (*start)[k + 1] += (*start)[k];
    size_t *at = malloc(((size_t)m->nmaterials + 1) * sizeof *at);
    if (!at) return -1;
    memcpy(at, *start, ((size_t)m->nmaterials + 1) * sizeof *at);
    for (size_t i = 0; i < m->nfaces; i++)
        if (!skip || !skip[i]) (*order)[at[m->faces[i].material]++] = (uint32_t)i;
    free(at);
    return 0;
}

/* Past this the glb's 32-bit lengths overflow, leaving room for the JSON. */
#define GLB_MAX_BIN (UINT32_MAX - ((uint64_t)64 << 20))

static int add_prims(nn_glb_writer *w, const nn_mesh *m, const uint32_t *order, const size_t *start,
                     const nn_glb_quant *q, nn_error *err)
{
    for (int k = 0; k < m->nmaterials; k++) {
        size_t n = start[k + 1] - start[k];
        if (n == 0) continue;
        if (n > UINT32_MAX / 4)
            return nn_error_set(err, "%s: chunk '%s' has too many faces for glb", w->path, m->name);
        if (nn_glb_grow(&w->prims, &w->cap_prims, w->nprims + 1, sizeof *w->prims))
            return nn_error_set(err, "%s: out of memory", w->path);
        prim *p = &w->prims[w->nprims];
        memset(p, 0, sizeof *p);
        if ((p->material = note_material(w, m, k)) < 0 || put_prim(w, m, order + start[k], n, q, p))
            return nn_error_set(err, "%s: out of memory", w->path);
        w->nprims++;
        if (nn_spool_size(w->bin) > GLB_MAX_BIN)
            return nn_error_set(err, "%s: a glb file cannot pass 4 GiB; write .obj or .ply instead", w->path);
    }
    return nn_spool_check(w->bin, err);
}

void nn_glb_set_instancing(nn_glb_writer *w, int on) { w->instancing = on != 0; }

void nn_glb_set_compress(nn_glb_writer *w, int on) { w->compress = on != 0; }

static char *dup_printf(const char *a, const char *sep, const char *b)
{
    size_t n = strlen(a) + strlen(sep) + strlen(b) + 1;
    char *d = malloc(n);
    if (d) snprintf(d, n, "%s%s%s", a, sep, b);
    return d;
}

/* A node, its index or -1 when out of memory. */
static long add_node(nn_glb_writer *w, const char *name, long mesh, long inst)
{
    if (nn_glb_grow(&w->nodes, &w->cap_nodes, w->nnodes + 1, sizeof *w->nodes)) return -1;
    node_rec *n = &w->nodes[w->nnodes];
    if (!(n->name = strdup(name))) return -1;
    n->mesh = mesh, n->inst = inst, n->nchildren = 0, n->level = w->level, n->lods = -1, n->quant = 0;
    return (long)w->nnodes++;
}

/* A mesh of the chunk's faces but those marked in skip; *mesh is -1 when no
 * face is left. */
static int add_faces_mesh(nn_glb_writer *w, const nn_mesh *m, const uint8_t *skip, const nn_glb_quant *q, long *mesh,
                          nn_error *err)
{
    *mesh = -1;
    uint32_t *order = NULL;
    size_t *start = NULL;
    int rc = group_faces(m, skip, &order, &start) ? nn_error_set(err, "%s: out of memory", w->path) : 0;
    if (rc == 0 && start[m->nmaterials] > 0) {
        int room = nn_glb_grow(&w->meshes, &w->cap_meshes, w->nmeshes + 1, sizeof *w->meshes) == 0;
        mesh_rec *r = room ? &w->meshes[w->nmeshes] : NULL;
        if (!r || !(r->name = strdup(m->name))) rc = nn_error_set(err, "%s: out of memory", w->path);
        else {
            r->first = w->nprims;
            r->material = -1, r->proto = -1;
            /* On failure the writer is failed from here (the spool holds part of
             * a chunk); what it keeps must still be whole for nn_glb_abort. */
            if ((rc = add_prims(w, m, order, start, q, err)) != 0) free(r->name), w->nprims = r->first;
            else r->nprims = w->nprims - r->first, *mesh = (long)w->nmeshes++;
        }
    }
    free(order);
    free(start);
    return rc;
}

/* ---- prototypes and their instances -------------------------------------- */

static unsigned shape_hash(const nn_solid *key, int material)
{
    return nn_proto_hash(key) * 31u + (unsigned)material;
}

/* Room for one more entry in t, rehashing it when it is half full. */
static int table_room(table *t)
{
    if (2 * (t->n + 1) <= t->cap) return 0;
    size_t cap = t->cap ? 2 * t->cap : 64;
    uint64_t *slot = calloc(cap, sizeof *slot);
    if (!slot) return -1;
    for (size_t i = 0; i < t->cap; i++) {
        if (!t->slot[i]) continue;
        size_t at = (t->slot[i] >> 32) & (cap - 1);
        while (slot[at]) at = (at + 1) & (cap - 1);
        slot[at] = t->slot[i];
    }
    free(t->slot);
    t->slot = slot;
    t->cap = cap;
    return 0;
}

static void table_set(table *t, uint64_t *slot, unsigned h, size_t index)
{
    *slot = (uint64_t)h << 32 | (uint32_t)(index + 1);
    t->n++;
}

/* The entry in a slot (its index), -1 when empty. */
static long slot_entry(const uint64_t *slot) { return *slot ? (long)(uint32_t)*slot - 1 : -1; }

/* The slot of s's shape in proto_at (h its hash): its entry, or the empty slot
 * where it goes. */
static uint64_t *proto_slot(nn_glb_writer *w, const nn_solid *s, unsigned h)
{
    size_t mask = w->proto_at.cap - 1;
    for (size_t i = h & mask;; i = (i + 1) & mask) {
        uint64_t *sl = &w->proto_at.slot[i];
        if (!*sl || ((*sl >> 32) == h && nn_proto_same(&w->protos[slot_entry(sl)].key, s))) return sl;
    }
}

static uint64_t *shape_slot(nn_glb_writer *w, const nn_solid *s, int material, unsigned h)
{
    size_t mask = w->shape_at.cap - 1;
    for (size_t i = h & mask;; i = (i + 1) & mask) {
        uint64_t *sl = &w->shape_at.slot[i];
        if (!*sl) return sl;
        const shape_rec *r = &w->shapes[slot_entry(sl)];
        if ((*sl >> 32) == h && r->material == material && nn_proto_same(&w->protos[r->proto].key, s)) return sl;
    }
}

/* s's unit shape written into the BIN once: its index in protos, or -1. */
static long proto_of(nn_glb_writer *w, const nn_solid *s, nn_error *err)
{
    unsigned h = nn_proto_hash(s);
    if (table_room(&w->proto_at)) return nn_error_set(err, "%s: out of memory", w->path);
    uint64_t *sl = proto_slot(w, s, h);
    if (*sl) return slot_entry(sl);
    char name[96];
    nn_proto_name(s, name, sizeof name);
    nn_mesh *u = nn_mesh_new(name);
    int oom = !u || nn_mesh_material(u, "proto") != 0 ||
              nn_glb_grow(&w->protos, &w->cap_protos, w->nprotos + 1, sizeof *w->protos) ||
              nn_glb_grow(&w->prims, &w->cap_prims, w->nprims + 1, sizeof *w->prims);
    int rc = oom ? nn_error_set(err, "%s: out of memory", w->path) : nn_proto_build(u, s, 0, err);
    if (rc == 0) {
        uint32_t *order = NULL;
        size_t *start = NULL;
        if (group_faces(u, NULL, &order, &start)) rc = nn_error_set(err, "%s: out of memory", w->path);
        else {
            prim *p = &w->prims[w->nprims];
            proto_rec *r = &w->protos[w->nprotos];
            memset(p, 0, sizeof *p);
            nn_glb_quant_of(u->pos, u->nverts, &r->q);
            if (put_prim(w, u, order, u->nfaces, &r->q, p)) rc = nn_error_set(err, "%s: out of memory", w->path);
        }
        if (rc == 0) {
            prim *p = &w->prims[w->nprims];
            proto_rec *r = &w->protos[w->nprotos];
            p->material = -1;
            r->key = *s;
            r->prim = w->nprims++;
            table_set(&w->proto_at, sl, h, w->nprotos++);
        }
        free(order);
        free(start);
    }
    nn_mesh_free(u);
    return rc ? -1 : (long)w->nprotos - 1;
}

/* The mesh of s's shape in s's material, made on first sight; -1 on failure. */
static long shape_mesh(nn_glb_writer *w, const nn_mesh *m, const nn_solid *s, nn_error *err)
{
    int mat = note_material(w, m, s->material);
    if (mat < 0 || table_room(&w->shape_at)) return nn_error_set(err, "%s: out of memory", w->path);
    unsigned h = shape_hash(s, mat);
    uint64_t *sl = shape_slot(w, s, mat, h);
    if (*sl) return (long)w->shapes[slot_entry(sl)].mesh;
    long pr = proto_of(w, s, err); /* which touches proto_at, never this table */
    if (pr < 0) return -1;
    char name[96];
    nn_proto_name(s, name, sizeof name);
    if (nn_glb_grow(&w->meshes, &w->cap_meshes, w->nmeshes + 1, sizeof *w->meshes) ||
        nn_glb_grow(&w->shapes, &w->cap_shapes, w->nshapes + 1, sizeof *w->shapes))
        return nn_error_set(err, "%s: out of memory", w->path);
    mesh_rec *r = &w->meshes[w->nmeshes];
    if (!(r->name = dup_printf(name, ":", w->mats.names[mat]))) return nn_error_set(err, "%s: out of memory", w->path);
    r->first = w->protos[pr].prim, r->nprims = 1, r->material = mat, r->proto = pr;
    shape_rec *sr = &w->shapes[w->nshapes];
    sr->proto = (size_t)pr, sr->material = mat, sr->mesh = w->nmeshes++;
    table_set(&w->shape_at, sl, h, w->nshapes++);
    return (long)sr->mesh;
}

/* A solid kept as an instance: its mesh, its place among the chunk's solids
 * (the order within a mesh), and its translation, rotation and scale. */
typedef struct placed {
    long mesh;
    size_t solid;
    float trs[10];
} placed;

static int by_mesh(const void *a, const void *b)
{
    const placed *p = a, *q = b;
    if (p->mesh != q->mesh) return p->mesh < q->mesh ? -1 : 1;
    return p->solid < q->solid ? -1 : p->solid > q->solid;
}

/* The chunk's solids that can be instances, their faces marked in skip. */
static long place_solids(nn_glb_writer *w, const nn_mesh *m, placed *pl, uint8_t *skip, nn_error *err)
{
    long n = 0;
    for (size_t i = 0; i < m->nsolids; i++) {
        const nn_solid *s = &m->solids[i];
        placed *p = &pl[n];
        if ((uint64_t)s->first_face + s->nfaces > m->nfaces || nn_proto_trs(m, s, p->trs, p->trs + 3, p->trs + 7))
            continue;
        if ((p->mesh = shape_mesh(w, m, s, err)) < 0) return -1;
        p->solid = i;
        memset(skip + s->first_face, 1, s->nfaces);
        n++;
    }
    qsort(pl, (size_t)n, sizeof *pl, by_mesh);
    return n;
}

/* v rotated by the unit quaternion r (x, y, z, w). */
static void rotate(const float r[4], const double v[3], double out[3])
{
    double q[3] = {r[0], r[1], r[2]}, w = r[3];
    double c[3] = {q[1] * v[2] - q[2] * v[1], q[2] * v[0] - q[0] * v[2], q[0] * v[1] - q[1] * v[0]};
    double cc[3] = {q[1] * c[2] - q[2] * c[1], q[2] * c[0] - q[0] * c[2], q[0] * c[1] - q[1] * c[0]};
    for (int k = 0; k < 3; k++) out[k] = v[k] + 2 * (w * c[k] + cc[k]);
}

/* Under --compress a placement takes in its shape's dequantisation (first,
 * as it must act before the placement: lo + step * q, the step uniform so
 * that it commutes with the rotation) and undoes its parent node's (whose
 * translation and scale would act after it): the same world positions. */
static void fold_quant(const nn_glb_quant *shape, const nn_glb_quant *parent, float trs[10])
{
    double s[3], lo[3] = {shape->lo[0], shape->lo[1], shape->lo[2]}, t[3];
    for (int k = 0; k < 3; k++) s[k] = (double)trs[7 + k] * lo[k];
    rotate(trs + 3, s, t);
    for (int k = 0; k < 3; k++) {
        double tk = trs[k] + t[k], sk = (double)trs[7 + k] * shape->step;
        if (parent) tk = (tk - parent->lo[k]) / parent->step, sk /= parent->step;
        trs[k] = (float)tk, trs[7 + k] = (float)sk;
    }
}

/* --compress: the n placements' three streams encoded, each after the last. */
static int put_packed_insts(nn_glb_writer *w, const placed *pl, size_t n, const nn_glb_quant *shape,
                            const nn_glb_quant *parent, inst_rec *r)
{
    static const int from[3] = {0, 3, 7}, width[3] = {3, 4, 3};
    float *v = malloc((n ? n : 1) * 10 * sizeof *v);
    if (!v) return -1;
    for (size_t i = 0; i < n; i++) {
        float trs[10];
        memcpy(trs, pl[i].trs, sizeof trs);
        fold_quant(shape, parent, trs);
        for (int a = 0, at = 0; a < 3; at += width[a] * (int)n, a++) memcpy(v + at + width[a] * i, trs + from[a], 4 * (size_t)width[a]);
    }
    int rc = 0;
    for (int a = 0, at = 0; a < 3 && rc == 0; at += width[a] * (int)n, a++) {
        unsigned char *e;
        size_t len;
        if ((rc = nn_glb_pack_attrs(v + at, n, 4 * (size_t)width[a], &e, &len)) != 0) break;
        r->eoff[a] = nn_spool_size(w->bin);
        r->elen[a] = len;
        spool_padded(w->bin, e, len);
        free(e);
    }
    free(v);
    return rc;
}

/* One instanced node for the n placements from pl, all of one mesh, under
 * the chunk's node `parent`. */
static int add_instances(nn_glb_writer *w, const nn_mesh *m, const placed *pl, size_t n, long parent, nn_error *err)
{
    if (nn_glb_grow(&w->insts, &w->cap_insts, w->ninsts + 1, sizeof *w->insts))
        return nn_error_set(err, "%s: out of memory", w->path);
    inst_rec *r = &w->insts[w->ninsts];
    r->off = nn_spool_size(w->bin);
    r->count = (uint32_t)n;
    static const int from[3] = {0, 3, 7}, width[3] = {3, 4, 3};
    if (w->compress) {
        const node_rec *up = &w->nodes[parent];
        const nn_glb_quant *shape = &w->protos[w->meshes[pl[0].mesh].proto].q;
        if (put_packed_insts(w, pl, n, shape, up->quant ? &up->q : NULL, r))
            return nn_error_set(err, "%s: out of memory", w->path);
    } else {
        for (int a = 0; a < 3; a++)
            for (size_t i = 0; i < n; i++) nn_spool_f32s(w->bin, pl[i].trs + from[a], (size_t)width[a]);
    }
    char *name = dup_printf(m->name, "/", w->meshes[pl[0].mesh].name);
    long node = name ? add_node(w, name, pl[0].mesh, (long)w->ninsts) : -1;
    free(name);
    if (node < 0) return nn_error_set(err, "%s: out of memory", w->path);
    w->ninsts++;
    return 0;
}

static int write_instanced(nn_glb_writer *w, const nn_mesh *m, const nn_glb_quant *q, nn_error *err)
{
    uint8_t *skip = calloc(m->nfaces, 1);
    placed *pl = malloc((m->nsolids ? m->nsolids : 1) * sizeof *pl);
    long n = !skip || !pl ? nn_error_set(err, "%s: out of memory", w->path) : place_solids(w, m, pl, skip, err);
    long mesh = -1, node = -1;
    int rc = n < 0 ? -1 : add_faces_mesh(w, m, skip, q, &mesh, err);
    if (rc == 0 && (mesh >= 0 || n > 0) && (node = add_node(w, m->name, mesh, -1)) < 0)
        rc = nn_error_set(err, "%s: out of memory", w->path);
    if (rc == 0 && node >= 0 && w->compress && mesh >= 0) w->nodes[node].quant = 1, w->nodes[node].q = *q;
    for (long a = 0, b; rc == 0 && a < n; a = b) {
        for (b = a + 1; b < n && pl[b].mesh == pl[a].mesh && b - a < (long)UINT32_MAX; b++) continue;
        if ((rc = add_instances(w, m, pl + a, (size_t)(b - a), node, err)) == 0) w->nodes[node].nchildren++;
    }
    free(skip);
    free(pl);
    if (rc == 0 && nn_spool_size(w->bin) > GLB_MAX_BIN)
        return nn_error_set(err, "%s: a glb file cannot pass 4 GiB; write .obj or .ply instead", w->path);
    return rc ? -1 : nn_spool_check(w->bin, err);
}

/* The chunk's sockets, each numbered among those of its kind so far. */
static int add_sockets(nn_glb_writer *w, const nn_mesh *m)
{
    size_t need = w->nsockets + m->nsockets;
    if (nn_glb_grow(&w->sockets, &w->cap_sockets, need, sizeof *w->sockets) ||
        nn_glb_grow(&w->socket_no, &w->cap_socket_no, need, sizeof *w->socket_no))
        return -1;
    for (size_t i = 0; i < m->nsockets; i++) {
        const nn_socket *s = &m->sockets[i];
        size_t k = 0;
        while (k < w->nkinds && strcmp(w->kinds[k].kind, s->kind)) k++;
        if (k == w->nkinds) {
            if (nn_glb_grow(&w->kinds, &w->cap_kinds, k + 1, sizeof *w->kinds)) return -1;
            memcpy(w->kinds[k].kind, s->kind, sizeof s->kind);
            w->kinds[k].count = 0;
            w->nkinds++;
        }
        w->socket_no[w->nsockets] = w->kinds[k].count++;
        w->sockets[w->nsockets++] = *s;
    }
    return 0;
}

static int write_chunk(nn_glb_writer *w, const nn_mesh *m, nn_error *err)
{
    if (m->nfaces == 0) return 0;
    nn_glb_quant q;
    nn_glb_quant_of(m->pos, m->nverts, &q);
    if (w->instancing) return write_instanced(w, m, &q, err);
    long mesh, node;
    if (add_faces_mesh(w, m, NULL, &q, &mesh, err)) return -1;
    if ((node = add_node(w, m->name, mesh, -1)) < 0) return nn_error_set(err, "%s: out of memory", w->path);
    if (w->compress && mesh >= 0) w->nodes[node].quant = 1, w->nodes[node].q = q;
    return 0;
}

/* ---- levels of detail (MSFT_lod) ------------------------------------------ */

void nn_glb_set_levels(nn_glb_writer *w, int levels) { w->levels = w->kept = levels; }
void nn_glb_keep_levels(nn_glb_writer *w, int kept) { w->kept = kept < w->levels ? kept : w->levels; }

/* The chunk once per level, each a node named CHUNK_LODk (the names Unity's
 * importers group), written as its own chunk is (plain or instanced); level
 * 0's node is the scene's and names the others in its MSFT_lod. A level with
 * no faces is an empty node, so every chunk has every level. */
static int write_levels(nn_glb_writer *w, const nn_mesh *m, nn_error *err)
{
    if (nn_glb_grow(&w->lodsets, &w->cap_lodsets, w->nlodsets + 1, sizeof *w->lodsets))
        return nn_error_set(err, "%s: out of memory", w->path);
    lodset *set = &w->lodsets[w->nlodsets];
    int rc = 0;
    for (int k = 0; rc == 0 && k <= w->levels; k++) {
        char name[32];
        snprintf(name, sizeof name, "_LOD%d", k);
        char *full = dup_printf(m->name, "", name);
        nn_mesh *v = full ? nn_lod_view(m, k, full) : NULL;
        size_t before = w->nnodes;
        w->level = k;
        if (!v) rc = nn_error_set(err, "%s: out of memory", w->path);
        else if ((rc = write_chunk(w, v, err)) == 0 && w->nnodes == before && add_node(w, full, -1, -1) < 0)
            rc = nn_error_set(err, "%s: out of memory", w->path);
        set->node[k] = before;
        nn_mesh_free(v);
        free(full);
    }
    w->level = 0;
    if (rc == 0) w->nodes[set->node[0]].lods = (long)w->nlodsets++;
    return rc;
}

int nn_glb_write_mesh(nn_glb_writer *w, const nn_mesh *m, nn_error *err)
{
    if (nn_spool_check(w->bin, err)) return -1;
    if (add_sockets(w, m)) return nn_error_set(err, "%s: out of memory", w->path);
    if (m->nfaces == 0) return 0;
    if (w->levels) return write_levels(w, m, err);
    return write_chunk(w, m, err);
}

/* ---- the JSON chunk ------------------------------------------------------ */

typedef struct jbuf {
    char *p;
    size_t n, cap;
    int oom;
} jbuf;

static void jput(jbuf *j, const char *s, size_t n)
{
    if (j->oom) return;
    if (nn_glb_grow(&j->p, &j->cap, j->n + n + 1, 1)) {
        j->oom = 1;
        return;
    }
    memcpy(j->p + j->n, s, n);
    j->n += n;
}

static void jputs(jbuf *j, const char *s) { jput(j, s, strlen(s)); }

static void NN_PRINTF(2, 3) jprintf(jbuf *j, const char *fmt, ...)
{
    char buf[256];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (n > 0 && (size_t)n < sizeof buf) jput(j, buf, (size_t)n);
    else j->oom = 1; /* nothing printed here is that long */
}

/* Length of the valid UTF-8 sequence at s, 0 when there is none. */
static int utf8_len(const unsigned char *s)
{
    if (s[0] < 0x80) return 1;
    int n = s[0] >= 0xF0 && s[0] <= 0xF4 ? 4 : s[0] >= 0xE0 ? 3 : s[0] >= 0xC2 && s[0] < 0xE0 ? 2 : 0;
    for (int k = 1; k < n; k++)
        if ((s[k] & 0xC0) != 0x80) return 0;
    return n;
}

/* A JSON string; bytes that are not UTF-8 (JSON must be) become '?'. */
static void jstr(jbuf *j, const char *s)
{
    jput(j, "\"", 1);
    for (const unsigned char *p = (const unsigned char *)s; *p;) {
        int n = utf8_len(p);
        if (n == 0) jput(j, "?", 1), p++;
        else if (*p == '"' || *p == '\\') jput(j, "\\", 1), jput(j, (const char *)p++, 1);
        else if (*p < 0x20) jprintf(j, "\\u%04x", *p++);
        else jput(j, (const char *)p, (size_t)n), p += n;
    }
    jput(j, "\"", 1);
}

/* A float exactly as stored (17 digits of its double), as min/max must match
 * the data bit for bit. */
static void jfloats(jbuf *j, const float *v, int n)
{
    jputs(j, "[");
    for (int k = 0; k < n; k++) jprintf(j, "%s%.17g", k ? "," : "", (double)v[k]);
    jputs(j, "]");
}

/* A node is written unless it is of a level past those kept; at[i] is node
 * i's index in the file. */
static int kept_node(const nn_glb_writer *w, size_t i) { return w->nodes[i].level <= w->kept; }

/* The chunks' nodes are the scene's (their finest level's, with --lod);
 * their instanced nodes their children. */
static void json_scene(jbuf *j, const nn_glb_writer *w, const size_t *at)
{
    jputs(j, "{\"asset\":{\"generator\":\"nurnie\",\"version\":\"2.0\"},");
    /* Required, not just used: without instancing a viewer would show each
     * shape once at the origin, which is wrong rather than plain; without
     * quantization the positions are not of a type glTF allows; without the
     * codec there are no bytes to read (the fallback buffer holds none).
     * MSFT_lod is only used: a viewer without it shows the finest level,
     * which is right. */
    const char *ext[4];
    int n = 0, nreq;
    if (w->ninsts) ext[n++] = EXT_INSTANCING;
    if (w->compress && w->nprims) ext[n++] = EXT_QUANTIZATION;
    if (w->compress && (w->nprims || w->ninsts)) ext[n++] = EXT_MESHOPT;
    nreq = n;
    if (w->nlodsets && w->kept) ext[n++] = "MSFT_lod";
    for (int pass = 0; pass < 2; pass++) {
        int upto = pass ? nreq : n;
        if (!upto) continue;
        jputs(j, pass ? "\"extensionsRequired\":[" : "\"extensionsUsed\":[");
        for (int k = 0; k < upto; k++) jprintf(j, "%s\"%s\"", k ? "," : "", ext[k]);
        jputs(j, "],");
    }
    jputs(j, "\"scene\":0,\"scenes\":[{");
    if (w->nnodes || w->nsockets) {
        jputs(j, "\"nodes\":[");
        size_t k = 0, kept = 0;
        for (size_t i = 0; i < w->nnodes; i += 1 + w->nodes[i].nchildren)
            if (w->nodes[i].level == 0) jprintf(j, "%s%zu", k++ ? "," : "", at[i]);
        for (size_t i = 0; i < w->nnodes; i++) kept += kept_node(w, i);
        for (size_t i = 0; i < w->nsockets; i++) jprintf(j, "%s%zu", k++ ? "," : "", kept + i);
        jputs(j, "]");
    }
    jputs(j, "}]");
}

/* A level-0 node's coarser levels, and the share of the screen from which
 * each level is drawn (a quarter of the triangles for half the size: a
 * quarter of the area), the last level's included (ids + 1 values). */
static void json_lods(jbuf *j, const nn_glb_writer *w, const node_rec *n, const size_t *at)
{
    if (n->lods < 0 || !w->kept) return;
    const lodset *set = &w->lodsets[n->lods];
    jputs(j, ",\"extensions\":{\"MSFT_lod\":{\"ids\":[");
    for (int k = 1; k <= w->kept; k++) jprintf(j, "%s%zu", k > 1 ? "," : "", at[set->node[k]]);
    jputs(j, "]}},\"extras\":{\"MSFT_screencoverage\":[");
    for (int k = 0; k <= w->kept; k++) jprintf(j, "%s%.6g", k ? "," : "", 0.5 * pow(0.25, k));
    jputs(j, "]}");
}

static void json_node(jbuf *j, const nn_glb_writer *w, size_t i, const size_t *at)
{
    const node_rec *n = &w->nodes[i];
    jputs(j, at[i] ? ",{\"name\":" : "{\"name\":");
    jstr(j, n->name);
    if (n->mesh >= 0) jprintf(j, ",\"mesh\":%ld", n->mesh);
    if (n->quant) {
        jputs(j, ",\"translation\":");
        jfloats(j, n->q.lo, 3);
        const float sc[3] = {n->q.step, n->q.step, n->q.step};
        jputs(j, ",\"scale\":");
        jfloats(j, sc, 3);
    }
    if (n->nchildren) {
        jputs(j, ",\"children\":[");
        for (size_t k = 0; k < n->nchildren; k++) jprintf(j, "%s%zu", k ? "," : "", at[i + 1 + k]);
        jputs(j, "]");
    }
    if (n->inst >= 0) {
        size_t a = 4 * w->nprims + 3 * (size_t)n->inst;
        jprintf(j, ",\"extensions\":{\"" EXT_INSTANCING "\":{\"attributes\":{\"TRANSLATION\":%zu,", a);
        jprintf(j, "\"ROTATION\":%zu,\"SCALE\":%zu}}}", a + 1, a + 2);
    }
    json_lods(j, w, n, at);
    jputs(j, "}");
}

/* A socket: an empty node at its place, named socket_KIND_N (N counting the
 * sockets of its kind in file order), its kind, size and direction in extras,
 * after the chunks' nodes. */
static void json_socket(jbuf *j, const nn_glb_writer *w, size_t i)
{
    const nn_socket *s = &w->sockets[i];
    jprintf(j, "%s{\"name\":\"socket_%s_%u\",\"translation\":", i || w->nnodes ? "," : "", s->kind, w->socket_no[i]);
    jfloats(j, s->pos, 3);
    jprintf(j, ",\"extras\":{\"kind\":\"%s\",\"size\":%.9g,\"direction\":", s->kind, (double)s->size);
    jfloats(j, s->dir, 3);
    jputs(j, "}}");
}

static void json_nodes(jbuf *j, const nn_glb_writer *w, const size_t *at)
{
    jputs(j, ",\"nodes\":[");
    for (size_t i = 0; i < w->nnodes; i++)
        if (kept_node(w, i)) json_node(j, w, i, at);
    for (size_t i = 0; i < w->nsockets; i++) json_socket(j, w, i);
    jputs(j, "]");
}

static void json_meshes(jbuf *j, const nn_glb_writer *w)
{
    jputs(j, ",\"meshes\":[");
    for (size_t i = 0; i < w->nmeshes; i++) {
        const mesh_rec *r = &w->meshes[i];
        jputs(j, i ? ",{\"name\":" : "{\"name\":");
        jstr(j, r->name);
        jputs(j, ",\"primitives\":[");
        for (size_t k = 0; k < r->nprims; k++) {
            size_t p = r->first + k, a = 4 * p;
            int mat = r->material >= 0 ? r->material : w->prims[p].material;
            jprintf(j, "%s{\"attributes\":{\"POSITION\":%zu,\"NORMAL\":%zu,\"TEXCOORD_0\":%zu},", k ? "," : "", a,
                    a + 1, a + 2);
            jprintf(j, "\"indices\":%zu,\"material\":%d,\"mode\":%d}", a + 3, mat, GL_TRIANGLES);
        }
        jputs(j, "]}");
    }
    jputs(j, "]");
}

static void json_materials(jbuf *j, const nn_glb_writer *w)
{
    jputs(j, ",\"materials\":[");
    for (int i = 0; i < w->mats.n; i++) {
        jputs(j, i ? ",{\"name\":" : "{\"name\":");
        jstr(j, w->mats.names[i]);
        jputs(j, ",\"pbrMetallicRoughness\":{\"baseColorFactor\":[");
        for (int k = 0; k < 3; k++) jprintf(j, "%.6g,", nn_srgb_to_linear(fmin(1, fmax(0, w->mats.rgb[i][k]))));
        jprintf(j, "1],\"metallicFactor\":0,\"roughnessFactor\":%g}}", ROUGHNESS);
    }
    jputs(j, "]");
}

/* Under --compress every view is in the fallback buffer (1), which has no
 * bytes, and says where its encoded bytes are in the BIN (buffer 0): the
 * decoded views lie back to back in the fallback, from *fall. */
static void json_packed_view(jbuf *j, const char *sep, uint64_t *fall, uint64_t len, int stride, int target,
                             uint64_t eoff, uint64_t elen, uint64_t count, const char *mode)
{
    jprintf(j, "%s{\"buffer\":1,\"byteOffset\":%llu,\"byteLength\":%llu", sep, (unsigned long long)*fall,
            (unsigned long long)len);
    if (target == GL_ARRAY_BUFFER) jprintf(j, ",\"byteStride\":%d", stride);
    if (target) jprintf(j, ",\"target\":%d", target);
    jprintf(j, ",\"extensions\":{\"" EXT_MESHOPT "\":{\"buffer\":0,\"byteOffset\":%llu,\"byteLength\":%llu,",
            (unsigned long long)eoff, (unsigned long long)elen);
    jprintf(j, "\"byteStride\":%d,\"count\":%llu,\"mode\":\"%s\"}}}", stride, (unsigned long long)count, mode);
    *fall += len;
}

/* Three accessors and views per instanced node, after the primitives': a
 * view each for the translations, rotations and scales. */
static void json_inst_accessors(jbuf *j, const nn_glb_writer *w)
{
    static const char *const type[3] = {"VEC3", "VEC4", "VEC3"};
    for (size_t i = 0; i < w->ninsts; i++)
        for (int a = 0; a < 3; a++)
            jprintf(j, "%s{\"bufferView\":%zu,\"componentType\":%d,\"count\":%u,\"type\":\"%s\"}",
                    i || a || w->nprims ? "," : "", 2 * w->nprims + 3 * i + (size_t)a, GL_FLOAT, w->insts[i].count,
                    type[a]);
}

static void json_inst_views(jbuf *j, const nn_glb_writer *w, uint64_t *fall)
{
    for (size_t i = 0; i < w->ninsts; i++) {
        uint64_t off = w->insts[i].off, n = w->insts[i].count;
        const uint64_t len[3] = {12 * n, 16 * n, 12 * n};
        for (int a = 0; a < 3; a++) {
            const char *sep = i || a || w->nprims ? "," : "";
            if (w->compress) {
                json_packed_view(j, sep, fall, len[a], (int)(len[a] / n), 0, w->insts[i].eoff[a], w->insts[i].elen[a], n,
                                 "ATTRIBUTES");
                continue;
            }
            jprintf(j, "%s{\"buffer\":0,\"byteOffset\":%llu,\"byteLength\":%llu}", i || a || w->nprims ? "," : "",
                    (unsigned long long)off, (unsigned long long)len[a]);
            off += len[a];
        }
    }
}

/* A packed primitive's four accessors (nn_glb_pack.h's layout). */
static void json_packed_accessors(jbuf *j, const prim *p, size_t i)
{
    const nn_glb_packed *k = &p->pk;
    size_t v = 2 * i;
    jprintf(j, "%s{\"bufferView\":%zu,\"componentType\":%d,\"count\":%u,\"type\":\"VEC3\",", i ? "," : "", v,
            GL_UNSIGNED_SHORT, p->ncorners);
    jprintf(j, "\"min\":[%u,%u,%u],\"max\":[%u,%u,%u]}", k->qlo[0], k->qlo[1], k->qlo[2], k->qhi[0], k->qhi[1],
            k->qhi[2]);
    jprintf(j, ",{\"bufferView\":%zu,\"byteOffset\":8,\"componentType\":%d,\"normalized\":true,\"count\":%u,"
               "\"type\":\"VEC3\"}",
            v, GL_BYTE, p->ncorners);
    if (k->uv_float)
        jprintf(j, ",{\"bufferView\":%zu,\"byteOffset\":12,\"componentType\":%d,\"count\":%u,\"type\":\"VEC2\"}",
                v, GL_FLOAT, p->ncorners);
    else
        jprintf(j, ",{\"bufferView\":%zu,\"byteOffset\":12,\"componentType\":%d,\"normalized\":true,\"count\":%u,"
                   "\"type\":\"VEC2\"}",
                v, GL_UNSIGNED_SHORT, p->ncorners);
    jprintf(j, ",{\"bufferView\":%zu,\"componentType\":%d,\"count\":%llu,\"type\":\"SCALAR\"}", v + 1,
            GL_UNSIGNED_INT, (unsigned long long)p->nindex);
}

/* Four accessors and two views per primitive: 4p.. and 2p.. */
static void json_accessors(jbuf *j, const nn_glb_writer *w)
{
    jputs(j, ",\"accessors\":[");
    for (size_t i = 0; i < w->nprims; i++) {
        const prim *p = &w->prims[i];
        size_t v = 2 * i;
        if (w->compress) {
            json_packed_accessors(j, p, i);
            continue;
        }
        jprintf(j, "%s{\"bufferView\":%zu,\"componentType\":%d,\"count\":%u,\"type\":\"VEC3\",\"min\":", i ? "," : "",
                v, GL_FLOAT, p->ncorners);
        jfloats(j, p->lo, 3);
        jputs(j, ",\"max\":");
        jfloats(j, p->hi, 3);
        jprintf(j, "},{\"bufferView\":%zu,\"byteOffset\":12,\"componentType\":%d,\"count\":%u,\"type\":\"VEC3\"}", v,
                GL_FLOAT, p->ncorners);
        jprintf(j, ",{\"bufferView\":%zu,\"byteOffset\":24,\"componentType\":%d,\"count\":%u,\"type\":\"VEC2\"}", v,
                GL_FLOAT, p->ncorners);
        jprintf(j, ",{\"bufferView\":%zu,\"componentType\":%d,\"count\":%llu,\"type\":\"SCALAR\"}", v + 1,
                GL_UNSIGNED_INT, (unsigned long long)p->nindex);
    }
    json_inst_accessors(j, w);
    jputs(j, "],\"bufferViews\":[");
    uint64_t fall = 0;
    for (size_t i = 0; i < w->nprims; i++) {
        const prim *p = &w->prims[i];
        if (w->compress) {
            const nn_glb_packed *k = &p->pk;
            json_packed_view(j, i ? "," : "", &fall, (uint64_t)p->ncorners * (uint64_t)k->stride, k->stride,
                             GL_ARRAY_BUFFER, p->voff, k->vbytes, p->ncorners, "ATTRIBUTES");
            json_packed_view(j, ",", &fall, p->nindex * 4, 4, GL_ELEMENT_ARRAY_BUFFER, p->ioff, k->ibytes, p->nindex,
                             "TRIANGLES");
            continue;
        }
        jprintf(j, "%s{\"buffer\":0,\"byteOffset\":%llu,\"byteLength\":%llu,\"byteStride\":%d,\"target\":%d}",
                i ? "," : "", (unsigned long long)p->voff, (unsigned long long)p->ncorners * CORNER_BYTES,
                CORNER_BYTES, GL_ARRAY_BUFFER);
        jprintf(j, ",{\"buffer\":0,\"byteOffset\":%llu,\"byteLength\":%llu,\"target\":%d}",
                (unsigned long long)p->ioff, (unsigned long long)p->nindex * 4, GL_ELEMENT_ARRAY_BUFFER);
    }
    json_inst_views(j, w, &fall);
    jprintf(j, "],\"buffers\":[{\"byteLength\":%llu}", (unsigned long long)nn_spool_size(w->bin));
    if (w->compress)
        jprintf(j, ",{\"byteLength\":%llu,\"extensions\":{\"" EXT_MESHOPT "\":{\"fallback\":true}}}",
                (unsigned long long)fall);
    jputs(j, "]");
}

/* The JSON, padded with spaces to a multiple of 4 as the chunk wants. */
static int build_json(const nn_glb_writer *w, jbuf *j, nn_error *err)
{
    size_t *at = malloc((w->nnodes ? w->nnodes : 1) * sizeof *at);
    if (!at) return nn_error_set(err, "%s: out of memory", w->path);
    for (size_t i = 0, n = 0; i < w->nnodes; i++) at[i] = kept_node(w, i) ? n++ : SIZE_MAX;
    json_scene(j, w, at);
    if (w->nnodes || w->nsockets) json_nodes(j, w, at);
    if (w->nnodes) {
        json_meshes(j, w);
        json_materials(j, w);
        json_accessors(j, w);
    }
    free(at);
    jputs(j, "}");
    while (j->n % 4 && !j->oom) jputs(j, " ");
    return j->oom ? nn_error_set(err, "%s: out of memory", w->path) : 0;
}

/* ---- commit -------------------------------------------------------------- */

static void put_u32(nn_file *f, uint32_t x)
{
    char b[4] = {(char)(x & 0xff), (char)(x >> 8 & 0xff), (char)(x >> 16 & 0xff), (char)(x >> 24 & 0xff)};
    nn_file_put(f, b, 4);
}

static int write_file(nn_glb_writer *w, const jbuf *j, nn_error *err)
{
    uint64_t bin = nn_spool_size(w->bin); /* a multiple of 4: floats and uint32 only */
    uint64_t total = 12 + 8 + (uint64_t)j->n + (bin ? 8 + bin : 0);
    if (total > UINT32_MAX)
        return nn_error_set(err, "%s: a glb file cannot pass 4 GiB; write .obj or .ply instead", w->path);
    put_u32(w->out, GLB_MAGIC);
    put_u32(w->out, 2);
    put_u32(w->out, (uint32_t)total);
    put_u32(w->out, (uint32_t)j->n);
    put_u32(w->out, GLB_JSON);
    nn_file_put(w->out, j->p, j->n);
    if (bin) {
        put_u32(w->out, (uint32_t)bin);
        put_u32(w->out, GLB_BIN);
        if (nn_spool_copy(w->bin, w->out, err)) return -1;
    }
    return nn_file_check(w->out, err);
}

int nn_glb_commit(nn_glb_writer *w, nn_error *err)
{
    if (!w) return nn_error_set(err, "glb output: no writer to commit");
    jbuf j = {0};
    int rc = nn_spool_check(w->bin, err);
    if (rc == 0) rc = build_json(w, &j, err);
    if (rc == 0) rc = write_file(w, &j, err);
    free(j.p);
    if (rc == 0) {
        rc = nn_file_commit(w->out, err); /* frees it whatever happens */
        w->out = NULL;
    }
    writer_free(w); /* removes the temporary unless it was renamed */
    return rc;
}

void nn_glb_abort(nn_glb_writer *w)
{
    if (w) writer_free(w);
}

/* ---- the format's row (nn_format.h) ----------------------------------------- */

static void *row_open(const char *path, const nn_format_opts *o, nn_error *err)
{
    nn_glb_writer *w = nn_glb_open(path, err);
    if (w) nn_glb_set_instancing(w, o->instances), nn_glb_set_levels(w, o->levels), nn_glb_set_compress(w, o->compress);
    return w;
}
static void row_keep_levels(void *w, int kept) { nn_glb_keep_levels(w, kept); }
static int row_write(void *w, const nn_mesh *m, nn_error *err) { return nn_glb_write_mesh(w, m, err); }
static int row_commit(void *w, nn_error *err) { return nn_glb_commit(w, err); }
static void row_abort(void *w) { nn_glb_abort(w); }

const nn_format nn_format_glb = {
    .name = "glb",
    .ext = ".glb",
    .help = "binary glTF 2.0, one node per chunk",
    .open = row_open,
    .write_mesh = row_write,
    .commit = row_commit,
    .abort = row_abort,
    .read = nn_glb_read,
    .read_level = nn_glb_read_level,
    .read_placed = nn_glb_read_placed,
    .keep = nn_glb_keep,
    .instances = 1,
    .levels = 1,
    .keep_levels = row_keep_levels,
    .compress = 1,
};
