/* Check suite for nn_obj: the OBJ + MTL writer, read back line by line. */
/* _GNU_SOURCE: O_TMPFILE, for temps_way (scratch.h). */
#define _GNU_SOURCE
#include <check.h>
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nn_obj.h"
#include "nn_uv.h"

#define PREC 4

#include "scratch.h"

/* ---- meshes -------------------------------------------------------------- */

static nn_node node_at(nn_vec3 o)
{
    nn_node nd;
    memset(&nd, 0, sizeof nd);
    nd.origin = o;
    nd.u = nn_v3_norm(nn_v3(1, 1, 0));
    nd.v = nn_v3(0, 0, 1);
    nd.n = nn_v3_cross(nd.u, nd.v);
    return nd;
}

/* Chunk A: a plate, a cuboid and a cylinder, then another plate (so "plate"
 * comes back after other materials). */
static nn_mesh *mesh_a(void)
{
    nn_node nd = node_at(nn_v3(2, 1, -3));
    nn_mesh *m = nn_mesh_new("hull A");
    nn_mesh_set_xform(m, nn_xform_node(&nd, -1));
    nn_rect r = {0, 0, 2, 1.5};
    int plate = nn_mesh_material(m, "plate"), cub = nn_mesh_material(m, "cuboid");
    int cyl = nn_mesh_material(m, "cylinder");
    ck_assert_int_eq(nn_mesh_plate(m, r, 0.1, 0.05, plate, NULL), 0);
    ck_assert_int_eq(nn_mesh_cuboid(m, r, 0.05, 0.4, cub, NULL), 0);
    ck_assert_int_eq(nn_mesh_cylinder(m, r, 0.45, 0.3, 8, cyl, NULL), 0);
    nn_rect r2 = {2, 0, 3, 1};
    ck_assert_int_eq(nn_mesh_plate(m, r2, 0.1, 0.05, plate, NULL), 0);
    return m;
}

/* Chunk B: mirrored across x, with a material A does not use. */
static nn_mesh *mesh_b(void)
{
    nn_node nd = node_at(nn_v3(2, 1, -3));
    nn_mesh *m = nn_mesh_new("hull-B+x");
    nn_mesh_set_xform(m, nn_xform_node(&nd, 0));
    nn_rect r = {0.5, 0.25, 1.75, 1.5};
    int w = nn_mesh_material(m, "wedge"), cub = nn_mesh_material(m, "cuboid");
    ck_assert_int_eq(nn_mesh_wedge(m, r, 0, 0.5, NN_SIDE_V0, w, NULL), 0);
    ck_assert_int_eq(nn_mesh_cuboid(m, r, 0.5, 0.2, cub, NULL), 0);
    return m;
}

/* ---- reading an OBJ back -------------------------------------------------- */

typedef struct parsed {
    char mtllib[128];
    char objects[8][64];
    int nobjects;
    double *v; /* xyz */
    size_t nv;
    double *vt; /* uv */
    size_t nvt, cap_vt;
    long (*f)[4];
    long (*ft)[4];      /* each corner's vt, 0 when it has none */
    int *fcount;
    char (*fmat)[64];   /* the usemtl in force */
    int *fobj;          /* the object it belongs to */
    int *fnew_usemtl;   /* a usemtl line came right before this face */
    size_t nf;
    size_t cap_v, cap_f;
    int bad_lines;
} parsed;

/* Doubling, or ASan's copying realloc makes a big file quadratic. */
static void *grow(void *ptr, size_t n, size_t elem)
{
    void *q = realloc(ptr, n * elem);
    ck_assert_ptr_nonnull(q);
    return q;
}

static void make_room(parsed *p)
{
    if (p->nv >= p->cap_v) {
        p->cap_v = p->cap_v ? 2 * p->cap_v : 1024;
        p->v = grow(p->v, 3 * p->cap_v, sizeof *p->v);
    }
    if (p->nf >= p->cap_f) {
        size_t c = p->cap_f = p->cap_f ? 2 * p->cap_f : 1024;
        p->f = grow(p->f, c, sizeof *p->f);
        p->ft = grow(p->ft, c, sizeof *p->ft);
        p->fcount = grow(p->fcount, c, sizeof *p->fcount);
        p->fmat = grow(p->fmat, c, sizeof *p->fmat);
        p->fobj = grow(p->fobj, c, sizeof *p->fobj);
        p->fnew_usemtl = grow(p->fnew_usemtl, c, sizeof *p->fnew_usemtl);
    }
}

