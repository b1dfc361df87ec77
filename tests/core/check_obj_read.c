/* Check suite for nn_obj_read: the parallel OBJ reader gives the triangles,
 * floats, materials and colours of the one-thread reader it replaced
 * (obj_read_old.h), whatever the thread count and however the file is cut
 * into ranges, and names the same line when a file is wrong. */
#include <check.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nn_obj.h"
#include "obj_read_old.h"
#include "scratch.h"

/* Thread counts and range sizes every file is read with: one range, and
 * ranges cut inside nearly every line. */
static const int THREADS[] = {1, 2, 3, 7};
static const size_t SPLITS[] = {(size_t)8 << 20, 1, 7, 64, 1000};

static void write_text(const char *path, const char *text, size_t n)
{
    FILE *f = fopen(path, "wb");
    ck_assert_ptr_nonnull(f);
    ck_assert_uint_eq(fwrite(text, 1, n, f), n);
    ck_assert_int_eq(fclose(f), 0);
}

static void expect_same(const nn_tris *a, const nn_tris *b, const char *what)
{
    ck_assert_msg(a->nverts == b->nverts, "%s: %zu vertices, want %zu", what, a->nverts, b->nverts);
    ck_assert_msg(a->ntris == b->ntris, "%s: %zu triangles, want %zu", what, a->ntris, b->ntris);
    ck_assert_msg(a->nmaterials == b->nmaterials, "%s: %d materials, want %d", what, a->nmaterials, b->nmaterials);
    ck_assert_msg(!memcmp(a->pos, b->pos, 12 * a->nverts), "%s: other floats", what);
    ck_assert_msg(!memcmp(a->tri, b->tri, 12 * a->ntris), "%s: other indices", what);
    ck_assert_msg(!memcmp(a->mat, b->mat, 2 * a->ntris), "%s: other materials", what);
    ck_assert_msg(!memcmp(a->rgb, b->rgb, sizeof *a->rgb * (size_t)a->nmaterials), "%s: other colours", what);
}

static int has_nul(const char *path)
{
    FILE *f = fopen(path, "rb");
    ck_assert_ptr_nonnull(f);
    int c, nul = 0;
    while (!nul && (c = getc(f)) != EOF) nul = c == 0;
    fclose(f);
    return nul;
}

/* `path` read by the old reader and by the new one at every thread count and
 * split: the same triangles, or the same failure naming the same line. */
static void expect_as_old(const char *path)
{
    nn_tris old, t;
    nn_error oe = {{0}}, e = {{0}};
    int orc = old_obj_read(path, &old, &oe);
    if (has_nul(path)) { /* where the old reader stopped, the new one refuses */
        ck_assert_msg(nn_obj_read(path, &t, &e) == -1 && strstr(e.msg, "a NUL byte"), "%s: %s", path, e.msg);
        if (orc == 0) nn_tris_free(&old);
        return;
    }
    for (size_t s = 0; s < sizeof SPLITS / sizeof *SPLITS; s++)
        for (size_t k = 0; k < sizeof THREADS / sizeof *THREADS; k++) {
            char what[600];
            snprintf(what, sizeof what, "%s, %d threads, ranges of %zu bytes", path, THREADS[k], SPLITS[s]);
            int rc = nn_obj_read_split(path, THREADS[k], SPLITS[s], &t, &e);
            ck_assert_msg(rc == orc, "%s: %d (%s), the old reader %d (%s)", what, rc, e.msg, orc, oe.msg);
            if (rc == 0) {
                expect_same(&t, &old, what);
                nn_tris_free(&t);
            } else {
                /* The old message, with what is wrong after it. */
                ck_assert_msg(!strncmp(e.msg, oe.msg, strlen(oe.msg)), "%s: '%s', the old reader '%s'", what, e.msg,
                              oe.msg);
            }
        }
    if (orc == 0) nn_tris_free(&old);
}

static void expect_text_as_old(const char *text)
{
    write_text(in_tmp("t.obj"), text, strlen(text));
    expect_as_old(in_tmp("t.obj"));
}

