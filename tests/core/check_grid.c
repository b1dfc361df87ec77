/* nn_grid: cells fit the node exactly and are as square as it allows; edge
 * cells; n-omino stamping keeps stamps inside, apart and distinct; neighbour
 * masks and their six classes (paper §3.1, §3.2). */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nn_grid.h"
#include "nn_rng.h"
#include "require.h"

static nn_grid *grid(double w, double h, double cell)
{
    nn_error err;
    nn_grid *g = nn_grid_new(w, h, cell, &err);
    ck_assert_msg(g != NULL, "%s", err.msg);
    return g;
}

/* ---- cells ----------------------------------------------------------------- */

START_TEST(cells_round_to_the_nearest_count)
{
    static const struct {
        double w, h, cell;
        int nu, nv;
    } cases[] = {
        {400, 40, 6, 67, 7},  /* 66.7, 6.7 */
        {10, 3, 2, 5, 2},     /* 1.5 rounds up */
        {10, 10, 30, 1, 1},   /* 0.33: never fewer than one */
        {2.5, 7.49, 1, 3, 7}, /* 2.5 rounds away from zero */
        {1, 1, 1, 1, 1},      {1e-3, 5e-3, 1e-3, 1, 5},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        nn_grid *g = grid(cases[c].w, cases[c].h, cases[c].cell);
        ck_assert_int_eq(g->nu, cases[c].nu);
        ck_assert_int_eq(g->nv, cases[c].nv);
        ck_assert_double_eq_tol(g->du, cases[c].w / cases[c].nu, 1e-15 * cases[c].w);
        ck_assert_double_eq_tol(g->dv, cases[c].h / cases[c].nv, 1e-15 * cases[c].h);
        nn_grid_free(g);
    }
}
END_TEST

/* The cells tile the node with shared edges, and the last ones end exactly on
 * its border, even where nu * du rounds short (1 / 49 * 49 < 1). */
START_TEST(cells_fit_the_node_exactly)
{
    static const double sizes[][3] = {{1, 1, 1.0 / 49}, {400, 40, 6}, {3, 7, 0.7}, {0.1, 0.3, 0.01}, {13, 11, 0.9}};
    for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
        double w = sizes[s][0], h = sizes[s][1];
        nn_grid *g = grid(w, h, sizes[s][2]);
        for (int j = 0; j < g->nv; j++)
            for (int i = 0; i < g->nu; i++) {
                nn_rect r = nn_grid_cell(g, i, j);
                REQUIRE(r.u0 < r.u1 && r.v0 < r.v1);
                REQUIRE(fabs(nn_rect_w(r) - g->du) <= 1e-9 * g->du && fabs(nn_rect_h(r) - g->dv) <= 1e-9 * g->dv);
                if (i == 0) REQUIRE(r.u0 == 0);
                if (j == 0) REQUIRE(r.v0 == 0);
                if (i == g->nu - 1) REQUIRE(r.u1 == w);
                if (j == g->nv - 1) REQUIRE(r.v1 == h);
                if (i + 1 < g->nu) REQUIRE(r.u1 == nn_grid_cell(g, i + 1, j).u0);
                if (j + 1 < g->nv) REQUIRE(r.v1 == nn_grid_cell(g, i, j + 1).v0);
            }
        nn_grid_free(g);
    }
}
END_TEST

START_TEST(bad_sizes_are_rejected)
{
    static const double bad[] = {0, -1, NAN, INFINITY, -INFINITY};
    static const char *const names[] = {"width", "height", "cell"};
    for (size_t b = 0; b < sizeof bad / sizeof bad[0]; b++)
        for (int which = 0; which < 3; which++) {
            double x[3] = {40, 30, 5};
            x[which] = bad[b];
            nn_error err = {{0}};
            ck_assert_ptr_null(nn_grid_new(x[0], x[1], x[2], &err));
            ck_assert_msg(strncmp(err.msg, names[which], strlen(names[which])) == 0, "message '%s'", err.msg);
        }
    ck_assert_ptr_null(nn_grid_new(0, 1, 1, NULL)); /* no error struct: still refused */
}
END_TEST

