/* Check suite for nn_glb: the binary glTF writer, parsed back (JSON through
 * cJSON, the binary chunk by hand) and held against the meshes and against the
 * OBJ of the same meshes; and its reader. */
#include <check.h>
#include <cjson/cJSON.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nn_glb.h"
#include "nn_obj.h"
#include "nn_uv.h"

#include "sample_meshes.h"
#include "scratch.h"

/* ---- reading a glb back ----------------------------------------------------- */

typedef struct glb {
    char *file;
    size_t len;
    cJSON *doc;
    const unsigned char *bin;
    size_t nbin;
} glb;

static uint32_t u32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static float f32(const unsigned char *p)
{
    uint32_t u = u32(p);
    float f;
    memcpy(&f, &u, 4);
    return f;
}

/* The container: header, a JSON chunk padded with spaces, a BIN chunk. */
static void glb_load(const char *path, glb *g)
{
    memset(g, 0, sizeof *g);
    g->file = slurp(path, &g->len);
    ck_assert_msg(g->file != NULL, "%s missing", path);
    const unsigned char *p = (const unsigned char *)g->file;
    ck_assert_uint_ge(g->len, 20);
    ck_assert_uint_eq(u32(p), 0x46546C67u);
    ck_assert_uint_eq(u32(p + 4), 2);
    ck_assert_uint_eq(u32(p + 8), g->len);
    uint32_t jlen = u32(p + 12);
    ck_assert_uint_eq(u32(p + 16), 0x4E4F534Au);
    ck_assert_uint_eq(jlen % 4, 0);
    ck_assert_uint_le(20 + (size_t)jlen, g->len);
    g->doc = cJSON_ParseWithLength(g->file + 20, jlen);
    ck_assert_msg(g->doc != NULL, "the JSON chunk does not parse");
    size_t at = 20 + jlen;
    if (at < g->len) {
        ck_assert_uint_eq(u32(p + at + 4), 0x004E4942u);
        g->nbin = u32(p + at);
        ck_assert_uint_eq(g->nbin % 4, 0);
        ck_assert_uint_eq(at + 8 + g->nbin, g->len);
        g->bin = p + at + 8;
    }
}

static void glb_free(glb *g)
{
    cJSON_Delete(g->doc);
    free(g->file);
}

static const cJSON *get(const cJSON *o, const char *k)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, k);
    ck_assert_msg(v != NULL, "no '%s'", k);
    return v;
}

static long num(const cJSON *o, const char *k, long def)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, k);
    if (!v) return def;
    ck_assert(cJSON_IsNumber(v));
    return (long)v->valuedouble;
}

static const cJSON *at(const cJSON *doc, const char *array, long i)
{
    const cJSON *a = get(doc, array);
    ck_assert_msg(i >= 0 && i < cJSON_GetArraySize(a), "%s[%ld] out of range", array, i);
    return cJSON_GetArrayItem(a, (int)i);
}

/* An accessor's elements: start, count, stride, after checking its view and
 * bounds (every offset 4-aligned, everything inside the BIN chunk). */
typedef struct view {
    const unsigned char *p;
    size_t count, stride;
} view;

static view accessor(const glb *g, long idx, const char *type, int ctype, size_t size)
{
    const cJSON *a = at(g->doc, "accessors", idx);
    ck_assert_str_eq(get(a, "type")->valuestring, type);
    ck_assert_int_eq(num(a, "componentType", -1), ctype);
    const cJSON *v = at(g->doc, "bufferViews", num(a, "bufferView", -1));
    ck_assert_int_eq(num(v, "buffer", -1), 0);
    long voff = num(v, "byteOffset", 0), vlen = num(v, "byteLength", -1), aoff = num(a, "byteOffset", 0);
    long stride = num(v, "byteStride", (long)size), count = num(a, "count", -1);
    ck_assert_int_eq(voff % 4, 0);
    ck_assert_int_eq(aoff % 4, 0);
    ck_assert_int_eq(stride % 4, 0);
    ck_assert_int_ge(count, 1);
    ck_assert_int_le(voff + vlen, (long)g->nbin);
    ck_assert_int_le(aoff + stride * (count - 1) + (long)size, vlen);
    view r = {g->bin + voff + aoff, (size_t)count, (size_t)stride};
    return r;
}

/* ---- checks ---------------------------------------------------------------- */

static double srgb_to_linear(double c) { return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4); }

/* POSITION min/max exactly the data's, as the spec requires. */
static void check_min_max(const glb *g, long idx, view pos)
{
    const cJSON *a = at(g->doc, "accessors", idx);
    const cJSON *lo = get(a, "min"), *hi = get(a, "max");
    ck_assert_int_eq(cJSON_GetArraySize(lo), 3);
    ck_assert_int_eq(cJSON_GetArraySize(hi), 3);
    for (int k = 0; k < 3; k++) {
        float mn = INFINITY, mx = -INFINITY;
        for (size_t i = 0; i < pos.count; i++) {
            float x = f32(pos.p + i * pos.stride + 4 * (size_t)k);
            mn = fminf(mn, x), mx = fmaxf(mx, x);
        }
        ck_assert_msg(cJSON_GetArrayItem(lo, k)->valuedouble == (double)mn, "min[%d] %.9g, data %.9g", k,
                      cJSON_GetArrayItem(lo, k)->valuedouble, (double)mn);
        ck_assert_msg(cJSON_GetArrayItem(hi, k)->valuedouble == (double)mx, "max[%d] %.9g, data %.9g", k,
                      cJSON_GetArrayItem(hi, k)->valuedouble, (double)mx);
    }
}