static void parse_face(parsed *p, const char *line, const char *mat, int fresh)
{
    make_room(p);
    size_t i = p->nf++;
    int n = 0;
    const char *s = line + 1;
    for (;;) {
        char *end;
        long x = strtol(s, &end, 10), t = 0;
        if (end == s) break;
        if (*end == '/') {
            const char *at = end + 1;
            t = strtol(at, &end, 10);
            if (end == at) p->bad_lines++;
        }
        if (n < 4) p->f[i][n] = x, p->ft[i][n] = t;
        n++;
        s = end;
    }
    if (n < 3 || n > 4 || *s != '\0') p->bad_lines++;
    p->fcount[i] = n;
    snprintf(p->fmat[i], sizeof p->fmat[i], "%s", mat);
    p->fobj[i] = p->nobjects - 1;
    p->fnew_usemtl[i] = fresh;
}

static void parse_vertex(parsed *p, const char *line)
{
    make_room(p);
    char *end;
    const char *s = line + 1;
    for (int k = 0; k < 3; k++, s = end) {
        p->v[3 * p->nv + k] = strtod(s, &end);
        if (end == s) p->bad_lines++;
    }
    if (*end != '\0') p->bad_lines++;
    p->nv++;
}

static void parse_texcoord(parsed *p, const char *line)
{
    if (p->nvt >= p->cap_vt) {
        p->cap_vt = p->cap_vt ? 2 * p->cap_vt : 1024;
        p->vt = grow(p->vt, 2 * p->cap_vt, sizeof *p->vt);
    }
    char *end;
    const char *s = line + 2;
    for (int k = 0; k < 2; k++, s = end) {
        p->vt[2 * p->nvt + k] = strtod(s, &end);
        if (end == s) p->bad_lines++;
    }
    if (*end != '\0') p->bad_lines++;
    p->nvt++;
}

static void parse_obj(const char *path, parsed *p)
{
    memset(p, 0, sizeof *p);
    char *text = slurp(path, NULL);
    ck_assert_msg(text != NULL, "%s missing", path);
    char mat[64] = "";
    int fresh = 0;
    for (char *line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
        if (line[0] == '#') continue;
        if (!strncmp(line, "mtllib ", 7)) snprintf(p->mtllib, sizeof p->mtllib, "%s", line + 7);
        else if (!strncmp(line, "o ", 2)) {
            ck_assert_int_lt(p->nobjects, 8);
            snprintf(p->objects[p->nobjects++], 64, "%s", line + 2);
            mat[0] = '\0';
        } else if (!strncmp(line, "v ", 2)) parse_vertex(p, line);
        else if (!strncmp(line, "vt ", 3)) parse_texcoord(p, line);
        else if (!strncmp(line, "usemtl ", 7)) {
            snprintf(mat, sizeof mat, "%s", line + 7);
            fresh = 1;
            continue;
        } else if (!strncmp(line, "f ", 2)) parse_face(p, line, mat, fresh);
        else p->bad_lines++;
        fresh = 0;
    }
    free(text);
}

static void parsed_free(parsed *p)
{
    free(p->v);
    free(p->f);
    free(p->ft);
    free(p->vt);
    free(p->fcount);
    free(p->fmat);
    free(p->fobj);
    free(p->fnew_usemtl);
}

/* The chunk's vertices and faces at offset `v0`, `f0` in what was read. Plain
 * tests with ck_abort_msg: Check logs every passing assertion, too slow for
 * hundreds of thousands. */
