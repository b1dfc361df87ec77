/* Check suite for nn_lod: which faces each level of detail keeps, the
 * triangles counted per rank and per level, a level's view, and a glb written
 * with levels (MSFT_lod) read back level by level with as many triangles. */
#include <check.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_glb.h"
#include "nn_lod.h"
#include "nn_mesh.h"

#include "sample_meshes.h"
#include "scratch.h"

/* Four shapes of falling ranks, a plate kept, a merged plate last; cuboid
 * 10 triangles, cylinder 8 segments 24, plates 10 each. */
static nn_mesh *ranked(void)
{
    nn_node nd = sample_node(nn_v3(0, 0, 0));
    nn_mesh *m = nn_mesh_new("ranked");
    nn_mesh_set_xform(m, nn_xform_node(&nd, -1));
    int mat = nn_mesh_material(m, "plate");
    nn_rect r = {0, 0, 2, 1};
    ck_assert_int_eq(nn_lod_set_rank(m, 10), 0);
    ck_assert_int_eq(nn_mesh_cuboid(m, r, 0, 1, mat, NULL), 0);
    ck_assert_int_eq(nn_lod_set_rank(m, 100), 0);
    ck_assert_int_eq(nn_mesh_cylinder(m, r, 0, 1, 8, mat, NULL), 0);
    ck_assert_int_eq(nn_lod_set_rank(m, NN_LOD_KEEP), 0);
    ck_assert_int_eq(nn_mesh_plate(m, r, 0.1, 0.1, mat, NULL), 0);
    ck_assert_int_eq(nn_lod_set_rank(m, NN_LOD_STANDIN + 10), 0); /* under the cuboid */
    ck_assert_int_eq(nn_mesh_plate(m, r, 0.1, 0.1, mat, NULL), 0);
    ck_assert_int_eq(nn_lod_set_rank(m, NN_LOD_ONLY_LAST), 0);
    ck_assert_int_eq(nn_mesh_plate(m, r, 0, 0.1, mat, NULL), 0);
    return m;
}

static uint64_t all_tris(const nn_mesh *m)
{
    uint64_t n = 0;
    for (size_t i = 0; i < m->nfaces; i++) n += m->faces[i].count - 2u;
    return n;
}

START_TEST(levels_keep_by_rank)
{
    nn_mesh *m = ranked();
    uint64_t hist[NN_LOD_ALL_RANKS];
    nn_lod_histogram(m, hist);
    ck_assert_uint_eq(hist[10], 10);
    ck_assert_uint_eq(hist[100], 24);
    ck_assert_uint_eq(hist[NN_LOD_KEEP], 10);
    ck_assert_uint_eq(hist[NN_LOD_STANDIN + 10], 10);
    ck_assert_uint_gt(hist[NN_LOD_ONLY_LAST], 0);
    /* before any cut: level 0 is everything but the merged and stand-in faces */
    ck_assert_uint_eq(nn_lod_triangles(m, 0), 44);
    int cuts[3] = {11, NN_LOD_KEEP, NN_LOD_ONLY_LAST};
    ck_assert_int_eq(nn_lod_set_cuts(m, cuts, 3), 0);
    ck_assert_uint_eq(nn_lod_triangles(m, 0), 44);
    ck_assert_uint_eq(nn_lod_triangles(m, 1), 24 + 10 + 10); /* cuboid gone, its plate in */
    ck_assert_uint_eq(nn_lod_triangles(m, 2), 10 + 10);
    ck_assert_uint_eq(nn_lod_triangles(m, 3), hist[NN_LOD_ONLY_LAST]);
    ck_assert_uint_eq(nn_lod_triangles(m, 7), hist[NN_LOD_ONLY_LAST]); /* past the last: the last */
    for (int k = 0; k <= 3; k++) {
        nn_mesh *v = nn_lod_view(m, k, NULL);
        ck_assert_ptr_nonnull(v);
        ck_assert_uint_eq(all_tris(v), nn_lod_triangles(m, k));
        uint64_t f, t, nv;
        ck_assert_int_eq(nn_lod_count(m, k, &f, &t, &nv), 0);
        ck_assert_uint_eq(f, v->nfaces);
        ck_assert_uint_eq(nv, v->nverts);
        for (size_t i = 0; i < v->nindex; i++) ck_assert_uint_lt(v->index[i], v->nverts);
        nn_mesh_free(v);
    }
    /* a coarser level never keeps more ranks than the one before */
    int bad[2] = {50, 40};
    ck_assert_int_eq(nn_lod_set_cuts(m, bad, 2), -1);
    ck_assert_int_eq(nn_lod_set_rank(m, NN_LOD_ALL_RANKS), -1);
    nn_mesh_free(m);
}
END_TEST

/* A chunk never ranked keeps everything at every level, and its level-0
 * view is the chunk. */
