/* nn_split: the paper's T-junction split (§3.1), checked as invariants over
 * many seeds: panels tile their cell, respect min_panel and the scaled centred
 * region, follow the aspect rule, form T junctions (never crosses), come from
 * picked share by area (split_pick: all but the smallest k share, or the top k
 * share, which splits exactly as before the choice existed), and repeat for a
 * seed; mirror pairs share splits in proportion to symmetric_split and
 * symmetric_bias, with either pick. */
#include <stdint.h>
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nn_split.h"
#include "require.h"

#define SEEDS 300

static nn_split_params params(double scale, double aspect, double k, int splits, double min_panel)
{
    nn_split_params p = {.scale = scale, .aspect = aspect, .k = k, .splits = splits, .min_panel = min_panel};
    return p;
}

static nn_split_params with_pick(nn_split_params p, nn_split_pick pick)
{
    p.pick = pick;
    return p;
}

static nn_rng rng_for(unsigned long seed)
{
    nn_rng r;
    nn_rng_init(&r, seed, "check_split", "panels");
    return r;
}

static nn_rect rect(double u0, double v0, double u1, double v1)
{
    nn_rect r = {u0, v0, u1, v1};
    return r;
}

static int same_rect(nn_rect a, nn_rect b)
{
    return a.u0 == b.u0 && a.v0 == b.v0 && a.u1 == b.u1 && a.v1 == b.v1;
}

static int contains(const nn_panels *ps, nn_rect r)
{
    for (size_t i = 0; i < ps->n; i++)
        if (same_rect(ps->r[i], r)) return 1;
    return 0;
}

static int same_panels(const nn_panels *a, const nn_panels *b)
{
    return a->n == b->n && memcmp(a->r, b->r, a->n * sizeof *a->r) == 0;
}

static int by_u0(const void *a, const void *b)
{
    double x = ((const nn_rect *)a)->u0, y = ((const nn_rect *)b)->u0;
    return (x > y) - (x < y);
}

/* Panels tile the cell: inside it, interiors pairwise disjoint, areas adding
 * up to the cell's (so there are no gaps either). The pairs are swept in u0
 * order, so only panels whose u ranges overlap are compared. */
static void assert_tiles(nn_rect cell, const nn_panels *ps)
{
    double sum = 0;
    nn_rect *r = malloc(ps->n * sizeof *r);
    ck_assert_ptr_nonnull(r);
    memcpy(r, ps->r, ps->n * sizeof *r);
    qsort(r, ps->n, sizeof *r, by_u0);
    for (size_t i = 0; i < ps->n; i++) {
        REQUIRE(r[i].u0 < r[i].u1 && r[i].v0 < r[i].v1);
        REQUIRE(r[i].u0 >= cell.u0 && r[i].v0 >= cell.v0 && r[i].u1 <= cell.u1 && r[i].v1 <= cell.v1);
        sum += nn_rect_area(r[i]);
        for (size_t j = i + 1; j < ps->n && r[j].u0 < r[i].u1; j++) {
            double oh = fmin(r[i].v1, r[j].v1) - fmax(r[i].v0, r[j].v0);
            REQUIRE_MSG(!(oh > 0), "panels [%g %g %g %g] and [%g %g %g %g] overlap", r[i].u0, r[i].v0, r[i].u1,
                          r[i].v1, r[j].u0, r[j].v0, r[j].u1, r[j].v1);
        }
    }
    free(r);
    REQUIRE_MSG(fabs(sum - nn_rect_area(cell)) <= 1e-9 * nn_rect_area(cell), "areas add up to %.17g, not %.17g",
                  sum, nn_rect_area(cell));
}

static void split(nn_rect cell, nn_split_params p, unsigned long seed, nn_panels *out)
{
    nn_rng r = rng_for(seed);
    nn_error err;
    out->n = 0;
    REQUIRE_MSG(nn_split_cell(cell, &p, &r, out, &err) == 0, "%s", err.msg);
}

/* A spread of cells: squares, elongated both ways, off the origin, tiny. */
static const nn_rect cells[] = {
    {0, 0, 1, 1}, {0, 0, 6, 6}, {-3, 2, 5, 4}, {10, 10, 11, 17}, {0, 0, 40, 3}, {1e-3, 0, 2e-3, 1e-3}, {-7, -7, -2, -1},
};
#define NCELLS (sizeof cells / sizeof cells[0])