static void compare_mesh(const parsed *p, const nn_mesh *m, size_t v0, size_t f0, int obj)
{
    double tol = 0.5 * pow(10, -PREC) + 1e-9;
    for (size_t i = 0; i < m->nverts; i++)
        for (int k = 0; k < 3; k++) {
            double d = fabs(p->v[3 * (v0 + i) + k] - m->pos[3 * i + k]);
            if (d > tol) ck_abort_msg("vertex %zu.%d off by %g", v0 + i, k, d);
        }
    int prev = -1;
    for (size_t i = 0; i < m->nfaces; i++) {
        const nn_face *f = &m->faces[i];
        size_t j = f0 + i;
        if (p->fcount[j] != f->count || p->fobj[j] != obj)
            ck_abort_msg("face %zu: %d corners in object %d", j, p->fcount[j], p->fobj[j]);
        for (int k = 0; k < f->count; k++) {
            if (p->f[j][k] != (long)(v0 + m->index[f->first + k] + 1))
                ck_abort_msg("face %zu corner %d: %ld", j, k, p->f[j][k]);
            /* Every corner has its vt, the UV of its projection. */
            long t = p->ft[j][k];
            if (t < 1 || (size_t)t > p->nvt) ck_abort_msg("face %zu corner %d: vt %ld of %zu", j, k, t, p->nvt);
            float uv[2];
            nn_uv_of(m, m->index[f->first + k], f->uv, uv);
            for (int c = 0; c < 2; c++)
                if (!isfinite(p->vt[2 * (t - 1) + c]) || fabs(p->vt[2 * (t - 1) + c] - uv[c]) > tol)
                    ck_abort_msg("face %zu corner %d: vt %g, want %g", j, k, p->vt[2 * (t - 1) + c], uv[c]);
        }
        if (strcmp(p->fmat[j], m->materials[f->material]) != 0)
            ck_abort_msg("face %zu: material %s", j, p->fmat[j]);
        /* usemtl exactly where the material changes, and at each object's start. */
        if (p->fnew_usemtl[j] != (i == 0 || f->material != prev))
            ck_abort_msg("face %zu: usemtl %s where it should %s", j, p->fnew_usemtl[j] ? "present" : "absent",
                         p->fnew_usemtl[j] ? "not be" : "be");
        prev = f->material;
    }
}

/* ---- tests --------------------------------------------------------------- */

START_TEST(writes_and_reads_back)
{
    nn_mesh *a = mesh_a(), *b = mesh_b(), *empty = nn_mesh_new("empty");
    nn_error err = {{0}};
    nn_obj_writer *w = nn_obj_open(in_tmp("ship.obj"), PREC, &err);
    ck_assert_msg(w != NULL, "%s", err.msg);
    ck_assert_int_eq(nn_obj_write_mesh(w, a, &err), 0);
    ck_assert_int_eq(nn_obj_write_mesh(w, empty, &err), 0);
    ck_assert_int_eq(nn_obj_write_mesh(w, b, &err), 0);
    ck_assert_msg(nn_obj_commit(w, &err) == 0, "%s", err.msg);

    parsed p;
    parse_obj(in_tmp("ship.obj"), &p);
    ck_assert_int_eq(p.bad_lines, 0);
    ck_assert_str_eq(p.mtllib, "ship.mtl");
    ck_assert_int_eq(p.nobjects, 2); /* the empty chunk writes nothing */
    ck_assert_str_eq(p.objects[0], "hull_A");
    ck_assert_str_eq(p.objects[1], "hull-B+x");
    ck_assert_uint_eq(p.nv, a->nverts + b->nverts);
    ck_assert_uint_eq(p.nf, a->nfaces + b->nfaces);
    nn_uv_table ta, tb; /* a vt per (vertex, projection) pair, chunk after chunk */
    ck_assert_int_eq(nn_uv_table_build(&ta, a), 0);
    ck_assert_int_eq(nn_uv_table_build(&tb, b), 0);
    ck_assert_uint_eq(p.nvt, ta.count + tb.count);
    nn_uv_table_free(&ta);
    nn_uv_table_free(&tb);
    compare_mesh(&p, a, 0, 0, 0);
    compare_mesh(&p, b, a->nverts, a->nfaces, 1);
    parsed_free(&p);

    /* Every material, once, in first-seen order, with its palette colour. */
    char *mtl = slurp(in_tmp("ship.mtl"), NULL);
    ck_assert_ptr_nonnull(mtl);
    const char *order[] = {"plate", "cuboid", "cylinder", "wedge"};
    const char *at = mtl;
    for (int i = 0; i < 4; i++) {
        char key[80];
        snprintf(key, sizeof key, "newmtl %s\n", order[i]);
        const char *hit = strstr(at, key);
        ck_assert_msg(hit != NULL, "%s missing or out of order", key);
        ck_assert_ptr_null(strstr(hit + 1, key));
        float rgb[3], kd[3];
        nn_material_color(order[i], rgb);
        ck_assert_int_eq(sscanf(strstr(hit, "Kd "), "Kd %f %f %f", &kd[0], &kd[1], &kd[2]), 3);
        for (int k = 0; k < 3; k++) ck_assert_float_eq_tol(kd[k], rgb[k], 1e-4f);
        at = hit + 1;
    }
    ck_assert_ptr_nonnull(strstr(mtl, "Ks 0 0 0\n"));
    ck_assert_ptr_nonnull(strstr(mtl, "illum 1\n"));
    ck_assert_ptr_nonnull(strstr(mtl, "\nKa "));
    free(mtl);
    ck_assert_int_eq(count_hidden(), 0);
    nn_mesh_free(a);
    nn_mesh_free(b);
    nn_mesh_free(empty);
}
END_TEST

