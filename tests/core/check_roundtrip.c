/* What nn_obj writes, read back by tinyobjloader (what other tools use), is
 * the mesh within the precision: every coordinate within half a unit of the
 * last decimal written (plus float rounding), every face with its corners in
 * order, over many random meshes, transforms (mirrored ones too) and every
 * precision 0 to 6. */
#include <check.h>
#include <math.h>
#include <stdlib.h>

#include "nn_mesh.h"
#include "nn_obj.h"
#include "nn_part_obj.h"
#include "nn_rng.h"
#include "scratch.h"

/* Random boxes, wedges and cylinders under a random (sometimes mirrored) transform. */
static nn_mesh *random_mesh(nn_rng *r, double scale)
{
    nn_mesh *m = nn_mesh_new("piece");
    ck_assert_ptr_nonnull(m);
    double sx = nn_rng_float(r) < 0.5 ? -1 : 1;
    nn_xform xf = {{scale * (nn_rng_float(r) - 0.5), scale * nn_rng_float(r), -scale * nn_rng_float(r)},
                   {sx, 0, 0}, {0, 0, -1}, {0, sx, 0}, sx < 0};
    nn_mesh_set_xform(m, xf);
    int mat = nn_mesh_material(m, "cuboid");
    for (int i = 0; i < 40; i++) {
        double u = scale * nn_rng_float(r), v = scale * nn_rng_float(r), w = 0.01 + nn_rng_float(r);
        nn_rect rc = {u, v, u + w, v + w * (0.5 + nn_rng_float(r))};
        double h = 0.001 + nn_rng_float(r);
        int kind = (int)nn_rng_int(r, 0, 2);
        int rc_ok = kind == 0   ? nn_mesh_cuboid(m, rc, 0, h, mat, NULL)
                    : kind == 1 ? nn_mesh_wedge(m, rc, 0.1, h, NN_SIDE_U1, mat, NULL)
                                : nn_mesh_cylinder(m, rc, 0, h, 12, mat, NULL);
        ck_assert_int_eq(rc_ok, 0);
    }
    return m;
}

static void compare(const nn_mesh *m, const nn_part_obj *o, int precision)
{
    ck_assert_uint_eq(o->nverts, m->nverts);
    ck_assert_uint_eq(o->nfaces, m->nfaces);
    double tol = 0.5 * pow(10, -precision);
    for (size_t i = 0; i < 3 * m->nverts; i++) {
        double want = m->pos[i], got = o->pos[i];
        ck_assert_msg(fabs(got - want) <= tol + 1e-6 * (1 + fabs(want)), "coordinate %zu: %.9g read back as %.9g at %d decimals",
                      i, want, got, precision);
    }
    size_t k = 0;
    for (size_t f = 0; f < m->nfaces; f++) {
        ck_assert_uint_eq(o->counts[f], m->faces[f].count);
        for (int c = 0; c < m->faces[f].count; c++, k++) ck_assert_uint_eq(o->index[k], m->index[m->faces[f].first + c]);
    }
}

START_TEST(tinyobjloader_reads_what_was_written)
{
    make_tmpdir();
    nn_rng r;
    nn_rng_init(&r, 99, "roundtrip", "meshes");
    for (int trial = 0; trial < 28; trial++) {
        int precision = trial % 7;
        double scale = trial % 2 ? 1000.0 : 10.0;
        nn_mesh *m = random_mesh(&r, scale);
        nn_error err = {{0}};
        nn_obj_writer *w = nn_obj_open(in_tmp("rt.obj"), precision, &err);
        ck_assert_msg(w != NULL, "%s", err.msg);
        ck_assert_int_eq(nn_obj_write_mesh(w, m, &err), 0);
        ck_assert_msg(nn_obj_commit(w, &err) == 0, "%s", err.msg);
        nn_part_obj o;
        char msg[512];
        ck_assert_msg(nn_part_obj_read(in_tmp("rt.obj"), 10000000, &o, msg, sizeof msg) == 0, "%s", msg);
        compare(m, &o, precision);
        nn_part_obj_free(&o);
        nn_mesh_free(m);
    }
    remove_tmpdir();
}
END_TEST

int main(void)
{
    Suite *s = suite_create("roundtrip");
    TCase *tc = tcase_create("tinyobjloader");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, tinyobjloader_reads_what_was_written);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
