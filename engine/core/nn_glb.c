#include "nn_glb.h"

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "nn_file.h"
#include "nn_matlist.h"
#include "nn_spool.h"
#include "nn_uv.h"

#define GLB_MAGIC 0x46546C67u /* "glTF" */
#define GLB_JSON 0x4E4F534Au  /* "JSON" */
#define GLB_BIN 0x004E4942u   /* "BIN\0" */
#define GL_FLOAT 5126
#define GL_UNSIGNED_INT 5125
#define GL_ARRAY_BUFFER 34962
#define GL_ELEMENT_ARRAY_BUFFER 34963
#define GL_TRIANGLES 4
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
} prim;

typedef struct mesh_rec {
    char *name;
    size_t first, nprims; /* into prims */
} mesh_rec;

struct nn_glb_writer {
    char *path;
    nn_file *out;   /* opened at once, so a bad path fails before any work */
    nn_spool *bin;
    prim *prims;
    size_t nprims, cap_prims;
    mesh_rec *meshes;
    size_t nmeshes, cap_meshes;
    nn_matlist mats;       /* first-seen order, with their colours */
};

/* ---- small helpers ------------------------------------------------------- */

static char *str_dup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d) memcpy(d, s, n);
    return d;
}

/* Room for need items of size elem in *p; -1 when out of memory. */
static int grow(void *p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap) return 0;
    size_t c = *cap ? *cap : 16;
    while (c < need) c *= 2;
    void *q = realloc(*(void **)p, c * elem);
    if (!q) return -1;
    *(void **)p = q;
    *cap = c;
    return 0;
}

/* An MTL's Kd is a display (sRGB) value; glTF's baseColorFactor is linear. */
static double srgb_to_linear(double c)
{
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

static double linear_to_srgb(double c)
{
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1 / 2.4) - 0.055;
}

/* ---- the writer ---------------------------------------------------------- */

static void writer_free(nn_glb_writer *w)
{
    nn_file_abort(w->out);
    nn_spool_free(w->bin);
    for (size_t i = 0; i < w->nmeshes; i++) free(w->meshes[i].name);
    free(w->meshes);
    free(w->prims);
    nn_matlist_free(&w->mats);
    free(w->path);
    free(w);
}