/* A plate's corners share their vt (one planar map); a box corner has one per
 * side it bounds: 8 for a plate, 20 for a cuboid's 8 corners. */
START_TEST(texcoords_per_projection)
{
    nn_node nd = node_at(nn_v3(0, 0, 0));
    for (int k = 0; k < 2; k++) {
        nn_mesh *m = nn_mesh_new("one");
        nn_mesh_set_xform(m, nn_xform_node(&nd, k ? 1 : -1));
        nn_rect r = {0, 0, 2, 1.5};
        ck_assert_int_eq(nn_mesh_plate(m, r, 0.1, 0.05, nn_mesh_material(m, "plate"), NULL), 0);
        nn_mesh *c = nn_mesh_new("two");
        nn_mesh_set_xform(c, nn_xform_node(&nd, k ? 1 : -1));
        ck_assert_int_eq(nn_mesh_cuboid(c, r, 0, 1, nn_mesh_material(c, "cuboid"), NULL), 0);
        nn_obj_writer *w = nn_obj_open(in_tmp("uv.obj"), PREC, NULL);
        ck_assert_int_eq(nn_obj_write_mesh(w, m, NULL), 0);
        ck_assert_int_eq(nn_obj_write_mesh(w, c, NULL), 0);
        ck_assert_int_eq(nn_obj_commit(w, NULL), 0);
        parsed p;
        parse_obj(in_tmp("uv.obj"), &p);
        ck_assert_int_eq(p.bad_lines, 0);
        ck_assert_uint_eq(p.nvt, 8 + 20);
        compare_mesh(&p, m, 0, 0, 0);
        compare_mesh(&p, c, m->nverts, m->nfaces, 1);
        parsed_free(&p);
        nn_mesh_free(m);
        nn_mesh_free(c);
    }
}
END_TEST

START_TEST(header_and_mtl_name)
{
    nn_mesh *a = mesh_a();
    nn_obj_writer *w = nn_obj_open(in_tmp("plain"), 3, NULL);
    ck_assert_ptr_nonnull(w);
    ck_assert_int_eq(nn_obj_write_mesh(w, a, NULL), 0);
    ck_assert_int_eq(nn_obj_commit(w, NULL), 0);
    char *obj = slurp(in_tmp("plain"), NULL);
    ck_assert_ptr_nonnull(obj);
    ck_assert_int_eq(strncmp(obj, "# nurnie", 8), 0);
    ck_assert_ptr_nonnull(strstr(obj, "\nmtllib plain.mtl\n"));
    free(obj);
    struct stat st;
    ck_assert_int_eq(stat(in_tmp("plain.mtl"), &st), 0);
    ck_assert_int_eq(count_hidden(), 0);
    nn_mesh_free(a);
}
END_TEST

START_TEST(output_mode_follows_umask)
{
    mode_t old = umask(022);
    nn_obj_writer *w = nn_obj_open(in_tmp("m.obj"), 3, NULL);
    ck_assert_int_eq(nn_obj_commit(w, NULL), 0);
    umask(old);
    struct stat st;
    ck_assert_int_eq(stat(in_tmp("m.obj"), &st), 0);
    ck_assert_int_eq(st.st_mode & 0777, 0644);
    ck_assert_int_eq(stat(in_tmp("m.mtl"), &st), 0);
    ck_assert_int_eq(st.st_mode & 0777, 0644);
}
END_TEST

