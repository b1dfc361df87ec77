/* The reader half of nn_glb (nn_glb.h): a glb as nurnie writes it, instanced
 * nodes expanded into triangles or kept as shapes and placements, for a
 * preview, at any of its levels of detail (MSFT_lod). Also what --compress
 * writes: views decoded through EXT_meshopt_compression (once each, when
 * first used), quantized positions, and the nodes' transforms down the scene. */
#include "nn_glb.h"

#include <math.h>
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "nn_glb_defs.h"
#include "nn_glb_pack.h"

/* The most a file may expand to when its instances are placed: about 6 GB of
 * triangles, a plain ship of some 10^5 sub-panels. */
#define READ_MAX_TRIS 150000000.0
#define READ_MAX_VERTS 300000000.0
/* Placements kept as such: 56 bytes each, some 3 GB. */
#define READ_MAX_PLACES 50000000.0

/* ---- reading back ---------------------------------------------------------- */

typedef struct glb_in {
    const char *path;
    const unsigned char *bin;
    size_t nbin;
    cJSON *doc;
    int level; /* of detail to read (MSFT_lod) */
    int placed;            /* 1: instances as shapes and placements */
    size_t cap_places;
    unsigned char **dec; /* per buffer view: its decoded bytes, or NULL */
    size_t ndec;
    /* The top-level arrays' items by index: cJSON's arrays are linked lists,
     * and looking up each of 27,000 nodes by walking the list was 31% of
     * reading back an instanced destroyer. */
    const cJSON **items[5];
    int nitems[5];
} glb_in;

static const char *const ARRAYS[5] = {"accessors", "bufferViews", "meshes", "nodes", "scenes"};

static uint32_t get_u32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static int bad(const glb_in *g, const char *what, nn_error *err)
{
    return nn_error_set(err, "%s: %s", g->path, what);
}

/* A non-negative integer member, or -1. */
static long long int_of(const cJSON *o, const char *key, long long def)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, key);
    if (!v) return def;
    if (!cJSON_IsNumber(v) || v->valuedouble < 0 || v->valuedouble > 1e15 || v->valuedouble != floor(v->valuedouble))
        return -1;
    return (long long)v->valuedouble;
}

/* Item i of top-level array `array` (one of ARRAYS), or NULL. */
static const cJSON *item(const glb_in *g, const char *array, long long i)
{
    for (int k = 0; k < 5; k++)
        if (!strcmp(array, ARRAYS[k])) return i >= 0 && i < g->nitems[k] ? g->items[k][i] : NULL;
    return NULL;
}

static int index_items(glb_in *g)
{
    for (int k = 0; k < 5; k++) {
        const cJSON *a = cJSON_GetObjectItemCaseSensitive(g->doc, ARRAYS[k]), *x;
        if (!cJSON_IsArray(a)) continue;
        int n = cJSON_GetArraySize(a), i = 0;
        if (!(g->items[k] = malloc(sizeof *g->items[k] * (size_t)(n ? n : 1)))) return -1;
        cJSON_ArrayForEach(x, a) g->items[k][i++] = x;
        g->nitems[k] = n;
    }
    return 0;
}

/* View vi's EXT_meshopt_compression data decoded into g->dec[vi] (vlen
 * bytes); 0, or -1 with err set. */