/* A primitive against the faces of one material of m, in face order: corner
 * positions, the face's unit normal, (u, 1 - v), and its triangles. Returns
 * the faces matched. Plain ck_abort_msg in loops: Check logs every passing
 * assertion. */
static size_t check_prim(const glb *g, const cJSON *p, const nn_mesh *m, int material, size_t *tris)
{
    const cJSON *attrs = get(p, "attributes");
    long ipos = num(attrs, "POSITION", -1);
    view pos = accessor(g, ipos, "VEC3", 5126, 12);
    view nrm = accessor(g, num(attrs, "NORMAL", -1), "VEC3", 5126, 12);
    view uv = accessor(g, num(attrs, "TEXCOORD_0", -1), "VEC2", 5126, 8);
    view idx = accessor(g, num(p, "indices", -1), "SCALAR", 5125, 4);
    ck_assert_int_eq(num(p, "mode", 4), 4);
    ck_assert_uint_eq(pos.count, nrm.count);
    ck_assert_uint_eq(pos.count, uv.count);
    check_min_max(g, ipos, pos);
    size_t corner = 0, tri = 0, faces = 0;
    for (size_t i = 0; i < m->nfaces; i++) {
        const nn_face *f = &m->faces[i];
        if (f->material != material) continue;
        faces++;
        for (int k = 0; k < f->count; k++, corner++) {
            if (corner >= pos.count) ck_abort_msg("more corners than POSITION holds");
            uint32_t v = m->index[f->first + k];
            float want[2];
            nn_uv_of(m, v, f->uv, want);
            const unsigned char *c = pos.p + corner * pos.stride, *n = nrm.p + corner * nrm.stride;
            const unsigned char *t = uv.p + corner * uv.stride;
            for (int a = 0; a < 3; a++)
                if (f32(c + 4 * a) != m->pos[3 * v + (size_t)a]) ck_abort_msg("corner %zu: position", corner);
            double nx = f32(n), ny = f32(n + 4), nz = f32(n + 8), len = sqrt(nx * nx + ny * ny + nz * nz);
            if (fabs(len - 1) > 1e-5) ck_abort_msg("corner %zu: normal of length %g", corner, len);
            if (!(f32(t) == want[0] && fabsf(f32(t + 4) - (1 - want[1])) < 1e-6f))
                ck_abort_msg("corner %zu: uv (%g, %g), want (%g, 1 - %g)", corner, f32(t), f32(t + 4), want[0],
                             want[1]);
        }
        /* Fans from the first corner; a mirrored quad from the second, so that
         * it is split as the mirror image of its original. */
        uint32_t base = (uint32_t)(corner - f->count), d = f->count == 4 && m->xf.flip;
        for (uint32_t k = 1; k + 1 < f->count; k++, tri++) {
            uint32_t fan[3] = {base, base + k, base + k + 1}, turned[3] = {base + k - 1, base + k, base + 3};
            const uint32_t *want = d ? turned : fan;
            for (int a = 0; a < 3; a++)
                if (3 * tri + a >= idx.count || u32(idx.p + (3 * tri + a) * idx.stride) != want[a])
                    ck_abort_msg("triangle %zu corner %d", tri, a);
        }
    }
    ck_assert_uint_eq(corner, pos.count);
    ck_assert_uint_eq(3 * tri, idx.count);
    *tris += tri;
    return faces;
}

/* Every chunk with faces is a node and a mesh of its name; each of its
 * materials a primitive, the faces of each in one of them. */
static void check_glb_against(const glb *g, nn_mesh **ms, int n)
{
    const cJSON *nodes = get(g->doc, "nodes"), *meshes = get(g->doc, "meshes");
    const cJSON *scene = at(g->doc, "scenes", num(g->doc, "scene", -1));
    int k = 0;
    for (int i = 0; i < n; i++) {
        if (ms[i]->nfaces == 0) continue;
        const cJSON *node = cJSON_GetArrayItem(nodes, k), *mesh = cJSON_GetArrayItem(meshes, k);
        ck_assert_ptr_nonnull(node);
        ck_assert_int_eq(num(node, "mesh", -1), k);
        ck_assert_int_eq(cJSON_GetArrayItem(get(scene, "nodes"), k)->valueint, k);
        ck_assert_str_eq(get(node, "name")->valuestring, ms[i]->name);
        ck_assert_str_eq(get(mesh, "name")->valuestring, ms[i]->name);
        size_t faces = 0, tris = 0;
        const cJSON *p;
        cJSON_ArrayForEach(p, get(mesh, "primitives"))
        {
            const char *name = get(at(g->doc, "materials", num(p, "material", -1)), "name")->valuestring;
            int mat = -1;
            for (int j = 0; j < ms[i]->nmaterials; j++)
                if (!strcmp(ms[i]->materials[j], name)) mat = j;
            ck_assert_msg(mat >= 0, "%s: material %s is not the chunk's", ms[i]->name, name);
            size_t got = check_prim(g, p, ms[i], mat, &tris);
            ck_assert_uint_gt(got, 0);
            faces += got;
        }
        ck_assert_uint_eq(faces, ms[i]->nfaces); /* so no material had two primitives */
        k++;
    }
    ck_assert_int_eq(cJSON_GetArraySize(nodes), k);
    ck_assert_int_eq(cJSON_GetArraySize(meshes), k);
    ck_assert_int_eq(num(at(g->doc, "buffers", 0), "byteLength", -1), (long)g->nbin);
}

