/* Check suite for nn_ply: the binary PLY writer, its header and elements parsed
 * back and held against the meshes; and its reader. */
#include <check.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nn_ply.h"
#include "nn_uv.h"

#include "sample_meshes.h"
#include "scratch.h"

/* ---- reading a PLY back ------------------------------------------------------ */

typedef struct ply {
    char *file;
    size_t len, data;    /* where the elements start */
    long nverts, nfaces;
    char mats[32][64];   /* from "comment material N NAME R G B" */
    float rgb[32][3];
    int nmats;
    char props[16][64];  /* the property lines, in order */
    int nprops;
} ply;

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

static void ply_load(const char *path, ply *p)
{
    memset(p, 0, sizeof *p);
    p->file = slurp(path, &p->len);
    ck_assert_msg(p->file != NULL, "%s missing", path);
    char *end = strstr(p->file, "end_header\n");
    ck_assert_ptr_nonnull(end);
    p->data = (size_t)(end - p->file) + strlen("end_header\n");
    char *head = strndup(p->file, p->data);
    int line = 0;
    for (char *l = strtok(head, "\n"); l; l = strtok(NULL, "\n"), line++) {
        int n;
        char name[64];
        float c[3];
        if (line == 0) ck_assert_str_eq(l, "ply");
        else if (line == 1) ck_assert_str_eq(l, "format binary_little_endian 1.0");
        else if (sscanf(l, "comment material %d %63s %f %f %f", &n, name, &c[0], &c[1], &c[2]) == 5) {
            ck_assert_int_eq(n, p->nmats);
            strcpy(p->mats[p->nmats], name);
            memcpy(p->rgb[p->nmats++], c, sizeof c);
        } else if (sscanf(l, "element vertex %ld", &p->nverts) == 1 || sscanf(l, "element face %ld", &p->nfaces) == 1)
            ;
        else if (!strncmp(l, "property ", 9)) snprintf(p->props[p->nprops++], 64, "%s", l);
        else ck_assert_msg(!strncmp(l, "comment", 7) || !strcmp(l, "end_header"), "header line '%s'", l);
    }
    free(head);
}

static void check_layout(const ply *p)
{
    static const char *want[] = {"property float x", "property float y", "property float z",
                                 "property float u", "property float v",
                                 "property list uchar int vertex_indices", "property int material_index"};
    ck_assert_int_eq(p->nprops, 7);
    for (int i = 0; i < 7; i++) ck_assert_str_eq(p->props[i], want[i]);
}

/* The elements against the chunks in order: each face's corners at the mesh's
 * positions with its projection's UV, its material by name; the file ends
 * where the last face does. */
static void check_against(const ply *p, nn_mesh **ms, int n)
{
    const unsigned char *d = (const unsigned char *)p->file + p->data;
    const unsigned char *faces = d + 20 * (size_t)p->nverts;
    size_t at = 0, vbase = 0, nfaces = 0;
    ck_assert_uint_le(p->data + 20 * (size_t)p->nverts, p->len);
    for (int i = 0; i < n; i++) {
        const nn_mesh *m = ms[i];
        nn_uv_table t;
        ck_assert_int_eq(nn_uv_table_build(&t, m), 0);
        for (size_t j = 0; j < m->nfaces; j++, nfaces++) {
            const nn_face *f = &m->faces[j];
            if (faces + at + 1 + 4 * (size_t)f->count + 4 > (const unsigned char *)p->file + p->len)
                ck_abort_msg("face %zu past the end", nfaces);
            if (faces[at] != f->count) ck_abort_msg("face %zu: %d corners", nfaces, faces[at]);
            at++;
            for (int k = 0; k < f->count; k++, at += 4) {
                uint32_t vi = u32(faces + at), v = m->index[f->first + k];
                if (vi != vbase + nn_uv_table_index(&t, v, f->uv) || vi >= (uint32_t)p->nverts)
                    ck_abort_msg("face %zu corner %d: vertex %u", nfaces, k, vi);
                const unsigned char *r = d + 20 * (size_t)vi;
                float uv[2];
                nn_uv_of(m, v, f->uv, uv);
                for (int c = 0; c < 3; c++)
                    if (f32(r + 4 * c) != m->pos[3 * v + (size_t)c]) ck_abort_msg("face %zu corner %d: position", nfaces, k);
                if (f32(r + 12) != uv[0] || f32(r + 16) != uv[1] || !isfinite(uv[0]) || !isfinite(uv[1]))
                    ck_abort_msg("face %zu corner %d: uv", nfaces, k);
            }
            uint32_t mat = u32(faces + at);
            at += 4;
            if ((int)mat >= p->nmats || strcmp(p->mats[mat], m->materials[f->material]))
                ck_abort_msg("face %zu: material_index %u", nfaces, mat);
        }
        vbase += t.count;
        nn_uv_table_free(&t);
    }
    ck_assert_uint_eq(vbase, (size_t)p->nverts);
    ck_assert_uint_eq(nfaces, (size_t)p->nfaces);
    ck_assert_uint_eq(p->data + 20 * (size_t)p->nverts + at, p->len);
}