START_TEST(cell_limit_names_cell)
{
    nn_error err;
    ck_assert_ptr_null(nn_grid_new(400, 40, 0.001, &err));
    ck_assert_str_eq(err.msg,
                     "cell 0.001 makes 16000000000 cells on a 400 x 40 node, more than the limit of 50000000 (raise cell)");
    ck_assert_ptr_null(nn_grid_new(1e300, 1e300, 1e-300, &err)); /* counts that overflow are refused too */
    ck_assert_ptr_nonnull(strstr(err.msg, "(raise cell)"));
    ck_assert_ptr_null(nn_grid_new(NN_GRID_MAX_CELLS + 1, 1, 1, &err));
    nn_grid *g = grid(NN_GRID_MAX_CELLS / 1000, 1000, 1); /* exactly the limit */
    ck_assert_int_eq((long)g->nu * g->nv, NN_GRID_MAX_CELLS);
    nn_grid_free(g);
}
END_TEST

START_TEST(edge_cells_touch_the_border)
{
    static const int dims[][2] = {{1, 1}, {1, 5}, {5, 1}, {2, 2}, {3, 3}, {7, 4}};
    for (size_t d = 0; d < sizeof dims / sizeof dims[0]; d++) {
        int nu = dims[d][0], nv = dims[d][1];
        nn_grid *g = grid(nu, nv, 1);
        int edges = 0;
        for (int j = 0; j < nv; j++)
            for (int i = 0; i < nu; i++) {
                nn_rect r = nn_grid_cell(g, i, j);
                int touches = r.u0 == 0 || r.v0 == 0 || r.u1 == nu || r.v1 == nv;
                REQUIRE_EQ(nn_grid_is_edge(g, i, j), touches);
                edges += touches;
            }
        ck_assert_int_eq(edges, nu <= 2 || nv <= 2 ? nu * nv : 2 * nu + 2 * nv - 4);
        ck_assert(!nn_grid_is_edge(g, -1, 0) && !nn_grid_is_edge(g, nu, 0));
        nn_grid_free(g);
    }
}
END_TEST

/* ---- stamping ------------------------------------------------------------ */

static const int ell[] = {0, 0, 1, 0, 2, 0, 2, 1}; /* L tetromino: three along u, one up at the end */

static int count_pattern(const nn_grid *g)
{
    int n = 0;
    for (int j = 0; j < g->nv; j++)
        for (int i = 0; i < g->nu; i++) n += nn_grid_is_pattern(g, i, j);
    return n;
}

START_TEST(stamp_marks_the_shape)
{
    nn_grid *g = grid(8, 6, 1);
    ck_assert(nn_grid_can_stamp(g, ell, 4, 1, 1, NN_STAMP_APART));
    ck_assert_int_eq(nn_grid_stamp(g, ell, 4, 1, 1, NN_STAMP_APART), 4);
    ck_assert_int_eq(count_pattern(g), 4);
    ck_assert(nn_grid_is_pattern(g, 1, 1) && nn_grid_is_pattern(g, 2, 1) && nn_grid_is_pattern(g, 3, 1));
    ck_assert(nn_grid_is_pattern(g, 3, 2));
    ck_assert(!nn_grid_is_pattern(g, 1, 2) && !nn_grid_is_pattern(g, 0, 0));
    ck_assert(!nn_grid_is_pattern(g, -1, 0) && !nn_grid_is_pattern(g, 0, 6));
    nn_grid_free(g);
}
END_TEST

/* A shape that does not fit (out of the grid, on a pattern cell, or touching
 * one side to side) is refused and marks nothing; corners may touch. */
