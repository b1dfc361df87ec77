/* nn_tiling: oversized nodes become equal tiles of at most `tile` a side that
 * cover the node exactly, keep its params and tags, pair across the mirror
 * plane, and meet each other at flat seams; small nodes stay as they are. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_node_tiles.h"

static nn_frame *parse(const char *text, double tile)
{
    nn_error err = {{0}};
    nn_frame *f = nn_frame_parse_tiled(text, strlen(text), "t.json", tile, &err);
    ck_assert_msg(f != NULL, "%s", err.msg);
    return f;
}

static const char *DECK =
    "{\"nurnie_frame\": 1, \"nodes\": [{\"name\": \"deck\", \"origin\": [0, 0, 0], \"u\": [1, 0, 0],"
    " \"v\": [0, 0, -1], \"size\": [300, 250], \"tags\": [\"quiet\"], \"params\": {\"cell\": 6}},"
    " {\"name\": \"fin\", \"origin\": [0, 0, 10], \"u\": [1, 0, 0], \"v\": [0, 1, 0], \"size\": [20, 20]}]}";

START_TEST(cuts_only_what_is_too_big)
{
    nn_frame *f = parse(DECK, 128);
    ck_assert_int_eq(f->nnodes, 3 * 2 + 1); /* 300 -> 3 tiles of 100, 250 -> 2 of 125 */
    double area = 0;
    for (int i = 0; i < 6; i++) {
        const nn_node *n = &f->nodes[i];
        ck_assert(n->size[0] <= 128 && n->size[1] <= 128);
        ck_assert_double_eq_tol(n->size[0], 100, 1e-9);
        ck_assert_double_eq_tol(n->size[1], 125, 1e-9);
        ck_assert_int_eq(n->ntags, 1);
        ck_assert_str_eq(n->tags[0], "quiet");
        ck_assert_ptr_nonnull(n->params);
        area += n->size[0] * n->size[1];
    }
    ck_assert_double_eq_tol(area, 300.0 * 250.0, 1e-6);
    ck_assert_str_eq(f->nodes[0].name, "deck.0.0");
    ck_assert_str_eq(f->nodes[4].name, "deck.1.1");
    nn_vec3 c = f->nodes[4].origin; /* 100 along u = +x, 125 along v = -z */
    ck_assert_double_eq_tol(c.x, 100, 1e-9);
    ck_assert_double_eq_tol(c.z, -125, 1e-9);
    ck_assert_str_eq(f->nodes[6].name, "fin");
    /* Neighbouring tiles meet flat; five inner edges between six tiles... */
    int flat = 0;
    for (int i = 0; i < f->nseams; i++)
        if (f->seams[i].a < 6 && f->seams[i].b < 6) flat += fabs(f->seams[i].angle - 180) < 1e-6;
    ck_assert_int_ge(flat, 7); /* 3 across v, 4 across u (corner contacts may add more) */
    nn_frame_free(f);
}
END_TEST

/* The rule is a side longer than the tile, not an area larger than its
 * square: a 400 x 40 strip (area 16000) is cut along its length only, at 128
 * (16384, the default) and 200 as at 100, and one of 40 x 400 the other way.
 * Each tile is as long as the fewest tiles of at most `tile` make it. */