static int decode_view(glb_in *g, long long vi, const cJSON *ext, long long vlen, nn_error *err)
{
    if ((size_t)vi < g->ndec && g->dec[vi]) return 0;
    const cJSON *views = cJSON_GetObjectItemCaseSensitive(g->doc, "bufferViews");
    if (!g->dec) {
        g->ndec = (size_t)cJSON_GetArraySize(views);
        if (!(g->dec = calloc(g->ndec ? g->ndec : 1, sizeof *g->dec))) return bad(g, "out of memory", err);
    }
    long long off = int_of(ext, "byteOffset", 0), len = int_of(ext, "byteLength", -1);
    long long st = int_of(ext, "byteStride", -1), n = int_of(ext, "count", -1);
    const cJSON *mode = cJSON_GetObjectItemCaseSensitive(ext, "mode");
    const cJSON *filter = cJSON_GetObjectItemCaseSensitive(ext, "filter");
    int tris = cJSON_IsString(mode) && !strcmp(mode->valuestring, "TRIANGLES");
    int attrs = cJSON_IsString(mode) && !strcmp(mode->valuestring, "ATTRIBUTES");
    if (int_of(ext, "buffer", -1) != 0 || off < 0 || len < 0 || st <= 0 || st > 256 || n < 0 || st * n != vlen ||
        off + len > (long long)g->nbin || !(tris ? st == 4 : attrs && st % 4 == 0) ||
        (filter && (!cJSON_IsString(filter) || strcmp(filter->valuestring, "NONE"))))
        return bad(g, "a compressed buffer view is malformed or of a kind nurnie does not write", err);
    unsigned char *d = malloc(vlen ? (size_t)vlen : 1);
    if (!d) return bad(g, "out of memory", err);
    int rc = tris ? nn_glb_unpack_tris((uint32_t *)(void *)d, (size_t)n, g->bin + off, (size_t)len)
                  : nn_glb_unpack_attrs(d, (size_t)n, (size_t)st, g->bin + off, (size_t)len);
    if (rc) {
        free(d);
        return bad(g, "a compressed buffer view does not decode", err);
    }
    g->dec[vi] = d;
    return 0;
}

/* Bytes a component of componentType ctype takes; 0 for none. */
static size_t component_size(long long ctype)
{
    switch (ctype) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_FLOAT: case GL_UNSIGNED_INT: return 4;
    default: return 0;
    }
}

/* The bytes of accessor `idx`: start, count and stride, checked against the
 * BIN chunk (or its view's decoded bytes) for elements of `type`. ctype is
 * the componentType wanted, or -1 for a position's (float, or integers as
 * KHR_mesh_quantization allows), then set to the one found, with *normalized. */
static int accessor_data(glb_in *g, long long idx, const char *type, int *ctype, int *normalized,
                         const unsigned char **start, size_t *count, size_t *stride, nn_error *err)
{
    const cJSON *a = item(g, "accessors", idx);
    const cJSON *t = a ? cJSON_GetObjectItemCaseSensitive(a, "type") : NULL;
    long long ct = a ? int_of(a, "componentType", -1) : -1;
    if (!a || !cJSON_IsString(t) || strcmp(t->valuestring, type) || (*ctype >= 0 ? ct != *ctype : !component_size(ct) || ct == GL_UNSIGNED_INT))
        return bad(g, "an accessor is missing or not of a kind nurnie writes", err);
    *ctype = (int)ct;
    if (normalized) *normalized = cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(a, "normalized"));
    size_t size = component_size(ct) * (size_t)(type[0] == 'S' ? 1 : type[3] - '0');
    long long vi = int_of(a, "bufferView", -1);
    const cJSON *v = item(g, "bufferViews", vi);
    const cJSON *ext = v ? cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(v, "extensions"), EXT_MESHOPT)
                         : NULL;
    long long n = int_of(a, "count", -1), aoff = int_of(a, "byteOffset", 0);
    long long voff = v ? int_of(v, "byteOffset", 0) : -1, vlen = v ? int_of(v, "byteLength", -1) : -1;
    long long st = v ? int_of(v, "byteStride", (long long)size) : -1;
    if (n < 0 || aoff < 0 || voff < 0 || vlen < 0 || st < (long long)size || (v && !ext && int_of(v, "buffer", 0) != 0))
        return bad(g, "an accessor or buffer view is malformed", err);
    /* Bounds in 64 bits: every term is below 1e15. */
    if ((!ext && voff + vlen > (long long)g->nbin) || (n > 0 && aoff + st * (n - 1) + (long long)size > vlen))
        return bad(g, "an accessor reaches past its data", err);
    if (ext && decode_view(g, vi, ext, vlen, err)) return -1;
    *start = ext ? g->dec[vi] + aoff : g->bin + voff + aoff;
    *count = (size_t)n;
    *stride = (size_t)st;
    return 0;
}

