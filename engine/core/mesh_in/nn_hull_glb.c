/* nn_hull_glb: glTF 2.0 binary hulls, as Blender and other tools write them.
 *
 * Walks the default scene's node graph (matrix or translation/rotation/scale
 * per node, applied down the tree), and takes every triangle primitive
 * (mode 4, the default) of every mesh a node names: POSITION as float VEC3
 * through its buffer view's byteStride, indices as unsigned byte, short or
 * int (or none: consecutive triples). A mirroring transform reverses the
 * triangles so that they still face out. A cyclic graph, or one nested deeper
 * than MAX_DEPTH, is refused; so is any accessor reaching outside the BIN
 * chunk. Buffers other than the BIN chunk (external files, data URIs) are
 * refused rather than fetched. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "nn_hull_read.h"

#define MAX_DEPTH 256
#define MAX_VISITS 1000000 /* node instances; a graph sharing children can multiply them */

/* A top-level list of the JSON, indexed once: cJSON's lists are linked, and
 * looking an item up by index each time would make a hostile file with many
 * nodes or accessors quadratic. */
typedef struct list {
    const cJSON **item;
    int n;
} list;

typedef struct gl {
    cJSON *root;
    list nodes, meshes, accessors, views, buffers;
    const unsigned char *bin;
    size_t bin_len;
    nn_hull_mesh *m;
    nn_error *err;
    char *state; /* per node: 0 unseen, 1 on the current path */
    int nnodes;
    long visits;
} gl;

static uint32_t u32le(const unsigned char *p) { return p[0] | p[1] << 8 | p[2] << 16 | (uint32_t)p[3] << 24; }

static int gfail(gl *g, const char *fmt, const char *a, int i)
{
    char what[200];
    snprintf(what, sizeof what, fmt, a, i);
    return nn_error_at(g->err, g->m->path, "", "%s", what);
}

static int num(const cJSON *o, const char *key, double dflt, double *out)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, key);
    if (!v) {
        *out = dflt;
        return 0;
    }
    if (!cJSON_IsNumber(v) || !isfinite(v->valuedouble)) return -1;
    *out = v->valuedouble;
    return 0;
}

static const cJSON *item(const list *l, int i)
{
    if (i < 0 || i >= l->n) return NULL;
    return cJSON_IsObject(l->item[i]) ? l->item[i] : NULL;
}

static int index_list(const cJSON *root, const char *key, list *l)
{
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(root, key), *e;
    l->n = 0;
    l->item = NULL;
    if (!cJSON_IsArray(a)) return 0;
    int n = cJSON_GetArraySize(a);
    l->item = malloc(((size_t)n + 1) * sizeof *l->item);
    if (!l->item) return -1;
    cJSON_ArrayForEach(e, a) l->item[l->n++] = e;
    return 0;
}

static int index_of(const cJSON *o, const char *key, int *out)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, key);
    if (!v) return 0;
    if (!cJSON_IsNumber(v) || v->valuedouble < 0 || v->valuedouble > 1e9 || v->valuedouble != (int)v->valuedouble)
        return -1;
    *out = (int)v->valuedouble;
    return 1;
}

/* An accessor's bytes: where element i starts is base + i * stride. */
typedef struct view {
    const unsigned char *base;
    size_t stride, count;
    int ctype, ncomp;
} view;