static void write_glb(const char *path, nn_mesh **ms, int n)
{
    nn_error err = {{0}};
    nn_glb_writer *w = nn_glb_open(path, &err);
    ck_assert_msg(w != NULL, "%s", err.msg);
    for (int i = 0; i < n; i++) ck_assert_msg(nn_glb_write_mesh(w, ms[i], &err) == 0, "%s", err.msg);
    ck_assert_msg(nn_glb_commit(w, &err) == 0, "%s", err.msg);
}

/* Corners and triangles of the OBJ's f lines (fans, as every reader makes). */
static void obj_counts(const char *path, size_t *tris, size_t *corners)
{
    char *text = slurp(path, NULL);
    ck_assert_ptr_nonnull(text);
    *tris = *corners = 0;
    for (char *line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
        if (strncmp(line, "f ", 2)) continue;
        size_t n = 0;
        for (char *s = line + 1; *s; s++)
            if (*s == ' ') n++;
        *tris += n - 2;
        *corners += n;
    }
    free(text);
}

static void glb_counts(const glb *g, size_t *tris, size_t *verts)
{
    *tris = *verts = 0;
    const cJSON *m, *p;
    cJSON_ArrayForEach(m, cJSON_GetObjectItemCaseSensitive(g->doc, "meshes"))
    {
        cJSON_ArrayForEach(p, get(m, "primitives"))
        {
            *verts += (size_t)num(at(g->doc, "accessors", num(get(p, "attributes"), "POSITION", -1)), "count", 0);
            *tris += (size_t)num(at(g->doc, "accessors", num(p, "indices", -1)), "count", 0) / 3;
        }
    }
}

/* ---- tests ----------------------------------------------------------------- */

START_TEST(writes_and_parses_back)
{
    nn_mesh *ms[3] = {sample_a(), nn_mesh_new("empty"), sample_b()};
    write_glb(in_tmp("ship.glb"), ms, 3);
    glb g;
    glb_load(in_tmp("ship.glb"), &g);
    ck_assert_str_eq(get(get(g.doc, "asset"), "version")->valuestring, "2.0");
    check_glb_against(&g, ms, 3);
    ck_assert_int_eq(cJSON_GetArraySize(get(at(g.doc, "meshes", 0), "primitives")), 3);
    ck_assert_int_eq(cJSON_GetArraySize(get(at(g.doc, "meshes", 1), "primitives")), 2);
    /* A material per name, first-seen order, the chunk's colour made linear. */
    const char *order[] = {"plate", "cuboid", "cylinder", "wedge"};
    ck_assert_int_eq(cJSON_GetArraySize(get(g.doc, "materials")), 4);
    for (int i = 0; i < 4; i++) {
        const cJSON *mat = at(g.doc, "materials", i), *pbr = get(mat, "pbrMetallicRoughness");
        ck_assert_str_eq(get(mat, "name")->valuestring, order[i]);
        float rgb[3];
        nn_material_color(order[i], rgb);
        const cJSON *c = get(pbr, "baseColorFactor");
        ck_assert_int_eq(cJSON_GetArraySize(c), 4);
        for (int k = 0; k < 3; k++)
            ck_assert_double_eq_tol(cJSON_GetArrayItem(c, k)->valuedouble, srgb_to_linear(rgb[k]), 1e-5);
        ck_assert_double_eq(cJSON_GetArrayItem(c, 3)->valuedouble, 1);
        ck_assert_double_eq(get(pbr, "metallicFactor")->valuedouble, 0);
        ck_assert_double_eq_tol(get(pbr, "roughnessFactor")->valuedouble, 0.8, 1e-9);
    }
    glb_free(&g);
    ck_assert_int_eq(count_hidden(), 0); /* no temporary, no spool left */
    for (int i = 0; i < 3; i++) nn_mesh_free(ms[i]);
}
END_TEST

/* Over many seeds: random chunks, half of them mirrored, in glb and OBJ. The
 * glb's triangles are the OBJ's, its vertices the OBJ's face corners. */
START_TEST(random_scenes_match_obj)
{
    nn_mesh *ms[6];
    size_t tris = 0, corners = 0;
    for (int i = 0; i < 6; i++) {
        ms[i] = sample_random((uint64_t)_i + 1, i);
        sample_counts(ms[i], &tris, &corners);
    }
    write_glb(in_tmp("r.glb"), ms, 6);
    nn_obj_writer *w = nn_obj_open(in_tmp("r.obj"), 4, NULL);
    for (int i = 0; i < 6; i++) ck_assert_int_eq(nn_obj_write_mesh(w, ms[i], NULL), 0);
    ck_assert_int_eq(nn_obj_commit(w, NULL), 0);
    glb g;
    glb_load(in_tmp("r.glb"), &g);
    check_glb_against(&g, ms, 6);
    size_t gt, gv, ot, oc;
    glb_counts(&g, &gt, &gv);
    obj_counts(in_tmp("r.obj"), &ot, &oc);
    ck_assert_uint_eq(gt, ot);
    ck_assert_uint_eq(gv, oc);
    ck_assert_uint_eq(gt, tris);
    ck_assert_uint_eq(gv, corners);
    glb_free(&g);
    for (int i = 0; i < 6; i++) nn_mesh_free(ms[i]);
}
END_TEST