/* Both picks; the top sets are the ones the recorded hashes below were made with. */
#define P NN_SPLIT_PERCENTILE
#define T NN_SPLIT_TOP
static const nn_split_params sets[] = {
    {0.8, 2.5, 0.2, 12, 0, 0, 0, T},   {0.5, 2.5, 0.2, 30, 0, 0, 0, T},  {1.0, 2.5, 1.0, 20, 0, 0, 0, T},
    {0.9, 1.0, 0.5, 8, 0.3, 0, 0, T},  {0.6, 4.0, 0.05, 40, 0.1, 0, 0, T}, {0.3, 2.5, 0.2, 6, 1.5, 0, 0, T},
    {1.0, 2.5, 0.2, 200, 0.5, 0, 0, T},
    {0.8, 2.5, 0.2, 12, 0, 0, 0, P},   {0.5, 2.5, 0.2, 30, 0, 0, 0, P},  {1.0, 2.5, 1.0, 20, 0, 0, 0, P},
    {0.9, 1.0, 0.5, 8, 0.3, 0, 0, P},  {0.6, 4.0, 0.05, 40, 0.1, 0, 0, P}, {0.3, 2.5, 0.2, 6, 1.5, 0, 0, P},
    {1.0, 2.5, 0.2, 200, 0.5, 0, 0, P},
};
#define NTOPSETS 7
#undef P
#undef T
#define NSETS (sizeof sets / sizeof sets[0])

START_TEST(panels_tile_the_cell)
{
    nn_panels ps = {0};
    for (unsigned long seed = 0; seed < SEEDS; seed++)
        for (size_t c = 0; c < NCELLS; c++)
            for (size_t s = 0; s < NSETS; s++) {
                split(cells[c], sets[s], seed, &ps);
                assert_tiles(cells[c], &ps);
                REQUIRE_LE(ps.n, 1 + 2 * (size_t)sets[s].splits);
            }
    nn_panels_free(&ps);
}
END_TEST

START_TEST(no_side_shorter_than_min_panel)
{
    nn_panels ps = {0};
    int split_some = 0;
    for (unsigned long seed = 0; seed < SEEDS; seed++)
        for (size_t c = 0; c < NCELLS; c++)
            for (size_t s = 0; s < NSETS; s++) {
                double m = sets[s].min_panel;
                if (nn_rect_w(cells[c]) < m || nn_rect_h(cells[c]) < m) continue;
                split(cells[c], sets[s], seed, &ps);
                split_some += m > 0 && ps.n > 1;
                for (size_t i = 0; i < ps.n; i++)
                    REQUIRE_MSG(nn_rect_w(ps.r[i]) >= m && nn_rect_h(ps.r[i]) >= m, "panel %g x %g under min_panel %g",
                                  nn_rect_w(ps.r[i]), nn_rect_h(ps.r[i]), m);
            }
    REQUIRE_GT(split_some, SEEDS); /* the rule was exercised, not dodged */
    nn_panels_free(&ps);
}
END_TEST

START_TEST(cell_too_small_for_min_panel_stays_whole)
{
    nn_panels ps = {0};
    for (unsigned long seed = 0; seed < SEEDS; seed++) {
        split(rect(0, 0, 1.9, 1.9), params(1, 2.5, 1, 50, 1), seed, &ps);
        REQUIRE_EQ(ps.n, 1);
        REQUIRE(same_rect(ps.r[0], rect(0, 0, 1.9, 1.9)));
    }
    nn_panels_free(&ps);
}
END_TEST

/* One step, looked at directly: no child is thinner along the cut axis than
 * (1 - scale) / 2 of its parent, since the point lies in the scaled centred copy. */
START_TEST(children_stay_out_of_the_margins)
{
    static const double scales[] = {0.1, 0.4, 0.8, 1.0};
    nn_panels ps = {0};
    for (size_t si = 0; si < 4; si++)
        for (unsigned long seed = 0; seed < SEEDS; seed++)
            for (size_t c = 0; c < NCELLS; c++) {
                double s = scales[si], w = nn_rect_w(cells[c]), h = nn_rect_h(cells[c]);
                split(cells[c], params(s, 2.5, 0.2, 1, 0), seed, &ps);
                REQUIRE_GE(ps.n, 2);
                for (size_t i = 0; i < ps.n; i++) {
                    double cw = nn_rect_w(ps.r[i]), ch = nn_rect_h(ps.r[i]);
                    if (cw < w) REQUIRE_MSG(cw >= (1 - s) / 2 * w * (1 - 1e-12), "child %g of %g", cw, w);
                    if (ch < h) REQUIRE_MSG(ch >= (1 - s) / 2 * h * (1 - 1e-12), "child %g of %g", ch, h);
                    /* and every cut lies in the centred copy's span */
                    if (ps.r[i].u0 > cells[c].u0) REQUIRE(ps.r[i].u0 <= cells[c].u1 - (1 - s) / 2 * w * (1 - 1e-12));
                }
            }
    nn_panels_free(&ps);
}
END_TEST

static double elongation(nn_rect r)
{
    return fmax(nn_rect_w(r) / nn_rect_h(r), nn_rect_h(r) / nn_rect_w(r));
}

/* Past split_aspect, a step is one line across the long side: 2 children,
 * squarer than their parent (scale 0.6 keeps the thin child squarer too). */