static float get_f32(const unsigned char *p)
{
    uint32_t u = get_u32(p);
    float f;
    memcpy(&f, &u, 4);
    return f;
}

/* A placement as a 3 x 4 matrix (rows; the last column the translation). */
typedef struct placement {
    double m[3][4];
} placement;

static const placement IDENTITY = {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};

/* out = a * b (b first). */
static void compose(const placement *a, const placement *b, placement *out)
{
    placement r;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++) {
            double s = j == 3 ? a->m[i][3] : 0;
            for (int k = 0; k < 3; k++) s += a->m[i][k] * b->m[k][j];
            r.m[i][j] = s;
        }
    *out = r;
}

/* A number member's n numbers into v; 0 when it is absent (v untouched), -1
 * when it is not n numbers. */
static int numbers(const cJSON *o, const char *key, double *v, int n)
{
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(o, key);
    if (!a) return 0;
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) != n) return -1;
    for (int k = 0; k < n; k++) {
        const cJSON *x = cJSON_GetArrayItem(a, k);
        if (!cJSON_IsNumber(x) || !isfinite(x->valuedouble)) return -1;
        v[k] = x->valuedouble;
    }
    return 0;
}

/* A node's own transform (its matrix, or translation * rotation * scale);
 * -1 when malformed. */
static int node_transform(const cJSON *node, placement *x)
{
    double mat[16], t[3] = {0, 0, 0}, q[4] = {0, 0, 0, 1}, s[3] = {1, 1, 1};
    if (cJSON_GetObjectItemCaseSensitive(node, "matrix")) {
        if (numbers(node, "matrix", mat, 16)) return -1;
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 4; c++) x->m[r][c] = mat[4 * c + r]; /* column-major */
        return 0;
    }
    if (numbers(node, "translation", t, 3) || numbers(node, "rotation", q, 4) || numbers(node, "scale", s, 3)) return -1;
    double qx = q[0], qy = q[1], qz = q[2], qw = q[3];
    double r[3][3] = {{1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)},
                      {2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)},
                      {2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)}};
    for (int row = 0; row < 3; row++) {
        for (int c = 0; c < 3; c++) x->m[row][c] = r[row][c] * s[c];
        x->m[row][3] = t[row];
    }
    return 0;
}

static void place_point(const placement *x, const float *p, float *out)
{
    for (int r = 0; r < 3; r++)
        out[r] = (float)(x->m[r][0] * p[0] + x->m[r][1] * p[1] + x->m[r][2] * p[2] + x->m[r][3]);
}

static int mirrors(const placement *x)
{
    const double(*m)[4] = x->m;
    double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                 m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    return det < 0;
}

/* One primitive's triangles appended to t once per placement, each copy's
 * vertices after the last; a mirroring placement re-winds them. */
/* Component k of a position of componentType ctype at p, as a float. */
static float get_component(const unsigned char *p, int ctype, int normalized, int k)
{
    switch (ctype) {
    case GL_FLOAT: return get_f32(p + 4 * k);
    case GL_UNSIGNED_SHORT: {
        unsigned x = (unsigned)p[2 * k] | (unsigned)p[2 * k + 1] << 8;
        return normalized ? (float)x / 65535.0f : (float)x;
    }
    case GL_SHORT: {
        int x = (int16_t)(uint16_t)((unsigned)p[2 * k] | (unsigned)p[2 * k + 1] << 8);
        return normalized ? fmaxf((float)x / 32767.0f, -1.0f) : (float)x;
    }
    case GL_UNSIGNED_BYTE: return normalized ? p[k] / 255.0f : (float)p[k];
    default: return normalized ? fmaxf((signed char)p[k] / 127.0f, -1.0f) : (float)(signed char)p[k];
    }
}

/* A primitive's positions and indices, as read_prim and place_prim take them. */
typedef struct prim_in {
    long long mat;
    const unsigned char *pos, *idx;
    size_t nv, ni, sv, si;
    int pct, pnorm;
} prim_in;