/* Files a and b of the scratch folder hold the same bytes. */
static void check_same_bytes(const char *na, const char *nb)
{
    size_t la = 0, lb = 0;
    char *a = slurp(in_tmp(na), &la);
    char *b = slurp(in_tmp(nb), &lb);
    ck_assert_uint_eq(la, lb);
    ck_assert_int_eq(memcmp(a, b, la), 0);
    free(a);
    free(b);
}

START_TEST(same_meshes_same_bytes)
{
    nn_mesh *ms[2] = {sample_a(), sample_b()};
    write_glb(in_tmp("a.glb"), ms, 2);
    write_glb(in_tmp("b.glb"), ms, 2);
    check_same_bytes("a.glb", "b.glb");
    nn_mesh_free(ms[0]);
    nn_mesh_free(ms[1]);
}
END_TEST

/* No faces at all: still a glTF, with a scene and nothing in it. */
START_TEST(empty_output)
{
    nn_mesh *e = nn_mesh_new("empty");
    write_glb(in_tmp("e.glb"), &e, 1);
    glb g;
    glb_load(in_tmp("e.glb"), &g);
    ck_assert_ptr_null(g.bin);
    ck_assert_ptr_null(cJSON_GetObjectItemCaseSensitive(g.doc, "meshes"));
    ck_assert_ptr_null(cJSON_GetObjectItemCaseSensitive(g.doc, "buffers"));
    ck_assert_int_eq(cJSON_GetArraySize(get(g.doc, "scenes")), 1);
    glb_free(&g);
    nn_tris t;
    nn_error err = {{0}};
    ck_assert_int_eq(nn_glb_read(in_tmp("e.glb"), &t, &err), -1);
    ck_assert_ptr_nonnull(strstr(err.msg, "e.glb"));
    nn_mesh_free(e);
}
END_TEST

START_TEST(commit_replaces_abort_keeps)
{
    nn_mesh *m = sample_a();
    spit(in_tmp("ship.glb"), "old");
    nn_glb_writer *w = nn_glb_open(in_tmp("ship.glb"), NULL);
    ck_assert_int_eq(nn_glb_write_mesh(w, m, NULL), 0);
    nn_glb_abort(w);
    assert_file(in_tmp("ship.glb"), "old");
    ck_assert_int_eq(count_hidden(), 0);
    write_glb(in_tmp("ship.glb"), &m, 1);
    glb g;
    glb_load(in_tmp("ship.glb"), &g);
    glb_free(&g);
    ck_assert_int_eq(count_hidden(), 0);
    nn_mesh_free(m);
}
END_TEST

START_TEST(open_and_commit_failures)
{
    nn_error err = {{0}};
    ck_assert_ptr_null(nn_glb_open(in_tmp("no/such/dir.glb"), &err));
    ck_assert_ptr_nonnull(strstr(err.msg, "dir.glb"));
    ck_assert_ptr_null(nn_glb_open("", &err));
    /* A directory appears where the target goes: the rename fails, nothing
     * is left; one there from the start is refused at once. */
    nn_mesh *m = sample_a();
    nn_glb_writer *w = nn_glb_open(in_tmp("d.glb"), &err);
    ck_assert_ptr_nonnull(w);
    ck_assert_int_eq(mkdir(in_tmp("d.glb"), 0755), 0);
    ck_assert_ptr_null(nn_glb_open(in_tmp("d.glb"), &err));
    ck_assert_ptr_nonnull(strstr(err.msg, "d.glb: is a directory"));
    ck_assert_int_eq(nn_glb_write_mesh(w, m, &err), 0);
    ck_assert_int_eq(nn_glb_commit(w, &err), -1);
    ck_assert_ptr_nonnull(strstr(err.msg, "d.glb"));
    struct stat st;
    ck_assert_int_eq(stat(in_tmp("d.glb"), &st), 0);
    ck_assert(S_ISDIR(st.st_mode));
    ck_assert_int_eq(count_hidden(), 0);
    nn_mesh_free(m);
}
END_TEST

/* The preview's reader: the same triangles, at the same places. */
START_TEST(reads_back_triangles)
{
    nn_mesh *ms[3] = {sample_a(), sample_b(), sample_random(9, 1)};
    write_glb(in_tmp("t.glb"), ms, 3);
    nn_tris t;
    nn_error err = {{0}};
    ck_assert_msg(nn_glb_read(in_tmp("t.glb"), &t, &err) == 0, "%s", err.msg);
    size_t tris = 0, corners = 0;
    for (int i = 0; i < 3; i++) sample_counts(ms[i], &tris, &corners);
    ck_assert_uint_eq(t.ntris, tris);
    ck_assert_uint_eq(t.nverts, corners);
    const char *names[64];
    int nnames = 0;
    for (int i = 0; i < 3; i++)
        for (size_t f = 0; f < ms[i]->nfaces; f++) {
            const char *name = ms[i]->materials[ms[i]->faces[f].material];
            int seen = 0;
            for (int j = 0; j < nnames; j++) seen |= !strcmp(names[j], name);
            if (!seen) names[nnames++] = name;
        }
    ck_assert_int_eq(t.nmaterials, nnames);
    for (size_t i = 0; i < 3 * t.ntris; i++) ck_assert_uint_lt(t.tri[i], t.nverts);
    for (size_t i = 0; i < t.ntris; i++) ck_assert_int_lt(t.mat[i], t.nmaterials);
    /* The first triangle is the first face of chunk A's first material. */
    const nn_mesh *a = ms[0];
    for (int k = 0; k < 3; k++)
        for (int c = 0; c < 3; c++)
            ck_assert_float_eq(t.pos[3 * t.tri[k] + (size_t)c], a->pos[3 * a->index[a->faces[0].first + k] + (size_t)c]);
    float rgb[3];
    nn_material_color("plate", rgb);
    for (int c = 0; c < 3; c++) ck_assert_float_eq_tol(t.rgb[t.mat[0]][c], rgb[c], 1e-4f);
    nn_tris_free(&t);
    for (int i = 0; i < 3; i++) nn_mesh_free(ms[i]);
}
END_TEST