static int accessor(gl *g, int ai, view *out)
{
    const cJSON *a = item(&g->accessors, ai);
    if (!a) return gfail(g, "accessor %s%d does not exist", "", ai);
    if (cJSON_GetObjectItemCaseSensitive(a, "sparse")) return gfail(g, "accessor %s%d: sparse accessors are not read", "", ai);
    int bv = -1, ctype = 0;
    double count, aoff;
    if (index_of(a, "bufferView", &bv) != 1) return gfail(g, "accessor %s%d: no bufferView", "", ai);
    const cJSON *ct = cJSON_GetObjectItemCaseSensitive(a, "componentType"), *ty = cJSON_GetObjectItemCaseSensitive(a, "type");
    if (!cJSON_IsNumber(ct) || !cJSON_IsString(ty)) return gfail(g, "accessor %s%d: no componentType or type", "", ai);
    ctype = ct->valueint;
    int ncomp = !strcmp(ty->valuestring, "SCALAR") ? 1 : !strcmp(ty->valuestring, "VEC3") ? 3 : 0;
    if (!ncomp) return gfail(g, "accessor %s%d: type is neither SCALAR nor VEC3", "", ai);
    int csize = ctype == 5121 ? 1 : ctype == 5123 ? 2 : ctype == 5125 || ctype == 5126 ? 4 : 0;
    if (!csize) return gfail(g, "accessor %s%d: unsupported componentType", "", ai);
    if (num(a, "count", -1, &count) || count < 0 || count != floor(count) || count > 3.0 * NN_HULL_MAX_TRIS)
        return gfail(g, "accessor %s%d: bad count", "", ai);
    if (num(a, "byteOffset", 0, &aoff) || aoff < 0 || aoff != floor(aoff)) return gfail(g, "accessor %s%d: bad byteOffset", "", ai);
    const cJSON *v = item(&g->views, bv);
    if (!v) return gfail(g, "accessor %s%d: its bufferView does not exist", "", ai);
    int buf = 0;
    double voff, vlen, stride;
    if (index_of(v, "buffer", &buf) != 1 || buf != 0) return gfail(g, "accessor %s%d: its buffer is not the BIN chunk", "", ai);
    const cJSON *b0 = item(&g->buffers, 0);
    if (!b0 || cJSON_GetObjectItemCaseSensitive(b0, "uri")) return gfail(g, "accessor %s%d: buffer 0 is not the BIN chunk", "", ai);
    if (num(v, "byteOffset", 0, &voff) || num(v, "byteLength", -1, &vlen) || num(v, "byteStride", 0, &stride) || voff < 0 ||
        vlen < 0 || stride < 0 || stride > 252 || voff != floor(voff) || vlen != floor(vlen) || stride != floor(stride))
        return gfail(g, "accessor %s%d: bad bufferView", "", ai);
    size_t esize = (size_t)csize * (size_t)ncomp;
    if (stride == 0) stride = (double)esize;
    if (stride < esize) return gfail(g, "accessor %s%d: byteStride smaller than an element", "", ai);
    if (voff + vlen > (double)g->bin_len) return gfail(g, "accessor %s%d: bufferView reaches past the BIN chunk", "", ai);
    if (count > 0 && aoff + (count - 1) * stride + (double)esize > vlen)
        return gfail(g, "accessor %s%d: reaches past its bufferView", "", ai);
    out->base = g->bin + (size_t)voff + (size_t)aoff;
    out->stride = (size_t)stride;
    out->count = (size_t)count;
    out->ctype = ctype;
    out->ncomp = ncomp;
    return 0;
}

static double get_f32(const unsigned char *p)
{
    uint32_t u = u32le(p);
    float f;
    memcpy(&f, &u, 4);
    return f;
}

static int get_index(const view *v, size_t i)
{
    const unsigned char *p = v->base + i * v->stride;
    return v->ctype == 5121 ? p[0] : v->ctype == 5123 ? (p[0] | p[1] << 8) : (int)(u32le(p) & 0x7fffffff) | (p[3] & 0x80 ? -1 : 0);
}

static int primitive(gl *g, const cJSON *prim, const double *M, int pi)
{
    double mode;
    if (num(prim, "mode", 4, &mode)) return gfail(g, "primitive %s%d: bad mode", "", pi);
    if (mode != 4) return 0; /* points, lines and strips carry no hull faces */
    const cJSON *attrs = cJSON_GetObjectItemCaseSensitive(prim, "attributes");
    int pa = -1, ia = -1;
    if (!cJSON_IsObject(attrs) || index_of(attrs, "POSITION", &pa) != 1)
        return gfail(g, "primitive %s%d: no POSITION attribute", "", pi);
    view pos, ind = {0};
    if (accessor(g, pa, &pos)) return -1;
    if (pos.ncomp != 3 || pos.ctype != 5126) return gfail(g, "primitive %s%d: POSITION is not float VEC3", "", pi);
    int hi = index_of(prim, "indices", &ia);
    if (hi < 0) return gfail(g, "primitive %s%d: bad indices", "", pi);
    if (hi && accessor(g, ia, &ind)) return -1;
    if (hi && (ind.ncomp != 1 || ind.ctype == 5126)) return gfail(g, "primitive %s%d: indices are not unsigned integers", "", pi);
    int base = g->m->nverts;
    for (size_t i = 0; i < pos.count; i++) {
        const unsigned char *p = pos.base + i * pos.stride;
        double x = get_f32(p), y = get_f32(p + 4), z = get_f32(p + 8);
        double w[3];
        for (int r = 0; r < 3; r++) w[r] = M[r] * x + M[4 + r] * y + M[8 + r] * z + M[12 + r];
        if (nn_hull_mesh_vert(g->m, w[0], w[1], w[2], g->err)) return -1;
    }
    /* A transform with a negative determinant turns the winding over. */
    double det = M[0] * (M[5] * M[10] - M[9] * M[6]) - M[4] * (M[1] * M[10] - M[9] * M[2]) + M[8] * (M[1] * M[6] - M[5] * M[2]);
    size_t n = hi ? ind.count : pos.count;
    for (size_t i = 0; i + 2 < n; i += 3) {
        int t[3];
        for (int k = 0; k < 3; k++) {
            int v = hi ? get_index(&ind, i + k) : (int)(i + k);
            if (v < 0 || (size_t)v >= pos.count) return gfail(g, "primitive %s%d: an index out of range", "", pi);
            t[k] = base + v;
        }
        if (det < 0) {
            int s = t[1];
            t[1] = t[2];
            t[2] = s;
        }
        if (nn_hull_mesh_face(g->m, t, 3, g->err)) return -1;
    }
    return 0;
}

