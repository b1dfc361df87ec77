/* check_proto: solids as noted by nn_mesh, and their unit shapes placed by
 * nn_proto_trs landing exactly on the faces the chunk holds. */
#include <check.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_part.h"
#include "nn_proto.h"

#include "sample_meshes.h"

static void rotate(const float q[4], const double p[3], double out[3])
{
    double x = q[0], y = q[1], z = q[2], w = q[3];
    double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                      {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                      {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    for (int i = 0; i < 3; i++) out[i] = r[i][0] * p[0] + r[i][1] * p[1] + r[i][2] * p[2];
}

/* Solid s of chunk m against its unit shape placed by nn_proto_trs: the same
 * faces, corner for corner (a mirrored chunk stores its corners backwards). */
static void check_solid(const nn_mesh *m, const nn_solid *s)
{
    float t[3], q[4], sc[3];
    ck_assert_int_eq(nn_proto_trs(m, s, t, q, sc), 0);
    ck_assert_float_eq_tol(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1, 1e-6);
    nn_mesh *u = nn_mesh_new("unit");
    ck_assert_int_eq(nn_mesh_material(u, "x"), 0);
    nn_error err = {{0}};
    ck_assert_msg(nn_proto_build(u, s, 0, &err) == 0, "%s", err.msg);
    ck_assert_uint_eq(u->nfaces, s->nfaces);
    ck_assert_uint_eq(u->nsolids, 1);
    ck_assert(nn_proto_same(&u->solids[0], s));
    double tol = 1e-5 * (1 + fabs(t[0]) + fabs(t[1]) + fabs(t[2]) + fabs(sc[0]) + fabs(sc[1]) + fabs(sc[2]));
    for (size_t f = 0; f < s->nfaces; f++) {
        const nn_face *a = &m->faces[s->first_face + f], *b = &u->faces[f];
        ck_assert_int_eq(a->count, b->count);
        ck_assert_int_eq(a->material, s->material);
        for (int k = 0; k < a->count; k++) {
            int kb = m->xf.flip ? a->count - 1 - k : k;
            const float *pa = m->pos + 3 * (size_t)m->index[a->first + k];
            const float *pb = u->pos + 3 * (size_t)u->index[b->first + kb];
            double scaled[3] = {pb[0] * sc[0], pb[1] * sc[1], pb[2] * sc[2]}, w[3];
            rotate(q, scaled, w);
            for (int c = 0; c < 3; c++) ck_assert_double_eq_tol(pa[c], w[c] + t[c], tol);
        }
    }
    nn_mesh_free(u);
}

/* Solids in order, each with a run of faces of its own. */
static void check_chunk(const nn_mesh *m)
{
    size_t next = 0, covered = 0;
    for (size_t i = 0; i < m->nsolids; i++) {
        const nn_solid *s = &m->solids[i];
        ck_assert_uint_ge(s->first_face, next);
        ck_assert_uint_le(s->first_face + s->nfaces, m->nfaces);
        next = s->first_face + s->nfaces;
        covered += s->nfaces;
        check_solid(m, s);
    }
    ck_assert_uint_le(covered, m->nfaces);
}

START_TEST(unit_shapes_land_on_the_faces)
{
    for (int which = 0; which < 4; which++) {
        nn_mesh *m = sample_random((uint64_t)_i, which);
        check_chunk(m);
        nn_mesh_free(m);
    }
}
END_TEST

START_TEST(fixed_chunks_and_mirrors)
{
    nn_mesh *a = sample_a(), *b = sample_b();
    ck_assert_uint_eq(a->nsolids, 2); /* the cuboid and the cylinder: plates are not solids */
    ck_assert_uint_eq(b->nsolids, 2);
    ck_assert_int_eq(b->xf.flip, 1);
    check_chunk(a);
    check_chunk(b);
    float t[3], q[4], sc[3];
    ck_assert_int_eq(nn_proto_trs(b, &b->solids[0], t, q, sc), 0);
    ck_assert_float_lt(sc[2], 0); /* the mirror image: h runs the other way */
    nn_mesh_free(a);
    nn_mesh_free(b);
}
END_TEST

/* A two-quad part: a box's top and one wall, enough to tell its corners apart. */
START_TEST(parts_are_solids)
{
    float pos[] = {0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1, 0, 0, 0, 1, 0, 0};
    uint32_t index[] = {0, 1, 2, 3, 4, 5, 1, 0};
    uint8_t counts[] = {4, 4};
    nn_part p;
    memset(&p, 0, sizeof p);
    p.name = "slab";
    p.pos = pos, p.nverts = 6, p.index = index, p.counts = counts, p.nfaces = 2, p.aspect = 1;
    for (int mirror = -1; mirror <= 2; mirror++) {
        nn_node nd = sample_node(nn_v3(3, -2, 5));
        nn_mesh *m = nn_mesh_new("parts");
        nn_mesh_set_xform(m, nn_xform_node(&nd, mirror));
        int mat = nn_mesh_material(m, "kitbash");
        nn_error err = {{0}};
        nn_rect r = {1, 2, 4.5, 3};
        ck_assert_msg(nn_mesh_part(m, &p, r, 0.25, 2, mat, &err) == 0, "%s", err.msg);
        ck_assert_uint_eq(m->nsolids, 1);
        ck_assert_int_eq(m->solids[0].kind, NN_SOLID_PART);
        ck_assert_ptr_eq(m->solids[0].part, &p);
        char name[64];
        nn_proto_name(&m->solids[0], name, sizeof name);
        ck_assert_str_eq(name, "part_slab");
        check_chunk(m);
        nn_mesh_free(m);
    }
}
END_TEST

START_TEST(names_and_sameness)
{
    nn_solid a = {NULL, {0, 0, 1, 1}, 0, 1, 0, 0, 0, 12, NN_SOLID_CYLINDER}, b = a;
    char name[64];
    nn_proto_name(&a, name, sizeof name);
    ck_assert_str_eq(name, "cylinder_12");
    b.r.u1 = 7, b.material = 3; /* placement and material are not the shape */
    ck_assert(nn_proto_same(&a, &b));
    ck_assert_uint_eq(nn_proto_hash(&a), nn_proto_hash(&b));
    b.param = 8;
    ck_assert(!nn_proto_same(&a, &b));
    nn_solid w = {NULL, {0, 0, 1, 1}, 0, 1, 0, 0, 0, NN_SIDE_V1, NN_SOLID_WEDGE};
    nn_proto_name(&w, name, sizeof name);
    ck_assert_str_eq(name, "wedge_v1");
}
END_TEST

/* Axes that are no rotation: the solid cannot be an instance. */
START_TEST(skewed_axes_refused)
{
    nn_mesh *m = nn_mesh_new("skew");
    nn_xform xf = {nn_v3(0, 0, 0), nn_v3(1, 0, 0), nn_v3(0.1, 1, 0), nn_v3(0, 0, 1), 0};
    nn_mesh_set_xform(m, xf);
    int mat = nn_mesh_material(m, "cuboid");
    nn_rect r = {0, 0, 1, 1};
    ck_assert_int_eq(nn_mesh_cuboid(m, r, 0, 1, mat, NULL), 0);
    float t[3], q[4], sc[3];
    ck_assert_int_eq(nn_proto_trs(m, &m->solids[0], t, q, sc), -1);
    xf.v = nn_v3(0, 1, 0);
    xf.u = nn_v3(2, 0, 0);
    nn_mesh_set_xform(m, xf);
    ck_assert_int_eq(nn_proto_trs(m, &m->solids[0], t, q, sc), -1);
    xf.u = nn_v3(1, 0, 0);
    xf.n = nn_v3(0.5, 0, 1); /* parallel enough to u x v, but leaning */
    nn_mesh_set_xform(m, xf);
    ck_assert_int_eq(nn_proto_trs(m, &m->solids[0], t, q, sc), -1);
    xf.n = nn_v3(0, 0, -1); /* a mirror image is a rotation and a flip */
    nn_mesh_set_xform(m, xf);
    ck_assert_int_eq(nn_proto_trs(m, &m->solids[0], t, q, sc), 0);
    ck_assert_float_lt(sc[2], 0);
    nn_mesh_free(m);
}
END_TEST

/* A solid that fails adds nothing and is not noted. */
START_TEST(failures_note_nothing)
{
    nn_mesh *m = nn_mesh_new("fail");
    int mat = nn_mesh_material(m, "cuboid");
    nn_rect huge = {0, 0, 1e300, 1};
    nn_error err = {{0}};
    ck_assert_int_eq(nn_mesh_cuboid(m, huge, 0, 1, mat, &err), -1);
    ck_assert_int_eq(nn_mesh_cylinder(m, huge, 0, 1, 8, mat, &err), -1);
    ck_assert_uint_eq(m->nsolids, 0);
    ck_assert_uint_eq(m->nfaces, 0);
    nn_mesh_free(m);
}
END_TEST

static Suite *proto_suite(void)
{
    Suite *s = suite_create("proto");
    TCase *tc = tcase_create("core");
    tcase_add_loop_test(tc, unit_shapes_land_on_the_faces, 0, 24);
    tcase_add_test(tc, fixed_chunks_and_mirrors);
    tcase_add_test(tc, parts_are_solids);
    tcase_add_test(tc, names_and_sameness);
    tcase_add_test(tc, skewed_axes_refused);
    tcase_add_test(tc, failures_note_nothing);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(proto_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
