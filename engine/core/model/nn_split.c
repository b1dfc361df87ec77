/* nn_split: the paper's T-junction split of grid cells into sub-panels (§3.1).
 *
 * A cell's panels live in a small array; a parallel index (`order`) keeps the
 * panels that can still be split sorted by area, descending, ties broken by
 * creation order, so neither pick (top k share, or all but the smallest k
 * share) needs a sort per step. A split puts its
 * first child in the parent's slot and appends the others, so indices never
 * move and a mirror pair can link panels by index. */
#include "nn_split.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define MAX_SPLITS 10000

/* k * count is compared with a whole number; keep rounding noise (0.7 * 10 =
 * 7.000000000000001) from adding a panel to the top share, or (0.35 * 180 =
 * 62.99999999999999) from keeping one out of the smallest share. */
#define TOP_EPS 1e-9

enum { CUT_NONE, CUT_U, CUT_V, CUT_T }; /* CUT_U: one line at u = x; CUT_V: one line at v = y */

typedef struct piece {
    nn_rect r;
    double area;
    unsigned long id; /* creation order */
    long link;        /* index of the identical panel in the partner cell, or -1 */
} piece;

typedef struct cellset {
    piece *p;
    size_t *order; /* splittable pieces, by area descending then id; same capacity as p */
    size_t n, norder, cap;
    unsigned long next_id;
    double area; /* the whole cell's, for the symmetric bias */
} cellset;

typedef struct span {
    double lo, hi, need;
    int ok;
} span;

typedef struct cut {
    int kind;
    double x, y;
    int drop; /* T junctions: the half line left out, as a direction 0 +u, 1 +v, 2 -u, 3 -v */
} cut;

int nn_split_pick_parse(const char *name, nn_split_pick *out, nn_error *err)
{
    if (name && !strcmp(name, "percentile")) *out = NN_SPLIT_PERCENTILE;
    else if (name && !strcmp(name, "top")) *out = NN_SPLIT_TOP;
    else return nn_error_set(err, "split_pick must be \"percentile\" or \"top\", got \"%s\"", name ? name : "");
    return 0;
}

void nn_panels_free(nn_panels *p)
{
    if (!p) return;
    free(p->r);
    p->r = NULL;
    p->n = p->cap = 0;
}

int nn_split_check(const nn_split_params *p, nn_error *err)
{
    if (!p) return nn_error_set(err, "no split parameters");
    /* Written as !(in range) so that NaN is refused too. */
    if (!(p->scale > 0 && p->scale <= 1)) return nn_error_set(err, "split_scale must be in (0, 1], got %g", p->scale);
    if (!(p->aspect >= 1)) return nn_error_set(err, "split_aspect must be >= 1, got %g", p->aspect);
    if (!(p->k > 0 && p->k <= 1)) return nn_error_set(err, "split_k must be in (0, 1], got %g", p->k);
    if (p->pick != NN_SPLIT_PERCENTILE && p->pick != NN_SPLIT_TOP)
        return nn_error_set(err, "split_pick must be \"percentile\" or \"top\", got %d", (int)p->pick);
    if (p->splits < 0 || p->splits > MAX_SPLITS)
        return nn_error_set(err, "splits must be in [0, %d], got %d", MAX_SPLITS, p->splits);
    if (!(isfinite(p->min_panel) && p->min_panel >= 0))
        return nn_error_set(err, "min_panel must be a finite number >= 0, got %g", p->min_panel);
    if (!(p->symmetric >= 0 && p->symmetric <= 1))
        return nn_error_set(err, "symmetric_split must be in [0, 1], got %g", p->symmetric);
    if (!(p->symmetric_bias >= 0))
        return nn_error_set(err, "symmetric_bias must be >= 0, got %g", p->symmetric_bias);
    return 0;
}

static int check_cell(nn_rect c, nn_error *err)
{
    double w = nn_rect_w(c), h = nn_rect_h(c);
    if (!(isfinite(c.u0) && isfinite(c.v0) && isfinite(c.u1) && isfinite(c.v1) && w > 0 && h > 0 &&
          isfinite(w * h)))
        return nn_error_set(err, "cell [%g, %g, %g, %g] is not a finite rectangle with u0 < u1 and v0 < v1",
                            c.u0, c.v0, c.u1, c.v1);
    return 0;
}

/* ---- one step ------------------------------------------------------------- */

/* Where a cut across [a, b] may fall: inside the centred copy scaled by `scale`
 * and at least min_panel from both ends. Usable when its midpoint passes the
 * exact child-width test, so draw_in always has a safe fallback. */