START_TEST(small_files)
{
    make_tmpdir();
    static const char mtl[] = "newmtl red\nKd 1 0 0\n\nnewmtl blue\n  Kd 0 0 1.5 # over\nnewmtl grey\nKd 0.25\n";
    write_text(in_tmp("t.mtl"), mtl, strlen(mtl));
    /* Polygons, negative and v/vt/vn indices, CRLF, materials, comments. */
    expect_text_as_old("# test\r\nmtllib t.mtl\r\n"
                       "v -2 0 -1\nv 0 0 -1\nv 0 0 1\nv -2 0 1\n"
                       "v 0 0 -1\nv 2 0 -1\nv 2 0 1\nv 0 0 1\n"
                       "vn 0 1 0\nvt 0 0\n"
                       "usemtl red\nf -8/1/1 -5/1/1 -6/1/1 -7/1/1\r\n"
                       "usemtl blue\nf 5//1 8//1 7//1\nf 5 7 6 # comment\n"
                       "usemtl red\r\nf 1/1 2/1 3/1 4/1 5/1 6/1\n");
    /* No newline at the end; tabs; a w; trailing junk after 3 numbers. */
    expect_text_as_old("v\t1 2 3 1\nv 4 5 6x\nv 7 8 9\nf 1 2 3");
    expect_text_as_old("v 1 2 3\r\nv 4 5 6\r\nv 7 8 9\r\nf 1 2 3\r\n");
    /* Every form of a number strtof takes. */
    expect_text_as_old("v +1.5 -.25 5.\nv 1e3 -2.5E-2 0x1p3\nv 123456789012345678901234 0.1000000000000000055511151231257827 "
                       "1e-40\nv 3.4028234e38 -0 0.000000000000000000000000000001\nf 1 2 3 4\n");
    /* usemtl before any face, an empty name (the default), names repeated;
     * o, g, s, l lines; keywords that are not (vx, fo, "v" alone). */
    expect_text_as_old("usemtl grey\nusemtl\no a\ng b c\ns 1\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvx 1\nfo 1 2 3\nv\nf\n"
                       "f 1 2 3\nusemtl   \nf 3 2 1\nusemtl grey # c\nf 1 3 2\nl 1 2\n");
    /* A second mtllib is not read; a material the MTL lacks stays grey. */
    expect_text_as_old("mtllib t.mtl\nmtllib none.mtl\nusemtl nothere\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    expect_text_as_old("mtllib\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    /* Indices: the last vertex by -1, a face before later vertices. */
    expect_text_as_old("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 1 1 0\nf 2 4 3\nf -1 -2 -3 -4\n");
    remove_tmpdir();
}
END_TEST

/* Files of other tools and of nurnie's kitbash library, from the tests' data. */
static int scan_dir(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return 0;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        size_t len = strlen(e->d_name);
        if (len < 5 || strcmp(e->d_name + len - 4, ".obj")) continue;
        char p[1024];
        snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
        expect_as_old(p);
        n++;
    }
    closedir(d);
    return n;
}

START_TEST(data_files)
{
    int n = scan_dir(NN_TEST_DATA "/hulls") + scan_dir(NN_TEST_DATA "/kitbash") + scan_dir(NN_TEST_DATA "/kitbash/bad") +
            scan_dir(NN_TEST_DATA "/../../kitbash") + scan_dir(NN_TEST_DATA "/meshes/bad");
    ck_assert_msg(n >= 10, "only %d OBJ files found", n);
}
END_TEST

/* A file of many ranges: relative corners reaching back across them, a
 * material in use from one range into the next, nurnie-like lines. */
START_TEST(many_ranges)
{
    make_tmpdir();
    size_t cap = 4 << 20, n = 0;
    char *buf = malloc(cap);
    ck_assert_ptr_nonnull(buf);
    n += (size_t)snprintf(buf + n, cap - n, "# nurnie\nmtllib t.mtl\n");
    unsigned x = 1;
    for (int q = 0; n + 4096 < cap; q++) {
        n += (size_t)snprintf(buf + n, cap - n, "o part.%d\n", q);
        for (int k = 0; k < 4; k++) {
            x = x * 1103515245u + 12345u;
            n += (size_t)snprintf(buf + n, cap - n, "v %d.%04u %u -%u.%u\nvt 0.%u 1\n", q, x % 10000, x % 7, x % 1000,
                                  x % 13, x % 9999);
        }
        if (q % 5 == 0) n += (size_t)snprintf(buf + n, cap - n, "usemtl m%d\n", q % 3);
        if (q % 2) n += (size_t)snprintf(buf + n, cap - n, "f -4/-4 -3/-3 -2/-2 -1/-1\r\n");
        else n += (size_t)snprintf(buf + n, cap - n, "f %d/1 %d/2 %d/3\nf -1 -3 -2\n", 4 * q + 1, 4 * q + 2, 4 * q + 4);
    }
    write_text(in_tmp("big.obj"), buf, n);
    write_text(in_tmp("t.mtl"), "newmtl m1\nKd 0.5 0.25 1\n", strlen("newmtl m1\nKd 0.5 0.25 1\n"));
    nn_tris old, t;
    nn_error err = {{0}};
    ck_assert_msg(old_obj_read(in_tmp("big.obj"), &old, &err) == 0, "%s", err.msg);
    static const size_t splits[] = {100000, 4096, 333};
    for (size_t s = 0; s < sizeof splits / sizeof *splits; s++)
        for (int threads = 1; threads <= 4; threads++) {
            ck_assert_msg(nn_obj_read_split(in_tmp("big.obj"), threads, splits[s], &t, &err) == 0, "%s", err.msg);
            expect_same(&t, &old, "many ranges");
            nn_tris_free(&t);
        }
    /* nn_obj_read itself: its default ranges, every core. */
    ck_assert_msg(nn_obj_read(in_tmp("big.obj"), &t, &err) == 0, "%s", err.msg);
    expect_same(&t, &old, "nn_obj_read");
    nn_tris_free(&t);
    nn_tris_free(&old);
    free(buf);
    remove_tmpdir();
}
END_TEST