static void write_ply(const char *path, nn_mesh **ms, int n)
{
    nn_error err = {{0}};
    nn_ply_writer *w = nn_ply_open(path, &err);
    ck_assert_msg(w != NULL, "%s", err.msg);
    for (int i = 0; i < n; i++) ck_assert_msg(nn_ply_write_mesh(w, ms[i], &err) == 0, "%s", err.msg);
    ck_assert_msg(nn_ply_commit(w, &err) == 0, "%s", err.msg);
}

/* ---- tests ----------------------------------------------------------------- */

START_TEST(writes_and_parses_back)
{
    nn_mesh *ms[3] = {sample_a(), nn_mesh_new("empty"), sample_b()};
    write_ply(in_tmp("ship.ply"), ms, 3);
    ply p;
    ply_load(in_tmp("ship.ply"), &p);
    check_layout(&p);
    const char *order[] = {"plate", "cuboid", "cylinder", "wedge"};
    ck_assert_int_eq(p.nmats, 4);
    for (int i = 0; i < 4; i++) {
        ck_assert_str_eq(p.mats[i], order[i]);
        float rgb[3];
        nn_material_color(order[i], rgb);
        for (int k = 0; k < 3; k++) ck_assert_float_eq_tol(p.rgb[i][k], rgb[k], 1e-3f);
    }
    ck_assert_int_eq(p.nfaces, (long)(ms[0]->nfaces + ms[2]->nfaces));
    check_against(&p, ms, 3);
    free(p.file);
    ck_assert_int_eq(count_hidden(), 0);
    for (int i = 0; i < 3; i++) nn_mesh_free(ms[i]);
}
END_TEST

/* Over many seeds, mirrored chunks among them. */
START_TEST(random_scenes)
{
    nn_mesh *ms[5];
    for (int i = 0; i < 5; i++) ms[i] = sample_random((uint64_t)_i + 100, i);
    write_ply(in_tmp("r.ply"), ms, 5);
    ply p;
    ply_load(in_tmp("r.ply"), &p);
    check_layout(&p);
    check_against(&p, ms, 5);
    free(p.file);
    for (int i = 0; i < 5; i++) nn_mesh_free(ms[i]);
}
END_TEST

START_TEST(commit_replaces_abort_keeps)
{
    nn_mesh *m = sample_a();
    spit(in_tmp("ship.ply"), "old");
    nn_ply_writer *w = nn_ply_open(in_tmp("ship.ply"), NULL);
    ck_assert_int_eq(nn_ply_write_mesh(w, m, NULL), 0);
    nn_ply_abort(w);
    assert_file(in_tmp("ship.ply"), "old");
    ck_assert_int_eq(count_hidden(), 0);
    write_ply(in_tmp("ship.ply"), &m, 1);
    ply p;
    ply_load(in_tmp("ship.ply"), &p);
    check_against(&p, &m, 1);
    free(p.file);
    ck_assert_int_eq(count_hidden(), 0);
    nn_mesh_free(m);
}
END_TEST