static span cut_span(double a, double b, const nn_split_params *p)
{
    double need = fmax((b - a) * (1 - p->scale) * 0.5, p->min_panel);
    span s = {a + need, b - need, need, 0};
    double mid = 0.5 * (s.lo + s.hi);
    s.ok = s.lo <= s.hi && mid > a && mid < b && mid - a >= need && b - mid >= need;
    return s;
}

static double draw_in(span s, double a, double b, nn_rng *rng)
{
    double x = s.lo + (s.hi - s.lo) * nn_rng_float(rng);
    /* Rounding at the span's ends can leave a child a hair narrower than
     * `need` (or empty); the midpoint was checked, so fall back to it. */
    if (!(x > a && x < b && x - a >= s.need && b - x >= s.need)) x = 0.5 * (s.lo + s.hi);
    return x;
}

/* The kind of step r allows: a single line across an elongated rectangle (for
 * squarer children), else a T junction, else whichever single line fits. */
static int cut_kind(nn_rect r, const nn_split_params *p, span *su, span *sv)
{
    double w = nn_rect_w(r), h = nn_rect_h(r);
    *su = cut_span(r.u0, r.u1, p);
    *sv = cut_span(r.v0, r.v1, p);
    if (h > p->aspect * w) return sv->ok ? CUT_V : CUT_NONE;
    if (w > p->aspect * h) return su->ok ? CUT_U : CUT_NONE;
    if (su->ok && sv->ok) return CUT_T;
    return su->ok ? CUT_U : sv->ok ? CUT_V : CUT_NONE;
}

static int splittable(nn_rect r, const nn_split_params *p)
{
    span su, sv;
    return cut_kind(r, p, &su, &sv) != CUT_NONE;
}

/* Draws in a fixed order: x, then y, then the dropped line. */
static cut plan_cut(nn_rect r, const nn_split_params *p, nn_rng *rng)
{
    span su, sv;
    cut c = {cut_kind(r, p, &su, &sv), 0, 0, 0};
    if (c.kind == CUT_U || c.kind == CUT_T) c.x = draw_in(su, r.u0, r.u1, rng);
    if (c.kind == CUT_V || c.kind == CUT_T) c.y = draw_in(sv, r.v0, r.v1, rng);
    if (c.kind == CUT_T) c.drop = (int)nn_rng_int(rng, 0, 3);
    return c;
}

static nn_rect rect(double u0, double v0, double u1, double v1)
{
    nn_rect r = {u0, v0, u1, v1};
    return r;
}

/* The children of r under c, the undivided side first; returns their count. */
static int children(nn_rect r, cut c, nn_rect out[3])
{
    double x = c.x, y = c.y;
    switch (c.kind) {
    case CUT_U:
        out[0] = rect(r.u0, r.v0, x, r.v1);
        out[1] = rect(x, r.v0, r.u1, r.v1);
        return 2;
    case CUT_V:
        out[0] = rect(r.u0, r.v0, r.u1, y);
        out[1] = rect(r.u0, y, r.u1, r.v1);
        return 2;
    default: break;
    }
    switch (c.drop) {
    case 0: /* no line to +u: the right side stays whole */
        out[0] = rect(x, r.v0, r.u1, r.v1);
        out[1] = rect(r.u0, r.v0, x, y);
        out[2] = rect(r.u0, y, x, r.v1);
        break;
    case 1: /* no line to +v: the top stays whole */
        out[0] = rect(r.u0, y, r.u1, r.v1);
        out[1] = rect(r.u0, r.v0, x, y);
        out[2] = rect(x, r.v0, r.u1, y);
        break;
    case 2: /* no line to -u: the left side stays whole */
        out[0] = rect(r.u0, r.v0, x, r.v1);
        out[1] = rect(x, r.v0, r.u1, y);
        out[2] = rect(x, y, r.u1, r.v1);
        break;
    default: /* no line to -v: the bottom stays whole */
        out[0] = rect(r.u0, r.v0, r.u1, y);
        out[1] = rect(r.u0, y, x, r.v1);
        out[2] = rect(x, y, r.u1, r.v1);
        break;
    }
    return 3;
}

/* ---- a cell's panels ------------------------------------------------------- */

static void cellset_free(cellset *c)
{
    free(c->p);
    free(c->order);
}

