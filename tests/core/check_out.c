/* Check suite for nn_format and nn_out: the table of formats (lookups, the
 * lists users see, every row whole), and one writer over its rows, each
 * atomic, each read back and rendered for a preview. */
#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nn_out.h"
#include "nn_preview.h"

#include "sample_meshes.h"
#include "scratch.h"

START_TEST(formats_by_name_and_path)
{
    ck_assert_ptr_eq(nn_format_by_name("obj"), &nn_format_obj);
    ck_assert_ptr_eq(nn_format_by_name("glb"), &nn_format_glb);
    ck_assert_ptr_eq(nn_format_by_name("ply"), &nn_format_ply);
    const char *bad[] = {"", "OBJ", "gltf", "stl", "glb ", NULL};
    for (int i = 0; i < 6; i++) ck_assert_ptr_null(nn_format_by_name(bad[i]));
    ck_assert_ptr_eq(nn_format_by_path("ship.obj"), &nn_format_obj);
    ck_assert_ptr_eq(nn_format_by_path("out/ship.glb"), &nn_format_glb);
    ck_assert_ptr_eq(nn_format_by_path("a.b/ship.ply"), &nn_format_ply);
    const char *none[] = {"ship", "ship.gltf", "ship.GLB", ".obj", "dir/.ply", "ship.obj/", "ship.objx", NULL};
    for (int i = 0; i < 8; i++) ck_assert_ptr_null(nn_format_by_path(none[i]));
    char bar[128], or[128], exts[128];
    nn_format_list(bar, sizeof bar, NN_LIST_BAR, 0);
    nn_format_list(or, sizeof or, NN_LIST_OR, 0);
    nn_format_list(exts, sizeof exts, NN_LIST_EXTS, 0);
    ck_assert_str_eq(bar, "obj|glb|ply");
    ck_assert_str_eq(or, "obj, glb or ply");
    ck_assert_str_eq(exts, ".obj, .glb or .ply");
    char cut[4];
    ck_assert_str_eq(nn_format_list(cut, sizeof cut, NN_LIST_BAR, 0), "obj"); /* cut, and terminated */
    ck_assert_str_eq(nn_format_list(cut, sizeof cut, NN_LIST_OR, 1), "glb");
    ck_assert_int_ge(nn_format_count(), 3);
    ck_assert_ptr_null(nn_format_at(nn_format_count()));
    ck_assert_ptr_null(nn_format_at(-1));
    for (int i = 0; i < nn_format_count(); i++) {
        const nn_format *f = nn_format_at(i);
        char path[32];
        snprintf(path, sizeof path, "x%s", f->ext);
        ck_assert_ptr_eq(nn_format_by_path(path), f);
        ck_assert_ptr_eq(nn_format_by_name(f->name), f);
        ck_assert_ptr_nonnull(strstr(bar, f->name));
        /* Every row is whole: a writer and a reader for previews. */
        ck_assert(f->open && f->write_mesh && f->commit && f->abort && f->read && f->help && *f->help);
        ck_assert_int_eq(f->ext[0], '.');
        for (int j = 0; j < i; j++) ck_assert_str_ne(nn_format_at(j)->name, f->name);
        if (f->chunks) ck_assert(f->chunks->chunk_new && f->chunks->chunk_format && f->chunks->chunk_free &&
                                 f->chunks->account && f->chunks->file);
    }
}
END_TEST

/* Each format through the front: written, renamed into place with nothing
 * hidden left, and rendered back. */
START_TEST(each_format_writes_and_renders)
{
    const nn_format *f = nn_format_at(_i);
    char path[64], png[64];
    snprintf(path, sizeof path, "ship%s", f->ext);
    snprintf(png, sizeof png, "ship-%s.png", f->name);
    nn_mesh *ms[2] = {sample_a(), sample_b()};
    nn_error err = {{0}};
    nn_out_writer *w = nn_out_open(in_tmp(path), f, &(nn_format_opts){.precision = 4}, &err);
    ck_assert_msg(w != NULL, "%s", err.msg);
    for (int i = 0; i < 2; i++) ck_assert_msg(nn_out_write_mesh(w, ms[i], &err) == 0, "%s", err.msg);
    ck_assert_msg(nn_out_commit(w, &err) == 0, "%s", err.msg);
    ck_assert_int_eq(access(in_tmp(path), F_OK), 0);
    ck_assert_int_eq(access(in_tmp("ship.mtl"), F_OK), f == &nn_format_obj ? 0 : -1); /* only OBJ has an MTL */
    ck_assert_int_eq(count_hidden(), 0);
    char full[512];
    snprintf(full, sizeof full, "%s", in_tmp(path));
    nn_render_opts ro = {.width = 64, .height = 48, .samples = 1, .view = "iso", .quiet = 1};
    ck_assert_msg(nn_preview_file(full, in_tmp(png), &ro, &err) == 0, "%s", err.msg);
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
    ck_assert_ptr_null(nn_out_open(in_tmp("x.obj"), NULL, NULL, &err));
    ck_assert_ptr_null(nn_out_open(in_tmp("x.obj"), &nn_format_obj, &(nn_format_opts){.precision = 10}, &err));
    ck_assert_ptr_nonnull(strstr(err.msg, "precision"));
    /* Instances only where the row keeps them, and the message names those. */
    for (int i = 0; i < nn_format_count(); i++) {
        const nn_format *f = nn_format_at(i);
        nn_out_writer *w = nn_out_open(in_tmp("i.out"), f, &(nn_format_opts){.instances = 1}, &err);
        ck_assert_int_eq(w != NULL, f->instances);
        if (!w) ck_assert_msg(strstr(err.msg, "only glb output keeps instances") != NULL, "%s", err.msg);
        nn_out_abort(w);
    }
    for (int i = 0; i < nn_format_count(); i++) {
        const nn_format *f = nn_format_at(i);
        nn_mesh *m = sample_a();
        nn_out_writer *w = nn_out_open(in_tmp("gone.out"), f, NULL, &err);
        ck_assert_ptr_nonnull(w);
        ck_assert_int_eq(nn_out_write_mesh(w, m, &err), 0);
        nn_out_abort(w);
        ck_assert_int_eq(access(in_tmp("gone.out"), F_OK), -1);
        ck_assert_int_eq(count_hidden(), 0);
        ck_assert_ptr_null(nn_out_open(in_tmp("no/dir/x.out"), f, NULL, &err));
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
    tcase_add_loop_test(tc, each_format_writes_and_renders, 0, nn_format_count());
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