START_TEST(commit_replaces_existing)
{
    spit(in_tmp("ship.obj"), "old obj\n");
    spit(in_tmp("ship.mtl"), "old mtl\n");
    nn_mesh *a = mesh_a();
    nn_obj_writer *w = nn_obj_open(in_tmp("ship.obj"), PREC, NULL);
    ck_assert_int_eq(nn_obj_write_mesh(w, a, NULL), 0);
    ck_assert_int_eq(nn_obj_commit(w, NULL), 0);
    char *obj = slurp(in_tmp("ship.obj"), NULL);
    ck_assert_ptr_nonnull(strstr(obj, "\no hull_A\n"));
    free(obj);
    char *mtl = slurp(in_tmp("ship.mtl"), NULL);
    ck_assert_ptr_nonnull(strstr(mtl, "newmtl cuboid\n"));
    free(mtl);
    ck_assert_int_eq(count_hidden(), 0);
    nn_mesh_free(a);
}
END_TEST

START_TEST(abort_keeps_existing)
{
    int hidden = temps_way(_i);
    spit(in_tmp("ship.obj"), "old obj\n");
    spit(in_tmp("ship.mtl"), "old mtl\n");
    nn_mesh *a = mesh_a();
    nn_obj_writer *w = nn_obj_open(in_tmp("ship.obj"), PREC, NULL);
    ck_assert_ptr_nonnull(w);
    ck_assert_int_eq(nn_obj_write_mesh(w, a, NULL), 0);
    ck_assert_int_eq(count_hidden(), hidden); /* a named temporary, beside the output */
    nn_obj_abort(w);
    assert_file(in_tmp("ship.obj"), "old obj\n");
    assert_file(in_tmp("ship.mtl"), "old mtl\n");
    ck_assert_int_eq(count_hidden(), 0);
    nn_obj_abort(NULL);
    nn_mesh_free(a);
}
END_TEST

START_TEST(open_failures)
{
    nn_error err = {{0}};
    char missing[512];
    snprintf(missing, sizeof missing, "%s/no/such/dir/ship.obj", tmpdir);
    ck_assert_ptr_null(nn_obj_open(missing, 3, &err));
    ck_assert_msg(strstr(err.msg, missing) != NULL, "message '%s' lacks the path", err.msg);
    ck_assert_ptr_nonnull(strstr(err.msg, strerror(ENOENT)));
    ck_assert_ptr_null(nn_obj_open("/proc/nurnie-check.obj", 3, &err));
    ck_assert_ptr_nonnull(strstr(err.msg, "/proc/nurnie-check.obj"));
    ck_assert_ptr_null(nn_obj_open(in_tmp("x.obj"), 10, &err));
    ck_assert_ptr_nonnull(strstr(err.msg, "precision"));
    ck_assert_ptr_null(nn_obj_open(in_tmp("x.obj"), -1, &err));
    ck_assert_ptr_null(nn_obj_open("", 3, &err));
    ck_assert_ptr_null(nn_obj_open(in_tmp(""), 3, &err)); /* a directory, not a file name */
    ck_assert_int_eq(count_hidden(), 0);
}
END_TEST

/* A mesh whose OBJ text runs to megabytes: enough to overflow the buffer. */
static nn_mesh *big_mesh(void)
{
    nn_mesh *m = nn_mesh_new("big");
    int mat = nn_mesh_material(m, "cylinder");
    for (int i = 0; i < 400; i++) {
        nn_rect r = {i, 0, i + 0.9, 0.9};
        ck_assert_int_eq(nn_mesh_cylinder(m, r, 0, 1.2345, 64, mat, NULL), 0);
    }
    return m;
}

/* A write that fails half way (the file size limit, which binds root too)
 * leaves the old outputs and no temporaries. */
