#include "nn_node_tiles.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_clip.h"
#include "nn_frame_geom.h"

/* Tiles along one side: as few as keep each at most `tile` long. Past
 * NN_MAX_TILES the count is capped (the cut is refused anyway), so that a
 * vast side never reaches a conversion to long that would overflow. */
static long tiles_along(double side, double tile)
{
    if (!(side > tile)) return 1;
    return side / tile > NN_MAX_TILES ? NN_MAX_TILES + 1 : (long)ceil(side / tile);
}

/* A node is cut when either side is longer than `tile` (what --tile promises:
 * no tile longer than that on a side), so a long thin strip is cut along its
 * length only. 1 when it is cut. */
static int tile_counts(const cJSON *node, double tile, long *nu, long *nv)
{
    const cJSON *size = cJSON_GetObjectItemCaseSensitive(node, "size");
    double w = cJSON_GetArrayItem(size, 0)->valuedouble, h = cJSON_GetArrayItem(size, 1)->valuedouble;
    *nu = tiles_along(w, tile), *nv = tiles_along(h, tile);
    return *nu > 1 || *nv > 1;
}

static void read_vec(const cJSON *node, const char *key, double out[3])
{
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(node, key);
    for (int k = 0; k < 3; k++) out[k] = cJSON_GetArrayItem(a, k)->valuedouble;
}

static cJSON *vec_json(const double v[3]) { return cJSON_CreateDoubleArray(v, 3); }

/* The node without its outline and holes: a tile gets its own piece of them,
 * and copying 16384 points for every tile and piece would cost their product. */
static cJSON *copy_but_outline(const cJSON *node)
{
    cJSON *t = cJSON_CreateObject();
    for (const cJSON *k = node->child; t && k; k = k->next) {
        if (!strcmp(k->string, "outline") || !strcmp(k->string, "holes")) continue;
        cJSON *v = cJSON_Duplicate(k, 1);
        if (!v || !cJSON_AddItemToObject(t, k->string, v)) cJSON_Delete(v), cJSON_Delete(t), t = NULL;
    }
    if (t && cJSON_GetObjectItemCaseSensitive(node, "outline") && !cJSON_AddArrayToObject(t, "outline"))
        cJSON_Delete(t), t = NULL;
    return t;
}