/* Cut short anywhere, or not a glb: an error naming the file, no crash. */
START_TEST(reader_refuses_broken_files)
{
    nn_mesh *m = sample_a();
    write_glb(in_tmp("t.glb"), &m, 1);
    size_t len = 0;
    char *full = slurp(in_tmp("t.glb"), &len);
    for (size_t cut = 0; cut < len; cut += 1 + cut / 3) {
        FILE *f = fopen(in_tmp("cut.glb"), "wb");
        ck_assert_uint_eq(fwrite(full, 1, cut, f), cut);
        fclose(f);
        nn_tris t;
        nn_error err = {{0}};
        if (nn_glb_read(in_tmp("cut.glb"), &t, &err) != -1) ck_abort_msg("a glb cut at %zu read", cut);
        if (!strstr(err.msg, "cut.glb")) ck_abort_msg("cut at %zu: '%s'", cut, err.msg);
    }
    spit(in_tmp("x.glb"), "solid cube\nendsolid\n");
    nn_tris t;
    nn_error err = {{0}};
    ck_assert_int_eq(nn_glb_read(in_tmp("x.glb"), &t, &err), -1);
    ck_assert_ptr_nonnull(strstr(err.msg, "not a glTF"));
    ck_assert_int_eq(nn_glb_read(in_tmp("none.glb"), &t, &err), -1);
    free(full);
    nn_mesh_free(m);
}
END_TEST


/* ---- instances ------------------------------------------------------------- */

static void write_glb_instanced(const char *path, nn_mesh **ms, int n)
{
    nn_error err = {{0}};
    nn_glb_writer *w = nn_glb_open(path, &err);
    ck_assert_msg(w != NULL, "%s", err.msg);
    nn_glb_set_instancing(w, 1);
    for (int i = 0; i < n; i++) ck_assert_msg(nn_glb_write_mesh(w, ms[i], &err) == 0, "%s", err.msg);
    ck_assert_msg(nn_glb_commit(w, &err) == 0, "%s", err.msg);
}

typedef struct tri_key {
    float c[3], v[9], rgb[3];
    int used;
} tri_key;

static int by_centre_x(const void *a, const void *b)
{
    float x = ((const tri_key *)a)->c[0], y = ((const tri_key *)b)->c[0];
    return x < y ? -1 : x > y;
}

static tri_key *tri_keys(const nn_tris *t)
{
    tri_key *k = calloc(t->ntris ? t->ntris : 1, sizeof *k);
    ck_assert_ptr_nonnull(k);
    for (size_t i = 0; i < t->ntris; i++) {
        for (int j = 0; j < 3; j++)
            for (int c = 0; c < 3; c++) {
                k[i].v[3 * j + c] = t->pos[3 * (size_t)t->tri[3 * i + j] + (size_t)c];
                k[i].c[c] += k[i].v[3 * j + c] / 3;
            }
        memcpy(k[i].rgb, t->rgb[t->mat[i]], sizeof k[i].rgb);
    }
    return k;
}

/* The same triangle: corners equal within tol in the same cyclic order (so
 * the same winding), and the same colour. */
static int same_tri(const tri_key *a, const tri_key *b, double tol)
{
    for (int c = 0; c < 3; c++)
        if (fabs(a->rgb[c] - b->rgb[c]) > 1e-6) return 0;
    for (int rot = 0; rot < 3; rot++) {
        int ok = 1;
        for (int j = 0; j < 3 && ok; j++)
            for (int c = 0; c < 3; c++) ok &= fabs(a->v[3 * j + c] - b->v[3 * ((j + rot) % 3) + c]) <= tol;
        if (ok) return 1;
    }
    return 0;
}

/* a and b hold the same triangles, one for one, whatever their order. */
static void check_same_triangles(const nn_tris *a, const nn_tris *b, double tol)
{
    ck_assert_uint_eq(a->ntris, b->ntris);
    tri_key *ka = tri_keys(a), *kb = tri_keys(b);
    qsort(kb, b->ntris, sizeof *kb, by_centre_x);
    for (size_t i = 0; i < a->ntris; i++) {
        size_t lo = 0, hi = b->ntris;
        while (lo < hi) {
            size_t mid = (lo + hi) / 2;
            if (kb[mid].c[0] < ka[i].c[0] - tol) lo = mid + 1;
            else hi = mid;
        }
        int found = 0;
        for (size_t j = lo; j < b->ntris && kb[j].c[0] <= ka[i].c[0] + tol && !found; j++)
            if (!kb[j].used && same_tri(&ka[i], &kb[j], tol)) kb[j].used = found = 1;
        ck_assert_msg(found, "triangle %zu (centre %g %g %g) has no twin", i, ka[i].c[0], ka[i].c[1], ka[i].c[2]);
    }
    free(ka);
    free(kb);
}