static void mul(const double *A, const double *B, double *C)
{
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) {
            double s = 0;
            for (int k = 0; k < 4; k++) s += A[k * 4 + r] * B[c * 4 + k];
            C[c * 4 + r] = s;
        }
}

static int local_matrix(gl *g, const cJSON *node, int ni, double *L)
{
    static const double I[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    memcpy(L, I, sizeof I);
    const cJSON *mat = cJSON_GetObjectItemCaseSensitive(node, "matrix");
    if (mat) {
        if (!cJSON_IsArray(mat) || cJSON_GetArraySize(mat) != 16) return gfail(g, "node %s%d: matrix is not 16 numbers", "", ni);
        int k = 0;
        const cJSON *e;
        cJSON_ArrayForEach(e, mat)
        {
            if (!cJSON_IsNumber(e) || !isfinite(e->valuedouble)) return gfail(g, "node %s%d: matrix is not 16 numbers", "", ni);
            L[k++] = e->valuedouble;
        }
        return 0;
    }
    double t[3] = {0, 0, 0}, q[4] = {0, 0, 0, 1}, s[3] = {1, 1, 1};
    const char *keys[3] = {"translation", "rotation", "scale"};
    double *dst[3] = {t, q, s};
    int want[3] = {3, 4, 3};
    for (int j = 0; j < 3; j++) {
        const cJSON *a = cJSON_GetObjectItemCaseSensitive(node, keys[j]);
        if (!a) continue;
        if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) != want[j]) return gfail(g, "node %s%d: bad translation, rotation or scale", "", ni);
        int k = 0;
        const cJSON *e;
        cJSON_ArrayForEach(e, a)
        {
            if (!cJSON_IsNumber(e) || !isfinite(e->valuedouble)) return gfail(g, "node %s%d: bad translation, rotation or scale", "", ni);
            dst[j][k++] = e->valuedouble;
        }
    }
    double x = q[0], y = q[1], z = q[2], w = q[3];
    double R[9] = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),
                   2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
                   2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y)};
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++) L[c * 4 + r] = R[c * 3 + r] * s[c];
    L[12] = t[0];
    L[13] = t[1];
    L[14] = t[2];
    return 0;
}

static int visit(gl *g, int ni, const double *P, int depth)
{
    const cJSON *node = item(&g->nodes, ni);
    if (!node || ni >= g->nnodes) return gfail(g, "node %s%d does not exist", "", ni);
    if (depth > MAX_DEPTH) return gfail(g, "the node graph is nested more than %s%d deep", "", MAX_DEPTH);
    if (g->state[ni]) return gfail(g, "the node graph has a cycle through node %s%d", "", ni);
    if (++g->visits > MAX_VISITS) return gfail(g, "the node graph names more than %s%d node instances", "", MAX_VISITS);
    double L[16], W[16];
    if (local_matrix(g, node, ni, L)) return -1;
    mul(P, L, W);
    int mi = -1, has = index_of(node, "mesh", &mi);
    if (has < 0) return gfail(g, "node %s%d: bad mesh index", "", ni);
    if (has) {
        const cJSON *mesh = item(&g->meshes, mi);
        const cJSON *prims = mesh ? cJSON_GetObjectItemCaseSensitive(mesh, "primitives") : NULL;
        if (!cJSON_IsArray(prims)) return gfail(g, "mesh %s%d does not exist or has no primitives", "", mi);
        int pi = 0;
        const cJSON *p;
        cJSON_ArrayForEach(p, prims)
        {
            if (!cJSON_IsObject(p) || primitive(g, p, W, pi)) return cJSON_IsObject(p) ? -1 : gfail(g, "primitive %s%d is not an object", "", pi);
            pi++;
        }
    }
    const cJSON *kids = cJSON_GetObjectItemCaseSensitive(node, "children");
    if (kids) {
        if (!cJSON_IsArray(kids)) return gfail(g, "node %s%d: children is not a list", "", ni);
        g->state[ni] = 1;
        const cJSON *k;
        cJSON_ArrayForEach(k, kids)
        {
            if (!cJSON_IsNumber(k) || k->valuedouble < 0 || k->valuedouble >= g->nnodes) {
                g->state[ni] = 0;
                return gfail(g, "node %s%d: a child index out of range", "", ni);
            }
            if (visit(g, k->valueint, W, depth + 1)) return -1;
        }
        g->state[ni] = 0;
    }
    return 0;
}