START_TEST(elongated_rects_get_one_line_across)
{
    nn_panels ps = {0};
    nn_split_params p = params(0.6, 2.5, 1, 1, 0);
    for (unsigned long seed = 0; seed < SEEDS; seed++) {
        nn_rng r = rng_for(seed + 1000);
        double ratio = 2.5 * (1 + 1e-9) + 7.5 * nn_rng_float(&r);
        nn_rect tall = rect(1, 2, 2, 2 + ratio), wide = rect(-1, 0, -1 + ratio, 1);
        split(tall, p, seed, &ps);
        REQUIRE_EQ(ps.n, 2);
        for (int i = 0; i < 2; i++) {
            REQUIRE(ps.r[i].u0 == tall.u0 && ps.r[i].u1 == tall.u1); /* a line at constant v */
            REQUIRE(elongation(ps.r[i]) < elongation(tall));
        }
        split(wide, p, seed, &ps);
        REQUIRE_EQ(ps.n, 2);
        for (int i = 0; i < 2; i++) {
            REQUIRE(ps.r[i].v0 == wide.v0 && ps.r[i].v1 == wide.v1); /* a line at constant u */
            REQUIRE(elongation(ps.r[i]) < elongation(wide));
        }
    }
    nn_panels_free(&ps);
}
END_TEST

/* A corner of some child strictly inside the parent. */
static int interior_corners(nn_rect parent, const nn_panels *ps, double *x, double *y)
{
    int n = 0;
    for (size_t i = 0; i < ps->n; i++) {
        double cu[2] = {ps->r[i].u0, ps->r[i].u1}, cv[2] = {ps->r[i].v0, ps->r[i].v1};
        for (int a = 0; a < 2; a++)
            for (int b = 0; b < 2; b++) {
                if (!(cu[a] > parent.u0 && cu[a] < parent.u1 && cv[b] > parent.v0 && cv[b] < parent.v1)) continue;
                if (n > 0 && cu[a] == *x && cv[b] == *y) continue;
                if (n == 0) *x = cu[a], *y = cv[b];
                n++;
            }
    }
    return n;
}

static int corners_at(const nn_panels *ps, double x, double y)
{
    int n = 0;
    for (size_t i = 0; i < ps->n; i++)
        n += (ps->r[i].u0 == x || ps->r[i].u1 == x) && (ps->r[i].v0 == y || ps->r[i].v1 == y);
    return n;
}

/* Inside split_aspect a step is a T: 3 children around one junction point,
 * which is a corner of two of them and lies on a side of the third (a cross
 * would make it a corner of four); one child spans the parent. All four
 * choices of the dropped line turn up. */
START_TEST(squarish_rects_get_a_t_junction)
{
    nn_panels ps = {0};
    int whole[4] = {0}; /* which side stayed whole: +u, +v, -u, -v */
    for (unsigned long seed = 0; seed < 4 * SEEDS; seed++) {
        nn_rect cell = cells[seed % 4 == 3 ? 2 : seed % 4]; /* 1x1, 6x6, 8x2 (elongation 4 < aspect 5) */
        split(cell, params(0.8, 5, 1, 1, 0), seed, &ps);
        REQUIRE_EQ(ps.n, 3);
        double x = 0, y = 0;
        REQUIRE_EQ(interior_corners(cell, &ps, &x, &y), 1);
        REQUIRE_EQ(corners_at(&ps, x, y), 2);
        int spans = 0;
        for (size_t i = 0; i < 3; i++) {
            nn_rect r = ps.r[i];
            int full_w = r.u0 == cell.u0 && r.u1 == cell.u1, full_h = r.v0 == cell.v0 && r.v1 == cell.v1;
            spans += full_w || full_h;
            if (full_h) whole[r.u0 == cell.u0 ? 2 : 0]++;
            if (full_w) whole[r.v0 == cell.v0 ? 3 : 1]++;
        }
        REQUIRE_EQ(spans, 1);
    }
    for (int d = 0; d < 4; d++) REQUIRE_GT(whole[d], 4 * SEEDS / 4 * 0.8);
    nn_panels_free(&ps);
}
END_TEST

/* When the split point has no room along one axis, the step cuts the other
 * axis only, even though the rect is within split_aspect. */
START_TEST(no_room_on_one_axis_means_one_line)
{
    nn_panels ps = {0};
    for (unsigned long seed = 0; seed < SEEDS; seed++) {
        split(rect(0, 0, 10, 3), params(1, 5, 1, 1, 2), seed, &ps);
        REQUIRE_EQ(ps.n, 2);
        for (int i = 0; i < 2; i++) REQUIRE(ps.r[i].v0 == 0 && ps.r[i].v1 == 3);
    }
    nn_panels_free(&ps);
}
END_TEST

START_TEST(zero_splits_return_the_cell)
{
    nn_panels ps = {0};
    for (size_t c = 0; c < NCELLS; c++) {
        split(cells[c], params(0.8, 2.5, 0.2, 0, 0), 7, &ps);
        REQUIRE_EQ(ps.n, 1);
        REQUIRE(same_rect(ps.r[0], cells[c]));
    }
    nn_panels_free(&ps);
}
END_TEST