static int prim_data(glb_in *g, const cJSON *p, const nn_tris *t, prim_in *d, nn_error *err)
{
    const cJSON *attrs = cJSON_GetObjectItemCaseSensitive(p, "attributes");
    d->mat = int_of(p, "material", 0);
    if (!cJSON_IsObject(attrs) || int_of(p, "mode", GL_TRIANGLES) != GL_TRIANGLES || d->mat < 0 ||
        d->mat >= t->nmaterials)
        return bad(g, "a primitive is not a list of triangles with a material", err);
    int ict = GL_UNSIGNED_INT;
    d->pct = -1;
    if (accessor_data(g, int_of(attrs, "POSITION", -1), "VEC3", &d->pct, &d->pnorm, &d->pos, &d->nv, &d->sv, err) ||
        accessor_data(g, int_of(p, "indices", -1), "SCALAR", &ict, NULL, &d->idx, &d->ni, &d->si, err))
        return -1;
    if (d->ni % 3) return bad(g, "a primitive's index count is not triangles", err);
    return 0;
}

static int read_prim(glb_in *g, const cJSON *p, const placement *at, size_t nat, nn_tris *t, size_t *cap_v,
                     size_t *cap_t, nn_error *err)
{
    prim_in d;
    if (prim_data(g, p, t, &d, err)) return -1;
    if (nat && (d.nv > (UINT32_MAX - t->nverts) / nat || d.ni > SIZE_MAX / 8 / nat))
        return bad(g, "too many instances to render", err);
    uint16_t *mat_of = NULL;
    if (nn_glb_grow(&t->pos, cap_v, 3 * (t->nverts + d.nv * nat), sizeof *t->pos) ||
        nn_glb_grow(&t->tri, cap_t, t->ntris * 3 + d.ni * nat, sizeof *t->tri) ||
        !(mat_of = realloc(t->mat, (t->ntris + d.ni / 3 * nat + 1) * sizeof *t->mat)))
        return bad(g, "out of memory", err);
    t->mat = mat_of;
    for (size_t c = 0; c < nat; c++) {
        for (size_t i = 0; i < d.nv; i++) {
            float x[3];
            for (int k = 0; k < 3; k++) x[k] = get_component(d.pos + i * d.sv, d.pct, d.pnorm, k);
            if (!isfinite(x[0]) || !isfinite(x[1]) || !isfinite(x[2])) return bad(g, "a position is not finite", err);
            float *out = t->pos + 3 * (t->nverts + i);
            place_point(&at[c], x, out);
            if (!isfinite(out[0]) || !isfinite(out[1]) || !isfinite(out[2]))
                return bad(g, "an instance places a position beyond float range", err);
        }
        int flip = mirrors(&at[c]);
        for (size_t i = 0; i < d.ni; i++) {
            uint32_t v = get_u32(d.idx + (flip ? i - i % 3 + 2 - i % 3 : i) * d.si);
            if (v >= d.nv) return bad(g, "an index is out of range", err);
            t->tri[3 * t->ntris + i] = (uint32_t)t->nverts + v;
        }
        for (size_t i = 0; i < d.ni / 3; i++) t->mat[t->ntris + i] = (uint16_t)d.mat;
        t->nverts += d.nv;
        t->ntris += d.ni / 3;
    }
    return 0;
}