START_TEST(unranked_keeps_all)
{
    nn_mesh *m = sample_a();
    for (int k = 0; k < 4; k++) ck_assert_uint_eq(nn_lod_triangles(m, k), all_tris(m));
    nn_mesh *v = nn_lod_view(m, 2, "x");
    ck_assert_uint_eq(v->nfaces, m->nfaces);
    ck_assert_uint_eq(v->nverts, m->nverts);
    ck_assert_uint_eq(v->nsolids, m->nsolids);
    ck_assert_int_eq(memcmp(v->pos, m->pos, 3 * sizeof(float) * m->nverts), 0);
    nn_mesh_free(v);
    nn_mesh_free(m);
}
END_TEST

/* A solid stays a solid in the views that keep it, its faces renumbered. */
START_TEST(views_keep_solids)
{
    nn_mesh *m = ranked();
    int cuts[2] = {11, NN_LOD_ONLY_LAST};
    ck_assert_int_eq(nn_lod_set_cuts(m, cuts, 2), 0);
    nn_mesh *v0 = nn_lod_view(m, 0, NULL), *v1 = nn_lod_view(m, 1, NULL);
    ck_assert_uint_eq(v0->nsolids, 2);
    ck_assert_uint_eq(v1->nsolids, 1);
    ck_assert_int_eq(v1->solids[0].kind, NN_SOLID_CYLINDER);
    ck_assert_uint_eq(v1->solids[0].first_face, 0);
    nn_mesh_free(v0);
    nn_mesh_free(v1);
    nn_mesh_free(m);
}
END_TEST

/* The glb's levels read back (nn_glb_read_level) with each level's
 * triangles, plain and instanced; a level past the file's is refused. */
START_TEST(glb_levels_read_back)
{
    for (int inst = 0; inst < 2; inst++) {
        nn_mesh *a = ranked(), *b = sample_b();
        int cuts[3] = {11, NN_LOD_KEEP, NN_LOD_ONLY_LAST};
        ck_assert_int_eq(nn_lod_set_cuts(a, cuts, 3), 0);
        nn_error err = {{0}};
        nn_glb_writer *w = nn_glb_open(in_tmp("l.glb"), &err);
        ck_assert_ptr_nonnull(w);
        nn_glb_set_instancing(w, inst);
        nn_glb_set_levels(w, 3);
        ck_assert_int_eq(nn_glb_write_mesh(w, a, &err), 0);
        ck_assert_int_eq(nn_glb_write_mesh(w, b, &err), 0);
        ck_assert_msg(nn_glb_commit(w, &err) == 0, "%s", err.msg);
        for (int k = 0; k <= 3; k++) {
            nn_tris t;
            ck_assert_msg(nn_glb_read_level(in_tmp("l.glb"), k, &t, &err) == 0, "%s", err.msg);
            ck_assert_uint_eq(t.ntris, nn_lod_triangles(a, k) + nn_lod_triangles(b, k));
            nn_tris_free(&t);
        }
        nn_tris t;
        ck_assert_int_eq(nn_glb_read_level(in_tmp("l.glb"), 4, &t, &err), -1);
        ck_assert_ptr_nonnull(strstr(err.msg, "levels of detail 0 to 3"));
        nn_mesh_free(a);
        nn_mesh_free(b);
    }
}
END_TEST

/* Kept levels: the levels past them leave the file, the rest keep their
 * counts; kept 0 is level 0 alone. */
START_TEST(glb_keeps_fewer_levels)
{
    nn_mesh *a = ranked();
    int cuts[3] = {11, NN_LOD_KEEP, NN_LOD_ONLY_LAST};
    ck_assert_int_eq(nn_lod_set_cuts(a, cuts, 3), 0);
    for (int kept = 0; kept <= 3; kept++) {
        nn_error err = {{0}};
        nn_glb_writer *w = nn_glb_open(in_tmp("k.glb"), &err);
        nn_glb_set_levels(w, 3);
        ck_assert_int_eq(nn_glb_write_mesh(w, a, &err), 0);
        nn_glb_keep_levels(w, kept);
        ck_assert_msg(nn_glb_commit(w, &err) == 0, "%s", err.msg);
        nn_tris t;
        for (int k = 0; k <= kept; k++) {
            ck_assert_msg(nn_glb_read_level(in_tmp("k.glb"), k, &t, &err) == 0, "%s", err.msg);
            ck_assert_uint_eq(t.ntris, nn_lod_triangles(a, k));
            nn_tris_free(&t);
        }
        ck_assert_int_eq(nn_glb_read_level(in_tmp("k.glb"), kept + 1, &t, &err), -1);
    }
    nn_mesh_free(a);
}
END_TEST

static Suite *lod_suite(void)
{
    Suite *s = suite_create("lod");
    TCase *tc = tcase_create("levels");
    tcase_add_checked_fixture(tc, make_tmpdir, remove_tmpdir);
    tcase_add_test(tc, levels_keep_by_rank);
    tcase_add_test(tc, unranked_keeps_all);
    tcase_add_test(tc, views_keep_solids);
    tcase_add_test(tc, glb_levels_read_back);
    tcase_add_test(tc, glb_keeps_fewer_levels);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(lod_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