START_TEST(splits_count_until_none_is_possible)
{
    nn_panels ps = {0};
    for (unsigned long seed = 0; seed < SEEDS; seed++)
        for (int n = 0; n < 25; n += 6) {
            split(cells[1], params(0.8, 2.5, 0.2, n, 0), seed, &ps);
            /* with min_panel 0 every step succeeds, adding 1 or 2 panels */
            REQUIRE_GE(ps.n, 1 + (size_t)n);
            REQUIRE_LE(ps.n, 1 + 2 * (size_t)n);
        }
    nn_panels_free(&ps);
}
END_TEST

/* The panel split by step n+1: the one in the first n steps' result that is
 * missing from n+1 steps' result (the same seed draws the same first n steps). */
static size_t split_panel(const nn_panels *before, const nn_panels *after)
{
    size_t missing = 0, which = 0;
    for (size_t i = 0; i < before->n; i++)
        if (!contains(after, before->r[i])) missing++, which = i;
    REQUIRE_EQ(missing, 1);
    return which;
}

/* Rank by area, descending, among the panels of ps. */
static size_t area_rank(const nn_panels *ps, size_t k)
{
    size_t rank = 0;
    for (size_t i = 0; i < ps->n; i++) rank += nn_rect_area(ps->r[i]) > nn_rect_area(ps->r[k]);
    return rank;
}

/* "top": each step splits a panel among the first max(1, ceil(k * count)) by
 * area: with a tiny k always the largest; with k = 1 sometimes others. */
START_TEST(the_split_panel_is_in_the_top_share)
{
    static const double ks[] = {1e-9, 0.2, 0.5, 1.0};
    nn_panels before = {0}, after = {0};
    for (size_t ki = 0; ki < 4; ki++) {
        int not_largest = 0;
        for (unsigned long seed = 0; seed < SEEDS; seed++)
            for (int n = 1; n <= 12; n += 3) {
                split(cells[1], with_pick(params(0.8, 2.5, ks[ki], n, 0), NN_SPLIT_TOP), seed, &before);
                split(cells[1], with_pick(params(0.8, 2.5, ks[ki], n + 1, 0), NN_SPLIT_TOP), seed, &after);
                size_t rank = area_rank(&before, split_panel(&before, &after));
                double top = fmax(1, ceil(ks[ki] * (double)before.n - 1e-9));
                REQUIRE_MSG((double)rank < top, "k %g: split the panel of rank %zu of %zu", ks[ki], rank, before.n);
                not_largest += rank > 0;
            }
        if (ks[ki] == 1.0) REQUIRE_GT(not_largest, SEEDS); /* the check above can fail */
    }
    nn_panels_free(&before);
    nn_panels_free(&after);
}
END_TEST

/* "percentile" (the paper's, §3.1: "a random panel in the kth percentile of
 * area or higher"): each step splits a panel at or above the k-th percentile,
 * i.e. one with fewer than count - floor(k * count) panels larger than it (all
 * panels can be split here: min_panel is 0), and each of those alike: every
 * rank allowed turns up, the largest panel is often passed over, and (k < 0.5)
 * a panel outside the top k share is split many times. With k = 1 only the
 * largest. */
START_TEST(the_split_panel_is_at_or_above_the_percentile)
{
    enum { MAXN = 40 };
    static const double ks[] = {0.2, 0.35, 0.5, 1.0};
    nn_panels before = {0}, after = {0};
    for (size_t ki = 0; ki < 4; ki++) {
        double k = ks[ki];
        int seen[MAXN][MAXN] = {{0}}, samples[MAXN] = {0};
        int outside_top = 0, not_largest = 0, steps = 0;
        for (unsigned long seed = 0; seed < SEEDS; seed++)
            for (int n = 1; n <= 13; n += 2) {
                split(cells[1], params(0.8, 2.5, k, n, 0), seed, &before);
                split(cells[1], params(0.8, 2.5, k, n + 1, 0), seed, &after);
                size_t count = before.n, rank = area_rank(&before, split_panel(&before, &after));
                size_t allowed = count - (size_t)floor(k * (double)count + 1e-9);
                if (allowed < 1) allowed = 1;
                REQUIRE_MSG(rank < allowed, "k %g: split the panel of rank %zu of %zu (ranks below %zu allowed)", k,
                            rank, count, allowed);
                double top = fmax(1, ceil(k * (double)count - 1e-9));
                outside_top += (double)rank >= top;
                not_largest += rank > 0;
                steps++;
                REQUIRE_LT(count, MAXN);
                seen[count][rank]++;
                samples[count]++;
            }
        for (size_t count = 1; count < MAXN; count++) {
            if (samples[count] < 100) continue; /* too few to expect every rank */
            size_t allowed = count - (size_t)floor(k * (double)count + 1e-9);
            if (allowed < 1) allowed = 1;
            for (size_t r = 0; r < allowed; r++)
                REQUIRE_MSG(seen[count][r] > 0, "k %g: of %zu panels, rank %zu never split in %d steps", k, count, r,
                            samples[count]);
        }
        if (k == 1.0) {
            REQUIRE_EQ(not_largest, 0);
        } else if (k < 0.5) { /* from k = 0.5 on, all but the smallest k share is within the top k share */
            /* what tells the paper's reading from the top share's */
            REQUIRE_MSG(outside_top > steps / 4, "k %g: only %d of %d splits outside the top share", k, outside_top,
                        steps);
            REQUIRE_GT(not_largest, steps / 2);
        }
    }
    nn_panels_free(&before);
    nn_panels_free(&after);
}
END_TEST