START_TEST(stamps_stay_inside_free_and_apart)
{
    nn_grid *g = grid(8, 6, 1);
    ck_assert_int_eq(nn_grid_stamp(g, ell, 4, 1, 1, NN_STAMP_APART), 4); /* (1,1) (2,1) (3,1) (3,2) */
    unsigned char before[48];
    memcpy(before, g->pattern, sizeof before);
    static const int refused[][2] = {
        {6, 0},  /* runs off +u */
        {-1, 3}, /* starts off -u */
        {0, 5},  /* the foot runs off +v */
        {1, 1},  /* on top of the first */
        {0, 2},  /* (1,2) and (2,2) sit right above (1,1) and (2,1) */
        {4, 2},  /* (4,2) touches (3,2) */
        {2, 3},  /* (3,3) sits right above (3,2) */
    };
    for (size_t k = 0; k < sizeof refused / sizeof refused[0]; k++) {
        ck_assert_msg(!nn_grid_can_stamp(g, ell, 4, refused[k][0], refused[k][1], NN_STAMP_APART), "case %zu fits", k);
        ck_assert_int_eq(nn_grid_stamp(g, ell, 4, refused[k][0], refused[k][1], NN_STAMP_APART), -1);
        ck_assert_mem_eq(g->pattern, before, sizeof before);
    }
    /* (4,3): cells (4,3) (5,3) (6,3) (6,4): only corner-touches (3,2) */
    ck_assert(nn_grid_can_stamp(g, ell, 4, 4, 3, NN_STAMP_APART));
    ck_assert_int_eq(nn_grid_stamp(g, ell, 4, 4, 3, NN_STAMP_APART), 4);
    ck_assert_int_eq(count_pattern(g), 8);
    ck_assert(!nn_grid_can_stamp(g, ell, 0, 0, 5, NN_STAMP_APART));  /* an empty shape is no shape */
    ck_assert(!nn_grid_can_stamp(g, NULL, 4, 0, 5, NN_STAMP_APART));
    nn_grid_free(g);
}
END_TEST

/* The three rules on one grid: "touch" lets a whole stamp lie beside
 * another (never on it, never off the grid); "free" lets it overlap and hang
 * off the border, marking (and counting) only its new cells inside. */
START_TEST(stamp_rules)
{
    nn_grid *g = grid(8, 6, 1);
    ck_assert_int_eq(nn_grid_stamp(g, ell, 4, 1, 1, NN_STAMP_APART), 4); /* (1,1) (2,1) (3,1) (3,2) */
    ck_assert_int_eq(nn_grid_can_stamp(g, ell, 4, 4, 2, NN_STAMP_APART), 0); /* (4,2) beside (3,2) */
    ck_assert_int_eq(nn_grid_can_stamp(g, ell, 4, 4, 2, NN_STAMP_TOUCH), 4);
    ck_assert_int_eq(nn_grid_can_stamp(g, ell, 4, 1, 1, NN_STAMP_TOUCH), 0); /* on top of it */
    ck_assert_int_eq(nn_grid_can_stamp(g, ell, 4, 6, 0, NN_STAMP_TOUCH), 0); /* off +u */
    ck_assert_int_eq(nn_grid_stamp(g, ell, 4, 4, 2, NN_STAMP_TOUCH), 4);
    ck_assert_int_eq(nn_grid_mask(g, 3, 2), 0x1 | 0x8); /* joined: (4,2) at +u, (3,1) at -v */
    /* free: (0,1) (1,1)* (2,1)* (2,2): two new cells; off +u at (6,4): (6,4) (7,4) only */
    ck_assert_int_eq(nn_grid_stamp(g, ell, 4, 0, 1, NN_STAMP_FREE), 2);
    ck_assert_int_eq(nn_grid_stamp(g, ell, 4, 6, 4, NN_STAMP_FREE), 2);
    ck_assert(nn_grid_is_pattern(g, 6, 4) && nn_grid_is_pattern(g, 7, 4) && !nn_grid_is_pattern(g, 7, 5));
    ck_assert_int_eq(count_pattern(g), 12);
    ck_assert_int_eq(nn_grid_stamp(g, ell, 4, 1, 1, NN_STAMP_FREE), -1); /* nothing new: refused */
    ck_assert_int_eq(nn_grid_stamp(g, ell, 4, 8, 0, NN_STAMP_FREE), -1); /* wholly off */
    static const int twice[] = {0, 0, 0, 0};
    ck_assert_int_eq(nn_grid_stamp(g, twice, 2, 0, 5, NN_STAMP_FREE), 1); /* a cell listed twice counts once */
    ck_assert_int_eq(nn_stamp_rule_from_name("apart"), NN_STAMP_APART);
    ck_assert_int_eq(nn_stamp_rule_from_name("touch"), NN_STAMP_TOUCH);
    ck_assert_int_eq(nn_stamp_rule_from_name("free"), NN_STAMP_FREE);
    ck_assert_int_eq(nn_stamp_rule_from_name("near"), -1);
    ck_assert_int_eq(nn_stamp_rule_from_name(NULL), -1);
    nn_grid_free(g);
}
END_TEST

