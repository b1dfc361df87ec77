/* Check suite for the style colours of nn_mesh (nn_mesh_set_color,
 * nn_mesh_color) and their way into the MTL that nn_obj writes. */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nn_mesh.h"
#include "nn_obj.h"

#include "scratch.h"

static void cube_in(nn_mesh *m, const char *material)
{
    nn_rect r = {0, 0, 1, 1};
    ck_assert_int_eq(nn_mesh_cuboid(m, r, 0, 1, nn_mesh_material(m, material), NULL), 0);
}

START_TEST(a_set_colour_wins_over_the_palette)
{
    nn_mesh *m = nn_mesh_new("a");
    ck_assert_ptr_nonnull(m);
    int plate = nn_mesh_material(m, "plate");
    float before[3], rgb[3], palette[3];
    nn_mesh_color(m, plate, before);
    nn_material_color("plate", palette);
    ck_assert_float_eq(before[0], palette[0]);
    const float dark[3] = {0.1f, 0.2f, 0.3f};
    ck_assert_int_eq(nn_mesh_set_color(m, "plate", dark), 0);
    nn_mesh_color(m, plate, rgb);
    ck_assert_float_eq(rgb[0], 0.1f);
    ck_assert_float_eq(rgb[1], 0.2f);
    ck_assert_float_eq(rgb[2], 0.3f);
    /* A colour for a name not used yet interns it; the others keep theirs. */
    const float brass[3] = {0.8f, 0.63f, 0.27f};
    ck_assert_int_eq(nn_mesh_set_color(m, "brass", brass), 0);
    int b = nn_mesh_material(m, "brass");
    ck_assert_int_gt(b, plate);
    nn_mesh_color(m, b, rgb);
    ck_assert_float_eq(rgb[1], 0.63f);
    int cub = nn_mesh_material(m, "cuboid");
    nn_mesh_color(m, cub, rgb);
    nn_material_color("cuboid", palette);
    ck_assert_float_eq(rgb[2], palette[2]);
    nn_mesh_free(m);
}
END_TEST

START_TEST(bad_colours_and_names_are_refused)
{
    nn_mesh *m = nn_mesh_new("a");
    const float over[3] = {0.5f, 1.5f, 0.5f}, under[3] = {-0.1f, 0, 0}, nan[3] = {0, NAN, 0};
    const float ok[3] = {0, 1, 0.5f};
    ck_assert_int_eq(nn_mesh_set_color(m, "x", over), -1);
    ck_assert_int_eq(nn_mesh_set_color(m, "x", under), -1);
    ck_assert_int_eq(nn_mesh_set_color(m, "x", nan), -1);
    ck_assert_int_eq(nn_mesh_set_color(m, "bad name", ok), -1);
    ck_assert_int_eq(nn_mesh_set_color(m, "", ok), -1);
    ck_assert_int_eq(m->nmaterials, 0);
    ck_assert_int_eq(nn_mesh_set_color(m, "x", ok), 0);
    nn_mesh_free(m);
}
END_TEST

/* The Kd of a material in an MTL text, or -1 when it has none. */
static float kd_of(const char *mtl, const char *name, int k)
{
    char key[96];
    snprintf(key, sizeof key, "newmtl %s\nKd ", name);
    const char *p = strstr(mtl, key);
    if (!p) return -1;
    p += strlen(key);
    float v[3];
    if (sscanf(p, "%f %f %f", &v[0], &v[1], &v[2]) != 3) return -1;
    return v[k];
}

START_TEST(the_mtl_takes_the_colour_of_the_first_chunk)
{
    make_tmpdir();
    nn_mesh *a = nn_mesh_new("a"), *b = nn_mesh_new("b");
    const float red[3] = {0.9f, 0.1f, 0.1f}, blue[3] = {0.1f, 0.1f, 0.9f};
    ck_assert_int_eq(nn_mesh_set_color(a, "paint", red), 0);
    ck_assert_int_eq(nn_mesh_set_color(b, "paint", blue), 0);
    cube_in(a, "paint");
    cube_in(a, "plate");
    cube_in(b, "paint");
    ck_assert_int_eq(nn_mesh_set_color(b, "unused", blue), 0);
    nn_error err;
    nn_obj_writer *w = nn_obj_open(in_tmp("c.obj"), 4, &err);
    ck_assert_ptr_nonnull(w);
    ck_assert_int_eq(nn_obj_write_mesh(w, a, &err), 0);
    ck_assert_int_eq(nn_obj_write_mesh(w, b, &err), 0);
    ck_assert_int_eq(nn_obj_commit(w, &err), 0);
    char *mtl = slurp(in_tmp("c.mtl"), NULL);
    ck_assert_ptr_nonnull(mtl);
    ck_assert_float_eq_tol(kd_of(mtl, "paint", 0), 0.9f, 1e-4f);
    ck_assert_float_eq_tol(kd_of(mtl, "paint", 2), 0.1f, 1e-4f);
    float palette[3];
    nn_material_color("plate", palette);
    ck_assert_float_eq_tol(kd_of(mtl, "plate", 1), palette[1], 1e-4f);
    ck_assert_ptr_null(strstr(mtl, "newmtl unused")); /* no face uses it */
    free(mtl);
    nn_mesh_free(a);
    nn_mesh_free(b);
    remove_tmpdir();
}
END_TEST

int main(void)
{
    Suite *s = suite_create("mesh_color");
    TCase *tc = tcase_create("colours");
    tcase_add_test(tc, a_set_colour_wins_over_the_palette);
    tcase_add_test(tc, bad_colours_and_names_are_refused);
    tcase_add_test(tc, the_mtl_takes_the_colour_of_the_first_chunk);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
