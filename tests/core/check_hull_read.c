/* nn_hull_read: the OBJ, ply and glb readers take what artists' tools write
 * (polygons, negative and v/vt/vn indices, any ply property layout in either
 * byte order, glb node graphs with transforms) into the same mesh, and refuse
 * every bad file with one line naming it, before allocating what a header
 * merely claims. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hull_meshes.h"
#include "nn_hull_read.h"
#include "require.h"
#include "scratch.h"

static int read_text_obj(const char *text, nn_hull_mesh *m, nn_error *err)
{
    memset(m, 0, sizeof *m);
    m->path = "t.obj";
    return nn_hull_read_obj(text, strlen(text), m, err);
}

static void refused(int rc, const nn_error *err, const char *path, const char *part)
{
    ck_assert_int_eq(rc, -1);
    ck_assert_msg(!strncmp(err->msg, path, strlen(path)) && err->msg[strlen(path)] == ':', "message names the file: %s", err->msg);
    ck_assert_msg(!strchr(err->msg, '\n'), "one line: %s", err->msg);
    if (part) ck_assert_msg(strstr(err->msg, part), "'%s' in: %s", part, err->msg);
}

START_TEST(obj_polygons_and_index_forms)
{
    /* A concave hexagon (an L) as one face with negative indices, and a quad
     * in v/vt/vn form, among keywords that carry no geometry. */
    const char *text = "mtllib x.mtl\no hull\ng side\nusemtl steel\ns 1\n"
                       "v 0 0 0\nv 4 0 0\nv 4 1 0\nv 1 1 0\nv 1 3 0\nv 0 3 0\n"
                       "vt 0 0\nvn 0 0 1\n"
                       "f -6 -5 -4 -3 -2 -1\n"
                       "v 0 0 5\nv 2 0 5\nv 2 2 5\nv 0 2 5\n"
                       "f 7/1/1 8/1/1 9//1 10/1\n"
                       "l 1 2\n";
    nn_hull_mesh m;
    nn_error err = {{0}};
    ck_assert_int_eq(read_text_obj(text, &m, &err), 0);
    ck_assert_int_eq(m.nverts, 10);
    ck_assert_int_eq(m.ntris, 4 + 2);
    /* Ear clipping keeps the concave face's area (a fan from corner 0 would not). */
    ck_assert_double_eq_tol(hm_area(&m), 4 + 2 + 4, 1e-12);
    nn_hull_mesh_free(&m);
}
END_TEST

START_TEST(obj_ear_clipping_keeps_area_of_stars)
{
    /* Star polygons with k points, turned at random: area by the shoelace. */
    hm_rng = 7;
    for (int k = 3; k <= 40; k++) {
        char *text = malloc(64 * (size_t)(2 * k) + 64 * (size_t)k + 64);
        size_t at = 0;
        double area = 0, px = 0, py = 0, a0 = hm_unit() * 6.28;
        for (int i = 0; i < 2 * k; i++) {
            double r = i % 2 ? 1 + hm_unit() : 4 + hm_unit(), a = a0 + M_PI * i / k;
            double x = r * cos(a), y = r * sin(a);
            at += (size_t)sprintf(text + at, "v %.17g %.17g 0\n", x, y);
            if (i) area += px * y - x * py;
            if (!i) a0 += 0;
            px = x, py = y;
        }
        double x0, y0;
        sscanf(text, "v %lf %lf", &x0, &y0);
        area = 0.5 * (area + px * y0 - x0 * py);
        at += (size_t)sprintf(text + at, "f");
        for (int i = 0; i < 2 * k; i++) at += (size_t)sprintf(text + at, " %d", i + 1);
        sprintf(text + at, "\n");
        nn_hull_mesh m;
        nn_error err = {{0}};
        REQUIRE(read_text_obj(text, &m, &err) == 0);
        REQUIRE_EQ(m.ntris, 2 * k - 2);
        REQUIRE_MSG(fabs(hm_area(&m) - area) < 1e-9 * area, "k %d: area %g, polygon %g", k, hm_area(&m), area);
        nn_hull_mesh_free(&m);
        free(text);
    }
}
END_TEST