/* 4-connected clusters of pattern cells, by flood fill; returns the count and
 * fills sizes. */
static int clusters(const nn_grid *g, int *sizes, int max)
{
    int n = g->nu * g->nv, found = 0;
    int *seen = calloc((size_t)n, sizeof *seen), *stack = malloc((size_t)n * sizeof *stack);
    ck_assert(seen && stack);
    for (int start = 0; start < n; start++) {
        if (!g->pattern[start] || seen[start]) continue;
        int top = 0, size = 0;
        stack[top++] = start;
        seen[start] = 1;
        while (top > 0) {
            int c = stack[--top], i = c % g->nu, j = c / g->nu;
            size++;
            static const int di[4] = {1, 0, -1, 0}, dj[4] = {0, 1, 0, -1};
            for (int d = 0; d < 4; d++) {
                int ni = i + di[d], nj = j + dj[d];
                if (!nn_grid_is_pattern(g, ni, nj) || seen[nj * g->nu + ni]) continue;
                seen[nj * g->nu + ni] = 1;
                stack[top++] = nj * g->nu + ni;
            }
        }
        if (found < max) sizes[found] = size;
        found++;
    }
    free(seen);
    free(stack);
    return found;
}

/* Random tetrominoes at random anchors, many seeds: every accepted stamp adds
 * exactly its cells and stays its own cluster of four. */
START_TEST(random_stamps_stay_distinct_clusters)
{
    static const int shapes[][8] = {
        {0, 0, 1, 0, 2, 0, 3, 0}, {0, 0, 1, 0, 0, 1, 1, 1}, {0, 0, 1, 0, 2, 0, 1, 1},
        {0, 0, 1, 0, 1, 1, 2, 1}, {0, 0, 0, 1, 0, 2, 1, 2}, {0, 0, 0, 1, -1, 1, -1, 2},
    };
    for (unsigned long seed = 0; seed < 200; seed++) {
        nn_rng r;
        nn_rng_init(&r, seed, "check_grid", "stamps");
        nn_grid *g = grid((double)nn_rng_int(&r, 4, 20), (double)nn_rng_int(&r, 4, 20), 1);
        int stamped = 0;
        for (int t = 0; t < 60; t++) {
            const int *s = shapes[nn_rng_int(&r, 0, 5)];
            int i = (int)nn_rng_int(&r, -1, g->nu), j = (int)nn_rng_int(&r, -1, g->nv);
            int fits = nn_grid_can_stamp(g, s, 4, i, j, NN_STAMP_APART) == 4, had = count_pattern(g);
            REQUIRE_EQ(nn_grid_stamp(g, s, 4, i, j, NN_STAMP_APART), fits ? 4 : -1);
            REQUIRE_EQ(count_pattern(g), had + (fits ? 4 : 0));
            stamped += fits;
        }
        int sizes[400];
        REQUIRE_EQ(clusters(g, sizes, 400), stamped);
        for (int c = 0; c < stamped; c++) REQUIRE_EQ(sizes[c], 4);
        nn_grid_free(g);
    }
}
END_TEST

/* ---- masks and classes ------------------------------------------------------ */