static void split_pair(nn_rect cell, nn_split_params p, unsigned long seed, nn_panels *a, nn_panels *b);

static uint64_t fnv(uint64_t h, const void *data, size_t n)
{
    const unsigned char *b = data;
    for (size_t i = 0; i < n; i++) h = (h ^ b[i]) * 1099511628211ull;
    return h;
}

static uint64_t fnv_panels(uint64_t h, const nn_panels *ps)
{
    return fnv(fnv(h, ps->r, ps->n * sizeof *ps->r), &ps->n, sizeof ps->n);
}

/* "top" splits exactly as the code did before split_pick existed (commit
 * cd1a19a): the hashes of its panels over the cells, the top sets and 100 seeds,
 * alone and as pairs, and one cell's panels in full, were recorded from it. */
START_TEST(top_pick_splits_as_before)
{
    uint64_t h = 1469598103934665603ull, hp = h;
    nn_panels a = {0}, b = {0};
    for (unsigned long seed = 0; seed < 100; seed++)
        for (size_t c = 0; c < NCELLS; c++)
            for (size_t s = 0; s < NTOPSETS; s++) {
                REQUIRE_EQ(sets[s].pick, NN_SPLIT_TOP);
                split(cells[c], sets[s], seed, &a);
                h = fnv_panels(h, &a);
                nn_split_params p = sets[s];
                p.symmetric = 0.6;
                p.symmetric_bias = (double)(seed % 3);
                split_pair(cells[c], p, seed, &a, &b);
                hp = fnv_panels(fnv_panels(hp, &a), &b);
            }
    REQUIRE_MSG(h == 0x788575ebf273d42cull, "cells hash to %#llx", (unsigned long long)h);
    REQUIRE_MSG(hp == 0xa4701bfef15409b7ull, "pairs hash to %#llx", (unsigned long long)hp);
    static const nn_rect want[] = {
        {0x1.76d3b59c06b19p+1, 0x0p+0, 0x1.d335a3e69cfep+1, 0x1.8p+2},
        {0x1.d335a3e69cfep+1, 0x0p+0, 0x1.8p+2, 0x1.36627edc1351p+1},
        {0x1.d335a3e69cfep+1, 0x1.36627edc1351p+1, 0x1.8p+2, 0x1.1aeca7254b0aap+2},
        {0x0p+0, 0x0p+0, 0x1.76d3b59c06b19p+1, 0x1.c7670115062ddp+0},
        {0x1.a5cc075df75d6p+0, 0x1.c7670115062ddp+0, 0x1.76d3b59c06b19p+1, 0x1.8p+2},
        {0x0p+0, 0x1.c7670115062ddp+0, 0x1.a5cc075df75d6p+0, 0x1.574a15db20dc2p+1},
        {0x0p+0, 0x1.574a15db20dc2p+1, 0x1.a5cc075df75d6p+0, 0x1.8p+2},
        {0x1.d335a3e69cfep+1, 0x1.1aeca7254b0aap+2, 0x1.1647d615363d4p+2, 0x1.8p+2},
        {0x1.1647d615363d4p+2, 0x1.1aeca7254b0aap+2, 0x1.8p+2, 0x1.8p+2},
    };
    split(cells[1], with_pick(params(0.8, 2.5, 0.2, 4, 0), NN_SPLIT_TOP), 5, &a);
    REQUIRE_EQ(a.n, sizeof want / sizeof want[0]);
    for (size_t i = 0; i < a.n; i++) REQUIRE_MSG(same_rect(a.r[i], want[i]), "panel %zu differs", i);
    nn_panels_free(&a);
    nn_panels_free(&b);
}
END_TEST

START_TEST(same_seed_same_panels)
{
    nn_panels a = {0}, b = {0};
    int differ = 0, tried = 0;
    for (unsigned long seed = 0; seed < SEEDS; seed++)
        for (size_t s = 0; s < NSETS; s++) {
            split(cells[seed % NCELLS], sets[s], seed, &a);
            split(cells[seed % NCELLS], sets[s], seed, &b);
            REQUIRE(same_panels(&a, &b));
            if (a.n == 1) continue; /* min_panel left nothing to vary */
            split(cells[seed % NCELLS], sets[s], seed + 1, &b);
            differ += !same_panels(&a, &b);
            tried++;
        }
    REQUIRE_GT(tried, SEEDS * (int)NSETS / 2);
    REQUIRE_GE(differ, tried * 99 / 100);
    nn_panels_free(&a);
    nn_panels_free(&b);
}
END_TEST