/* Each wrong file: the old reader's message (file, line, kind) and, after
 * it, what is wrong; at every split, so that the fault is found in a later
 * range and across ranges. */
static void expect_bad_from(const char *text, size_t n, const char *want, size_t min_split)
{
    write_text(in_tmp("bad.obj"), text, n);
    for (size_t s = 0; s < sizeof SPLITS / sizeof *SPLITS; s++)
        for (int threads = 1; threads <= 3 && SPLITS[s] >= min_split; threads++) {
            nn_tris t;
            nn_error e = {{0}};
            ck_assert_msg(nn_obj_read_split(in_tmp("bad.obj"), threads, SPLITS[s], &t, &e) == -1, "'%s' was read", text);
            ck_assert_msg(strstr(e.msg, in_tmp("bad.obj")) && strstr(e.msg, want), "'%s' lacks '%s'", e.msg, want);
            ck_assert_msg(!strchr(e.msg, '\n'), "'%s': more than a line", e.msg);
        }
}

static void expect_bad(const char *text, size_t n, const char *want) { expect_bad_from(text, n, want, 0); }

START_TEST(bad_files)
{
    make_tmpdir();
    static const char *const cases[][2] = {
        {"", "bad.obj: no faces to render"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\n", ": no faces to render"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", ":4: malformed f line: a corner's vertex is not there (index 4 with 3"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", ":4: malformed f line: a corner's vertex"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", ":4: malformed f line: a corner's vertex is not there (index -4 with 3"},
        {"v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n", ":3: malformed f line: a corner's vertex"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n", ":4: malformed f line: a corner's vertex"},
        {"v 0 0\nv 1 0 0\n", ":1: malformed v line: fewer than 3 coordinates"},
        {"v 0 0 # 0\n", ":1: malformed v line: fewer than 3"},
        {"v 0 0 0\nv 1 0 0\nf 1 2\n", ":3: malformed f line: fewer than 3 corners"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", ":4: malformed f line: a corner is not a vertex index"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3#\n", ":4: malformed f line: a corner is not"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3,\n", ":4: malformed f line: a corner is not"},
        {"v 0 0 nan\n", ":1: malformed v line: a coordinate is not a finite number"},
        {"v 0 0 inf\n", ":1: malformed v line: a coordinate is not a finite"},
        {"v 0 0 1e39\n", ":1: malformed v line: a coordinate is not a finite"},
        {"v 0 0 0\nv 1 ,0 0\n", ":2: malformed v line: a coordinate is not a number"},
        {"# a\r\n# b\r\nv 1 2 3\r\nv 1 2 3\r\nv 1 2 3\r\nf 1 2 3\r\nf 1 2 3 4\r\n", ":7: malformed f line"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        expect_bad(cases[i][0], strlen(cases[i][0]), cases[i][1]);
        expect_text_as_old(cases[i][0]); /* and the old message starts the new one */
    }
    /* A NUL byte: not a text file (the old reader stopped reading there). */
    static const char nul[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nv 0\0 0 0\n";
    expect_bad(nul, sizeof nul - 1, ":5: a NUL byte: not a text OBJ file");
    /* A fault far into a file of many ranges is named by its line. */
    size_t cap = 200000, n = 0;
    char *big = malloc(cap);
    ck_assert_ptr_nonnull(big);
    int line = 0;
    while (n + 100 < cap) n += (size_t)snprintf(big + n, cap - n, "v %d 0 0\n", line++);
    n += (size_t)snprintf(big + n, cap - n, "f 1 2 %d\n", line + 1);
    char want[64];
    snprintf(want, sizeof want, ":%d: malformed f line", line + 1);
    expect_bad_from(big, n, want, 64);
    free(big);
    remove_tmpdir();
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("obj_read");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, small_files);
    tcase_add_test(tc, data_files);
    tcase_add_test(tc, many_ranges);
    tcase_add_test(tc, bad_files);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