/* Instances in the file: the sum of the instanced nodes' counts. */
static size_t count_instances(const glb *g)
{
    size_t n = 0;
    const cJSON *node;
    cJSON_ArrayForEach(node, get(g->doc, "nodes"))
    {
        const cJSON *ext = cJSON_GetObjectItemCaseSensitive(node, "extensions");
        if (!ext) continue;
        const cJSON *attrs = get(get(ext, "EXT_mesh_gpu_instancing"), "attributes");
        view t = accessor(g, num(attrs, "TRANSLATION", -1), "VEC3", 5126, 12);
        view r = accessor(g, num(attrs, "ROTATION", -1), "VEC4", 5126, 16);
        view s = accessor(g, num(attrs, "SCALE", -1), "VEC3", 5126, 12);
        ck_assert_uint_eq(r.count, t.count);
        ck_assert_uint_eq(s.count, t.count);
        for (size_t i = 0; i < r.count; i++) {
            double len = 0;
            for (int k = 0; k < 4; k++) len += pow(f32(r.p + i * r.stride + 4 * (size_t)k), 2);
            ck_assert_double_eq_tol(len, 1, 1e-5);
        }
        n += t.count;
    }
    return n;
}

static int requires_instancing(const glb *g)
{
    const cJSON *req = cJSON_GetObjectItemCaseSensitive(g->doc, "extensionsRequired"), *e;
    cJSON_ArrayForEach(e, req) if (cJSON_IsString(e) && !strcmp(e->valuestring, "EXT_mesh_gpu_instancing")) return 1;
    return 0;
}

/* Written as instances, read back expanded: the very triangles of the plain
 * file, every solid an instance, mirrored chunks included. */
START_TEST(instances_match_plain)
{
    nn_mesh *ms[6] = {sample_a(), sample_b()};
    for (int k = 2; k < 6; k++) ms[k] = sample_random((uint64_t)_i, k);
    write_glb(in_tmp("p.glb"), ms, 6);
    write_glb_instanced(in_tmp("i.glb"), ms, 6);
    nn_tris p, q;
    nn_error err = {{0}};
    ck_assert_msg(nn_glb_read(in_tmp("p.glb"), &p, &err) == 0, "%s", err.msg);
    ck_assert_msg(nn_glb_read(in_tmp("i.glb"), &q, &err) == 0, "%s", err.msg);
    check_same_triangles(&q, &p, 1e-4);
    glb g;
    glb_load(in_tmp("i.glb"), &g);
    size_t solids = 0;
    for (int k = 0; k < 6; k++) solids += ms[k]->nsolids;
    ck_assert_uint_eq(count_instances(&g), solids);
    ck_assert(requires_instancing(&g));
    glb_free(&g);
    nn_tris_free(&p);
    nn_tris_free(&q);
    for (int k = 0; k < 6; k++) nn_mesh_free(ms[k]);
}
END_TEST

/* A placed read's shapes and placements, expanded here, give the plain file's
 * triangles: one placement per solid, no solid's triangle among the plain ones. */
static void expand_places(nn_tris *t)
{
    size_t nv = t->nverts, nt = t->ntris;
    for (size_t i = 0; i < t->nplaces; i++)
        nv += t->shapes[t->places[i].shape].nverts, nt += t->shapes[t->places[i].shape].ntris;
    t->pos = realloc(t->pos, 12 * nv + 12);
    t->tri = realloc(t->tri, 12 * nt + 12);
    t->mat = realloc(t->mat, 2 * nt + 2);
    ck_assert(t->pos && t->tri && t->mat);
    for (size_t i = 0; i < t->nplaces; i++) {
        const nn_tris_place *pl = &t->places[i];
        const nn_tris_shape *sh = &t->shapes[pl->shape];
        for (uint32_t v = 0; v < sh->nverts; v++) {
            const float *q = sh->pos + 3 * v;
            for (int r = 0; r < 3; r++)
                t->pos[3 * (t->nverts + v) + r] =
                    pl->xf[r] * q[0] + pl->xf[3 + r] * q[1] + pl->xf[6 + r] * q[2] + pl->xf[9 + r];
        }
        /* A mirroring placement turns the winding: re-wound, as nn_glb_read expands it. */
        const float *x = pl->xf;
        double det = x[0] * (x[4] * x[8] - x[5] * x[7]) - x[3] * (x[1] * x[8] - x[2] * x[7]) +
                     x[6] * (x[1] * x[5] - x[2] * x[4]);
        for (uint32_t k = 0; k < sh->ntris; k++) {
            for (int c = 0; c < 3; c++)
                t->tri[3 * (t->ntris + k) + c] = (uint32_t)t->nverts + sh->tri[3 * k + (det < 0 && c ? 3 - c : c)];
            t->mat[t->ntris + k] = pl->mat;
        }
        t->nverts += sh->nverts, t->ntris += sh->ntris;
    }
}