int nn_hull_read_glb(const unsigned char *data, size_t len, nn_hull_mesh *m, nn_error *err)
{
    if (len < 20 || memcmp(data, "glTF", 4)) return nn_error_at(err, m->path, "", "not a glb file (no glTF header)");
    if (u32le(data + 4) != 2) return nn_error_at(err, m->path, "", "glTF version %u, only 2 is read", u32le(data + 4));
    size_t total = u32le(data + 8);
    if (total > len) return nn_error_at(err, m->path, "", "the header's length %zu is past the end of the file", total);
    size_t jlen = u32le(data + 12);
    if (u32le(data + 16) != 0x4E4F534A || jlen > total - 20)
        return nn_error_at(err, m->path, "", "the first chunk is not JSON, or is longer than the file");
    gl g = {.m = m, .err = err};
    size_t at2 = 20 + jlen;
    if (at2 + 8 <= total && u32le(data + at2 + 4) == 0x004E4942) {
        size_t blen = u32le(data + at2);
        if (blen > total - at2 - 8) return nn_error_at(err, m->path, "", "the BIN chunk is longer than the file");
        g.bin = data + at2 + 8;
        g.bin_len = blen;
    }
    g.root = cJSON_ParseWithLength((const char *)data + 20, jlen);
    if (!cJSON_IsObject(g.root)) {
        cJSON_Delete(g.root);
        return nn_error_at(err, m->path, "", "the JSON chunk is not a JSON object");
    }
    int rc = index_list(g.root, "nodes", &g.nodes) || index_list(g.root, "meshes", &g.meshes) ||
             index_list(g.root, "accessors", &g.accessors) || index_list(g.root, "bufferViews", &g.views) ||
             index_list(g.root, "buffers", &g.buffers);
    g.nnodes = g.nodes.n;
    g.state = rc ? NULL : calloc((size_t)g.nnodes + 1, 1);
    rc = g.state ? 0 : nn_error_at(err, m->path, "", "out of memory");
    static const double I[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    double sc = 0;
    const cJSON *scenes = cJSON_GetObjectItemCaseSensitive(g.root, "scenes");
    if (!rc && num(g.root, "scene", 0, &sc)) rc = gfail(&g, "scene is not a number%s%d", "", 0);
    list sl = {0};
    if (!rc && index_list(g.root, "scenes", &sl)) rc = nn_error_at(err, m->path, "", "out of memory");
    const cJSON *scene = !rc ? item(&sl, sc >= 0 && sc < 1e9 ? (int)sc : -1) : NULL;
    free(sl.item);
    if (!rc && scene) {
        const cJSON *roots = cJSON_GetObjectItemCaseSensitive(scene, "nodes"), *r;
        if (roots && !cJSON_IsArray(roots)) rc = gfail(&g, "scene %s%d: nodes is not a list", "", (int)sc);
        if (roots) cJSON_ArrayForEach(r, roots)
        {
            if (rc) break;
            if (!cJSON_IsNumber(r) || r->valuedouble < 0 || r->valuedouble >= g.nnodes)
                rc = gfail(&g, "scene %s%d: a node index out of range", "", (int)sc);
            else rc = visit(&g, r->valueint, I, 0);
        }
    } else if (!rc && !scenes) {
        /* No scene: every node no other node names as a child is a root. */
        char *child = calloc((size_t)g.nnodes + 1, 1);
        if (!child) rc = nn_error_at(err, m->path, "", "out of memory");
        for (int i = 0; !rc && i < g.nnodes; i++) {
            const cJSON *kids = cJSON_GetObjectItemCaseSensitive(item(&g.nodes, i), "children"), *k;
            if (cJSON_IsArray(kids)) cJSON_ArrayForEach(k, kids) if (cJSON_IsNumber(k) && k->valuedouble >= 0 && k->valuedouble < g.nnodes) child[k->valueint] = 1;
        }
        for (int i = 0; !rc && i < g.nnodes; i++)
            if (!child[i]) rc = visit(&g, i, I, 0);
        free(child);
    } else if (!rc) {
        rc = gfail(&g, "scene %s%d does not exist", "", (int)sc);
    }
    free(g.state);
    free(g.nodes.item), free(g.meshes.item), free(g.accessors.item), free(g.views.item), free(g.buffers.item);
    cJSON_Delete(g.root);
    if (rc) return -1;
    return nn_hull_mesh_check(m, err);
}
