/* Check suite for nn_part: loading and normalising OBJ parts, the kitbash
 * library (manifests, bare folders, overrides) and instancing into meshes. */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700 /* mkdtemp, nftw */
#endif
#include <check.h>
#include <dirent.h>
#include <ftw.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nn_part.h"

#include "hand_node.h"

#ifndef NN_TEST_DATA
#error "NN_TEST_DATA must point to tests/data"
#endif

/* ---- a temporary folder per test ----------------------------------------- */

static char g_dir[64];

static void make_dir(void)
{
    strcpy(g_dir, "/tmp/nn_check_part_XXXXXX");
    ck_assert_ptr_nonnull(mkdtemp(g_dir));
}

static int remove_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st, (void)flag, (void)ftw;
    return remove(path);
}

static void remove_dir(void) { nftw(g_dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS); }

/* g_dir/rel, into out (1024 bytes). */
static const char *in_dir(char *out, const char *rel)
{
    snprintf(out, 1024, "%s/%s", g_dir, rel);
    return out;
}

static const char *write_file(char *path, const char *rel, const char *text)
{
    in_dir(path, rel);
    FILE *f = fopen(path, "wb");
    ck_assert_ptr_nonnull(f);
    fputs(text, f);
    ck_assert_int_eq(fclose(f), 0);
    return path;
}

static void sub_dir(const char *rel)
{
    char path[1024];
    ck_assert_int_eq(mkdir(in_dir(path, rel), 0777), 0);
}

/* ---- OBJ text ------------------------------------------------------------ */

/* A closed box over [lo, hi], Y-up, faces counter-clockwise seen from outside.
 * With `tris`, the top and one side are split into triangles. */
static void box_obj(char *out, size_t n, const double lo[3], const double hi[3], int tris)
{
    int k = 0;
    for (int i = 0; i < 8; i++) {
        double x = (i == 1 || i == 2 || i == 5 || i == 6) ? hi[0] : lo[0];
        double y = (i == 2 || i == 3 || i == 6 || i == 7) ? hi[1] : lo[1];
        double z = i >= 4 ? hi[2] : lo[2];
        k += snprintf(out + k, n - (size_t)k, "v %.17g %.17g %.17g\n", x, y, z);
    }
    snprintf(out + k, n - (size_t)k, "%s",
             tris ? "f 1 2 6 5\nf 4 8 7\nf 4 7 3\nf 5 6 7 8\nf 1 4 3 2\nf 2 3 7\nf 2 7 6\nf 1 5 8 4\n"
                  : "f 1 2 6 5\nf 4 8 7 3\nf 5 6 7 8\nf 1 4 3 2\nf 2 3 7 6\nf 1 5 8 4\n");
}

static const char *write_box(char *path, const char *rel, const double lo[3], const double hi[3], int tris)
{
    char text[2048];
    box_obj(text, sizeof text, lo, hi, tris);
    return write_file(path, rel, text);
}

static const double UNIT_LO[3] = {0, 0, 0}, UNIT_HI[3] = {1, 1, 1};

static nn_part *load_ok(const char *path)
{
    nn_error err = {{0}};
    nn_part *p = nn_part_load(path, NULL, &err);
    ck_assert_msg(p != NULL, "%s: %s", path, err.msg);
    return p;
}

/* ---- geometry helpers ---------------------------------------------------- */

static nn_vec3 part_vert(const nn_part *p, uint32_t i)
{
    return nn_v3(p->pos[3 * i], p->pos[3 * i + 1], p->pos[3 * i + 2]);
}