START_TEST(split_appends)
{
    nn_panels ps = {0};
    nn_rng r = rng_for(3);
    nn_split_params p = params(0.8, 2.5, 0.2, 5, 0);
    REQUIRE_EQ(nn_split_cell(cells[0], &p, &r, &ps, NULL), 0);
    size_t first = ps.n;
    nn_rect keep = ps.r[0];
    REQUIRE_EQ(nn_split_cell(cells[1], &p, &r, &ps, NULL), 0);
    REQUIRE_GT(ps.n, first);
    REQUIRE(same_rect(ps.r[0], keep));
    nn_panels_free(&ps);
    REQUIRE(ps.r == NULL && ps.n == 0);
}
END_TEST

/* ---- mirror pairs --------------------------------------------------------- */

static void split_pair(nn_rect cell, nn_split_params p, unsigned long seed, nn_panels *a, nn_panels *b)
{
    nn_rng r = rng_for(seed);
    nn_error err;
    a->n = b->n = 0;
    REQUIRE_MSG(nn_split_pair(cell, &p, &r, a, b, &err) == 0, "%s", err.msg);
}

static size_t shared(const nn_panels *a, const nn_panels *b)
{
    size_t n = 0;
    for (size_t i = 0; i < a->n; i++) n += contains(b, a->r[i]);
    return n;
}

static nn_split_params pair_params(double symmetric, double bias)
{
    nn_split_params p = {.scale = 0.8, .aspect = 2.5, .k = 0.2, .splits = 15, .min_panel = 0.05,
                         .symmetric = symmetric, .symmetric_bias = bias};
    return p;
}

static const nn_split_pick picks[] = {NN_SPLIT_PERCENTILE, NN_SPLIT_TOP};

START_TEST(fully_symmetric_pairs_are_identical)
{
    nn_panels a = {0}, b = {0};
    for (size_t pk = 0; pk < 2; pk++)
        for (unsigned long seed = 0; seed < SEEDS; seed++)
            for (size_t c = 0; c < NCELLS; c++) {
                split_pair(cells[c], with_pick(pair_params(1, 0), picks[pk]), seed, &a, &b);
                REQUIRE(same_panels(&a, &b));
                assert_tiles(cells[c], &a);
            }
    nn_panels_free(&a);
    nn_panels_free(&b);
}
END_TEST

START_TEST(asymmetric_pairs_are_independent)
{
    nn_panels a = {0}, b = {0};
    int differ = 0;
    for (unsigned long seed = 0; seed < SEEDS; seed++) {
        split_pair(cells[1], pair_params(0, 0), seed, &a, &b);
        assert_tiles(cells[1], &a);
        assert_tiles(cells[1], &b);
        /* each step splits one panel of each cell */
        REQUIRE_GE(a.n, 1 + 15);
        REQUIRE_GE(b.n, 1 + 15);
        REQUIRE_LE(a.n, 1 + 2 * 15);
        REQUIRE_LE(b.n, 1 + 2 * 15);
        differ += !same_panels(&a, &b);
    }
    REQUIRE_GE(differ, SEEDS * 98 / 100);
    nn_panels_free(&a);
    nn_panels_free(&b);
}
END_TEST

START_TEST(partly_symmetric_pairs_share_some_panels)
{
    nn_panels a = {0}, b = {0};
    for (size_t pk = 0; pk < 2; pk++) {
    int some = 0, all = 0;
    for (unsigned long seed = 0; seed < SEEDS; seed++) {
        split_pair(cells[1], with_pick(pair_params(0.6, 0), picks[pk]), seed, &a, &b);
        assert_tiles(cells[1], &a);
        assert_tiles(cells[1], &b);
        /* a mirrored split counts for both cells, so each gets exactly one per step */
        REQUIRE_GE(a.n, 1 + 15);
        REQUIRE_GE(b.n, 1 + 15);
        REQUIRE_LE(a.n, 1 + 2 * 15);
        REQUIRE_LE(b.n, 1 + 2 * 15);
        size_t n = shared(&a, &b);
        some += n > 0;
        all += same_panels(&a, &b);
    }
    REQUIRE_GT(some, SEEDS / 3);
    REQUIRE_LT(all, SEEDS / 2);
    }
    nn_panels_free(&a);
    nn_panels_free(&b);
}
END_TEST

/* The whole cell's split is mirrored with probability symmetric_split whatever
 * the bias (its area share is 1); later, smaller panels' splits much less
 * often with a bias, so far fewer panels end up shared. */
START_TEST(bias_mirrors_small_panels_less)
{
    nn_panels a = {0}, b = {0};
    size_t shared_plain = 0, shared_biased = 0;
    int first_plain = 0, first_biased = 0;
    for (unsigned long seed = 0; seed < 2 * SEEDS; seed++) {
        nn_split_params one = pair_params(0.7, 0);
        one.splits = 1;
        split_pair(cells[1], one, seed, &a, &b);
        first_plain += same_panels(&a, &b);
        one.symmetric_bias = 2;
        split_pair(cells[1], one, seed, &a, &b);
        first_biased += same_panels(&a, &b);

        split_pair(cells[1], pair_params(0.7, 0), seed, &a, &b);
        shared_plain += shared(&a, &b);
        split_pair(cells[1], pair_params(0.7, 2), seed, &a, &b);
        shared_biased += shared(&a, &b);
    }
    REQUIRE_EQ(first_plain, first_biased); /* same draws, share 1: same outcome */
    REQUIRE(fabs(first_plain / (2.0 * SEEDS) - 0.7) < 0.08);
    REQUIRE_MSG(2 * shared_biased < shared_plain, "shared panels: %zu with bias 2, %zu without", shared_biased,
                  shared_plain);
    nn_panels_free(&a);
    nn_panels_free(&b);
}
END_TEST