/* Room for `extra` more pieces; 0 or -1. */
static int reserve(cellset *c, size_t extra)
{
    if (c->n + extra <= c->cap) return 0;
    size_t cap = c->cap ? c->cap : 16;
    while (cap < c->n + extra) cap *= 2;
    piece *p = realloc(c->p, cap * sizeof *p);
    if (!p) return -1;
    c->p = p;
    size_t *o = realloc(c->order, cap * sizeof *o);
    if (!o) return -1; /* p is merely larger than cap says: harmless */
    c->order = o;
    c->cap = cap;
    return 0;
}

static int before(const piece *a, const piece *b)
{
    return a->area > b->area || (a->area == b->area && a->id < b->id);
}

/* Where piece k sits, or would sit, in the order (ids are unique, so the
 * order is strict and this is exact). */
static size_t order_pos(const cellset *c, size_t k)
{
    size_t lo = 0, hi = c->norder;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (before(&c->p[c->order[mid]], &c->p[k])) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

static void order_remove(cellset *c, size_t pos)
{
    memmove(&c->order[pos], &c->order[pos + 1], (c->norder - pos - 1) * sizeof *c->order);
    c->norder--;
}

/* Fills slot k with a new, unlinked panel and indexes it if it can be split. */
static void place(cellset *c, size_t k, nn_rect r, const nn_split_params *p)
{
    piece pc = {r, nn_rect_area(r), c->next_id++, -1};
    c->p[k] = pc;
    if (!splittable(r, p)) return;
    size_t pos = order_pos(c, k);
    memmove(&c->order[pos + 1], &c->order[pos], (c->norder - pos) * sizeof *c->order);
    c->order[pos] = k;
    c->norder++;
}

static int cellset_init(cellset *c, nn_rect cell, const nn_split_params *p)
{
    memset(c, 0, sizeof *c);
    c->area = nn_rect_area(cell);
    if (reserve(c, 1)) return -1;
    c->n = 1;
    place(c, 0, cell, p);
    return 0;
}

/* How many of the first splittable panels in the order a step picks among.
 * Top: the first max(1, ceil(k * count)). Percentile: all but the smallest
 * floor(k * count), at least one. (Equal areas are ranked by creation, as in
 * the order; with cuts drawn at random they do not come up.) */
static size_t candidates(const cellset *c, const nn_split_params *p)
{
    double n = (double)c->norder;
    if (p->pick == NN_SPLIT_TOP) {
        double top = ceil(p->k * n - TOP_EPS);
        return top < 1 ? 1 : top > n ? c->norder : (size_t)top;
    }
    double below = floor(p->k * n + TOP_EPS);
    return below >= n ? 1 : c->norder - (size_t)below;
}

/* Picks one of the candidates, alike; 0 when none can be split. One draw
 * either way, so the pick does not shift the draws after it. The caller has
 * reserved room for the children. */
static int pick(const cellset *c, const nn_split_params *p, nn_rng *rng, size_t *pos)
{
    if (c->norder == 0) return 0;
    size_t n = candidates(c, p);
    *pos = (size_t)nn_rng_int(rng, 0, (int64_t)n - 1);
    return 1;
}

/* Replaces the panel at order position pos by the children of cut; their slot
 * indices go to kids. */
static int apply(cellset *c, size_t pos, cut ct, const nn_split_params *p, size_t kids[3])
{
    size_t k = c->order[pos];
    nn_rect ch[3];
    int n = children(c->p[k].r, ct, ch);
    order_remove(c, pos);
    kids[0] = k;
    place(c, k, ch[0], p);
    for (int i = 1; i < n; i++) {
        kids[i] = c->n++;
        place(c, kids[i], ch[i], p);
    }
    return n;
}

/* Splits the panel at pos alone; its partner (if any) forgets the link. */
static void split_alone(cellset *c, cellset *partner, size_t pos, const nn_split_params *p, nn_rng *rng)
{
    size_t k = c->order[pos], kids[3];
    if (partner && c->p[k].link >= 0) partner->p[c->p[k].link].link = -1;
    apply(c, pos, plan_cut(c->p[k].r, p, rng), p, kids);
}

/* 1 split, 0 none possible, -1 out of memory. */
static int step_one(cellset *c, const nn_split_params *p, nn_rng *rng)
{
    size_t pos;
    if (reserve(c, 2)) return -1;
    if (!pick(c, p, rng, &pos)) return 0;
    split_alone(c, NULL, pos, p, rng);
    return 1;
}

static int panels_append(nn_panels *out, const cellset *c)
{
    size_t need = out->n + c->n;
    if (need > out->cap) {
        size_t cap = out->cap ? out->cap : 16;
        while (cap < need) {
            if (cap > SIZE_MAX / 2 / sizeof *out->r) return -1;
            cap *= 2;
        }
        nn_rect *r = realloc(out->r, cap * sizeof *r);
        if (!r) return -1;
        out->r = r;
        out->cap = cap;
    }
    for (size_t i = 0; i < c->n; i++) out->r[out->n++] = c->p[i].r;
    return 0;
}

static int check_args(nn_rect cell, const nn_split_params *p, nn_rng *rng, nn_error *err)
{
    if (nn_split_check(p, err) || check_cell(cell, err)) return -1;
    if (!rng) return nn_error_set(err, "no random stream");
    return 0;
}

int nn_split_cell(nn_rect cell, const nn_split_params *p, nn_rng *rng, nn_panels *out, nn_error *err)
{
    if (check_args(cell, p, rng, err)) return -1;
    cellset c;
    int st = cellset_init(&c, cell, p);
    for (int s = 0; st == 0 && s < p->splits; s++) {
        int r = step_one(&c, p, rng);
        if (r < 0) st = -1;
        else if (r == 0) break; /* nothing left to split: stop early */
    }
    if (st == 0) st = panels_append(out, &c);
    cellset_free(&c);
    return st ? nn_error_set(err, "out of memory") : 0;
}

/* ---- mirror pairs ---------------------------------------------------------- */

/* Bigger panels are mirrored more often: p * (area / cell area)^bias. */
static int mirrors(const cellset *a, size_t k, const nn_split_params *p, nn_rng *rng)
{
    double share = a->p[k].area / a->area;
    return nn_rng_float(rng) < p->symmetric * pow(share, p->symmetric_bias);
}

/* Splits a's panel at pos and its partner q in b with the same cut, linking
 * the children pairwise. 0 when q is not where it should be (never, while
 * linked panels stay identical), so the caller splits alone instead. */
static int split_mirrored(cellset *a, cellset *b, size_t pos, size_t q, const nn_split_params *p, nn_rng *rng)
{
    size_t qpos = order_pos(b, q);
    if (qpos >= b->norder || b->order[qpos] != q) return 0;
    size_t ka[3], kb[3];
    cut ct = plan_cut(a->p[a->order[pos]].r, p, rng);
    int n = apply(a, pos, ct, p, ka);
    apply(b, qpos, ct, p, kb);
    for (int i = 0; i < n; i++) {
        a->p[ka[i]].link = (long)kb[i];
        b->p[kb[i]].link = (long)ka[i];
    }
    return 1;
}

/* One step of both cells: a mirrored split counts for both; otherwise each
 * splits a panel of its own. 1, 0 when neither can split, -1 out of memory. */
static int step_pair(cellset *a, cellset *b, const nn_split_params *p, nn_rng *rng)
{
    if (reserve(a, 2) || reserve(b, 2)) return -1;
    int did = 0;
    size_t pos;
    if (pick(a, p, rng, &pos)) {
        size_t k = a->order[pos];
        long q = a->p[k].link;
        if (q >= 0 && mirrors(a, k, p, rng) && split_mirrored(a, b, pos, (size_t)q, p, rng)) return 1;
        split_alone(a, b, pos, p, rng);
        did = 1;
    }
    if (pick(b, p, rng, &pos)) {
        split_alone(b, a, pos, p, rng);
        did = 1;
    }
    return did;
}

int nn_split_pair(nn_rect cell, const nn_split_params *p, nn_rng *rng, nn_panels *a, nn_panels *b,
                  nn_error *err)
{
    if (check_args(cell, p, rng, err)) return -1;
    cellset ca, cb;
    int st = cellset_init(&ca, cell, p);
    if (cellset_init(&cb, cell, p)) st = -1; /* both initialised either way, so both can be freed */
    if (st == 0) ca.p[0].link = cb.p[0].link = 0;
    for (int s = 0; st == 0 && s < p->splits; s++) {
        int r = step_pair(&ca, &cb, p, rng);
        if (r < 0) st = -1;
        else if (r == 0) break;
    }
    size_t a_was = a->n;
    if (st == 0) st = panels_append(a, &ca);
    if (st == 0 && panels_append(b, &cb) != 0) {
        a->n = a_was; /* all or nothing */
        st = -1;
    }
    cellset_free(&ca);
    cellset_free(&cb);
    return st ? nn_error_set(err, "out of memory") : 0;
}