START_TEST(placed_read_is_the_plain_file)
{
    nn_mesh *ms[6] = {sample_a(), sample_b()};
    for (int k = 2; k < 6; k++) ms[k] = sample_random((uint64_t)_i, k);
    write_glb(in_tmp("p.glb"), ms, 6);
    write_glb_instanced(in_tmp("i.glb"), ms, 6);
    nn_tris p, q;
    nn_error err = {{0}};
    ck_assert_msg(nn_glb_read(in_tmp("p.glb"), &p, &err) == 0, "%s", err.msg);
    ck_assert_msg(nn_glb_read_placed(in_tmp("i.glb"), &q, &err) == 0, "%s", err.msg);
    size_t solids = 0;
    for (int k = 0; k < 6; k++) solids += ms[k]->nsolids;
    ck_assert_uint_eq(q.nplaces, solids);
    ck_assert_int_gt(q.nshapes, 0);
    ck_assert_uint_lt(q.ntris, p.ntris);
    expand_places(&q);
    check_same_triangles(&q, &p, 1e-4);
    nn_tris_free(&p);
    nn_tris_free(&q);
    /* Cut anywhere, the placed reader refuses the file, naming it. */
    size_t len = 0;
    char *full = slurp(in_tmp("i.glb"), &len);
    for (size_t cut = 0; cut < len; cut += 1 + cut / 3) {
        FILE *f = fopen(in_tmp("cut.glb"), "wb");
        ck_assert_uint_eq(fwrite(full, 1, cut, f), cut);
        fclose(f);
        if (nn_glb_read_placed(in_tmp("cut.glb"), &q, &err) != -1) ck_abort_msg("a glb cut at %zu read", cut);
        if (!strstr(err.msg, "cut.glb")) ck_abort_msg("cut at %zu: '%s'", cut, err.msg);
    }
    free(full);
    for (int k = 0; k < 6; k++) nn_mesh_free(ms[k]);
}
END_TEST

START_TEST(instanced_same_bytes)
{
    nn_mesh *ms[3] = {sample_a(), sample_b(), sample_random(5, 3)};
    write_glb_instanced(in_tmp("a.glb"), ms, 3);
    write_glb_instanced(in_tmp("b.glb"), ms, 3);
    check_same_bytes("a.glb", "b.glb");
    for (int k = 0; k < 3; k++) nn_mesh_free(ms[k]);
}
END_TEST

/* A chunk whose axes are no rotation keeps its solids as faces, and a file
 * with no instance at all does not require the extension. */
START_TEST(skewed_and_plain_chunks_stay_faces)
{
    nn_mesh *m = nn_mesh_new("skew");
    nn_xform xf = {nn_v3(1, 2, 3), nn_v3(1, 0, 0), nn_v3(0.2, 1, 0), nn_v3(0, 0, 1), 0};
    nn_mesh_set_xform(m, xf);
    int mat = nn_mesh_material(m, "cuboid");
    nn_rect r = {0, 0, 1, 2};
    ck_assert_int_eq(nn_mesh_cuboid(m, r, 0, 1, mat, NULL), 0);
    ck_assert_int_eq(nn_mesh_plate(m, r, 0.1, 0.1, mat, NULL), 0);
    write_glb(in_tmp("p.glb"), &m, 1);
    write_glb_instanced(in_tmp("i.glb"), &m, 1);
    nn_tris p, q;
    nn_error err = {{0}};
    ck_assert_msg(nn_glb_read(in_tmp("p.glb"), &p, &err) == 0, "%s", err.msg);
    ck_assert_msg(nn_glb_read(in_tmp("i.glb"), &q, &err) == 0, "%s", err.msg);
    check_same_triangles(&q, &p, 1e-5);
    glb g;
    glb_load(in_tmp("i.glb"), &g);
    ck_assert_uint_eq(count_instances(&g), 0);
    ck_assert(!requires_instancing(&g));
    ck_assert_ptr_null(cJSON_GetObjectItemCaseSensitive(g.doc, "extensionsUsed"));
    glb_free(&g);
    nn_tris_free(&p);
    nn_tris_free(&q);
    nn_mesh_free(m);
}
END_TEST

/* Only solids: the chunk's node has no mesh of its own, only children. */
START_TEST(all_solids_chunk)
{
    nn_node nd = sample_node(nn_v3(0, 0, 0));
    nn_mesh *m = nn_mesh_new("solids");
    nn_mesh_set_xform(m, nn_xform_node(&nd, 2));
    int mat = nn_mesh_material(m, "cone");
    for (int k = 0; k < 5; k++) {
        nn_rect r = {k, 0, k + 0.5, 1};
        ck_assert_int_eq(nn_mesh_cone(m, r, 0, 1 + k, 6, mat, NULL), 0);
    }
    write_glb_instanced(in_tmp("i.glb"), &m, 1);
    glb g;
    glb_load(in_tmp("i.glb"), &g);
    const cJSON *chunk = at(g.doc, "nodes", 0);
    ck_assert_ptr_null(cJSON_GetObjectItemCaseSensitive(chunk, "mesh"));
    ck_assert_int_eq(cJSON_GetArraySize(get(chunk, "children")), 1);
    ck_assert_uint_eq(count_instances(&g), 5);
    ck_assert_int_eq(cJSON_GetArraySize(get(get(g.doc, "scenes")->child, "nodes")), 1);
    glb_free(&g);
    nn_mesh_free(m);
}
END_TEST

/* A glb of `json` (padded here) and `bin`, written to the scratch folder. */
static void put_glb(const char *name, const char *json, const void *bin, uint32_t nbin)
{
    uint32_t jlen = (uint32_t)strlen(json), jpad = (jlen + 3) / 4 * 4;
    uint32_t head[5] = {0x46546C67u, 2, 12 + 8 + jpad + 8 + nbin, jpad, 0x4E4F534Au};
    uint32_t bhead[2] = {nbin, 0x004E4942u};
    FILE *f = fopen(in_tmp(name), "wb");
    ck_assert_ptr_nonnull(f);
    fwrite(head, 4, 5, f);
    fwrite(json, 1, jlen, f);
    for (uint32_t k = jlen; k < jpad; k++) fputc(' ', f);
    fwrite(bhead, 4, 2, f);
    fwrite(bin, 1, nbin, f);
    fclose(f);
}

/* One triangle's mesh, with `ntris` indices all naming it, placed at
 * `ninst` instances whose first translation is `x`. */