START_TEST(failed_write_leaves_nothing)
{
    spit(in_tmp("ship.obj"), "old obj\n");
    nn_mesh *m = big_mesh();
    struct rlimit old, lim;
    ck_assert_int_eq(getrlimit(RLIMIT_FSIZE, &old), 0);
    lim = old;
    lim.rlim_cur = 65536;
    signal(SIGXFSZ, SIG_IGN); /* EFBIG instead of a signal */
    nn_error err = {{0}};
    nn_obj_writer *w = nn_obj_open(in_tmp("ship.obj"), 6, &err);
    ck_assert_ptr_nonnull(w);
    /* No ck_assert while the limit holds: Check writes its own files too. */
    int lim_rc = setrlimit(RLIMIT_FSIZE, &lim);
    int wrc = nn_obj_write_mesh(w, m, &err);
    int rc = wrc == 0 ? nn_obj_commit(w, &err) : (nn_obj_abort(w), -1);
    int restore_rc = setrlimit(RLIMIT_FSIZE, &old);
    signal(SIGXFSZ, SIG_DFL);
    ck_assert_int_eq(lim_rc, 0);
    ck_assert_int_eq(restore_rc, 0);
    ck_assert_int_eq(wrc, -1); /* the buffer overflowed in write_mesh */
    ck_assert_int_eq(rc, -1);
    ck_assert_msg(strstr(err.msg, in_tmp("ship.obj")) != NULL, "message '%s'", err.msg);
    ck_assert_ptr_nonnull(strstr(err.msg, strerror(EFBIG)));
    assert_file(in_tmp("ship.obj"), "old obj\n");
    ck_assert_int_eq(access(in_tmp("ship.mtl"), F_OK), -1);
    ck_assert_int_eq(count_hidden(), 0);
    nn_mesh_free(m);
}
END_TEST

/* The same, failing only in commit's final flush. */
START_TEST(failed_flush_in_commit)
{
    spit(in_tmp("ship.obj"), "old obj\n");
    spit(in_tmp("ship.mtl"), "old mtl\n");
    nn_mesh *m = mesh_a();
    struct rlimit old, lim;
    ck_assert_int_eq(getrlimit(RLIMIT_FSIZE, &old), 0);
    lim = old;
    lim.rlim_cur = 100; /* less than one mesh, more than nothing */
    signal(SIGXFSZ, SIG_IGN);
    nn_error err = {{0}};
    nn_obj_writer *w = nn_obj_open(in_tmp("ship.obj"), 6, &err);
    ck_assert_ptr_nonnull(w);
    int lim_rc = setrlimit(RLIMIT_FSIZE, &lim);
    int wrc = nn_obj_write_mesh(w, m, &err); /* still in the buffer: succeeds */
    int rc = nn_obj_commit(w, &err);
    int restore_rc = setrlimit(RLIMIT_FSIZE, &old);
    signal(SIGXFSZ, SIG_DFL);
    ck_assert_int_eq(lim_rc, 0);
    ck_assert_int_eq(restore_rc, 0);
    ck_assert_int_eq(wrc, 0);
    ck_assert_int_eq(rc, -1);
    ck_assert_ptr_nonnull(strstr(err.msg, "ship.obj: "));
    assert_file(in_tmp("ship.obj"), "old obj\n");
    assert_file(in_tmp("ship.mtl"), "old mtl\n");
    ck_assert_int_eq(count_hidden(), 0);
    nn_mesh_free(m);
}
END_TEST

/* The OBJ cannot be renamed into place (a directory appeared in the way while
 * it was written) after the MTL was: the old MTL comes back. */
START_TEST(failed_rename_restores_mtl)
{
    spit(in_tmp("ship.mtl"), "old mtl\n");
    nn_mesh *m = mesh_a();
    nn_error err = {{0}};
    nn_obj_writer *w = nn_obj_open(in_tmp("ship.obj"), 6, &err);
    ck_assert_ptr_nonnull(w);
    ck_assert_int_eq(mkdir(in_tmp("ship.obj"), 0755), 0);
    ck_assert_int_eq(nn_obj_write_mesh(w, m, &err), 0);
    ck_assert_int_eq(nn_obj_commit(w, &err), -1);
    ck_assert_ptr_nonnull(strstr(err.msg, "ship.obj: "));
    assert_file(in_tmp("ship.mtl"), "old mtl\n");
    struct stat st;
    ck_assert_int_eq(stat(in_tmp("ship.obj"), &st), 0);
    ck_assert(S_ISDIR(st.st_mode));
    ck_assert_int_eq(count_hidden(), 0);
    /* With no MTL before, none is left after. */
    ck_assert_int_eq(unlink(in_tmp("ship.mtl")), 0);
    ck_assert_int_eq(rmdir(in_tmp("ship.obj")), 0);
    w = nn_obj_open(in_tmp("ship.obj"), 6, &err);
    ck_assert_int_eq(mkdir(in_tmp("ship.obj"), 0755), 0);
    ck_assert_int_eq(nn_obj_write_mesh(w, m, &err), 0);
    ck_assert_int_eq(nn_obj_commit(w, &err), -1);
    ck_assert_int_eq(access(in_tmp("ship.mtl"), F_OK), -1);
    ck_assert_int_eq(count_hidden(), 0);
    nn_mesh_free(m);
}
END_TEST