/* Newell's method over `count` points. */
static nn_vec3 newell(const nn_vec3 *v, int count)
{
    nn_vec3 n = nn_v3(0, 0, 0);
    for (int k = 0; k < count; k++) {
        nn_vec3 a = v[k], b = v[(k + 1) % count];
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return n;
}

static nn_vec3 mean(const nn_vec3 *v, size_t count)
{
    nn_vec3 c = nn_v3(0, 0, 0);
    for (size_t k = 0; k < count; k++) c = nn_v3_add(c, v[k]);
    return nn_v3_scale(c, 1.0 / (double)count);
}

/* Every face of the part, in its unit cube, faces away from its centroid. */
static void check_part_outward(const nn_part *p)
{
    nn_vec3 *all = malloc(p->nverts * sizeof *all);
    ck_assert_ptr_nonnull(all);
    for (size_t i = 0; i < p->nverts; i++) all[i] = part_vert(p, (uint32_t)i);
    nn_vec3 c = mean(all, p->nverts);
    size_t k = 0;
    for (size_t f = 0; f < p->nfaces; f++) {
        nn_vec3 v[4];
        for (int j = 0; j < p->counts[f]; j++) v[j] = part_vert(p, p->index[k++]);
        double d = nn_v3_dot(newell(v, p->counts[f]), nn_v3_sub(mean(v, p->counts[f]), c));
        ck_assert_msg(d > 1e-9, "part face %zu faces inward (%g)", f, d);
    }
    free(all);
}

static nn_vec3 mesh_vert(const nn_mesh *m, size_t i)
{
    const float *q = m->pos + 3 * i;
    return nn_v3(q[0], q[1], q[2]);
}

/* The faces from `first_face` on, and the vertices from `first_vert` on: one
 * instance, each face facing away from the instance's centroid in world space. */
static void check_mesh_outward(const nn_mesh *m, size_t first_vert, size_t first_face)
{
    size_t n = m->nverts - first_vert;
    nn_vec3 *all = malloc(n * sizeof *all);
    ck_assert_ptr_nonnull(all);
    for (size_t i = 0; i < n; i++) all[i] = mesh_vert(m, first_vert + i);
    nn_vec3 c = mean(all, n);
    for (size_t f = first_face; f < m->nfaces; f++) {
        const nn_face *fc = &m->faces[f];
        nn_vec3 v[4];
        for (int j = 0; j < fc->count; j++) v[j] = mesh_vert(m, m->index[fc->first + j]);
        double d = nn_v3_dot(newell(v, fc->count), nn_v3_sub(mean(v, fc->count), c));
        ck_assert_msg(d > 1e-9, "instance face %zu faces inward (%g)", f, d);
    }
    free(all);
}

/* u and v along no axis, origin off the mirror planes. */
static nn_node rotated_node(void)
{
    nn_vec3 u = nn_v3_norm(nn_v3(1, 2, 3));
    nn_vec3 v = nn_v3_norm(nn_v3_cross(nn_v3(-2, 0.5, 1), u));
    return make_node(nn_v3(3.5, -2.25, 7), u, v);
}

static nn_vec3 to_local(nn_xform xf, nn_vec3 p)
{
    nn_vec3 d = nn_v3_sub(p, xf.o);
    return nn_v3(nn_v3_dot(d, xf.u), nn_v3_dot(d, xf.v), nn_v3_dot(d, xf.n));
}

/* ---- loading one part ---------------------------------------------------- */

START_TEST(cube_counts_and_unit_box)
{
    char path[1024];
    const double lo[3] = {-1, -1, -1}, hi[3] = {1, 1, 1};
    nn_part *p = load_ok(write_box(path, "cube.obj", lo, hi, 0));
    ck_assert_uint_eq(p->nverts, 8);
    ck_assert_uint_eq(p->nfaces, 6);
    for (size_t f = 0; f < 6; f++) ck_assert_int_eq(p->counts[f], 4);
    ck_assert_str_eq(p->name, "cube");
    ck_assert_int_eq(p->ntags, 0);
    ck_assert_int_eq(p->ntops, 0);
    ck_assert_double_eq_tol(p->aspect, 1.0, 1e-12);
    ck_assert_double_eq_tol(p->footprint[0], 2.0, 1e-12);
    ck_assert_double_eq_tol(p->footprint[1], 2.0, 1e-12);
    ck_assert_double_eq_tol(p->height, 2.0, 1e-12);
    for (size_t i = 0; i < 3 * p->nverts; i++) ck_assert(p->pos[i] == 0.0f || p->pos[i] == 1.0f);
    check_part_outward(p);
    nn_part_free(p);
}
END_TEST

/* A box off the origin, wider than deep, with triangles and quads: x, -z and y
 * each land on [0, 1], and aspect is height over the larger side. */
START_TEST(offset_box_normalised)
{
    char path[1024];
    const double lo[3] = {10, 5, -3}, hi[3] = {14, 6, -1};
    nn_part *p = load_ok(write_box(path, "slab.obj", lo, hi, 1));
    ck_assert_uint_eq(p->nverts, 8);
    ck_assert_uint_eq(p->nfaces, 8);
    int tris = 0;
    for (size_t f = 0; f < p->nfaces; f++) tris += p->counts[f] == 3;
    ck_assert_int_eq(tris, 4);
    ck_assert_double_eq_tol(p->aspect, 0.25, 1e-12);
    ck_assert_double_eq_tol(p->footprint[0], 4, 1e-12);
    ck_assert_double_eq_tol(p->footprint[1], 2, 1e-12);
    ck_assert_double_eq_tol(p->height, 1, 1e-12);
    /* File vertex 1 is (10, 5, -3): x and y at their least, z at its least,
     * so t = -z is at its greatest. Vertex 5 is (10, 5, -1): t = 0. */
    ck_assert(p->pos[0] == 0.0f && p->pos[1] == 1.0f && p->pos[2] == 0.0f);
    ck_assert(p->pos[12] == 0.0f && p->pos[13] == 0.0f && p->pos[14] == 0.0f);
    /* Vertex 7 is (14, 6, -1). */
    ck_assert(p->pos[18] == 1.0f && p->pos[19] == 0.0f && p->pos[20] == 1.0f);
    for (size_t i = 0; i < 3 * p->nverts; i++) ck_assert(p->pos[i] >= 0.0f && p->pos[i] <= 1.0f);
    check_part_outward(p);
    nn_part_free(p);
}
END_TEST

/* Vertices no face uses do not count and do not stretch the box; groups,
 * normals, texture coordinates, comments and CRLF line ends are fine. */
START_TEST(stray_vertices_and_extras)
{
    char path[1024];
    const char *text =
        "# a triangle and a quad\r\nmtllib nowhere.mtl\r\no piece\r\n"
        "v 0 0 0\r\nv 2 0 0\r\nv 2 1 0\r\nv 0 1 0\r\nv 100 100 100\r\nv 0 0 -2\r\n"
        "vt 0 0\r\nvn 0 0 1\r\nusemtl nothing\r\ng side\r\n"
        "f 1/1/1 2/1/1 3/1/1 4/1/1\r\nf 1//1 6//1 2//1\r\nl 1 5\r\n";
    nn_part *p = load_ok(write_file(path, "extras.obj", text));
    ck_assert_uint_eq(p->nverts, 5);
    ck_assert_uint_eq(p->nfaces, 2);
    ck_assert_double_eq_tol(p->footprint[0], 2, 1e-12);
    ck_assert_double_eq_tol(p->footprint[1], 2, 1e-12);
    ck_assert_double_eq_tol(p->height, 1, 1e-12);
    ck_assert_uint_eq(p->index[5], 4); /* file vertex 6, the fifth one used */
    nn_part_free(p);
}
END_TEST

START_TEST(relative_indices_and_given_name)
{
    char path[1024];
    nn_error err = {{0}};
    write_file(path, "rel.obj", "v 0 0 0\nv 1 0 0\nv 1 1 1\nf -3 -2 -1\n");
    nn_part *p = nn_part_load(path, "custom", &err);
    ck_assert_ptr_nonnull(p);
    ck_assert_str_eq(p->name, "custom");
    ck_assert_uint_eq(p->index[0], 0);
    ck_assert_uint_eq(p->index[2], 2);
    nn_part_free(p);
}
END_TEST

typedef struct bad_case {
    const char *file, *text, *expect;
} bad_case;

static const bad_case bad_cases[] = {
    {"empty.obj", "", "has no faces"},
    {"only-v.obj", "v 0 0 0\nv 1 0 0\nv 1 1 1\n", "has no faces"},
    {"nan.obj", "v nan 0 0\nv 1 0 0\nv 1 1 1\nf 1 2 3\n", ":1: has a non-finite coordinate"},
    {"inf.obj", "v 0 0 0\nv 1 -inf 0\nv 1 1 1\nf 1 2 3\n", ":2: has a non-finite coordinate"},
    {"huge.obj", "v 1e999 0 0\nv 1 0 0\nv 1 1 1\nf 1 2 3\n", "has a non-finite coordinate"},
    {"float-overflow.obj", "v 1e39 0 0\nv 1 0 0\nv 1 1 1\nf 1 2 3\n", "has a non-finite coordinate"},
    {"five.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 2 1\nf 1 2 3 4 5\n",
     ":6: has a face of 5 corners (parts take triangles and quads)"},
    {"two.obj", "v 0 0 0\nv 1 0 0\nv 1 1 1\nf 1 2\n", "has a face of 2 corners"},
    {"flat.obj", "v 0 0 0\nv 1 0 0\nv 1 0 1\nf 1 3 2\n", "is flat: it has no height"},
    {"no-width.obj", "v 0 0 0\nv 0 1 0\nv 0 1 1\nf 1 2 3\n", "has no footprint: it has no width (x)"},
    {"no-depth.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n", "has no footprint: it has no depth (z)"},
    {"zero.obj", "v 0 0 0\nv 1 0 0\nv 1 1 1\nf 0 1 2\n", "a face refers to vertex 0"},
    {"range.obj", "v 0 0 0\nv 1 0 0\nv 1 1 1\nf 1 2 4\n", "a face refers to vertex 4, but there are 3"},
    {"back.obj", "v 0 0 0\nv 1 0 0\nv 1 1 1\nf 1 2 -4\n", "a face refers to a vertex before the first"},
    {"word.obj", "v 0 0 0\nv 1 abc 0\nv 1 1 1\nf 1 2 3\n", ":2: 'abc' is not a number"},
    {"hex.obj", "v 0 0 0\nv 0x1p3 0 0\nv 1 1 1\nf 1 2 3\n", "'0x1p3' is not a number"},
    {"short.obj", "v 0 0 0\nv 1 0\nv 1 1 1\nf 1 2 3\n", ":2: a vertex needs three coordinates"},
    {"index-word.obj", "v 0 0 0\nv 1 0 0\nv 1 1 1\nf 1 2 x\n", "'x' is not a vertex index"},
    {"index-huge.obj", "v 0 0 0\nv 1 0 0\nv 1 1 1\nf 1 2 99999999999\n", "is out of range"},
};

START_TEST(bad_files_fail_with_path)
{
    const bad_case *c = &bad_cases[_i];
    char path[1024];
    nn_error err = {{0}};
    write_file(path, c->file, c->text);
    ck_assert_ptr_null(nn_part_load(path, NULL, &err));
    ck_assert_msg(strncmp(err.msg, path, strlen(path)) == 0, "%s: message '%s' lacks the path", c->file, err.msg);
    ck_assert_msg(strstr(err.msg, c->expect) != NULL, "%s: '%s' lacks '%s'", c->file, err.msg, c->expect);
    ck_assert(strchr(err.msg, '\n') == NULL);
}
END_TEST

START_TEST(missing_and_unreadable)
{
    char path[1024];
    nn_error err = {{0}};
    in_dir(path, "missing.obj");
    ck_assert_ptr_null(nn_part_load(path, NULL, &err));
    ck_assert_msg(strncmp(err.msg, path, strlen(path)) == 0 && strstr(err.msg, ": cannot read"), "%s", err.msg);
    sub_dir("folder.obj");
    in_dir(path, "folder.obj");
    ck_assert_ptr_null(nn_part_load(path, NULL, &err));
    ck_assert_msg(strncmp(err.msg, path, strlen(path)) == 0 && strstr(err.msg, ": cannot read"), "%s", err.msg);
}
END_TEST

/* The vertex limit is found by the scan, before tinyobjloader builds anything. */
START_TEST(too_many_vertices)
{
    char path[1024];
    FILE *f = fopen(in_dir(path, "big.obj"), "wb");
    ck_assert_ptr_nonnull(f);
    for (int i = 0; i <= 2000000; i++) fputs("v 0 0 0\n", f);
    fputs("f 1 2 3\n", f);
    ck_assert_int_eq(fclose(f), 0);
    nn_error err = {{0}};
    ck_assert_ptr_null(nn_part_load(path, NULL, &err));
    ck_assert_msg(strstr(err.msg, "has more than 2000000 vertices") != NULL, "%s", err.msg);
}
END_TEST

/* tests/data/kitbash/bad/NAME.obj fails with the text of NAME.expect. */
START_TEST(bad_fixtures)
{
    char dir[1024], path[2048], expect[512];
    snprintf(dir, sizeof dir, "%s/kitbash/bad", NN_TEST_DATA);
    DIR *d = opendir(dir);
    ck_assert_ptr_nonnull(d);
    int count = 0;
    for (struct dirent *e; (e = readdir(d));) {
        size_t n = strlen(e->d_name);
        if (n < 5 || strcmp(e->d_name + n - 4, ".obj") != 0) continue;
        snprintf(path, sizeof path, "%s/%.*s.expect", dir, (int)(n - 4), e->d_name);
        FILE *fp = fopen(path, "r");
        ck_assert_msg(fp != NULL, "%s has no .expect", e->d_name);
        ck_assert_ptr_nonnull(fgets(expect, sizeof expect, fp));
        fclose(fp);
        expect[strcspn(expect, "\n")] = '\0';
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        nn_error err = {{0}};
        ck_assert_msg(nn_part_load(path, NULL, &err) == NULL, "%s was accepted", e->d_name);
        ck_assert_msg(strncmp(err.msg, path, strlen(path)) == 0, "%s: %s", e->d_name, err.msg);
        ck_assert_msg(strstr(err.msg, expect) != NULL, "%s: '%s' lacks '%s'", e->d_name, err.msg, expect);
        count++;
    }
    closedir(d);
    ck_assert_int_ge(count, 10);
}
END_TEST

/* ---- instancing ---------------------------------------------------------- */

static const nn_rect R = {1.0, -2.0, 4.0, 0.5};
#define BASE 0.75
#define HEIGHT 1.5

/* xf: 0 identity, 1 a rotated node, 2..4 its mirror image across x, y, z. */
static nn_xform variant(int v)
{
    nn_node r = rotated_node();
    if (v == 0) {
        nn_node a = make_node(nn_v3(0, 0, 0), nn_v3(1, 0, 0), nn_v3(0, 1, 0));
        return nn_xform_node(&a, -1);
    }
    return nn_xform_node(&r, v == 1 ? -1 : v - 2);
}

START_TEST(instance_outward_and_inside)
{
    char path[1024];
    const double lo[3] = {10, 5, -3}, hi[3] = {14, 6, -1};
    nn_part *p = load_ok(write_box(path, "slab.obj", lo, hi, 1));
    nn_xform xf = variant(_i);
    nn_mesh *m = nn_mesh_new("node");
    ck_assert_ptr_nonnull(m);
    nn_mesh_set_xform(m, xf);
    int mat = nn_mesh_material(m, "kitbash");
    nn_error err = {{0}};
    /* Something before it, so that indices are offset. */
    ck_assert_int_eq(nn_mesh_cuboid(m, R, 0, 0.5, mat, &err), 0);
    size_t v0 = m->nverts, f0 = m->nfaces;
    ck_assert_msg(nn_mesh_part(m, p, R, BASE, HEIGHT, mat, &err) == 0, "%s", err.msg);
    ck_assert_uint_eq(m->nverts - v0, p->nverts);
    ck_assert_uint_eq(m->nfaces - f0, p->nfaces);
    check_mesh_outward(m, v0, f0);
    const double eps = 1e-5;
    double smin = INFINITY, smax = -INFINITY, tmin = INFINITY, tmax = -INFINITY, hmin = INFINITY, hmax = -INFINITY;
    for (size_t i = v0; i < m->nverts; i++) {
        nn_vec3 l = to_local(xf, mesh_vert(m, i));
        ck_assert_msg(l.x >= R.u0 - eps && l.x <= R.u1 + eps && l.y >= R.v0 - eps && l.y <= R.v1 + eps,
                      "vertex %zu (%g, %g) outside the footprint", i, l.x, l.y);
        ck_assert_msg(l.z >= BASE - eps && l.z <= BASE + HEIGHT + eps, "vertex %zu at h = %g", i, l.z);
        smin = fmin(smin, l.x), smax = fmax(smax, l.x), tmin = fmin(tmin, l.y), tmax = fmax(tmax, l.y);
        hmin = fmin(hmin, l.z), hmax = fmax(hmax, l.z);
    }
    /* It fills the rect and the height range exactly. */
    ck_assert_double_eq_tol(smin, R.u0, eps);
    ck_assert_double_eq_tol(smax, R.u1, eps);
    ck_assert_double_eq_tol(tmin, R.v0, eps);
    ck_assert_double_eq_tol(tmax, R.v1, eps);
    ck_assert_double_eq_tol(hmin, BASE, eps);
    ck_assert_double_eq_tol(hmax, BASE + HEIGHT, eps);
    nn_mesh_free(m);
    nn_part_free(p);
}
END_TEST

/* A point of the part lands where (s, t, h) say: t = -z runs along the node's v. */
START_TEST(instance_orientation)
{
    char path[1024];
    nn_part *p = load_ok(write_file(path, "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 -1\nf 1 2 3\n"));
    nn_mesh *m = nn_mesh_new("node");
    int mat = nn_mesh_material(m, "kitbash");
    nn_error err = {{0}};
    ck_assert_int_eq(nn_mesh_part(m, p, R, BASE, HEIGHT, mat, &err), 0);
    /* Vertex 3 at z = -1: t = 1, h = 1. Vertex 1 at z = 0: t = 0. */
    ck_assert_double_eq_tol(m->pos[6], R.u0, 1e-6);
    ck_assert_double_eq_tol(m->pos[7], R.v1, 1e-6);
    ck_assert_double_eq_tol(m->pos[8], BASE + HEIGHT, 1e-6);
    ck_assert_double_eq_tol(m->pos[1], R.v0, 1e-6);
    ck_assert_double_eq_tol(m->pos[2], BASE, 1e-6);
    nn_mesh_free(m);
    nn_part_free(p);
}
END_TEST

static void check_unchanged(const nn_mesh *m, size_t nv, size_t nf, size_t ni)
{
    ck_assert_uint_eq(m->nverts, nv);
    ck_assert_uint_eq(m->nfaces, nf);
    ck_assert_uint_eq(m->nindex, ni);
}

START_TEST(instance_bad_input_adds_nothing)
{
    char path[1024];
    nn_part *p = load_ok(write_box(path, "unit.obj", UNIT_LO, UNIT_HI, 0));
    nn_mesh *m = nn_mesh_new("node");
    int mat = nn_mesh_material(m, "kitbash");
    nn_error err = {{0}};
    ck_assert_int_eq(nn_mesh_part(m, p, R, 0, 1, mat, &err), 0);
    size_t nv = m->nverts, nf = m->nfaces, ni = m->nindex;
    ck_assert_int_eq(nn_mesh_part(m, p, R, 0, -1, mat, &err), -1);
    ck_assert_str_eq(err.msg, "part: height must be a positive finite number, got -1");
    ck_assert_int_eq(nn_mesh_part(m, p, R, 0, NAN, mat, &err), -1);
    ck_assert_int_eq(nn_mesh_part(m, p, R, INFINITY, 1, mat, &err), -1);
    ck_assert_str_eq(err.msg, "part: base must be a finite number, got inf");
    nn_rect empty = {1, 1, 1, 2};
    ck_assert_int_eq(nn_mesh_part(m, p, empty, 0, 1, mat, &err), -1);
    ck_assert_msg(strstr(err.msg, "part: footprint must be a non-empty finite rectangle") == err.msg, "%s", err.msg);
    ck_assert_int_eq(nn_mesh_part(m, p, R, 0, 1, 7, &err), -1);
    ck_assert(strstr(err.msg, "material 7") != NULL);
    ck_assert_int_eq(nn_mesh_part(m, NULL, R, 0, 1, mat, &err), -1);
    check_unchanged(m, nv, nf, ni);
    /* The bottom fits in a float, the top does not: the vertices already added
     * are taken back. */
    ck_assert_int_eq(nn_mesh_part(m, p, R, 3e38, 1e38, mat, &err), -1);
    ck_assert_msg(strstr(err.msg, "part 'unit': a vertex is beyond float range") == err.msg, "%s", err.msg);
    check_unchanged(m, nv, nf, ni);
    nn_mesh_free(m);
    nn_part_free(p);
}
END_TEST

/* ---- the library --------------------------------------------------------- */

static const char *GOOD_MANIFEST =
    "{\"nurnie_kitbash\": 1, \"parts\": [\n"
    "  {\"name\": \"vent_a\", \"file\": \"parts/vent.obj\", \"tags\": [\"vent\", \"small\"],\n"
    "   \"footprint\": [2, 1], \"height\": 0.5,\n"
    "   \"tops\": [{\"rect\": [0, 0, 0.5, 1], \"height\": 0.5}, {\"rect\": [0.5, 0, 1, 1], \"height\": 0.25}]},\n"
    "  {\"name\": \"box\", \"file\": \"parts/box.obj\"},\n"
    "  {\"name\": \"antenna\", \"file\": \"parts/box.obj\", \"tags\": [\"tall\"]}\n"
    "]}\n";

/* g_dir/lib with GOOD_MANIFEST and its parts. */
static void make_lib(void)
{
    char path[1024];
    const double vlo[3] = {0, 0, -1}, vhi[3] = {2, 0.5, 0};
    sub_dir("lib");
    sub_dir("lib/parts");
    write_box(path, "lib/parts/vent.obj", vlo, vhi, 1);
    write_box(path, "lib/parts/box.obj", UNIT_LO, UNIT_HI, 0);
    write_file(path, "lib/manifest.json", GOOD_MANIFEST);
}

static nn_kitbash *load_dirs(const char *a, const char *b, nn_error *err)
{
    char pa[1024], pb[1024];
    const char *dirs[2] = {in_dir(pa, a), b ? in_dir(pb, b) : NULL};
    return nn_kitbash_load(dirs, b ? 2 : 1, err);
}

START_TEST(library_from_manifest)
{
    make_lib();
    nn_error err = {{0}};
    nn_kitbash *kb = load_dirs("lib", NULL, &err);
    ck_assert_msg(kb != NULL, "%s", err.msg);
    ck_assert_int_eq(nn_kitbash_count(kb), 3);
    ck_assert_str_eq(nn_kitbash_get(kb, 0)->name, "antenna");
    ck_assert_str_eq(nn_kitbash_get(kb, 1)->name, "box");
    ck_assert_str_eq(nn_kitbash_get(kb, 2)->name, "vent_a");
    ck_assert_ptr_null(nn_kitbash_get(kb, 3));
    ck_assert_ptr_null(nn_kitbash_get(kb, -1));
    const nn_part *v = nn_kitbash_find(kb, "vent_a");
    ck_assert_ptr_nonnull(v);
    ck_assert_ptr_eq(v, nn_kitbash_get(kb, 2));
    ck_assert_int_eq(v->ntags, 2);
    ck_assert_str_eq(v->tags[0], "vent");
    ck_assert_str_eq(v->tags[1], "small");
    ck_assert_double_eq_tol(v->aspect, 0.25, 1e-12);
    ck_assert_int_eq(v->ntops, 2);
    ck_assert_double_eq(v->tops[0].r.u1, 0.5);
    ck_assert_double_eq(v->tops[0].h, 1.0);
    ck_assert_double_eq(v->tops[1].h, 0.5);
    ck_assert_uint_eq(v->nfaces, 8);
    const nn_part *b = nn_kitbash_find(kb, "box");
    ck_assert_int_eq(b->ntags, 0);
    ck_assert_int_eq(b->ntops, 0);
    ck_assert_double_eq_tol(b->aspect, 1, 1e-12);
    ck_assert_ptr_null(nn_kitbash_find(kb, "vent"));
    ck_assert_ptr_null(nn_kitbash_find(kb, NULL));
    ck_assert_ptr_eq(nn_kitbash_closest(kb, "vent"), v);
    ck_assert_ptr_eq(nn_kitbash_closest(kb, "bxo"), b);
    nn_kitbash_free(kb);
}
END_TEST

/* The manifest's size sets aspect; the geometry still fills the unit cube. */
START_TEST(manifest_size_overrides_measure)
{
    char path[1024];
    sub_dir("lib");
    write_box(path, "lib/b.obj", UNIT_LO, UNIT_HI, 0);
    write_file(path, "lib/manifest.json",
               "{\"nurnie_kitbash\": 1, \"parts\": [{\"name\": \"b\", \"file\": \"b.obj\", \"footprint\": [4, 2], "
               "\"height\": 3, \"tops\": [{\"rect\": [0, 0, 1, 1], \"height\": 3.001}]}]}");
    nn_error err = {{0}};
    nn_kitbash *kb = load_dirs("lib", NULL, &err);
    ck_assert_msg(kb != NULL, "%s", err.msg);
    const nn_part *b = nn_kitbash_get(kb, 0);
    ck_assert_double_eq_tol(b->aspect, 0.75, 1e-12);
    ck_assert_double_eq(b->footprint[0], 4);
    ck_assert_double_eq(b->height, 3);
    ck_assert_double_eq(b->tops[0].h, 1.0); /* rounding above the top is clamped */
    nn_kitbash_free(kb);
}
END_TEST

START_TEST(library_from_bare_folder)
{
    char path[1024];
    const double lo[3] = {0, 0, 0}, hi[3] = {1, 3, 1};
    sub_dir("bare");
    write_box(path, "bare/zeta.obj", UNIT_LO, UNIT_HI, 0);
    write_box(path, "bare/alpha.obj", lo, hi, 1);
    write_box(path, "bare/mid.part.obj", UNIT_LO, UNIT_HI, 0);
    write_file(path, "bare/notes.txt", "not a part");
    write_file(path, "bare/.hidden.obj", "broken");
    sub_dir("bare/folder.obj");
    nn_error err = {{0}};
    nn_kitbash *kb = load_dirs("bare", NULL, &err);
    ck_assert_msg(kb != NULL, "%s", err.msg);
    ck_assert_int_eq(nn_kitbash_count(kb), 3);
    ck_assert_str_eq(nn_kitbash_get(kb, 0)->name, "alpha");
    ck_assert_str_eq(nn_kitbash_get(kb, 1)->name, "mid.part");
    ck_assert_str_eq(nn_kitbash_get(kb, 2)->name, "zeta");
    const nn_part *a = nn_kitbash_get(kb, 0);
    ck_assert_int_eq(a->ntags, 0);
    ck_assert_int_eq(a->ntops, 0);
    ck_assert_double_eq_tol(a->aspect, 3, 1e-12);
    nn_kitbash_free(kb);
}
END_TEST

/* A later folder's part replaces an earlier one of the same name; the rest stay. */
START_TEST(later_folder_wins)
{
    char path[1024];
    make_lib();
    sub_dir("over");
    write_file(path, "over/box.obj", "v 0 0 0\nv 1 0 0\nv 0 1 -1\nf 1 2 3\n");
    write_box(path, "over/extra.obj", UNIT_LO, UNIT_HI, 0);
    nn_error err = {{0}};
    nn_kitbash *kb = load_dirs("lib", "over", &err);
    ck_assert_msg(kb != NULL, "%s", err.msg);
    ck_assert_int_eq(nn_kitbash_count(kb), 4);
    ck_assert_uint_eq(nn_kitbash_find(kb, "box")->nfaces, 1);
    ck_assert_int_eq(nn_kitbash_find(kb, "vent_a")->ntops, 2);
    const char *order[4] = {"antenna", "box", "extra", "vent_a"};
    for (int i = 0; i < 4; i++) ck_assert_str_eq(nn_kitbash_get(kb, i)->name, order[i]);
    nn_kitbash_free(kb);
    kb = load_dirs("over", "lib", &err);
    ck_assert_msg(kb != NULL, "%s", err.msg);
    ck_assert_uint_eq(nn_kitbash_find(kb, "box")->nfaces, 6);
    ck_assert_int_eq(nn_kitbash_count(kb), 4);
    nn_kitbash_free(kb);
}
END_TEST

START_TEST(empty_and_null_library)
{
    nn_error err = {{0}};
    nn_kitbash *kb = nn_kitbash_load(NULL, 0, &err);
    ck_assert_ptr_nonnull(kb);
    ck_assert_int_eq(nn_kitbash_count(kb), 0);
    ck_assert_ptr_null(nn_kitbash_closest(kb, "x"));
    nn_kitbash_free(kb);
    ck_assert_int_eq(nn_kitbash_count(NULL), 0);
    ck_assert_ptr_null(nn_kitbash_find(NULL, "x"));
    ck_assert_ptr_null(nn_kitbash_get(NULL, 0));
    nn_kitbash_free(NULL);
    nn_part_free(NULL);
}
END_TEST

START_TEST(folder_errors)
{
    char path[1024];
    nn_error err = {{0}};
    ck_assert_ptr_null(load_dirs("nowhere", NULL, &err));
    in_dir(path, "nowhere");
    ck_assert_msg(strncmp(err.msg, path, strlen(path)) == 0 && strstr(err.msg, "cannot open"), "%s", err.msg);
    write_file(path, "file", "x");
    ck_assert_ptr_null(load_dirs("file", NULL, &err));
    ck_assert_msg(strstr(err.msg, "is not a folder") != NULL, "%s", err.msg);
    /* A bad part in a bare folder fails the load, naming the file. */
    sub_dir("bare");
    write_box(path, "bare/good.obj", UNIT_LO, UNIT_HI, 0);
    write_file(path, "bare/bad.obj", "v 0 0 0\n");
    ck_assert_ptr_null(load_dirs("bare", NULL, &err));
    ck_assert_msg(strncmp(err.msg, path, strlen(path)) == 0 && strstr(err.msg, "has no faces"), "%s", err.msg);
    remove(path);
    write_box(path, "bare/bad name.obj", UNIT_LO, UNIT_HI, 0);
    ck_assert_ptr_null(load_dirs("bare", NULL, &err));
    ck_assert_msg(strstr(err.msg, "a part's name") != NULL, "%s", err.msg);
}
END_TEST

typedef struct manifest_case {
    const char *text, *expect;
} manifest_case;

#define PART(body) "{\"nurnie_kitbash\": 1, \"parts\": [{\"name\": \"p\", \"file\": \"box.obj\"}, " body "]}"

static const manifest_case manifest_cases[] = {
    {"{\"nurnie_kitbash\": 1, \"parts\": [", ":1:32: JSON syntax error near '['"},
    {"{\"nurnie_kitbash\": 1,\n \"parts\": []} x", ":2:15: JSON syntax error near 'x'"},
    {"[]", "must be an object"},
    {"{\"parts\": []}", "missing key 'nurnie_kitbash'"},
    {"{\"nurnie_kitbash\": 2, \"parts\": []}", "nurnie_kitbash: version 2 is not known"},
    {"{\"nurnie_kitbash\": \"1\", \"parts\": []}", "nurnie_kitbash: must be 1, got a string"},
    {"{\"nurnie_kitbash\": 1}", "missing key 'parts'"},
    {"{\"nurnie_kitbash\": 1, \"parts\": {}}", "parts: must be a list of parts, got an object"},
    {"{\"nurnie_kitbash\": 1, \"parts\": [], \"extra\": 1}", "unknown key 'extra'"},
    {"{\"nurnie_kitbash\": 1, \"parts\": [], \"parts\": []}", "duplicate key 'parts'"},
    {PART("3"), "part 1: must be an object, got a number"},
    {PART("{\"file\": \"box.obj\"}"), "part 1: missing key 'name'"},
    {PART("{\"name\": \"a b\", \"file\": \"box.obj\"}"), "part 1: name: must be 1 to 63"},
    {PART("{\"name\": \"q\"}"), "part 1 'q': missing key 'file'"},
    {PART("{\"name\": \"q\", \"file\": 3}"), "part 1 'q': file: must be a non-empty string, got a number"},
    {PART("{\"name\": \"q\", \"file\": \"/etc/box.obj\"}"), "part 1 'q': file: must be relative"},
    {PART("{\"name\": \"q\", \"file\": \"../box.obj\"}"), "part 1 'q': file: must stay inside"},
    {PART("{\"name\": \"q\", \"file\": \"a/../../box.obj\"}"), "file: must stay inside"},
    {PART("{\"name\": \"q\", \"file\": \"missing.obj\"}"), "part 1 'q': file: "},
    {PART("{\"name\": \"q\", \"file\": \"box.obj\", \"colour\": 1}"), "part 1 'q': unknown key 'colour'"},
    {PART("{\"name\": \"q\", \"file\": \"box.obj\", \"name\": \"r\"}"), "part 1 'q': duplicate key 'name'"},
    {PART("{\"name\": \"q\", \"file\": \"box.obj\", \"tags\": \"vent\"}"), "part 1 'q': tags: must be a list"},
    {PART("{\"name\": \"q\", \"file\": \"box.obj\", \"tags\": [\"ok\", 3]}"), "part 1 'q': tags: item 1"},
    {PART("{\"name\": \"q\", \"file\": \"box.obj\", \"footprint\": [1, 1]}"), "footprint: needs 'height' too"},
    {PART("{\"name\": \"q\", \"file\": \"box.obj\", \"height\": 1}"), "height: needs 'footprint' too"},
    {PART("{\"name\": \"q\", \"file\": \"box.obj\", \"footprint\": [1], \"height\": 1}"),
     "part 1 'q': footprint: must be a list of 2 numbers"},
    {PART("{\"name\": \"q\", \"file\": \"box.obj\", \"footprint\": [1, 0], \"height\": 1}"),
     "footprint: must be two positive numbers"},
    {PART("{\"name\": \"q\", \"file\": \"box.obj\", \"footprint\": [1, 1], \"height\": -2}"),
     "height: must be a positive number, got -2"},
    {PART("{\"name\": \"q\", \"file\": \"box.obj\", \"tops\": {}}"), "tops: must be a list"},
    {PART("{\"name\": \"q\", \"file\": \"box.obj\", \"tops\": [{\"rect\": [0, 0, 1, 1]}]}"),
     "tops[0]: missing key 'height'"},
    {PART("{\"name\": \"q\", \"file\": \"box.obj\", \"tops\": [{\"rect\": [0, 0, 1.5, 1], \"height\": 1}]}"),
     "tops[0].rect: item 2 must be a number in [0, 1], got 1.5"},
    {PART("{\"name\": \"q\", \"file\": \"box.obj\", \"tops\": [{\"rect\": [0.5, 0, 0.5, 1], \"height\": 1}]}"),
     "tops[0].rect: is empty or inverted"},
    {PART("{\"name\": \"q\", \"file\": \"box.obj\", \"tops\": [{\"rect\": [0, 0, 1, 1], \"height\": -1}]}"),
     "tops[0].height: must be a number >= 0, got -1"},
    {PART("{\"name\": \"q\", \"file\": \"box.obj\", \"tops\": [{\"rect\": [0, 0, 1, 1], \"height\": 2}]}"),
     "part 1 'q': tops[0].height: 2 is above the part's height 1"},
    {PART("{\"name\": \"q\", \"file\": \"box.obj\", \"tops\": [{\"rect\": [0, 0, 1, 1], \"height\": 1, \"x\": 0}]}"),
     "unknown key 'x'"},
    {PART("{\"name\": \"p\", \"file\": \"box.obj\"}"), "part 1 'p': name: duplicate of part 0"},
};

START_TEST(manifest_errors)
{
    const manifest_case *c = &manifest_cases[_i];
    char path[1024], manifest[1024];
    sub_dir("lib");
    write_box(path, "lib/box.obj", UNIT_LO, UNIT_HI, 0);
    write_file(manifest, "lib/manifest.json", c->text);
    nn_error err = {{0}};
    ck_assert_msg(load_dirs("lib", NULL, &err) == NULL, "case %d accepted", _i);
    ck_assert_msg(strncmp(err.msg, manifest, strlen(manifest)) == 0, "case %d: '%s' lacks the manifest", _i,
                  err.msg);
    ck_assert_msg(strstr(err.msg, c->expect) != NULL, "case %d: '%s' lacks '%s'", _i, err.msg, c->expect);
    ck_assert(strchr(err.msg, '\n') == NULL);
}
END_TEST

/* The fixtures under tests/data/kitbash: a manifest library and a bare folder. */
START_TEST(fixture_libraries)
{
    char lib[1024], bare[1024];
    snprintf(lib, sizeof lib, "%s/kitbash/lib", NN_TEST_DATA);
    snprintf(bare, sizeof bare, "%s/kitbash/bare", NN_TEST_DATA);
    const char *dirs[2] = {lib, bare};
    nn_error err = {{0}};
    nn_kitbash *kb = nn_kitbash_load(dirs, 2, &err);
    ck_assert_msg(kb != NULL, "%s", err.msg);
    ck_assert_int_eq(nn_kitbash_count(kb), 3);
    ck_assert_str_eq(nn_kitbash_get(kb, 0)->name, "block");
    ck_assert_int_eq(nn_kitbash_get(kb, 0)->ntags, 0); /* the bare folder's block replaced it */
    const nn_part *ramp = nn_kitbash_find(kb, "ramp"), *spike = nn_kitbash_find(kb, "spike");
    ck_assert_ptr_nonnull(ramp);
    ck_assert_ptr_nonnull(spike);
    ck_assert_double_eq_tol(ramp->aspect, 0.25, 1e-12);
    ck_assert_double_eq_tol(spike->aspect, 2, 1e-12);
    check_part_outward(ramp);
    check_part_outward(spike);
    nn_kitbash_free(kb);
    kb = nn_kitbash_load(dirs, 1, &err);
    ck_assert_msg(kb != NULL, "%s", err.msg);
    const nn_part *block = nn_kitbash_find(kb, "block");
    ck_assert_int_eq(block->ntops, 1);
    ck_assert_double_eq(block->tops[0].h, 1);
    check_part_outward(block);
    nn_kitbash_free(kb);
}
END_TEST

static Suite *part_suite(void)
{
    Suite *s = suite_create("part");
    TCase *tc = tcase_create("load");
    tcase_add_checked_fixture(tc, make_dir, remove_dir);
    tcase_add_test(tc, cube_counts_and_unit_box);
    tcase_add_test(tc, offset_box_normalised);
    tcase_add_test(tc, stray_vertices_and_extras);
    tcase_add_test(tc, relative_indices_and_given_name);
    tcase_add_loop_test(tc, bad_files_fail_with_path, 0, (int)(sizeof bad_cases / sizeof bad_cases[0]));
    tcase_add_test(tc, missing_and_unreadable);
    tcase_add_test(tc, too_many_vertices);
    tcase_add_test(tc, bad_fixtures);
    suite_add_tcase(s, tc);
    tc = tcase_create("instance");
    tcase_add_checked_fixture(tc, make_dir, remove_dir);
    tcase_add_loop_test(tc, instance_outward_and_inside, 0, 5);
    tcase_add_test(tc, instance_orientation);
    tcase_add_test(tc, instance_bad_input_adds_nothing);
    suite_add_tcase(s, tc);
    tc = tcase_create("library");
    tcase_add_checked_fixture(tc, make_dir, remove_dir);
    tcase_add_test(tc, library_from_manifest);
    tcase_add_test(tc, manifest_size_overrides_measure);
    tcase_add_test(tc, library_from_bare_folder);
    tcase_add_test(tc, later_folder_wins);
    tcase_add_test(tc, empty_and_null_library);
    tcase_add_test(tc, folder_errors);
    tcase_add_loop_test(tc, manifest_errors, 0, (int)(sizeof manifest_cases / sizeof manifest_cases[0]));
    tcase_add_test(tc, fixture_libraries);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(part_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