/* One instanced primitive as a new shape of t, placed at each of `at`. */
static int place_prim(glb_in *g, const cJSON *p, const placement *at, size_t nat, nn_tris *t, nn_error *err)
{
    prim_in d;
    if (prim_data(g, p, t, &d, err)) return -1;
    if (d.ni == 0 || nat == 0) return 0;
    if (d.nv > UINT32_MAX || d.ni / 3 > UINT32_MAX || t->nshapes >= INT32_MAX / 2)
        return bad(g, "a shape is too large to render", err);
    nn_tris_shape sh = {malloc(12 * (d.nv ? d.nv : 1)), malloc(4 * d.ni), (uint32_t)d.nv, (uint32_t)(d.ni / 3)};
    nn_tris_shape *shapes = sh.pos && sh.tri ? realloc(t->shapes, sizeof *shapes * (size_t)(t->nshapes + 1)) : NULL;
    if (!shapes) {
        free(sh.pos), free(sh.tri);
        return bad(g, "out of memory", err);
    }
    t->shapes = shapes;
    t->shapes[t->nshapes++] = sh; /* freed with t from here on */
    for (size_t i = 0; i < d.nv; i++)
        for (int k = 0; k < 3; k++)
            if (!isfinite(sh.pos[3 * i + k] = get_component(d.pos + i * d.sv, d.pct, d.pnorm, k)))
                return bad(g, "a position is not finite", err);
    for (size_t i = 0; i < d.ni; i++)
        if ((sh.tri[i] = get_u32(d.idx + i * d.si)) >= d.nv) return bad(g, "an index is out of range", err);
    if (nn_glb_grow(&t->places, &g->cap_places, t->nplaces + nat, sizeof *t->places))
        return bad(g, "out of memory", err);
    for (size_t c = 0; c < nat; c++) {
        nn_tris_place *pl = &t->places[t->nplaces++];
        for (int r = 0; r < 3; r++) {
            for (int k = 0; k < 4; k++) pl->xf[3 * k + r] = (float)at[c].m[r][k];
        }
        for (int k = 0; k < 12; k++)
            if (!isfinite(pl->xf[k])) return bad(g, "an instance places a position beyond float range", err);
        const double(*m)[4] = at[c].m;
        double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
        if (det == 0) return bad(g, "an instance flattens its shape (a scale of 0)", err);
        pl->shape = (uint32_t)(t->nshapes - 1);
        pl->mat = (uint16_t)d.mat;
    }
    return 0;
}

/* An instanced node's placements (EXT_mesh_gpu_instancing's T * R * S), in a
 * new array of *n; NULL with err set. */
static placement *read_placements(glb_in *g, const cJSON *ext, const placement *node, size_t *n, nn_error *err)
{
    const cJSON *attrs = cJSON_GetObjectItemCaseSensitive(ext, "attributes");
    const unsigned char *d[3];
    size_t cnt[3], st[3];
    int ct[3] = {GL_FLOAT, GL_FLOAT, GL_FLOAT};
    if (accessor_data(g, int_of(attrs, "TRANSLATION", -1), "VEC3", &ct[0], NULL, &d[0], &cnt[0], &st[0], err) ||
        accessor_data(g, int_of(attrs, "ROTATION", -1), "VEC4", &ct[1], NULL, &d[1], &cnt[1], &st[1], err) ||
        accessor_data(g, int_of(attrs, "SCALE", -1), "VEC3", &ct[2], NULL, &d[2], &cnt[2], &st[2], err))
        return NULL;
    if (cnt[1] != cnt[0] || cnt[2] != cnt[0])
        return bad(g, "an instanced node's attributes differ in count", err), NULL;
    placement *x = malloc((cnt[0] ? cnt[0] : 1) * sizeof *x);
    if (!x) return bad(g, "out of memory", err), NULL;
    for (size_t i = 0; i < cnt[0]; i++) {
        double v[10]; /* translation, rotation, scale */
        for (int a = 0, k = 0; a < 3; a++)
            for (int c = 0; c < (a == 1 ? 4 : 3); c++) v[k++] = get_f32(d[a] + i * st[a] + 4 * (size_t)c);
        double qx = v[3], qy = v[4], qz = v[5], qw = v[6];
        double r[3][3] = {{1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)},
                          {2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)},
                          {2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)}};
        placement local;
        for (int row = 0; row < 3; row++) {
            for (int c = 0; c < 3; c++) local.m[row][c] = r[row][c] * v[7 + c];
            local.m[row][3] = v[row];
        }
        compose(node, &local, &x[i]);
    }
    *n = cnt[0];
    return x;
}

/* The count an accessor claims, 0 when it has none (its data is checked when
 * it is read). */