START_TEST(large_output_round_trips)
{
    nn_mesh *m = big_mesh();
    nn_obj_writer *w = nn_obj_open(in_tmp("big.obj"), PREC, NULL);
    ck_assert_int_eq(nn_obj_write_mesh(w, m, NULL), 0);
    ck_assert_int_eq(nn_obj_write_mesh(w, m, NULL), 0); /* offsets keep counting */
    ck_assert_int_eq(nn_obj_commit(w, NULL), 0);
    parsed p;
    parse_obj(in_tmp("big.obj"), &p);
    ck_assert_int_eq(p.bad_lines, 0);
    ck_assert_uint_eq(p.nv, 2 * m->nverts);
    compare_mesh(&p, m, 0, 0, 0);
    compare_mesh(&p, m, m->nverts, m->nfaces, 1);
    parsed_free(&p);
    nn_mesh_free(m);
}
END_TEST

static int count_fds(void)
{
    DIR *d = opendir("/proc/self/fd");
    ck_assert_ptr_nonnull(d);
    int n = 0;
    while (readdir(d) != NULL) n++;
    closedir(d);
    return n;
}

/* Every way through the writer closes what it opened. */
START_TEST(no_descriptor_leaks)
{
    nn_mesh *m = mesh_a();
    int before = count_fds();
    nn_obj_abort(nn_obj_open(in_tmp("a.obj"), 3, NULL));
    nn_obj_writer *w = nn_obj_open(in_tmp("b.obj"), 3, NULL);
    ck_assert_int_eq(nn_obj_write_mesh(w, m, NULL), 0);
    ck_assert_int_eq(nn_obj_commit(w, NULL), 0);
    ck_assert_ptr_null(nn_obj_open(in_tmp("no/c.obj"), 3, NULL));
    w = nn_obj_open(in_tmp("d.obj"), 3, NULL);
    ck_assert_int_eq(mkdir(in_tmp("d.obj"), 0755), 0);
    ck_assert_ptr_null(nn_obj_open(in_tmp("d.obj"), 3, NULL));
    ck_assert_int_eq(nn_obj_write_mesh(w, m, NULL), 0);
    ck_assert_int_eq(nn_obj_commit(w, NULL), -1);
    ck_assert_int_eq(count_fds(), before);
    ck_assert_int_eq(count_hidden(), 0);
    nn_mesh_free(m);
}
END_TEST

static Suite *obj_suite(void)
{
    Suite *s = suite_create("obj");
    TCase *tc = tcase_create("writer");
    tcase_add_checked_fixture(tc, make_tmpdir, remove_tmpdir);
    tcase_add_test(tc, writes_and_reads_back);
    tcase_add_test(tc, texcoords_per_projection);
    tcase_add_test(tc, header_and_mtl_name);
    tcase_add_test(tc, output_mode_follows_umask);
    tcase_add_test(tc, commit_replaces_existing);
    tcase_add_loop_test(tc, abort_keeps_existing, 0, 2); /* named, then O_TMPFILE */
    tcase_add_test(tc, open_failures);
    tcase_add_test(tc, failed_write_leaves_nothing);
    tcase_add_test(tc, failed_flush_in_commit);
    tcase_add_test(tc, failed_rename_restores_mtl);
    tcase_add_test(tc, large_output_round_trips);
    tcase_add_test(tc, no_descriptor_leaks);
    tcase_set_timeout(tc, 60);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(obj_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