/* In a pair the primary's every step, mirrored or not, splits one of its own
 * panels picked as split_pick says: with "percentile" one at or above the k-th
 * percentile and often outside the top k share; with "top" never outside it. */
START_TEST(pairs_pick_as_split_pick_says)
{
    nn_panels a0 = {0}, b0 = {0}, a1 = {0}, b1 = {0};
    for (size_t pk = 0; pk < 2; pk++) {
        int outside_top = 0, steps = 0;
        for (unsigned long seed = 0; seed < SEEDS; seed++)
            for (int n = 2; n <= 12; n += 5) {
                nn_split_params p = with_pick(pair_params(0.5, 0), picks[pk]);
                p.min_panel = 0;
                p.splits = n;
                split_pair(cells[1], p, seed, &a0, &b0);
                p.splits = n + 1;
                split_pair(cells[1], p, seed, &a1, &b1);
                size_t count = a0.n, rank = area_rank(&a0, split_panel(&a0, &a1));
                size_t allowed = count - (size_t)floor(p.k * (double)count + 1e-9);
                size_t top = (size_t)fmax(1, ceil(p.k * (double)count - 1e-9));
                REQUIRE_LT(rank, picks[pk] == NN_SPLIT_TOP ? top : allowed);
                outside_top += rank >= top;
                steps++;
            }
        if (picks[pk] == NN_SPLIT_PERCENTILE) REQUIRE_GT(outside_top, steps / 4);
    }
    nn_panels_free(&a0);
    nn_panels_free(&b0);
    nn_panels_free(&a1);
    nn_panels_free(&b1);
}
END_TEST

START_TEST(pair_is_deterministic)
{
    nn_panels a1 = {0}, b1 = {0}, a2 = {0}, b2 = {0};
    for (unsigned long seed = 0; seed < SEEDS; seed++) {
        split_pair(cells[seed % NCELLS], pair_params(0.5, 1), seed, &a1, &b1);
        split_pair(cells[seed % NCELLS], pair_params(0.5, 1), seed, &a2, &b2);
        REQUIRE(same_panels(&a1, &a2) && same_panels(&b1, &b2));
    }
    nn_panels_free(&a1);
    nn_panels_free(&b1);
    nn_panels_free(&a2);
    nn_panels_free(&b2);
}
END_TEST

/* ---- parameters ----------------------------------------------------------- */

static void assert_rejected(nn_split_params p, const char *message)
{
    nn_error err = {{0}};
    REQUIRE_EQ(nn_split_check(&p, &err), -1);
    ck_assert_str_eq(err.msg, message);
    nn_panels a = {0}, b = {0};
    nn_rng r = rng_for(1);
    REQUIRE_EQ(nn_split_cell(cells[0], &p, &r, &a, &err), -1);
    REQUIRE_EQ(nn_split_pair(cells[0], &p, &r, &a, &b, &err), -1);
    REQUIRE_EQ(a.n + b.n, 0);
    ck_assert_str_eq(err.msg, message);
}