static void put_instanced(const char *name, uint32_t ntris, uint32_t ninst, float x)
{
    size_t nidx = 3 * (size_t)ntris, bytes = 36 + 4 * nidx + 40 * (size_t)ninst;
    unsigned char *bin = calloc(1, bytes);
    ck_assert_ptr_nonnull(bin);
    float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    memcpy(bin, tri, sizeof tri);
    uint32_t idx[3] = {0, 1, 2};
    for (size_t i = 0; i < ntris; i++) memcpy(bin + 36 + 12 * i, idx, 12);
    size_t toff = 36 + 4 * nidx, roff = toff + 12 * (size_t)ninst, soff = roff + 16 * (size_t)ninst;
    for (size_t i = 0; i < ninst; i++) {
        float r[4] = {0, 0, 0, 1}, sc[3] = {1, 1, 1};
        memcpy(bin + roff + 16 * i, r, 16);
        memcpy(bin + soff + 12 * i, sc, 12);
    }
    memcpy(bin + toff, &x, 4);
    char json[2048];
    snprintf(json, sizeof json,
             "{\"asset\":{\"version\":\"2.0\"},\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0,\"extensions\":"
             "{\"EXT_mesh_gpu_instancing\":{\"attributes\":{\"TRANSLATION\":2,\"ROTATION\":3,\"SCALE\":4}}}}],"
             "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1,\"material\":0}]}],"
             "\"materials\":[{}],\"accessors\":["
             "{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"},"
             "{\"bufferView\":1,\"componentType\":5125,\"count\":%zu,\"type\":\"SCALAR\"},"
             "{\"bufferView\":2,\"componentType\":5126,\"count\":%u,\"type\":\"VEC3\"},"
             "{\"bufferView\":3,\"componentType\":5126,\"count\":%u,\"type\":\"VEC4\"},"
             "{\"bufferView\":4,\"componentType\":5126,\"count\":%u,\"type\":\"VEC3\"}],\"bufferViews\":["
             "{\"buffer\":0,\"byteOffset\":0,\"byteLength\":36},{\"buffer\":0,\"byteOffset\":36,\"byteLength\":%zu},"
             "{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu},{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu},"
             "{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu}],\"buffers\":[{\"byteLength\":%zu}]}",
             nidx, ninst, ninst, ninst, 4 * nidx, toff, 12 * (size_t)ninst, roff, 16 * (size_t)ninst, soff,
             12 * (size_t)ninst, bytes);
    put_glb(name, json, bin, (uint32_t)bytes);
    free(bin);
}

/* A small file that would expand to gigabytes is refused before the memory
 * is spent (and read as placements, it is small); a placement beyond float
 * range is named; a modest one reads. */
START_TEST(reader_bounds_instances)
{
    nn_tris t;
    nn_error err = {{0}};
    put_instanced("ok.glb", 4, 5, 2.5f);
    ck_assert_msg(nn_glb_read(in_tmp("ok.glb"), &t, &err) == 0, "%s", err.msg);
    ck_assert_uint_eq(t.ntris, 20);
    ck_assert_float_eq(t.pos[0], 2.5f);
    nn_tris_free(&t);
    put_instanced("amp.glb", 30000, 6000, 0); /* 0.6 MB: 180 million triangles */
    ck_assert_int_eq(nn_glb_read(in_tmp("amp.glb"), &t, &err), -1);
    ck_assert_msg(strstr(err.msg, "amp.glb: its instances expand to more than") != NULL, "%s", err.msg);
    /* Kept as placements, the same file is one shape placed 6000 times. */
    ck_assert_msg(nn_glb_read_placed(in_tmp("amp.glb"), &t, &err) == 0, "%s", err.msg);
    ck_assert_int_eq(t.nshapes, 1);
    ck_assert_uint_eq(t.nplaces, 6000);
    nn_tris_free(&t);
    put_instanced("far.glb", 1, 2, INFINITY);
    ck_assert_int_eq(nn_glb_read(in_tmp("far.glb"), &t, &err), -1);
    ck_assert_msg(strstr(err.msg, "far.glb:") != NULL, "%s", err.msg);
    ck_assert_int_eq(nn_glb_read_placed(in_tmp("far.glb"), &t, &err), -1);
    ck_assert_msg(strstr(err.msg, "far.glb:") != NULL, "%s", err.msg);
}
END_TEST

static Suite *glb_suite(void)
{
    Suite *s = suite_create("glb");
    TCase *tc = tcase_create("writer");
    tcase_add_checked_fixture(tc, make_tmpdir, remove_tmpdir);
    tcase_add_test(tc, writes_and_parses_back);
    tcase_add_loop_test(tc, random_scenes_match_obj, 0, 12);
    tcase_add_test(tc, same_meshes_same_bytes);
    tcase_add_test(tc, empty_output);
    tcase_add_test(tc, commit_replaces_abort_keeps);
    tcase_add_test(tc, open_and_commit_failures);
    tcase_add_test(tc, reads_back_triangles);
    tcase_add_test(tc, reader_refuses_broken_files);
    tcase_add_loop_test(tc, instances_match_plain, 0, 12);
    tcase_add_loop_test(tc, placed_read_is_the_plain_file, 0, 4);
    tcase_add_test(tc, instanced_same_bytes);
    tcase_add_test(tc, skewed_and_plain_chunks_stay_faces);
    tcase_add_test(tc, all_solids_chunk);
    tcase_add_test(tc, reader_bounds_instances);
    tcase_set_timeout(tc, 60);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(glb_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
