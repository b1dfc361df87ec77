/* Check suite for nn_out: format names and extensions, and one writer API
 * over OBJ, glb and PLY, each atomic, each rendered back for a preview. */
#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nn_out.h"

#include "sample_meshes.h"
#include "scratch.h"

START_TEST(formats_by_name_and_path)
{
    ck_assert_int_eq(nn_out_format_by_name("obj"), NN_FORMAT_OBJ);
    ck_assert_int_eq(nn_out_format_by_name("glb"), NN_FORMAT_GLB);
    ck_assert_int_eq(nn_out_format_by_name("ply"), NN_FORMAT_PLY);
    const char *bad[] = {"", "OBJ", "gltf", "stl", "glb ", NULL};
    for (int i = 0; i < 6; i++) ck_assert_int_eq(nn_out_format_by_name(bad[i]), -1);
    ck_assert_int_eq(nn_out_format_by_path("ship.obj"), NN_FORMAT_OBJ);
    ck_assert_int_eq(nn_out_format_by_path("out/ship.glb"), NN_FORMAT_GLB);
    ck_assert_int_eq(nn_out_format_by_path("a.b/ship.ply"), NN_FORMAT_PLY);
    const char *none[] = {"ship", "ship.gltf", "ship.GLB", ".obj", "dir/.ply", "ship.obj/", "ship.objx", NULL};
    for (int i = 0; i < 8; i++) ck_assert_int_eq(nn_out_format_by_path(none[i]), -1);
    for (int f = 0; f < NN_FORMATS; f++) {
        char path[32];
        snprintf(path, sizeof path, "x%s", nn_out_format_ext(f));
        ck_assert_int_eq(nn_out_format_by_path(path), f);
        ck_assert_int_eq(nn_out_format_by_name(nn_out_format_name(f)), f);
        ck_assert_ptr_nonnull(strstr(nn_out_format_names(), nn_out_format_name(f)));
    }
}
END_TEST

/* Each format through the front: written, renamed into place with nothing
 * hidden left, and rendered back. */
START_TEST(each_format_writes_and_renders)
{
    int f = _i;
    char path[64], png[64];
    snprintf(path, sizeof path, "ship%s", nn_out_format_ext(f));
    snprintf(png, sizeof png, "ship-%s.png", nn_out_format_name(f));
    nn_mesh *ms[2] = {sample_a(), sample_b()};
    nn_error err = {{0}};
    nn_out_writer *w = nn_out_open(in_tmp(path), f, 4, &err);
    ck_assert_msg(w != NULL, "%s", err.msg);
    for (int i = 0; i < 2; i++) ck_assert_msg(nn_out_write_mesh(w, ms[i], &err) == 0, "%s", err.msg);
    ck_assert_msg(nn_out_commit(w, &err) == 0, "%s", err.msg);
    ck_assert_int_eq(access(in_tmp(path), F_OK), 0);
    ck_assert_int_eq(access(in_tmp("ship.mtl"), F_OK), f == NN_FORMAT_OBJ ? 0 : -1); /* only OBJ has an MTL */
    ck_assert_int_eq(count_hidden(), 0);
    char full[512];
    snprintf(full, sizeof full, "%s", in_tmp(path));
    nn_render_opts ro = {.width = 64, .height = 48, .samples = 1, .view = "iso", .quiet = 1};
    ck_assert_msg(nn_out_render(full, f, in_tmp(png), &ro, &err) == 0, "%s", err.msg);
    size_t len = 0;
    char *img = slurp(in_tmp(png), &len);
    ck_assert_ptr_nonnull(img);
    ck_assert_uint_gt(len, 8);
    ck_assert_int_eq(memcmp(img, "\x89PNG", 4), 0);
    free(img);
    nn_mesh_free(ms[0]);
    nn_mesh_free(ms[1]);
}
END_TEST

START_TEST(abort_and_bad_arguments)
{
    nn_error err = {{0}};
    ck_assert_ptr_null(nn_out_open(in_tmp("x.obj"), 7, 4, &err));
    ck_assert_ptr_null(nn_out_open(in_tmp("x.obj"), NN_FORMAT_OBJ, 10, &err));
    ck_assert_ptr_nonnull(strstr(err.msg, "precision"));
    for (int f = 0; f < NN_FORMATS; f++) {
        nn_mesh *m = sample_a();
        nn_out_writer *w = nn_out_open(in_tmp("gone.out"), f, 4, &err);
        ck_assert_ptr_nonnull(w);
        ck_assert_int_eq(nn_out_write_mesh(w, m, &err), 0);
        nn_out_abort(w);
        ck_assert_int_eq(access(in_tmp("gone.out"), F_OK), -1);
        ck_assert_int_eq(count_hidden(), 0);
        ck_assert_ptr_null(nn_out_open(in_tmp("no/dir/x.out"), f, 4, &err));
        nn_mesh_free(m);
    }
    nn_out_abort(NULL);
}
END_TEST

static Suite *out_suite(void)
{
    Suite *s = suite_create("out");
    TCase *tc = tcase_create("front");
    tcase_add_checked_fixture(tc, make_tmpdir, remove_tmpdir);
    tcase_add_test(tc, formats_by_name_and_path);
    tcase_add_loop_test(tc, each_format_writes_and_renders, 0, NN_FORMATS);
    tcase_add_test(tc, abort_and_bad_arguments);
    tcase_set_timeout(tc, 60);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(out_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