nn_glb_writer *nn_glb_open(const char *path, nn_error *err)
{
    if (!path || !*path) return nn_error_set(err, "glb output: the path is empty"), NULL;
    nn_glb_writer *w = calloc(1, sizeof *w);
    if (!w || !(w->path = str_dup(path))) {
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

/* The corners of the faces in `order` (one material's), then their triangles. */
static void put_prim(nn_glb_writer *w, const nn_mesh *m, const uint32_t *order, size_t n, prim *p)
{
    float v[4 * CORNER_FLOATS];
    for (int k = 0; k < 3; k++) p->lo[k] = INFINITY, p->hi[k] = -INFINITY;
    p->voff = nn_spool_size(w->bin);
    for (size_t i = 0; i < n; i++) {
        const nn_face *f = &m->faces[order[i]];
        float nrm[3];
        face_normal(m, f, nrm);
        for (int k = 0; k < f->count; k++) {
            uint32_t vi = m->index[f->first + k];
            float *c = v + CORNER_FLOATS * k;
            memcpy(c, m->pos + 3 * (size_t)vi, 3 * sizeof *c);
            memcpy(c + 3, nrm, sizeof nrm);
            nn_uv_of(m, vi, f->uv, c + 6);
            c[7] = 1.0f - c[7];
            for (int a = 0; a < 3; a++) p->lo[a] = fminf(p->lo[a], c[a]), p->hi[a] = fmaxf(p->hi[a], c[a]);
        }
        nn_spool_f32s(w->bin, v, (size_t)CORNER_FLOATS * f->count);
    }
    p->ioff = nn_spool_size(w->bin);
    uint32_t base = 0;
    for (size_t i = 0; i < n; i++) {
        const nn_face *f = &m->faces[order[i]];
        uint32_t t[6] = {base, base + 1, base + 2, base, base + 2, base + 3};
        nn_spool_u32s(w->bin, t, f->count == 4 ? 6 : 3);
        base += f->count;
    }
    p->ncorners = base;
    p->nindex = (nn_spool_size(w->bin) - p->ioff) / 4;
}

/* Face numbers grouped by material, in face order within each: a counting
 * sort. start[k] .. start[k + 1] is material k's run. */
static int group_faces(const nn_mesh *m, uint32_t **order, size_t **start)
{
    *order = malloc(m->nfaces * sizeof **order);
    *start = calloc((size_t)m->nmaterials + 1, sizeof **start);
    if (!*order || !*start) return -1;
    for (size_t i = 0; i < m->nfaces; i++) (*start)[m->faces[i].material + 1]++;
    for (int k = 0; k < m->nmaterials; k++) (*start)[k + 1] += (*start)[k];
    size_t *at = malloc(((size_t)m->nmaterials + 1) * sizeof *at);
    if (!at) return -1;
    memcpy(at, *start, ((size_t)m->nmaterials + 1) * sizeof *at);
    for (size_t i = 0; i < m->nfaces; i++) (*order)[at[m->faces[i].material]++] = (uint32_t)i;
    free(at);
    return 0;
}

/* Past this the glb's 32-bit lengths overflow, leaving room for the JSON. */
#define GLB_MAX_BIN (UINT32_MAX - ((uint64_t)64 << 20))

static int add_prims(nn_glb_writer *w, const nn_mesh *m, const uint32_t *order, const size_t *start,
                     nn_error *err)
{
    for (int k = 0; k < m->nmaterials; k++) {
        size_t n = start[k + 1] - start[k];
        if (n == 0) continue;
        if (n > UINT32_MAX / 4)
            return nn_error_set(err, "%s: chunk '%s' has too many faces for glb", w->path, m->name);
        if (grow(&w->prims, &w->cap_prims, w->nprims + 1, sizeof *w->prims))
            return nn_error_set(err, "%s: out of memory", w->path);
        prim *p = &w->prims[w->nprims];
        if ((p->material = note_material(w, m, k)) < 0) return nn_error_set(err, "%s: out of memory", w->path);
        put_prim(w, m, order + start[k], n, p);
        w->nprims++;
        if (nn_spool_size(w->bin) > GLB_MAX_BIN)
            return nn_error_set(err, "%s: a glb file cannot pass 4 GiB; write .obj or .ply instead", w->path);
    }
    return nn_spool_check(w->bin, err);
}

int nn_glb_write_mesh(nn_glb_writer *w, const nn_mesh *m, nn_error *err)
{
    if (nn_spool_check(w->bin, err)) return -1;
    if (m->nfaces == 0) return 0;
    if (grow(&w->meshes, &w->cap_meshes, w->nmeshes + 1, sizeof *w->meshes))
        return nn_error_set(err, "%s: out of memory", w->path);
    mesh_rec *r = &w->meshes[w->nmeshes];
    r->first = w->nprims;
    if (!(r->name = str_dup(m->name))) return nn_error_set(err, "%s: out of memory", w->path);
    uint32_t *order = NULL;
    size_t *start = NULL;
    int rc = group_faces(m, &order, &start) ? nn_error_set(err, "%s: out of memory", w->path)
                                            : add_prims(w, m, order, start, err);
    free(order);
    free(start);
    if (rc) {
        /* The writer is failed from here (the spool holds part of a chunk);
         * what it keeps must still be whole for nn_glb_abort. */
        free(r->name);
        w->nprims = r->first;
        return rc;
    }
    r->nprims = w->nprims - r->first;
    w->nmeshes++;
    return 0;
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
    if (grow(&j->p, &j->cap, j->n + n + 1, 1)) {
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

static void json_scene(jbuf *j, const nn_glb_writer *w)
{
    jputs(j, "{\"asset\":{\"generator\":\"nurnie\",\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{");
    if (w->nmeshes) {
        jputs(j, "\"nodes\":[");
        for (size_t i = 0; i < w->nmeshes; i++) jprintf(j, "%s%zu", i ? "," : "", i);
        jputs(j, "]");
    }
    jputs(j, "}]");
    if (!w->nmeshes) return;
    jputs(j, ",\"nodes\":[");
    for (size_t i = 0; i < w->nmeshes; i++) {
        jprintf(j, "%s{\"mesh\":%zu,\"name\":", i ? "," : "", i);
        jstr(j, w->meshes[i].name);
        jputs(j, "}");
    }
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
            jprintf(j, "%s{\"attributes\":{\"POSITION\":%zu,\"NORMAL\":%zu,\"TEXCOORD_0\":%zu},", k ? "," : "", a,
                    a + 1, a + 2);
            jprintf(j, "\"indices\":%zu,\"material\":%d,\"mode\":%d}", a + 3, w->prims[p].material, GL_TRIANGLES);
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
        for (int k = 0; k < 3; k++) jprintf(j, "%.6g,", srgb_to_linear(fmin(1, fmax(0, w->mats.rgb[i][k]))));
        jprintf(j, "1],\"metallicFactor\":0,\"roughnessFactor\":%g}}", ROUGHNESS);
    }
    jputs(j, "]");
}

/* Four accessors and two views per primitive: 4p.. and 2p.. */
static void json_accessors(jbuf *j, const nn_glb_writer *w)
{
    jputs(j, ",\"accessors\":[");
    for (size_t i = 0; i < w->nprims; i++) {
        const prim *p = &w->prims[i];
        size_t v = 2 * i;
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
    jputs(j, "],\"bufferViews\":[");
    for (size_t i = 0; i < w->nprims; i++) {
        const prim *p = &w->prims[i];
        jprintf(j, "%s{\"buffer\":0,\"byteOffset\":%llu,\"byteLength\":%llu,\"byteStride\":%d,\"target\":%d}",
                i ? "," : "", (unsigned long long)p->voff, (unsigned long long)p->ncorners * CORNER_BYTES,
                CORNER_BYTES, GL_ARRAY_BUFFER);
        jprintf(j, ",{\"buffer\":0,\"byteOffset\":%llu,\"byteLength\":%llu,\"target\":%d}",
                (unsigned long long)p->ioff, (unsigned long long)p->nindex * 4, GL_ELEMENT_ARRAY_BUFFER);
    }
    jprintf(j, "],\"buffers\":[{\"byteLength\":%llu}]", (unsigned long long)nn_spool_size(w->bin));
}

/* The JSON, padded with spaces to a multiple of 4 as the chunk wants. */
static int build_json(const nn_glb_writer *w, jbuf *j, nn_error *err)
{
    json_scene(j, w);
    if (w->nmeshes) {
        json_meshes(j, w);
        json_materials(j, w);
        json_accessors(j, w);
    }
    jputs(j, "}");
    while (j->n % 4) jputs(j, " ");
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

/* ---- reading back ---------------------------------------------------------- */

typedef struct glb_in {
    const char *path;
    const unsigned char *bin;
    size_t nbin;
    cJSON *doc;
} glb_in;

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

static const cJSON *item(const cJSON *doc, const char *array, long long i)
{
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(doc, array);
    if (!cJSON_IsArray(a) || i < 0 || i >= cJSON_GetArraySize(a)) return NULL;
    return cJSON_GetArrayItem(a, (int)i);
}

/* The bytes of accessor `idx`: start, count and stride, checked against the
 * BIN chunk for elements of `size` bytes of `type`/`ctype`. */
static int accessor_data(const glb_in *g, long long idx, const char *type, int ctype, size_t size,
                         const unsigned char **start, size_t *count, size_t *stride, nn_error *err)
{
    const cJSON *a = item(g->doc, "accessors", idx);
    const cJSON *t = a ? cJSON_GetObjectItemCaseSensitive(a, "type") : NULL;
    if (!a || !cJSON_IsString(t) || strcmp(t->valuestring, type) || int_of(a, "componentType", -1) != ctype)
        return bad(g, "an accessor is missing or not of a kind nurnie writes", err);
    const cJSON *v = item(g->doc, "bufferViews", int_of(a, "bufferView", -1));
    long long n = int_of(a, "count", -1), aoff = int_of(a, "byteOffset", 0);
    long long voff = v ? int_of(v, "byteOffset", 0) : -1, vlen = v ? int_of(v, "byteLength", -1) : -1;
    long long st = v ? int_of(v, "byteStride", (long long)size) : -1;
    if (n < 0 || aoff < 0 || voff < 0 || vlen < 0 || st < (long long)size || (v && int_of(v, "buffer", 0) != 0))
        return bad(g, "an accessor or buffer view is malformed", err);
    /* Bounds in 64 bits: every term is below 1e15. */
    if (voff + vlen > (long long)g->nbin || (n > 0 && aoff + st * (n - 1) + (long long)size > vlen))
        return bad(g, "an accessor reaches past its data", err);
    *start = g->bin + voff + aoff;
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

/* One primitive's triangles appended to t, its vertices at t->nverts. */
static int read_prim(const glb_in *g, const cJSON *p, nn_tris *t, size_t *cap_v, size_t *cap_t, nn_error *err)
{
    const cJSON *attrs = cJSON_GetObjectItemCaseSensitive(p, "attributes");
    long long mat = int_of(p, "material", 0);
    if (!cJSON_IsObject(attrs) || int_of(p, "mode", GL_TRIANGLES) != GL_TRIANGLES || mat < 0 || mat >= t->nmaterials)
        return bad(g, "a primitive is not a list of triangles with a material", err);
    const unsigned char *pos, *idx;
    size_t nv, ni, sv, si;
    if (accessor_data(g, int_of(attrs, "POSITION", -1), "VEC3", GL_FLOAT, 12, &pos, &nv, &sv, err) ||
        accessor_data(g, int_of(p, "indices", -1), "SCALAR", GL_UNSIGNED_INT, 4, &idx, &ni, &si, err))
        return -1;
    if (ni % 3 || t->nverts + nv > UINT32_MAX) return bad(g, "a primitive's index count is not triangles", err);
    uint16_t *mat_of = NULL;
    if (grow(&t->pos, cap_v, 3 * (t->nverts + nv), sizeof *t->pos) ||
        grow(&t->tri, cap_t, t->ntris * 3 + ni, sizeof *t->tri) ||
        !(mat_of = realloc(t->mat, (t->ntris + ni / 3 + 1) * sizeof *t->mat)))
        return bad(g, "out of memory", err);
    t->mat = mat_of;
    for (size_t i = 0; i < nv; i++)
        for (int k = 0; k < 3; k++) {
            float x = get_f32(pos + i * sv + 4 * (size_t)k);
            if (!isfinite(x)) return bad(g, "a position is not finite", err);
            t->pos[3 * (t->nverts + i) + (size_t)k] = x;
        }
    for (size_t i = 0; i < ni; i++) {
        uint32_t v = get_u32(idx + i * si);
        if (v >= nv) return bad(g, "an index is out of range", err);
        t->tri[3 * t->ntris + i] = (uint32_t)t->nverts + v;
    }
    for (size_t i = 0; i < ni / 3; i++) t->mat[t->ntris + i] = (uint16_t)mat;
    t->nverts += nv;
    t->ntris += ni / 3;
    return 0;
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
            t->rgb[i][k] = (float)linear_to_srgb(lin);
        }
    }
    return 0;
}

static int read_meshes(const glb_in *g, nn_tris *t, nn_error *err)
{
    if (read_materials(g, t, err)) return -1;
    size_t cap_v = 0, cap_t = 0;
    const cJSON *meshes = cJSON_GetObjectItemCaseSensitive(g->doc, "meshes"), *m, *p;
    cJSON_ArrayForEach(m, meshes)
    {
        cJSON_ArrayForEach(p, cJSON_GetObjectItemCaseSensitive(m, "primitives"))
        if (read_prim(g, p, t, &cap_v, &cap_t, err)) return -1;
    }
    if (t->ntris == 0) return bad(g, "no triangles to render", err);
    return 0;
}

/* The header and the two chunks; g->bin is NULL without a BIN chunk. */
static int split_chunks(glb_in *g, const unsigned char *p, size_t len, nn_error *err)
{
    if (len < 20 || get_u32(p) != GLB_MAGIC || get_u32(p + 4) != 2) return bad(g, "not a glTF 2.0 binary (glb)", err);
    uint64_t total = get_u32(p + 8), jlen = get_u32(p + 12);
    if (total > len || get_u32(p + 16) != GLB_JSON || 20 + jlen > total) return bad(g, "the glb is truncated", err);
    if (!(g->doc = cJSON_ParseWithLength((const char *)p + 20, (size_t)jlen))) return bad(g, "its JSON does not parse", err);
    uint64_t at = 20 + jlen;
    if (at + 8 <= total && get_u32(p + at + 4) == GLB_BIN) {
        uint64_t blen = get_u32(p + at);
        if (at + 8 + blen > total) return bad(g, "the glb is truncated", err);
        g->bin = p + at + 8;
        g->nbin = (size_t)blen;
    }
    return 0;
}

int nn_glb_read(const char *path, nn_tris *t, nn_error *err)
{
    memset(t, 0, sizeof *t);
    size_t len;
    const unsigned char *p = nn_tris_map(path, &len, err);
    if (!p) return -1;
    glb_in g = {path, NULL, 0, NULL};
    int rc = split_chunks(&g, p, len, err);
    if (rc == 0) rc = read_meshes(&g, t, err);
    cJSON_Delete(g.doc);
    nn_tris_unmap(p, len);
    if (rc) nn_tris_free(t);
    return rc;
}