/* Tile (i, j) of a node cut into nu x nv: its own name, corner and size. */
static cJSON *make_tile(const cJSON *node, long i, long j, long nu, long nv)
{
    cJSON *t = copy_but_outline(node);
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

/* ---- outlined nodes (frame format 2) ---- */

static int add_json_ring(nn_poly *p, const cJSON *ring)
{
    int n = cJSON_GetArraySize(ring), i = 0;
    double *xy = malloc(2 * (size_t)(n ? n : 1) * sizeof *xy);
    if (!xy) return -1;
    for (const cJSON *pt = ring->child; pt; pt = pt->next, i++) {
        xy[2 * i] = cJSON_GetArrayItem(pt, 0)->valuedouble;
        xy[2 * i + 1] = cJSON_GetArrayItem(pt, 1)->valuedouble;
    }
    int rc = nn_poly_add_ring(p, xy, (size_t)n);
    free(xy);
    return rc;
}

/* The node's outline as the loader accepted it, turned the nn_clip way round. */
static int json_outline(const cJSON *node, nn_poly *p)
{
    const cJSON *o = cJSON_GetObjectItemCaseSensitive(node, "outline");
    const cJSON *h = cJSON_GetObjectItemCaseSensitive(node, "holes");
    if (add_json_ring(p, o)) return -1;
    for (const cJSON *ring = h ? h->child : NULL; ring; ring = ring->next)
        if (add_json_ring(p, ring)) return -1;
    for (int r = 0; r < p->nrings; r++) {
        double a = nn_poly_ring_area(p, r);
        if ((r == 0 && a < 0) || (r > 0 && a > 0)) nn_poly_reverse_ring(p, r);
    }
    return 0;
}

static cJSON *ring_json(const nn_poly *p, int r, double s0, double t0)
{
    cJSON *ring = cJSON_CreateArray();
    size_t a = nn_poly_ring_start(p, r), c = nn_poly_ring_count(p, r);
    for (size_t k = 0; ring && k < c; k++) {
        double st[2] = {p->xy[2 * (a + k)] - s0, p->xy[2 * (a + k) + 1] - t0};
        cJSON *pt = cJSON_CreateDoubleArray(st, 2);
        if (!pt || !cJSON_AddItemToArray(ring, pt)) cJSON_Delete(pt), cJSON_Delete(ring), ring = NULL;
    }
    return ring;
}

/* Tile t takes the piece of the outline made of rings first .. end - 1 (an
 * outer ring and its holes), in its own (s, t). */
static int set_piece(cJSON *t, const nn_poly *p, int first, int end, double s0, double t0)
{
    cJSON *outline = ring_json(p, first, s0, t0), *holes = cJSON_CreateArray();
    for (int r = first + 1; outline && holes && r < end; r++) {
        cJSON *ring = ring_json(p, r, s0, t0);
        if (!ring || !cJSON_AddItemToArray(holes, ring)) cJSON_Delete(ring), cJSON_Delete(holes), holes = NULL;
    }
    cJSON_DeleteItemFromObjectCaseSensitive(t, "holes");
    if (!outline || !holes || !cJSON_ReplaceItemInObjectCaseSensitive(t, "outline", outline)) {
        cJSON_Delete(outline), cJSON_Delete(holes);
        return -1;
    }
    if (end - first > 1) return cJSON_AddItemToObject(t, "holes", holes) ? 0 : (cJSON_Delete(holes), -1);
    cJSON_Delete(holes);
    return 0;
}

/* An outlined node's tile (i, j): outline ∩ the tile's rectangle, one tile
 * node per piece ("<name>.<i>.<j>", then ".<k>" for a second piece on), none
 * when nothing of the outline is there. The piece is shrunk by a quarter of
 * the frame's tolerance: where a hole meets the tile's side the cut leaves
 * rings that touch at a point, which an outline may not; shrunk, they part,
 * and the tiles still meet within the tolerance (their seams are found). */
static int add_outlined_tile(cJSON *out, const cJSON *node, const nn_poly *outline, long i, long j, long nu, long nv,
                             double tol)
{
    const cJSON *size = cJSON_GetObjectItemCaseSensitive(node, "size");
    double w = cJSON_GetArrayItem(size, 0)->valuedouble / (double)nu;
    double h = cJSON_GetArrayItem(size, 1)->valuedouble / (double)nv;
    double s0 = (double)i * w, t0 = (double)j * h;
    nn_poly rect = {0}, cut = {0}, part = {0};
    double q = tol / 1000;
    int rc = nn_poly_add_rect(&rect, s0, t0, s0 + w, t0 + h) || nn_clip(outline, &rect, NN_CLIP_AND, q, &cut) ||
                     nn_clip_offset(&cut, -tol / 4, q, &part)
                 ? -1 : 0;
    nn_poly_free(&cut);
    int piece = 0;
    for (int g = 0; !rc && g < part.nrings; piece++) {
        int end = nn_poly_group_end(&part, g);
        /* What the loader would refuse as no area is dropped here (with room to spare). */
        if (nn_poly_ring_area(&part, g) <= 2 * tol * fmax(w, h)) {
            g = end;
            continue;
        }
        cJSON *t = make_tile(node, i, j, nu, nv);
        if (t && piece > 0) {
            char name[300];
            snprintf(name, sizeof name, "%s.%d", cJSON_GetObjectItemCaseSensitive(t, "name")->valuestring, piece);
            cJSON *n = cJSON_CreateString(name);
            if (!n || !cJSON_ReplaceItemInObjectCaseSensitive(t, "name", n)) cJSON_Delete(n), cJSON_Delete(t), t = NULL;
        }
        if (!t || set_piece(t, &part, g, end, s0, t0) || !cJSON_AddItemToArray(out, t)) cJSON_Delete(t), rc = -1;
        g = end;
    }
    nn_poly_free(&rect);
    nn_poly_free(&part);
    return rc;
}

static int add_tiles(cJSON *out, const cJSON *node, long nu, long nv, double tol)
{
    nn_poly outline = {0};
    int outlined = cJSON_GetObjectItemCaseSensitive(node, "outline") != NULL, rc = 0;
    if (outlined && json_outline(node, &outline)) rc = -1;
    for (long j = 0; !rc && j < nv; j++)
        for (long i = 0; !rc && i < nu; i++) {
            if (outlined) {
                rc = add_outlined_tile(out, node, &outline, i, j, nu, nv, tol);
                continue;
            }
            cJSON *t = make_tile(node, i, j, nu, nv);
            if (!t || !cJSON_AddItemToArray(out, t)) cJSON_Delete(t), rc = -1;
        }
    nn_poly_free(&outline);
    return rc;
}

/* The nodes array with every oversized node replaced by its tiles; NULL when
 * nothing needs cutting (*cut = 0) or on failure (err set). */
static cJSON *tiled_nodes(const cJSON *nodes, double tile, double tol, const char *path, int *cut, nn_error *err)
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
        int rc = nu * nv > 1 ? add_tiles(out, n, nu, nv, tol) : !cJSON_AddItemToArray(out, cJSON_Duplicate(n, 1));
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
    cJSON *nodes = tiled_nodes(cJSON_GetObjectItemCaseSensitive(root, "nodes"), tile, nn_frame_tolerance(f), path, &cut,
                               err);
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
