/* Check suite for nn_quads: consecutive triangles that share an edge in
 * opposite directions (and a material) become one quad whose two triangles
 * are theirs, in order; everything else stays a triangle, in order. */
#include <check.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "nn_quads.h"

/* a and b are the same triangle up to rotation (the winding kept). */
static int same_tri(const uint32_t *a, const uint32_t *b)
{
    for (int r = 0; r < 3; r++)
        if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return 1;
    return 0;
}

/* Whether a and b share an edge that runs one way in a, the other in b. */
static int opposite_edge(const uint32_t *a, const uint32_t *b)
{
    int n = 0;
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++) n += a[i] == b[(k + 1) % 3] && a[(i + 1) % 3] == b[k];
    return n > 0;
}

/* Pairs and fills tri, and checks the result against the input, walking both
 * in order: each quad's Embree triangles (q0, q1, q3) and (q2, q3, q1) are
 * the next two input triangles, which pair; each single is the next one,
 * which does not pair with the one after it. */
static nn_quads check_pairs(const uint32_t *tri, const uint16_t *mat, size_t n)
{
    nn_quads c = nn_quads_count(tri, mat, n);
    ck_assert_uint_eq(2 * c.nquads + c.ntris, n);
    uint32_t *quad = malloc(16 * (c.nquads + 1)), *single = malloc(12 * (c.ntris + 1));
    uint16_t *qm = malloc(2 * (c.nquads + 1)), *sm = malloc(2 * (c.ntris + 1));
    ck_assert(quad && single && qm && sm);
    nn_quads_fill(tri, mat, n, quad, qm, single, sm);
    /* Plain tests, not ck_assert: Check reports every assertion to its parent
     * process, and these run millions of times. */
    size_t qi = 0, si = 0;
    for (size_t i = 0; i < n;) {
        const uint32_t *t = tri + 3 * i;
        int pairs = i + 1 < n && (!mat || mat[i] == mat[i + 1]) && opposite_edge(t, t + 3);
        if (pairs) {
            if (qi >= c.nquads) ck_abort_msg("triangles %zu and %zu pair, but the quads are all used", i, i + 1);
            const uint32_t *q = quad + 4 * qi;
            uint32_t first[3] = {q[0], q[1], q[3]}, second[3] = {q[2], q[3], q[1]};
            if (!same_tri(first, t) || !same_tri(second, t + 3))
                ck_abort_msg("triangles %zu and %zu: quad %u %u %u %u", i, i + 1, q[0], q[1], q[2], q[3]);
            if (mat && qm[qi] != mat[i]) ck_abort_msg("quad of triangle %zu: material %u, not %u", i, qm[qi], mat[i]);
            qi++, i += 2;
        } else {
            if (si >= c.ntris) ck_abort_msg("triangle %zu stays single, but the singles are all used", i);
            if (memcmp(single + 3 * si, t, 12)) ck_abort_msg("triangle %zu changed", i);
            if (mat && sm[si] != mat[i]) ck_abort_msg("triangle %zu: material %u, not %u", i, sm[si], mat[i]);
            si++, i++;
        }
    }
    ck_assert_uint_eq(qi, c.nquads);
    ck_assert_uint_eq(si, c.ntris);
    free(quad), free(single), free(qm), free(sm);
    return c;
}

START_TEST(fan_and_glb_splits)
{
    /* An OBJ's `f 0 1 2 3` read as a fan, and a quad split the other way. */
    static const uint32_t fan[] = {0, 1, 2, 0, 2, 3};
    static const uint32_t other[] = {0, 1, 3, 1, 2, 3};
    ck_assert_uint_eq(check_pairs(fan, NULL, 2).nquads, 1);
    ck_assert_uint_eq(check_pairs(other, NULL, 2).nquads, 1);
    /* Both windings agree, so do their quad's: (w1, u, w2, v). */
    uint32_t q[4], s[3];
    nn_quads_fill(fan, NULL, 2, q, NULL, s, NULL);
    ck_assert(q[0] == 1 && q[1] == 2 && q[2] == 3 && q[3] == 0);
}
END_TEST

START_TEST(what_stays_single)
{
    /* The shared edge runs the same way in both: the windings disagree. */
    static const uint32_t flipped[] = {0, 1, 2, 0, 1, 3};
    ck_assert_uint_eq(check_pairs(flipped, NULL, 2).nquads, 0);
    /* One vertex in common only. */
    static const uint32_t corner[] = {0, 1, 2, 2, 3, 4};
    ck_assert_uint_eq(check_pairs(corner, NULL, 2).nquads, 0);
    /* A pair across two materials. */
    static const uint32_t fan[] = {0, 1, 2, 0, 2, 3};
    static const uint16_t two[] = {0, 1}, one[] = {4, 4};
    ck_assert_uint_eq(check_pairs(fan, two, 2).nquads, 0);
    ck_assert_uint_eq(check_pairs(fan, one, 2).nquads, 1);
    /* Three of a fan: the first two pair, the third is left. */
    static const uint32_t three[] = {0, 1, 2, 0, 2, 3, 0, 3, 4};
    nn_quads c = check_pairs(three, NULL, 3);
    ck_assert(c.nquads == 1 && c.ntris == 1);
    ck_assert_uint_eq(check_pairs(fan, NULL, 1).nquads, 0);
    ck_assert_uint_eq(check_pairs(NULL, NULL, 0).ntris, 0);
}
END_TEST

/* Random meshes of quads (split either way, from any corner), fans and loose
 * triangles, with materials, over many seeds. */
START_TEST(random_meshes)
{
    for (unsigned seed = 1; seed <= 200; seed++) {
        srand(seed);
        size_t n = 0, cap = 3000;
        uint32_t *tri = malloc(12 * cap);
        uint16_t *mat = malloc(2 * cap);
        ck_assert(tri && mat);
        while (n + 3 < cap) {
            uint32_t v[5];
            for (int k = 0; k < 5; k++) v[k] = (uint32_t)(rand() % 40);
            uint16_t m = (uint16_t)(rand() % 3);
            int kind = rand() % 4, r = rand() % 4;
            uint32_t q[4] = {v[r], v[(r + 1) % 4], v[(r + 2) % 4], v[(r + 3) % 4]};
            uint32_t *t = tri + 3 * n;
            if (kind == 0) { /* a fan */
                uint32_t f[6] = {q[0], q[1], q[2], q[0], q[2], q[3]};
                memcpy(t, f, sizeof f), mat[n] = mat[n + 1] = m, n += 2;
            } else if (kind == 1) { /* split along the other diagonal */
                uint32_t f[6] = {q[0], q[1], q[3], q[1], q[2], q[3]};
                memcpy(t, f, sizeof f), mat[n] = mat[n + 1] = m, n += 2;
            } else { /* a loose triangle, perhaps one that pairs by chance */
                memcpy(t, v, 12), mat[n++] = m;
            }
        }
        nn_quads a = check_pairs(tri, mat, n), b = check_pairs(tri, NULL, n);
        ck_assert_uint_ge(b.nquads, a.nquads); /* materials only forbid pairs */
        free(tri), free(mat);
    }
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("quads");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, fan_and_glb_splits);
    tcase_add_test(tc, what_stays_single);
    tcase_add_test(tc, random_meshes);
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