START_TEST(a_long_thin_node_is_cut_along_its_length)
{
    const char *text =
        "{\"nurnie_frame\": 1, \"nodes\": [{\"name\": \"strip\", \"origin\": [0, 0, 0], \"u\": [1, 0, 0],"
        " \"v\": [0, 1, 0], \"size\": [400, 40]}, {\"name\": \"mast\", \"origin\": [0, 0, 0], \"u\": [1, 0, 0],"
        " \"v\": [0, 0, 1], \"size\": [40, 400]}]}";
    static const struct { double tile; int n; } cases[] = {{100, 4}, {128, 4}, {200, 2}, {399, 2}};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        nn_frame *f = parse(text, cases[c].tile);
        int n = cases[c].n;
        double len = 400.0 / n;
        ck_assert_msg(f->nnodes == 2 * n, "tile %g: %d nodes", cases[c].tile, f->nnodes);
        char name[32];
        for (int i = 0; i < n; i++) {
            snprintf(name, sizeof name, "strip.%d.0", i);
            ck_assert_str_eq(f->nodes[i].name, name);
            ck_assert_double_eq_tol(f->nodes[i].size[0], len, 1e-9);
            ck_assert_double_eq_tol(f->nodes[i].size[1], 40, 1e-9);
            ck_assert_double_eq_tol(f->nodes[i].origin.x, i * len, 1e-9);
            snprintf(name, sizeof name, "mast.0.%d", i);
            ck_assert_str_eq(f->nodes[n + i].name, name);
            ck_assert_double_eq_tol(f->nodes[n + i].size[0], 40, 1e-9);
            ck_assert_double_eq_tol(f->nodes[n + i].size[1], len, 1e-9);
            ck_assert_double_eq_tol(f->nodes[n + i].origin.z, i * len, 1e-9);
        }
        nn_frame_free(f);
    }
    nn_frame *f = parse(text, 400); /* no side longer than the tile: whole */
    ck_assert_int_eq(f->nnodes, 2);
    ck_assert_str_eq(f->nodes[0].name, "strip");
    nn_frame_free(f);
}
END_TEST

START_TEST(zero_and_large_tiles_cut_nothing)
{
    nn_frame *f = parse(DECK, 0);
    ck_assert_int_eq(f->nnodes, 2);
    nn_frame_free(f);
    f = parse(DECK, 300);
    ck_assert_int_eq(f->nnodes, 2);
    ck_assert_str_eq(f->nodes[0].name, "deck");
    nn_frame_free(f);
}
END_TEST

START_TEST(mirror_pairs_stay_paired)
{
    const char *text =
        "{\"nurnie_frame\": 1, \"symmetry\": \"x\", \"nodes\": [{\"name\": \"deck\", \"origin\": [-200, 0, 0],"
        " \"u\": [1, 0, 0], \"v\": [0, 0, -1], \"size\": [400, 300]}]}";
    for (double tile = 60; tile <= 160; tile += 25) {
        nn_frame *f = parse(text, tile);
        ck_assert_int_gt(f->nnodes, 2);
        for (int i = 0; i < f->nnodes; i++)
            ck_assert_msg(f->nodes[i].partner >= 0, "tile %g: %s unpaired", tile, f->nodes[i].name);
        nn_frame_free(f);
    }
}
END_TEST

START_TEST(too_many_tiles_is_an_error)
{
    const char *text = "{\"nurnie_frame\": 1, \"nodes\": [{\"name\": \"moon\", \"origin\": [0, 0, 0],"
                       " \"u\": [1, 0, 0], \"v\": [0, 1, 0], \"size\": [5000, 5000]}]}";
    nn_error err = {{0}};
    ck_assert_ptr_null(nn_frame_parse_tiled(text, strlen(text), "t.json", 1, &err));
    ck_assert_msg(strstr(err.msg, "t.json: node 0 'moon'") && strstr(err.msg, "raise --tile"), "%s", err.msg);
    nn_frame *f = parse(text, 64); /* 79 x 79 tiles: fine */
    ck_assert_int_eq(f->nnodes, 79 * 79);
    nn_frame_free(f);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("tiling");
    TCase *tc = tcase_create("tiles");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, cuts_only_what_is_too_big);
    tcase_add_test(tc, a_long_thin_node_is_cut_along_its_length);
    tcase_add_test(tc, zero_and_large_tiles_cut_nothing);
    tcase_add_test(tc, mirror_pairs_stay_paired);
    tcase_add_test(tc, too_many_tiles_is_an_error);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
