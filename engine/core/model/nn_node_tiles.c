#include "nn_node_tiles.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Tiles along one side: as few as keep each at most `tile` long. */
static long tiles_along(double side, double tile) { return side > tile ? (long)ceil(side / tile) : 1; }

static int tile_counts(const cJSON *node, double tile, long *nu, long *nv)
{
    const cJSON *size = cJSON_GetObjectItemCaseSensitive(node, "size");
    double w = cJSON_GetArrayItem(size, 0)->valuedouble, h = cJSON_GetArrayItem(size, 1)->valuedouble;
    *nu = *nv = 1;
    if (w * h <= tile * tile) return 0;
    *nu = tiles_along(w, tile), *nv = tiles_along(h, tile);
    return 1;
}

static void read_vec(const cJSON *node, const char *key, double out[3])
{
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(node, key);
    for (int k = 0; k < 3; k++) out[k] = cJSON_GetArrayItem(a, k)->valuedouble;
}

static cJSON *vec_json(const double v[3]) { return cJSON_CreateDoubleArray(v, 3); }

/* Tile (i, j) of a node cut into nu x nv: its own name, corner and size. */
static cJSON *make_tile(const cJSON *node, long i, long j, long nu, long nv)
{
    cJSON *t = cJSON_Duplicate(node, 1);
    if (!t) return NULL;
    double o[3], u[3], v[3];
    read_vec(node, "origin", o), read_vec(node, "u", u), read_vec(node, "v", v);
    const cJSON *size = cJSON_GetObjectItemCaseSensitive(node, "size");
    double w = cJSON_GetArrayItem(size, 0)->valuedouble / (double)nu;
    double h = cJSON_GetArrayItem(size, 1)->valuedouble / (double)nv;
    double lu = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]), lv = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    double corner[3], wh[2] = {w, h};
    for (int k = 0; k < 3; k++) corner[k] = o[k] + (double)i * w * u[k] / lu + (double)j * h * v[k] / lv;
    char name[256];
    snprintf(name, sizeof name, "%s.%ld.%ld", cJSON_GetObjectItemCaseSensitive(node, "name")->valuestring, i, j);
    cJSON *fields[3] = {cJSON_CreateString(name), vec_json(corner), cJSON_CreateDoubleArray(wh, 2)};
    const char *keys[3] = {"name", "origin", "size"};
    for (int k = 0; k < 3; k++)
        if (!fields[k] || !cJSON_ReplaceItemInObjectCaseSensitive(t, keys[k], fields[k])) {
            for (int m = k; m < 3; m++) cJSON_Delete(fields[m]);
            cJSON_Delete(t);
            return NULL;
        }
    return t;
}

static int add_tiles(cJSON *out, const cJSON *node, long nu, long nv)
{
    for (long j = 0; j < nv; j++)
        for (long i = 0; i < nu; i++) {
            cJSON *t = make_tile(node, i, j, nu, nv);
            if (!t || !cJSON_AddItemToArray(out, t)) return cJSON_Delete(t), -1;
        }
    return 0;
}

/* The nodes array with every oversized node replaced by its tiles; NULL when
 * nothing needs cutting (*cut = 0) or on failure (err set). */
static cJSON *tiled_nodes(const cJSON *nodes, double tile, const char *path, int *cut, nn_error *err)
{
    long total = 0, nu, nv;
    int index = 0;
    *cut = 0;
    for (const cJSON *n = nodes->child; n; n = n->next, index++) {
        *cut |= tile_counts(n, tile, &nu, &nv);
        total += nu * nv;
        if (total > NN_MAX_TILES) {
            nn_error_set(err, "%s: node %d '%s': cut into tiles of %g, the frame has more than %d nodes (raise --tile)",
                         path, index, cJSON_GetObjectItemCaseSensitive(n, "name")->valuestring, tile, NN_MAX_TILES);
            return NULL;
        }
    }
    if (!*cut) return NULL;
    cJSON *out = cJSON_CreateArray();
    for (const cJSON *n = nodes->child; out && n; n = n->next) {
        tile_counts(n, tile, &nu, &nv);
        int rc = nu * nv > 1 ? add_tiles(out, n, nu, nv) : !cJSON_AddItemToArray(out, cJSON_Duplicate(n, 1));
        if (rc) cJSON_Delete(out), out = NULL;
    }
    if (!out) nn_error_set(err, "%s: out of memory", path);
    return out;
}

/* Called only on text the loader accepted, so every field is where it should be. */
static nn_frame *retile(nn_frame *f, const char *text, size_t len, const char *path, double tile, nn_error *err)
{
    cJSON *root = cJSON_ParseWithLength(text, len);
    if (!root) return f; /* cannot happen: the frame parsed */
    int cut;
    cJSON *nodes = tiled_nodes(cJSON_GetObjectItemCaseSensitive(root, "nodes"), tile, path, &cut, err);
    if (!cut) return cJSON_Delete(root), f;
    nn_frame_free(f);
    if (!nodes) return cJSON_Delete(root), NULL; /* err says why */
    if (!cJSON_ReplaceItemInObjectCaseSensitive(root, "nodes", nodes)) cJSON_Delete(nodes), nodes = NULL;
    char *tiled = nodes ? cJSON_PrintUnformatted(root) : NULL;
    cJSON_Delete(root);
    if (!tiled) return nn_error_set(err, "%s: out of memory", path), NULL;
    f = nn_frame_parse(tiled, strlen(tiled), path, err);
    cJSON_free(tiled);
    return f;
}

nn_frame *nn_frame_parse_tiled(const char *text, size_t len, const char *path, double tile, nn_error *err)
{
    nn_frame *f = nn_frame_parse(text, len, path, err);
    return f && tile > 0 ? retile(f, text, len, path, tile, err) : f;
}

nn_frame *nn_frame_load_tiled(const char *path, double tile, nn_error *err)
{
    char *text;
    size_t len;
    if (nn_frame_read(path, &text, &len, err)) return NULL;
    nn_frame *f = nn_frame_parse_tiled(text, len, path, tile, err);
    free(text);
    return f;
}