START_TEST(obj_bad_files_are_refused)
{
    static const struct { const char *text, *part; } bad[] = {
        {"", "no faces"},
        {"# nothing\nv 1 2 3\n", "no faces"},
        {"v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n", "finite"},
        {"v 0 0 0\nv 1 0 0\nv inf 1 0\nf 1 2 3\n", "finite"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "out of range"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", "line 4"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", "line 4"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "at least 3"},
        {"v 0 0\n", "line 1"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3x\n", "line 4"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999\n", "line 4"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        nn_hull_mesh m;
        nn_error err = {{0}};
        refused(read_text_obj(bad[i].text, &m, &err), &err, "t.obj", bad[i].part);
        nn_hull_mesh_free(&m);
    }
    /* Not text at all. */
    char bin[64] = {'v', ' ', 0, 1, 2};
    nn_hull_mesh m = {.path = "t.obj"};
    nn_error err = {{0}};
    refused(nn_hull_read_obj(bin, sizeof bin, &m, &err), &err, "t.obj", "NUL");
    nn_hull_mesh_free(&m);
}
END_TEST

static void same_mesh(const nn_hull_mesh *a, const nn_hull_mesh *b, double tol)
{
    REQUIRE_EQ(a->nverts, b->nverts);
    REQUIRE_EQ(a->ntris, b->ntris);
    for (int i = 0; i < 3 * a->nverts; i++) REQUIRE(fabs(a->pos[i] - b->pos[i]) <= tol);
    for (int i = 0; i < 3 * a->ntris; i++) REQUIRE_EQ(a->tri[i], b->tri[i]);
}

START_TEST(ply_every_format_reads_the_same)
{
    make_tmpdir();
    nn_hull_mesh src = {0};
    double lo[3] = {-1.5, 2, 0.25}, hi[3] = {3, 4.75, 9};
    hm_box(&src, lo, hi, 3);
    hm_cylinder(&src, 2.5, 7, 11);
    for (int fmt = 0; fmt < 3; fmt++) {
        hm_write_ply(&src, in_tmp("h.ply"), fmt);
        nn_hull_mesh m = {0};
        nn_error err = {{0}};
        ck_assert_msg(nn_hull_read(in_tmp("h.ply"), &m, &err) == 0, "format %d: %s", fmt, err.msg);
        same_mesh(&src, &m, 1e-12);
        nn_hull_mesh_free(&m);
    }
    nn_hull_mesh_free(&src);
    remove_tmpdir();
}
END_TEST

static int read_ply_text(const char *text, size_t len, nn_hull_mesh *m, nn_error *err)
{
    memset(m, 0, sizeof *m);
    m->path = "t.ply";
    return nn_hull_read_ply((const unsigned char *)text, len ? len : strlen(text), m, err);
}

START_TEST(ply_claims_are_checked_before_allocating)
{
    static const struct { const char *text, *part; } bad[] = {
        {"ply\nformat binary_little_endian 1.0\nelement face 100000000\nproperty list uchar int vertex_indices\n"
         "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n",
         "'face': 100000000 rows"},
        {"ply\nformat binary_little_endian 1.0\nelement face 1000000\nproperty list uchar int vertex_indices\n"
         "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n",
         "'face': 1000000 rows declared, more than the data holds"},
        {"ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0123456789",
         "more than the data holds"},
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0 1 0 0 0 1 0 3 0 1 5\n",
         "out of range"},
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0 1 0 0 nan 1 0 3 0 1 2\n",
         "finite"},
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0 1 0 0 0 1 0 3 0 1\n",
         "data holds"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n", "face"},
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list float int vertex_indices\nend_header\n", "list"},
        {"ply\nformat binary_middle_endian 1.0\nend_header\n", "format"},
        {"ply\nformat ascii 1.0\nelement vertex 3\n", "end_header"},
        {"PLY\n", "not a PLY"},
        {"", "not a PLY"},
        {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0 1 0 0 0 1 0 200 0 1 2\n",
         "list"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        nn_hull_mesh m;
        nn_error err = {{0}};
        refused(read_ply_text(bad[i].text, 0, &m, &err), &err, "t.ply", bad[i].part);
        /* Nothing as large as the claim was allocated. */
        REQUIRE(m.cap_tris < 1000000);
        nn_hull_mesh_free(&m);
    }
}
END_TEST

START_TEST(ply_blender_layout)
{
    /* As Blender 3.4 writes: normals, uv, colours around x y z, a uint list. */
    const char *text = "ply\r\nformat ascii 1.0\r\ncomment Created by Blender 3.4.1\r\nelement vertex 4\r\n"
                       "property float x\r\nproperty float y\r\nproperty float z\r\nproperty float nx\r\nproperty float ny\r\n"
                       "property float nz\r\nproperty float s\r\nproperty float t\r\nproperty uchar red\r\n"
                       "element face 1\r\nproperty list uchar uint vertex_indices\r\nend_header\r\n"
                       "0 0 0 0 0 1 0 0 255\r\n2 0 0 0 0 1 1 0 255\r\n2 2 0 0 0 1 1 1 255\r\n0 2 0 0 0 1 0 1 255\r\n4 0 1 2 3\r\n";
    nn_hull_mesh m;
    nn_error err = {{0}};
    ck_assert_msg(read_ply_text(text, 0, &m, &err) == 0, "%s", err.msg);
    ck_assert_int_eq(m.ntris, 2);
    ck_assert_double_eq_tol(hm_area(&m), 4, 1e-12);
    nn_hull_mesh_free(&m);
}
END_TEST