static double claimed_count(glb_in *g, long long accessor)
{
    const cJSON *a = item(g, "accessors", accessor);
    long long n = a ? int_of(a, "count", -1) : -1;
    return n > 0 ? (double)n : 0;
}

/* What a mesh claims to hold, summed over its primitives. */
static void mesh_counts(glb_in *g, const cJSON *mesh, double *verts, double *tris)
{
    const cJSON *p;
    *verts = *tris = 0;
    cJSON_ArrayForEach(p, cJSON_GetObjectItemCaseSensitive(mesh, "primitives"))
    {
        *verts += claimed_count(g, int_of(cJSON_GetObjectItemCaseSensitive(p, "attributes"), "POSITION", -1));
        *tris += claimed_count(g, int_of(p, "indices", -1)) / 3;
    }
}

/* A node's mesh, once or at each of its instances, within the budget: a small
 * file may place one mesh a million times in each of a thousand nodes, and
 * must be refused before the memory (or the time) is spent. */
static int read_node(glb_in *g, const cJSON *node, const placement *xf, nn_tris *t, size_t *cap_v, size_t *cap_t,
                     nn_error *err)
{
    long long mi = int_of(node, "mesh", -1);
    if (mi < 0) return 0;
    const cJSON *mesh = item(g, "meshes", mi), *p;
    if (!mesh) return bad(g, "a node's mesh is missing", err);
    const cJSON *ext = cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(node, "extensions"),
                                                       EXT_INSTANCING);
    double verts, tris;
    mesh_counts(g, mesh, &verts, &tris);
    if (tris == 0) return 0;
    const cJSON *attrs = ext ? cJSON_GetObjectItemCaseSensitive(ext, "attributes") : NULL;
    double copies = ext ? claimed_count(g, int_of(attrs, "TRANSLATION", -1)) : 1;
    if (ext && g->placed) { /* the shape once, and its placements */
        if ((double)t->nplaces + copies > READ_MAX_PLACES)
            return nn_error_set(err, "%s: more than %.0f instances, more than a preview takes", g->path,
                                READ_MAX_PLACES);
        copies = 1;
    }
    if ((double)t->ntris + tris * copies > READ_MAX_TRIS || (double)t->nverts + verts * copies > READ_MAX_VERTS)
        return nn_error_set(err, "%s: its instances expand to more than %.0f triangles or %.0f vertices, "
                            "more than a preview takes", g->path, (double)READ_MAX_TRIS, (double)READ_MAX_VERTS);
    size_t n = 1;
    placement *at = ext ? read_placements(g, ext, xf, &n, err) : (placement *)xf;
    if (!at) return -1;
    int rc = 0;
    cJSON_ArrayForEach(p, cJSON_GetObjectItemCaseSensitive(mesh, "primitives"))
    if ((rc = ext && g->placed ? place_prim(g, p, at, n, t, err) : read_prim(g, p, at, n, t, cap_v, cap_t, err)) != 0)
        break;
    if (ext) free(at);
    return rc;
}

/* Colours back in display values, as the renderer takes an MTL's Kd. */
static int read_materials(const glb_in *g, nn_tris *t, nn_error *err)
{
    const cJSON *mats = cJSON_GetObjectItemCaseSensitive(g->doc, "materials");
    int n = cJSON_IsArray(mats) ? cJSON_GetArraySize(mats) : 0;
    if (n > UINT16_MAX) return bad(g, "too many materials", err);
    t->rgb = malloc(sizeof *t->rgb * (size_t)(n ? n : 1));
    if (!t->rgb) return bad(g, "out of memory", err);
    t->nmaterials = n ? n : 1;
    t->rgb[0][0] = t->rgb[0][1] = t->rgb[0][2] = 0.77f;
    for (int i = 0; i < n; i++) {
        const cJSON *pbr = cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(mats, i), "pbrMetallicRoughness");
        const cJSON *c = cJSON_GetObjectItemCaseSensitive(pbr, "baseColorFactor");
        for (int k = 0; k < 3; k++) {
            const cJSON *x = cJSON_IsArray(c) ? cJSON_GetArrayItem(c, k) : NULL;
            double lin = cJSON_IsNumber(x) ? fmin(1, fmax(0, x->valuedouble)) : 1;
            t->rgb[i][k] = (float)nn_linear_to_srgb(lin);
        }
    }
    return 0;
}