START_TEST(open_and_commit_failures)
{
    nn_error err = {{0}};
    ck_assert_ptr_null(nn_ply_open(in_tmp("no/such/dir.ply"), &err));
    ck_assert_ptr_nonnull(strstr(err.msg, "dir.ply"));
    nn_mesh *m = sample_b();
    nn_ply_writer *w = nn_ply_open(in_tmp("d.ply"), &err);
    ck_assert_ptr_nonnull(w);
    ck_assert_int_eq(mkdir(in_tmp("d.ply"), 0755), 0); /* in the way of the rename */
    ck_assert_int_eq(nn_ply_write_mesh(w, m, &err), 0);
    ck_assert_int_eq(nn_ply_commit(w, &err), -1);
    ck_assert_ptr_nonnull(strstr(err.msg, "d.ply"));
    ck_assert_int_eq(count_hidden(), 0);
    nn_mesh_free(m);
}
END_TEST

START_TEST(reads_back_triangles)
{
    nn_mesh *ms[2] = {sample_a(), sample_random(3, 1)};
    write_ply(in_tmp("t.ply"), ms, 2);
    nn_tris t;
    nn_error err = {{0}};
    ck_assert_msg(nn_ply_read(in_tmp("t.ply"), &t, &err) == 0, "%s", err.msg);
    size_t tris = 0, corners = 0;
    for (int i = 0; i < 2; i++) sample_counts(ms[i], &tris, &corners);
    ck_assert_uint_eq(t.ntris, tris);
    for (size_t i = 0; i < 3 * t.ntris; i++) ck_assert_uint_lt(t.tri[i], t.nverts);
    for (size_t i = 0; i < t.ntris; i++) ck_assert_int_lt(t.mat[i], t.nmaterials);
    const nn_mesh *a = ms[0];
    for (int k = 0; k < 3; k++)
        for (int c = 0; c < 3; c++)
            ck_assert_float_eq(t.pos[3 * t.tri[k] + (size_t)c], a->pos[3 * a->index[a->faces[0].first + k] + (size_t)c]);
    nn_tris_free(&t);
    nn_mesh_free(ms[0]);
    nn_mesh_free(ms[1]);
}
END_TEST

START_TEST(reader_refuses_broken_files)
{
    nn_mesh *m = sample_a();
    write_ply(in_tmp("t.ply"), &m, 1);
    size_t len = 0;
    char *full = slurp(in_tmp("t.ply"), &len);
    for (size_t cut = 0; cut < len; cut += 1 + cut / 3) {
        FILE *f = fopen(in_tmp("cut.ply"), "wb");
        ck_assert_uint_eq(fwrite(full, 1, cut, f), cut);
        fclose(f);
        nn_tris t;
        nn_error err = {{0}};
        if (nn_ply_read(in_tmp("cut.ply"), &t, &err) != -1) ck_abort_msg("a PLY cut at %zu read", cut);
        if (!strstr(err.msg, "cut.ply")) ck_abort_msg("cut at %zu: '%s'", cut, err.msg);
    }
    nn_tris t;
    nn_error err = {{0}};
    spit(in_tmp("a.ply"), "ply\nformat ascii 1.0\nelement vertex 0\nend_header\n");
    ck_assert_int_eq(nn_ply_read(in_tmp("a.ply"), &t, &err), -1);
    ck_assert_ptr_nonnull(strstr(err.msg, "little-endian"));
    /* An index past the vertices. */
    full[len - 5] = (char)0x7f; /* the high byte of the last index */
    FILE *f = fopen(in_tmp("bad.ply"), "wb");
    fwrite(full, 1, len, f);
    fclose(f);
    ck_assert_int_eq(nn_ply_read(in_tmp("bad.ply"), &t, &err), -1);
    ck_assert_ptr_nonnull(strstr(err.msg, "out of range"));
    free(full);
    nn_mesh_free(m);
}
END_TEST

static Suite *ply_suite(void)
{
    Suite *s = suite_create("ply");
    TCase *tc = tcase_create("writer");
    tcase_add_checked_fixture(tc, make_tmpdir, remove_tmpdir);
    tcase_add_test(tc, writes_and_parses_back);
    tcase_add_loop_test(tc, random_scenes, 0, 12);
    tcase_add_test(tc, commit_replaces_abort_keeps);
    tcase_add_test(tc, open_and_commit_failures);
    tcase_add_test(tc, reads_back_triangles);
    tcase_add_test(tc, reader_refuses_broken_files);
    tcase_set_timeout(tc, 60);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(ply_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