START_TEST(glb_node_graph_transforms)
{
    make_tmpdir();
    nn_hull_mesh src = {0};
    double lo[3] = {-2, -3, 0}, hi[3] = {4, 5, 6};
    hm_box(&src, lo, hi, 2);
    double vol = hm_volume(&src);
    hm_write_glb(&src, in_tmp("h.glb"), 10);
    nn_hull_mesh m = {0};
    nn_error err = {{0}};
    ck_assert_msg(nn_hull_read(in_tmp("h.glb"), &m, &err) == 0, "%s", err.msg);
    /* Both halves, each with every vertex of its own copy. */
    ck_assert_int_eq(m.ntris, src.ntris);
    ck_assert_int_eq(m.nverts, 2 * src.nverts);
    ck_assert_double_eq_tol(hm_area(&m), hm_area(&src), 1e-6);
    /* Moved by the translation, turned back by the child's rotation: the same
     * box 10 along x, still facing out. */
    for (int i = 0; i < m.ntris; i++)
        for (int k = 0; k < 3; k++) {
            const double *p = m.pos + 3 * m.tri[3 * i + k], *q = src.pos + 3 * src.tri[3 * i + k];
            REQUIRE(fabs(p[0] - q[0] - 10) < 1e-5 && fabs(p[1] - q[1]) < 1e-5 && fabs(p[2] - q[2]) < 1e-5);
        }
    ck_assert_double_eq_tol(hm_volume(&m), vol, 1e-4);
    nn_hull_mesh_free(&m);
    nn_hull_mesh_free(&src);
    remove_tmpdir();
}
END_TEST

/* A glb holding json and no BIN chunk. */
static unsigned char *glb_of(const char *json, size_t *len)
{
    size_t jl = strlen(json), pad = (4 - jl % 4) % 4, n = 20 + jl + pad;
    unsigned char *b = calloc(n, 1);
    memcpy(b, "glTF", 4);
    uint32_t w = 2;
    memcpy(b + 4, &w, 4);
    w = (uint32_t)n;
    memcpy(b + 8, &w, 4);
    w = (uint32_t)(jl + pad);
    memcpy(b + 12, &w, 4);
    memcpy(b + 16, "JSON", 4);
    memcpy(b + 20, json, jl);
    memset(b + 20 + jl, ' ', pad);
    *len = n;
    return b;
}

START_TEST(glb_bad_graphs_are_refused)
{
    /* A cycle, and a chain 10^4 deep. */
    const char *cyc = "{\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"children\":[1]},{\"children\":[0]}]}";
    size_t len;
    unsigned char *b = glb_of(cyc, &len);
    nn_hull_mesh m = {.path = "t.glb"};
    nn_error err = {{0}};
    refused(nn_hull_read_glb(b, len, &m, &err), &err, "t.glb", "cycle");
    nn_hull_mesh_free(&m);
    free(b);
    size_t cap = 40 * 10000 + 100, at = 0;
    char *deep = malloc(cap);
    at += (size_t)sprintf(deep, "{\"scenes\":[{\"nodes\":[0]}],\"nodes\":[");
    for (int i = 0; i < 10000; i++) at += (size_t)sprintf(deep + at, "%s{\"children\":[%d]}", i ? "," : "", i + 1);
    sprintf(deep + at, ",{}]}");
    b = glb_of(deep, &len);
    memset(&m, 0, sizeof m);
    m.path = "t.glb";
    refused(nn_hull_read_glb(b, len, &m, &err), &err, "t.glb", "deep");
    nn_hull_mesh_free(&m);
    free(b);
    free(deep);
    static const struct { const char *json, *part; } bad[] = {
        {"{\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}],"
         "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],"
         "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}],\"buffers\":[{\"byteLength\":36}]}",
         "past the BIN chunk"},
        {"{\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":3}]}", "mesh 3"},
        {"{\"scenes\":[{\"nodes\":[5]}],\"nodes\":[{}]}", "out of range"},
        {"{\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"matrix\":[1,2]}]}", "matrix"},
        {"{\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{}]}", "no faces"},
        {"[1,2]", "JSON"},
        {"{\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}],"
         "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],"
         "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}],\"buffers\":[{\"byteLength\":36,\"uri\":\"x.bin\"}]}",
         "BIN chunk"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        b = glb_of(bad[i].json, &len);
        memset(&m, 0, sizeof m);
        m.path = "t.glb";
        refused(nn_hull_read_glb(b, len, &m, &err), &err, "t.glb", bad[i].part);
        nn_hull_mesh_free(&m);
        free(b);
    }
    memset(&m, 0, sizeof m);
    m.path = "t.glb";
    refused(nn_hull_read_glb((const unsigned char *)"GLTF....", 8, &m, &err), &err, "t.glb", "not a glb");
}
END_TEST