/* Node i and its children, under the transform `up`. */
static int read_tree(glb_in *g, long long i, const placement *up, int depth, nn_tris *t, size_t *cap_v, size_t *cap_t,
                     nn_error *err)
{
    const cJSON *node = item(g, "nodes", i), *c;
    placement own, xf;
    if (!node || depth > 64 || node_transform(node, &own)) return bad(g, "a node is missing, malformed or nested too deep", err);
    compose(up, &own, &xf);
    if (read_node(g, node, &xf, t, cap_v, cap_t, err)) return -1;
    cJSON_ArrayForEach(c, cJSON_GetObjectItemCaseSensitive(node, "children"))
    {
        if (!cJSON_IsNumber(c) || read_tree(g, (long long)c->valuedouble, &xf, depth + 1, t, cap_v, cap_t, err))
            return cJSON_IsNumber(c) ? -1 : bad(g, "a node's child is not an index", err);
    }
    return 0;
}

/* The node that stands for scene node i at the level read: i itself at level
 * 0 or when it has no levels, else its MSFT_lod ids' level-th; -1 when it has
 * levels but not that one. */
static long long at_level(const glb_in *g, long long i)
{
    const cJSON *lod = cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(item(g, "nodes", i), "extensions"), "MSFT_lod");
    if (!g->level || !lod) return i;
    const cJSON *id = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(lod, "ids"), g->level - 1);
    return cJSON_IsNumber(id) ? (long long)id->valuedouble : -1;
}

/* The most levels of detail a node has (0: none). */
static int top_level(const glb_in *g)
{
    int top = 0;
    const cJSON *node;
    cJSON_ArrayForEach(node, cJSON_GetObjectItemCaseSensitive(g->doc, "nodes"))
    {
        const cJSON *lod = cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(node, "extensions"),
                                                            "MSFT_lod");
        int k = cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(lod, "ids"));
        if (k > top) top = k;
    }
    return top;
}

static int read_meshes(glb_in *g, nn_tris *t, nn_error *err)
{
    if (read_materials(g, t, err)) return -1;
    size_t cap_v = 0, cap_t = 0;
    int top = top_level(g);
    if (g->level > top)
        return top ? nn_error_set(err, "%s: has levels of detail 0 to %d, not %d", g->path, top, g->level)
                   : nn_error_set(err, "%s: has no levels of detail (MSFT_lod) but level 0", g->path);
    /* The scene's nodes (or their stand-ins at the level read) down their
     * children, each under its parents' transforms (a compressed file's
     * dequantisation is its nodes'). */
    const cJSON *scene = item(g, "scenes", int_of(g->doc, "scene", 0)), *root;
    const cJSON *roots = scene ? cJSON_GetObjectItemCaseSensitive(scene, "nodes") : NULL;
    cJSON_ArrayForEach(root, roots)
    {
        if (!cJSON_IsNumber(root)) return bad(g, "a scene's node is not an index", err);
        long long i = at_level(g, (long long)root->valuedouble);
        if (i >= 0 && read_tree(g, i, &IDENTITY, 0, t, &cap_v, &cap_t, err)) return -1;
    }
    if (t->ntris == 0 && t->nplaces == 0) return bad(g, "no triangles to render", err);
    return 0;
}