/* A plus (centre (2,2)) in a 5x5 grid: the arms see only the centre. */
START_TEST(masks_of_a_plus)
{
    static const int plus[] = {0, 0, 1, 0, -1, 0, 0, 1, 0, -1};
    nn_grid *g = grid(5, 5, 1);
    ck_assert_int_eq(nn_grid_stamp(g, plus, 5, 2, 2, NN_STAMP_APART), 5);
    ck_assert_int_eq(nn_grid_mask(g, 2, 2), 0xf);
    ck_assert_int_eq(nn_grid_mask(g, 3, 2), 1 << 2); /* +u arm: centre at -u */
    ck_assert_int_eq(nn_grid_mask(g, 2, 3), 1 << 3); /* +v arm: centre at -v */
    ck_assert_int_eq(nn_grid_mask(g, 1, 2), 1 << 0);
    ck_assert_int_eq(nn_grid_mask(g, 2, 1), 1 << 1);
    ck_assert_int_eq(nn_grid_mask(g, 1, 1), (1 << 0) | (1 << 1)); /* a free corner cell sees two arms */
    ck_assert_int_eq(nn_grid_mask(g, 0, 0), 0);
    nn_grid_free(g);
}
END_TEST

/* A half's grid with its mirror image beyond -u (g->mirror): a line stamped
 * along that border sees its image there; under "apart" a stamp keeps off
 * that border (it would touch its image) but not off the others. */
START_TEST(masks_across_the_mirror_plane)
{
    static const int line[] = {0, 0, 0, 1, 0, 2};
    nn_grid *g = grid(4, 4, 1);
    g->mirror = 1 << 2;
    ck_assert_int_eq(nn_grid_can_stamp(g, line, 3, 0, 0, NN_STAMP_APART), 0);
    ck_assert_int_eq(nn_grid_can_stamp(g, line, 3, 3, 0, NN_STAMP_APART), 3);
    ck_assert_int_eq(nn_grid_stamp(g, line, 3, 0, 0, NN_STAMP_FREE), 3);
    ck_assert_int_eq(nn_grid_mask(g, 0, 0), (1 << 1) | (1 << 2));
    ck_assert_int_eq(nn_grid_mask(g, 0, 1), (1 << 1) | (1 << 2) | (1 << 3));
    ck_assert_int_eq(nn_grid_mask(g, 0, 2), (1 << 2) | (1 << 3));
    ck_assert_int_eq(nn_grid_mask(g, 1, 1), 1 << 2); /* inside: its -u neighbour, not an image */
    g->mirror = 0;
    ck_assert_int_eq(nn_grid_mask(g, 0, 1), (1 << 1) | (1 << 3)); /* a plain border */
    nn_grid_free(g);
}
END_TEST

/* An I tetromino along the border and an L: ends, middles, the corner. */
START_TEST(masks_of_a_line_and_an_ell)
{
    static const int line[] = {0, 0, 1, 0, 2, 0, 3, 0};
    nn_grid *g = grid(6, 6, 1);
    ck_assert_int_eq(nn_grid_stamp(g, line, 4, 0, 0, NN_STAMP_APART), 4);
    ck_assert_int_eq(nn_grid_mask(g, 0, 0), 0x1); /* on the border: nothing at -u or -v */
    ck_assert_int_eq(nn_grid_mask(g, 1, 0), 0x5);
    ck_assert_int_eq(nn_grid_mask(g, 2, 0), 0x5);
    ck_assert_int_eq(nn_grid_mask(g, 3, 0), 0x4);
    ck_assert_int_eq(nn_grid_stamp(g, ell, 4, 2, 2, NN_STAMP_APART), 4); /* (2,2) (3,2) (4,2) (4,3) */
    ck_assert_int_eq(nn_grid_mask(g, 4, 2), 0x6);        /* -u and +v: the corner */
    ck_assert_int_eq(nn_grid_mask(g, 4, 3), 0x8);
    ck_assert_int_eq(nn_grid_mask(g, 2, 2), 0x1);
    int r;
    ck_assert_int_eq(nn_pattern_classify(nn_grid_mask(g, 4, 2), &r), NN_PCLASS_ADJACENT);
    ck_assert_int_eq(r, 1); /* +u,+v turned once: +v,-u */
    nn_grid_free(g);
}
END_TEST