START_TEST(random_bytes_never_crash)
{
    /* Mutations of good files and plain noise: 0 or -1, one line, no crash. */
    make_tmpdir();
    nn_hull_mesh src = {0};
    double lo[3] = {0, 0, 0}, hi[3] = {1, 2, 3};
    hm_box(&src, lo, hi, 1);
    hm_write_ply(&src, in_tmp("a.ply"), 1);
    hm_write_ply(&src, in_tmp("b.ply"), 0);
    hm_write_glb(&src, in_tmp("c.glb"), 0);
    hm_write_obj(&src, in_tmp("d.obj"));
    const char *names[] = {"a.ply", "b.ply", "c.glb", "d.obj"};
    hm_rng = 99;
    for (int f = 0; f < 4; f++) {
        size_t len;
        char *orig = slurp(in_tmp(names[f]), &len);
        ck_assert_ptr_nonnull(orig);
        for (int round = 0; round < 400; round++) {
            char *d = malloc(len + 1);
            memcpy(d, orig, len);
            size_t n = round % 7 == 0 ? hm_rand() % len : len;
            for (int k = 0; k < 1 + (int)(hm_rand() % 8); k++) d[hm_rand() % len] = (char)hm_rand();
            nn_hull_mesh m = {.path = names[f]};
            nn_error err = {{0}};
            int rc = f == 3 ? nn_hull_read_obj(d, n, &m, &err)
                     : f == 2 ? nn_hull_read_glb((unsigned char *)d, n, &m, &err)
                              : nn_hull_read_ply((unsigned char *)d, n, &m, &err);
            REQUIRE(rc == 0 || rc == -1);
            if (rc) REQUIRE_MSG(!strncmp(err.msg, names[f], strlen(names[f])) && !strchr(err.msg, '\n'), "%s", err.msg);
            nn_hull_mesh_free(&m);
            free(d);
        }
        free(orig);
    }
    nn_hull_mesh_free(&src);
    remove_tmpdir();
}
END_TEST

START_TEST(files_by_extension)
{
    ck_assert_int_eq(nn_hull_kind_of("a/b.OBJ"), NN_HULL_OBJ);
    ck_assert_int_eq(nn_hull_kind_of("x.glb"), NN_HULL_GLB);
    ck_assert_int_eq(nn_hull_kind_of("x.Ply"), NN_HULL_PLY);
    ck_assert_int_eq(nn_hull_kind_of("x.json"), NN_HULL_NOT_MESH);
    ck_assert_int_eq(nn_hull_kind_of("x.obj/frame"), NN_HULL_NOT_MESH);
    ck_assert_int_eq(nn_hull_kind_of("obj"), NN_HULL_NOT_MESH);
    nn_hull_mesh m = {0};
    nn_error err = {{0}};
    refused(nn_hull_read("/nonexistent/h.obj", &m, &err), &err, "/nonexistent/h.obj", NULL);
    refused(nn_hull_read("/tmp", &m, &err), &err, "/tmp", "not a mesh");
}
END_TEST

int main(void)
{
    Suite *s = suite_create("hull_read");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, obj_polygons_and_index_forms);
    tcase_add_test(tc, obj_ear_clipping_keeps_area_of_stars);
    tcase_add_test(tc, obj_bad_files_are_refused);
    tcase_add_test(tc, ply_every_format_reads_the_same);
    tcase_add_test(tc, ply_claims_are_checked_before_allocating);
    tcase_add_test(tc, ply_blender_layout);
    tcase_add_test(tc, glb_node_graph_transforms);
    tcase_add_test(tc, glb_bad_graphs_are_refused);
    tcase_add_test(tc, random_bytes_never_crash);
    tcase_add_test(tc, files_by_extension);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