START_TEST(bad_parameters_are_named)
{
    nn_split_params ok = {.scale = 0.8, .aspect = 2.5, .k = 0.2, .splits = 10, .symmetric = 0.5, .symmetric_bias = 1};
    nn_error err;
    REQUIRE_EQ(nn_split_check(&ok, &err), 0);
    nn_split_params p = ok;
    p.scale = 0;
    assert_rejected(p, "split_scale must be in (0, 1], got 0");
    p.scale = 1.5;
    assert_rejected(p, "split_scale must be in (0, 1], got 1.5");
    p.scale = NAN;
    assert_rejected(p, "split_scale must be in (0, 1], got nan");
    p = ok, p.aspect = 0.5;
    assert_rejected(p, "split_aspect must be >= 1, got 0.5");
    p = ok, p.k = 0;
    assert_rejected(p, "split_k must be in (0, 1], got 0");
    p = ok, p.k = 2;
    assert_rejected(p, "split_k must be in (0, 1], got 2");
    p = ok, p.splits = -1;
    assert_rejected(p, "splits must be in [0, 10000], got -1");
    p = ok, p.splits = 10001;
    assert_rejected(p, "splits must be in [0, 10000], got 10001");
    p = ok, p.min_panel = -0.5;
    assert_rejected(p, "min_panel must be a finite number >= 0, got -0.5");
    p = ok, p.min_panel = INFINITY;
    assert_rejected(p, "min_panel must be a finite number >= 0, got inf");
    p = ok, p.symmetric = 1.01;
    assert_rejected(p, "symmetric_split must be in [0, 1], got 1.01");
    p = ok, p.symmetric = -0.1;
    assert_rejected(p, "symmetric_split must be in [0, 1], got -0.1");
    p = ok, p.symmetric_bias = -1;
    assert_rejected(p, "symmetric_bias must be >= 0, got -1");
    p = ok, p.pick = (nn_split_pick)7;
    assert_rejected(p, "split_pick must be \"percentile\" or \"top\", got 7");
    p = ok, p.pick = NN_SPLIT_TOP;
    REQUIRE_EQ(nn_split_check(&p, &err), 0);
    p = ok, p.splits = 10000;
    REQUIRE_EQ(nn_split_check(&p, &err), 0);
    nn_split_pick pick = NN_SPLIT_TOP;
    REQUIRE_EQ(nn_split_pick_parse("percentile", &pick, &err), 0);
    REQUIRE_EQ(pick, NN_SPLIT_PERCENTILE);
    REQUIRE_EQ(nn_split_pick_parse("top", &pick, &err), 0);
    REQUIRE_EQ(pick, NN_SPLIT_TOP);
    REQUIRE_EQ(nn_split_pick_parse("largest", &pick, &err), -1);
    ck_assert_str_eq(err.msg, "split_pick must be \"percentile\" or \"top\", got \"largest\"");
    REQUIRE_EQ(pick, NN_SPLIT_TOP); /* untouched on failure */
}
END_TEST

START_TEST(bad_cells_are_rejected)
{
    nn_split_params p = params(0.8, 2.5, 0.2, 3, 0);
    nn_panels ps = {0};
    nn_rng r = rng_for(1);
    nn_error err;
    REQUIRE_EQ(nn_split_cell(rect(1, 0, 1, 1), &p, &r, &ps, &err), -1);
    REQUIRE_EQ(nn_split_cell(rect(0, 2, 1, 1), &p, &r, &ps, &err), -1);
    REQUIRE_EQ(nn_split_cell(rect(0, 0, NAN, 1), &p, &r, &ps, &err), -1);
    REQUIRE_EQ(nn_split_cell(rect(-1e308, 0, 1e308, 1), &p, &r, &ps, &err), -1);
    REQUIRE_EQ(ps.n, 0);
    ck_assert_ptr_nonnull(strstr(err.msg, "cell"));
}
END_TEST

/* The largest panel count allowed finishes and still tiles. */
START_TEST(many_splits)
{
    nn_panels a = {0}, b = {0};
    nn_split_params p = {.scale = 0.8, .aspect = 2.5, .k = 0.2, .splits = 10000, .symmetric = 0.5, .symmetric_bias = 0.5};
    split(cells[1], p, 1, &a);
    REQUIRE_GE(a.n, 10001);
    assert_tiles(cells[1], &a);
    split_pair(cells[1], p, 1, &a, &b);
    REQUIRE_GE(a.n, 10001);
    REQUIRE_GE(b.n, 10001);
    nn_panels_free(&a);
    nn_panels_free(&b);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("split");
    TCase *step = tcase_create("step");
    tcase_add_test(step, panels_tile_the_cell);
    tcase_add_test(step, no_side_shorter_than_min_panel);
    tcase_add_test(step, cell_too_small_for_min_panel_stays_whole);
    tcase_add_test(step, children_stay_out_of_the_margins);
    tcase_add_test(step, elongated_rects_get_one_line_across);
    tcase_add_test(step, squarish_rects_get_a_t_junction);
    tcase_add_test(step, no_room_on_one_axis_means_one_line);
    tcase_add_test(step, zero_splits_return_the_cell);
    tcase_add_test(step, splits_count_until_none_is_possible);
    tcase_add_test(step, the_split_panel_is_in_the_top_share);
    tcase_add_test(step, the_split_panel_is_at_or_above_the_percentile);
    tcase_add_test(step, top_pick_splits_as_before);
    tcase_add_test(step, same_seed_same_panels);
    tcase_add_test(step, split_appends);
    tcase_set_timeout(step, 120);
    suite_add_tcase(s, step);
    TCase *pair = tcase_create("pair");
    tcase_add_test(pair, fully_symmetric_pairs_are_identical);
    tcase_add_test(pair, asymmetric_pairs_are_independent);
    tcase_add_test(pair, partly_symmetric_pairs_share_some_panels);
    tcase_add_test(pair, bias_mirrors_small_panels_less);
    tcase_add_test(pair, pairs_pick_as_split_pick_says);
    tcase_add_test(pair, pair_is_deterministic);
    tcase_set_timeout(pair, 120);
    suite_add_tcase(s, pair);
    TCase *args = tcase_create("parameters");
    tcase_add_test(args, bad_parameters_are_named);
    tcase_add_test(args, bad_cells_are_rejected);
    tcase_add_test(args, many_splits);
    tcase_set_timeout(args, 120);
    suite_add_tcase(s, args);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