static int turn(int mask, int r)
{
    return ((mask << r) | (mask >> (4 - r))) & 0xf;
}

START_TEST(every_mask_has_its_class_and_rotation)
{
    static const enum nn_pattern_class expect[16] = {
        NN_PCLASS_NONE,     NN_PCLASS_ONE,      NN_PCLASS_ONE,      NN_PCLASS_ADJACENT, /* 0 1 2 3 */
        NN_PCLASS_ONE,      NN_PCLASS_OPPOSITE, NN_PCLASS_ADJACENT, NN_PCLASS_THREE,    /* 4 5 6 7 */
        NN_PCLASS_ONE,      NN_PCLASS_ADJACENT, NN_PCLASS_OPPOSITE, NN_PCLASS_THREE,    /* 8 9 10 11 */
        NN_PCLASS_ADJACENT, NN_PCLASS_THREE,    NN_PCLASS_THREE,    NN_PCLASS_FOUR,     /* 12 13 14 15 */
    };
    static const int canonical[6] = {0x0, 0x1, 0x5, 0x3, 0x7, 0xf};
    static const char *const names[6] = {"none", "one", "opposite", "adjacent", "three", "four"};
    for (int m = 0; m < 16; m++) {
        int r = -1;
        enum nn_pattern_class t = nn_pattern_classify(m, &r);
        ck_assert_int_eq(t, expect[m]);
        ck_assert(r >= 0 && r < 4);
        ck_assert_int_eq(turn(canonical[t], r), m);
        for (int smaller = 0; smaller < r; smaller++) ck_assert_int_ne(turn(canonical[t], smaller), m);
        ck_assert_str_eq(nn_pattern_class_name(t), names[t]);
    }
}
END_TEST

/* Counted before any cell is made (from check_text: it is the grid's). */
START_TEST(grid_count)
{
    ck_assert(nn_grid_count(64, 48, 8) == 48);
    ck_assert(nn_grid_count(1e6, 1e6, 8) == 15625000000.0); /* counted, not overflowed */
    ck_assert(nn_grid_count(1, 1, 8) == 1);                 /* at least one cell */
    ck_assert(nn_grid_count(0, 1, 1) == 0 && nn_grid_count(1, 1, -1) == 0 && nn_grid_count(1, 1, 1.0 / 0.0) == 0);
    nn_error err;
    nn_grid *g = nn_grid_new(400, 40, 6, &err);
    ck_assert_ptr_nonnull(g);
    ck_assert(nn_grid_count(400, 40, 6) == (double)g->nu * g->nv);
    nn_grid_free(g);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("grid");
    TCase *cells = tcase_create("cells");
    tcase_add_test(cells, cells_round_to_the_nearest_count);
    tcase_add_test(cells, cells_fit_the_node_exactly);
    tcase_add_test(cells, bad_sizes_are_rejected);
    tcase_add_test(cells, cell_limit_names_cell);
    tcase_add_test(cells, edge_cells_touch_the_border);
    tcase_add_test(cells, grid_count);
    suite_add_tcase(s, cells);
    TCase *stamps = tcase_create("stamps");
    tcase_add_test(stamps, stamp_marks_the_shape);
    tcase_add_test(stamps, stamps_stay_inside_free_and_apart);
    tcase_add_test(stamps, stamp_rules);
    tcase_add_test(stamps, random_stamps_stay_distinct_clusters);
    suite_add_tcase(s, stamps);
    TCase *masks = tcase_create("masks");
    tcase_add_test(masks, masks_of_a_plus);
    tcase_add_test(masks, masks_of_a_line_and_an_ell);
    tcase_add_test(masks, masks_across_the_mirror_plane);
    tcase_add_test(masks, every_mask_has_its_class_and_rotation);
    suite_add_tcase(s, masks);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