/* The header and the two chunks; g->bin is NULL without a BIN chunk. */
static int split_chunks(glb_in *g, const unsigned char *p, size_t len, nn_error *err)
{
    if (len < 20 || get_u32(p) != GLB_MAGIC || get_u32(p + 4) != 2) return bad(g, "not a glTF 2.0 binary (glb)", err);
    uint64_t total = get_u32(p + 8), jlen = get_u32(p + 12);
    if (total > len || get_u32(p + 16) != GLB_JSON || 20 + jlen > total) return bad(g, "the glb is truncated", err);
    if (!(g->doc = cJSON_ParseWithLength((const char *)p + 20, (size_t)jlen))) return bad(g, "its JSON does not parse", err);
    if (index_items(g)) return bad(g, "out of memory", err);
    uint64_t at = 20 + jlen;
    if (at + 8 <= total && get_u32(p + at + 4) == GLB_BIN) {
        uint64_t blen = get_u32(p + at);
        if (at + 8 + blen > total) return bad(g, "the glb is truncated", err);
        g->bin = p + at + 8;
        g->nbin = (size_t)blen;
    }
    return 0;
}

static int read_glb(const char *path, nn_tris *t, int level, int placed, nn_error *err)
{
    memset(t, 0, sizeof *t);
    size_t len;
    const unsigned char *p = nn_tris_map(path, &len, err);
    if (!p) return -1;
    glb_in g = {.path = path, .level = level, .placed = placed};
    int rc = split_chunks(&g, p, len, err);
    if (rc == 0) rc = read_meshes(&g, t, err);
    for (size_t i = 0; i < g.ndec; i++) free(g.dec[i]);
    free(g.dec);
    for (int k = 0; k < 5; k++) free(g.items[k]);
    cJSON_Delete(g.doc);
    nn_tris_unmap(p, len);
    if (rc) nn_tris_free(t);
    return rc;
}

int nn_glb_read(const char *path, nn_tris *t, nn_error *err) { return read_glb(path, t, 0, 0, err); }

int nn_glb_read_level(const char *path, int level, nn_tris *t, nn_error *err)
{
    return read_glb(path, t, level, 0, err);
}

int nn_glb_read_placed(const char *path, nn_tris *t, nn_error *err) { return read_glb(path, t, 0, 1, err); }

/* ---- the same triangles, from a chunk in memory --------------------------- */

/* A colour channel as the reader gets it back from the JSON's linear value. */
static float colour_back(float display)
{
    char buf[32];
    snprintf(buf, sizeof buf, "%.6g", nn_srgb_to_linear(fmin(1, fmax(0, display))));
    return (float)nn_linear_to_srgb(fmin(1, fmax(0, strtod(buf, NULL))));
}

/* What nn_glb_read gives back for chunk m written without instances: its
 * faces grouped by material (a primitive each, in the chunk's material order),
 * the positions as they are, quads split as nn_glb.c's put_prim splits them
 * (a mirrored chunk's along the other diagonal). The vertices stay shared:
 * the file's copies per corner hold the same numbers. */
int nn_glb_keep(nn_tris_acc *a, const nn_mesh *m, int precision)
{
    (void)precision;
    size_t ntris = 0;
    for (size_t i = 0; i < m->nfaces; i++) ntris += m->faces[i].count - 2u;
    uint32_t base;
    float *pos = nn_tris_acc_verts(a, m->nverts, &base);
    uint16_t *mat;
    uint32_t *tri = pos ? nn_tris_acc_tris(a, ntris, &mat) : NULL;
    if (!tri) return -1;
    memcpy(pos, m->pos, 3 * sizeof(float) * m->nverts);
    for (int k = 0; k < m->nmaterials; k++) {
        int id = -1;
        for (size_t i = 0; i < m->nfaces; i++) {
            const nn_face *f = &m->faces[i];
            if (f->material != k) continue;
            if (id < 0) {
                float rgb[3];
                nn_mesh_color(m, k, rgb);
                for (int c = 0; c < 3; c++) rgb[c] = colour_back(rgb[c]);
                if ((id = nn_tris_acc_material(a, m->materials[k], rgb)) < 0) return -1;
            }
            const uint32_t *ix = m->index + f->first;
            uint32_t d = f->count == 4 && m->xf.flip;
            uint32_t c[6] = {0, 1, 2 + d, d, 2, 3};
            for (int t = 0; t < (f->count == 4 ? 6 : 3); t++) *tri++ = base + ix[c[t]];
            for (int t = 0; t < f->count - 2; t++) *mat++ = (uint16_t)id;
        }
    }
    return 0;
}
