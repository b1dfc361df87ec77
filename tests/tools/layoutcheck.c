/* layoutcheck: checks a layout dump (`nurnie run ... --dump-layout`) against
 * the frame it was made from, for the CLI tests.
 *
 *   layoutcheck DUMP.json FRAME.json [--min-panel X] [--nomino N]
 *               [--mirror-exact] [--mirror-differs] [--tile N]
 *
 * The frame is tiled as `nurnie run` tiles it (--tile N, NN_DEFAULT_TILE
 * unless given, 0 for none), so that the dump's nodes are the frame's.
 *
 * Checks the dump's shape; that the cells tile each node and the sub-panels
 * tile each non-pattern cell; the edge marks and pattern classes; with the
 * options, the smallest sub-panel side and the size of every cluster of
 * pattern cells; that pattern cells (and with --mirror-exact every sub-panel)
 * are mirror images on paired nodes; and that blocked sub-panels sit on one
 * side only of concave seams; that each pipe is a polyline of two or more
 * points inside its node, each step along u or v. Prints the first violations on stderr and a
 * summary on stdout. Exit status: 0 all good, 1 violations, 2 a file cannot be
 * read (or bad usage). */
#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_clip.h"
#include "nn_frame.h"
#include "nn_node_tiles.h"
#include "nn_grid.h"
#include "nn_layout.h"

/* Node-local lengths closer than this are the same: the dump rounds every
 * number to 6 decimals (by at most 5e-7), and the Lua side uses 1e-6 too. */
#define EPS 1e-6
/* Mirror images match within 1e-6, plus what floating point loses on the way
 * through world space. */
#define SYM_TOL (1e-6 + 1e-9)
/* The dump rounds both ends of a side: a side of exactly X may read X - 1e-6. */
#define ROUND_SLACK 1e-6
#define SHOW 10 /* violations printed; the rest only counted */

typedef struct opts {
    const char *dump, *frame;
    double min_panel; /* 0: not checked */
    int nomino;       /* 0: not checked */
    int mirror_exact, mirror_differs;
    double tile;      /* as nurnie run's --tile */
} opts;

/* A node of the dump, read into an nn_layout. */
typedef struct dnode {
    int fi;           /* index in the frame */
    double size[2];   /* as dumped */
    nn_layout *l;
    signed char *cls; /* per cell: -1 for a null class, else type * 4 + rotation */
} dnode;

typedef struct checker {
    const opts *o;
    const nn_frame *f;
    dnode *nodes;
    int n;
    int *of_frame;    /* frame index -> index in nodes, or -1 */
    long violations;
} checker;

static void bad(checker *c, const char *fmt, ...) NN_PRINTF(2, 3);
static void bad(checker *c, const char *fmt, ...)
{
    if (++c->violations > SHOW) return;
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "layoutcheck: %s: ", c->o->dump);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static void *xcalloc(size_t n, size_t size)
{
    void *p = calloc(n ? n : 1, size);
    if (!p) {
        fprintf(stderr, "layoutcheck: out of memory\n");
        exit(2);
    }
    return p;
}

static const char *node_name(const checker *c, const dnode *d) { return c->f->nodes[d->fi].name; }

/* ---- a uniform grid of buckets over rectangles --------------------------- */

/* Finds pairs of nearby rectangles and rectangles near a point in about linear
 * time: layouts hold up to millions of sub-panels. */
typedef struct gidx {
    double x0, y0, b; /* origin and bucket side */
    long nx, ny;
    size_t *start;    /* nx * ny + 1 offsets into item */
    size_t *item;     /* rectangle indices, bucket after bucket */
} gidx;

typedef struct span {
    long i0, i1, j0, j1;
} span;

static long bucket_1d(double x, double o, double b, long n)
{
    double k = floor((x - o) / b);
    if (!(k > 0)) return 0;
    return k >= (double)(n - 1) ? n - 1 : (long)k;
}

static span span_of(const gidx *g, nn_rect r, double pad)
{
    span s = {bucket_1d(r.u0 - pad, g->x0, g->b, g->nx), bucket_1d(r.u1 + pad, g->x0, g->b, g->nx),
              bucket_1d(r.v0 - pad, g->y0, g->b, g->ny), bucket_1d(r.v1 + pad, g->y0, g->b, g->ny)};
    return s;
}

static size_t count_entries(const gidx *g, const nn_rect *r, size_t n, double pad)
{
    size_t total = 0;
    for (size_t k = 0; k < n; k++) {
        span s = span_of(g, r[k], pad);
        total += (size_t)(s.i1 - s.i0 + 1) * (size_t)(s.j1 - s.j0 + 1);
    }
    return total;
}

/* Buckets about the size of an average rectangle, widened until neither the
 * bucket array nor the entries grow past a few per rectangle. */
static void choose_buckets(gidx *g, const nn_rect *r, size_t n, double pad)
{
    double x1 = -INFINITY, y1 = -INFINITY;
    g->x0 = g->y0 = INFINITY;
    for (size_t k = 0; k < n; k++) {
        g->x0 = fmin(g->x0, r[k].u0);
        g->y0 = fmin(g->y0, r[k].v0);
        x1 = fmax(x1, r[k].u1);
        y1 = fmax(y1, r[k].v1);
    }
    double w = x1 - g->x0, h = y1 - g->y0;
    g->b = sqrt(w * h / (double)n);
    if (!(g->b > 0)) g->b = fmax(w, h) / sqrt((double)n);
    if (!(g->b > 0)) g->b = 1;
    g->b = fmax(g->b, 4 * pad);
    for (;;) {
        g->nx = (long)(w / g->b) + 1;
        g->ny = (long)(h / g->b) + 1;
        if ((double)g->nx * (double)g->ny > 4.0 * (double)n + 64) {
            g->b *= 1.5;
            continue;
        }
        if (count_entries(g, r, n, pad) > 16 * n + ((size_t)1 << 20)) {
            g->b *= 2;
            continue;
        }
        return;
    }
}

static void gidx_build(gidx *g, const nn_rect *r, size_t n, double pad)
{
    memset(g, 0, sizeof *g);
    if (n == 0) return;
    choose_buckets(g, r, n, pad);
    size_t nb = (size_t)g->nx * (size_t)g->ny;
    g->start = xcalloc(nb + 1, sizeof *g->start);
    g->item = xcalloc(count_entries(g, r, n, pad), sizeof *g->item);
    size_t *cursor = xcalloc(nb, sizeof *cursor);
    for (int pass = 0; pass < 2; pass++) {
        for (size_t k = 0; k < n; k++) {
            span s = span_of(g, r[k], pad);
            for (long j = s.j0; j <= s.j1; j++)
                for (long i = s.i0; i <= s.i1; i++) {
                    size_t bid = (size_t)j * (size_t)g->nx + (size_t)i;
                    if (pass == 0) g->start[bid + 1]++;
                    else g->item[cursor[bid]++] = k;
                }
        }
        if (pass == 0) {
            for (size_t b = 0; b < nb; b++) g->start[b + 1] += g->start[b];
            memcpy(cursor, g->start, nb * sizeof *cursor);
        }
    }
    free(cursor);
}

static void gidx_free(gidx *g)
{
    free(g->start);
    free(g->item);
}

/* Whether (x, y) falls in bucket (i, j): a pair met in several buckets is
 * handled in the one that holds a point both rectangles contain. */
static int gidx_owns(const gidx *g, double x, double y, long i, long j)
{
    return bucket_1d(x, g->x0, g->b, g->nx) == i && bucket_1d(y, g->y0, g->b, g->ny) == j;
}

typedef void (*pair_fn)(void *ctx, size_t a, size_t b, long i, long j);

static void gidx_pairs(const gidx *g, pair_fn fn, void *ctx)
{
    if (!g->start) return;
    for (long j = 0; j < g->ny; j++)
        for (long i = 0; i < g->nx; i++) {
            size_t bid = (size_t)j * (size_t)g->nx + (size_t)i, s = g->start[bid], e = g->start[bid + 1];
            for (size_t a = s; a < e; a++)
                for (size_t b = a + 1; b < e; b++) fn(ctx, g->item[a], g->item[b], i, j);
        }
}

/* ---- reading the dump ---------------------------------------------------- */

static char *read_text(const char *path, size_t *len)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) return NULL;
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        n += fread(buf + n, 1, cap - n, fp);
        if (n < cap) break;
        char *more = cap < ((size_t)1 << 40) ? realloc(buf, cap * 2) : NULL;
        if (!more) free(buf);
        buf = more;
        cap *= 2;
    }
    int failed = !buf || ferror(fp);
    fclose(fp);
    if (failed) {
        free(buf);
        return NULL;
    }
    *len = n;
    return buf;
}

/* Every key present, and no other. */
static int check_keys(checker *c, const cJSON *o, const char *const *keys, const char *where)
{
    if (!cJSON_IsObject(o)) {
        bad(c, "%s: not an object", where);
        return -1;
    }
    int ok = 0;
    for (int i = 0; keys[i]; i++)
        if (!cJSON_GetObjectItemCaseSensitive(o, keys[i])) {
            bad(c, "%s: key '%s' missing", where, keys[i]);
            ok = -1;
        }
    for (const cJSON *k = o->child; k; k = k->next) {
        int known = 0;
        for (int i = 0; keys[i] && !known; i++) known = !strcmp(k->string, keys[i]);
        if (!known) {
            bad(c, "%s: unknown key '%s'", where, k->string);
            ok = -1;
        }
    }
    return ok;
}

static const cJSON *key(const cJSON *o, const char *k) { return cJSON_GetObjectItemCaseSensitive(o, k); }

static int read_nums(checker *c, const cJSON *a, int n, double *out, const char *where)
{
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) != n) {
        bad(c, "%s: not an array of %d numbers", where, n);
        return -1;
    }
    int i = 0;
    for (const cJSON *x = a->child; x; x = x->next, i++) {
        if (!cJSON_IsNumber(x) || !isfinite(x->valuedouble)) {
            bad(c, "%s: item %d is not a finite number", where, i);
            return -1;
        }
        out[i] = x->valuedouble;
    }
    return 0;
}

static int read_rect(checker *c, const cJSON *a, nn_rect *r, const char *where)
{
    double x[4];
    if (read_nums(c, a, 4, x, where)) return -1;
    *r = (nn_rect){x[0], x[1], x[2], x[3]};
    if (!(r->u0 < r->u1 && r->v0 < r->v1)) {
        bad(c, "%s: [%g, %g, %g, %g] is empty or reversed", where, x[0], x[1], x[2], x[3]);
        return -1;
    }
    return 0;
}

static int read_bool(checker *c, const cJSON *b, int *out, const char *where)
{
    if (!cJSON_IsBool(b)) {
        bad(c, "%s: not a boolean", where);
        return -1;
    }
    *out = cJSON_IsTrue(b);
    return 0;
}

/* null, or {"type": one of the six names, "rotation": 0..3}. */
static int read_class(checker *c, const cJSON *j, int *out, const char *where)
{
    static const char *const keys[] = {"type", "rotation", NULL};
    *out = -1;
    if (cJSON_IsNull(j)) return 0;
    if (check_keys(c, j, keys, where)) return -1;
    const cJSON *t = key(j, "type"), *r = key(j, "rotation");
    int type = -1;
    for (int k = 0; cJSON_IsString(t) && k < 6 && type < 0; k++)
        if (!strcmp(t->valuestring, nn_pattern_class_name((enum nn_pattern_class)k))) type = k;
    if (type < 0) {
        bad(c, "%s: type is not one of none, one, opposite, adjacent, three, four", where);
        return -1;
    }
    if (!cJSON_IsNumber(r) || r->valuedouble != floor(r->valuedouble) || r->valuedouble < 0 || r->valuedouble > 3) {
        bad(c, "%s: rotation is not 0, 1, 2 or 3", where);
        return -1;
    }
    *out = type * 4 + (int)r->valuedouble;
    return 0;
}

static void read_panels(checker *c, const cJSON *a, nn_layout *l, const char *where)
{
    static const char *const keys[] = {"rect", "blocked", NULL};
    char w[256];
    if (!cJSON_IsArray(a)) {
        bad(c, "%s: panels is not an array", where);
        return;
    }
    int k = 0;
    for (const cJSON *p = a->child; p; p = p->next, k++) {
        snprintf(w, sizeof w, "%s panel %d", where, k);
        nn_rect r;
        int blocked;
        if (check_keys(c, p, keys, w) || read_rect(c, key(p, "rect"), &r, w) ||
            read_bool(c, key(p, "blocked"), &blocked, w))
            continue;
        if (nn_layout_add_panel(l, r, blocked)) exit(2);
    }
}

/* Adds the cell to the node's layout; one that is malformed is left out, and
 * then shows again as a gap in the tiling. */
static void read_cell(checker *c, const cJSON *j, dnode *d, size_t *cap_cls, const char *where)
{
    static const char *const keys[] = {"rect", "pattern", "edge", "class", "panels", NULL};
    nn_rect r;
    int pattern, edge, cls;
    if (check_keys(c, j, keys, where) || read_rect(c, key(j, "rect"), &r, where) ||
        read_bool(c, key(j, "pattern"), &pattern, where) || read_bool(c, key(j, "edge"), &edge, where) ||
        read_class(c, key(j, "class"), &cls, where))
        return;
    if ((cls >= 0) != pattern) bad(c, "%s: class is %s for a %spattern cell", where, cls >= 0 ? "set" : "null",
                                   pattern ? "" : "non-");
    if (nn_layout_add_cell(d->l, r, pattern, edge, 0)) exit(2);
    if (d->l->ncells > *cap_cls) {
        *cap_cls = 2 * d->l->ncells;
        d->cls = realloc(d->cls, *cap_cls);
        if (!d->cls) exit(2);
    }
    d->cls[d->l->ncells - 1] = (signed char)cls;
    read_panels(c, key(j, "panels"), d->l, where);
}

static int near_all(const double *a, nn_vec3 b)
{
    return fabs(a[0] - b.x) <= EPS * (1 + fabs(b.x)) && fabs(a[1] - b.y) <= EPS * (1 + fabs(b.y)) &&
           fabs(a[2] - b.z) <= EPS * (1 + fabs(b.z));
}

/* The node's geometry and partner, as the frame has them. */
static void check_header(checker *c, const cJSON *j, const nn_node *nd, dnode *d, const char *where)
{
    double o[3], u[3], v[3];
    if (!read_nums(c, key(j, "origin"), 3, o, where) && !near_all(o, nd->origin))
        bad(c, "%s: origin differs from the frame", where);
    if (!read_nums(c, key(j, "u"), 3, u, where) && !near_all(u, nd->u)) bad(c, "%s: u differs from the frame", where);
    if (!read_nums(c, key(j, "v"), 3, v, where) && !near_all(v, nd->v)) bad(c, "%s: v differs from the frame", where);
    if (read_nums(c, key(j, "size"), 2, d->size, where)) {
        d->size[0] = nd->size[0];
        d->size[1] = nd->size[1];
    } else if (fabs(d->size[0] - nd->size[0]) > EPS * (1 + nd->size[0]) ||
               fabs(d->size[1] - nd->size[1]) > EPS * (1 + nd->size[1])) {
        bad(c, "%s: size [%g, %g] differs from the frame's [%g, %g]", where, d->size[0], d->size[1], nd->size[0],
            nd->size[1]);
    }
    const cJSON *p = key(j, "partner");
    const char *want = nd->partner >= 0 ? c->f->nodes[nd->partner].name : NULL;
    if (!cJSON_IsNull(p) && !cJSON_IsString(p)) bad(c, "%s: partner is neither a name nor null", where);
    else if (cJSON_IsNull(p) ? want != NULL : !want || strcmp(p->valuestring, want))
        bad(c, "%s: partner is %s, the frame says %s", where, cJSON_IsNull(p) ? "null" : p->valuestring,
            want ? want : "none");
}

/* A list of rings, each a list of [s, t], appended to p. */
static int read_rings(checker *c, const cJSON *a, nn_poly *p, const char *where)
{
    if (!cJSON_IsArray(a)) return bad(c, "%s: not a list of rings", where), -1;
    for (const cJSON *ring = a->child; ring; ring = ring->next) {
        int n = cJSON_GetArraySize(ring), i = 0;
        double *xy = xcalloc(2 * (size_t)(n + 1), sizeof *xy);
        for (const cJSON *pt = cJSON_IsArray(ring) ? ring->child : NULL; pt; pt = pt->next, i++)
            if (read_nums(c, pt, 2, xy + 2 * i, where)) return free(xy), -1;
        if (n < 3 || nn_poly_add_ring(p, xy, (size_t)n)) return free(xy), bad(c, "%s: a ring of %d points", where, n), -1;
        free(xy);
    }
    return 0;
}

/* An outlined node's cells the outline crosses, with their pieces. */
static void read_hull_cells(checker *c, const cJSON *a, dnode *d, const char *where)
{
    static const char *const keys[] = {"rect", "piece", NULL};
    char w[240];
    size_t i = 0;
    if (!cJSON_IsArray(a)) return bad(c, "%s: hull_cells is not an array", where);
    for (const cJSON *h = a->child; h; h = h->next, i++) {
        nn_rect r;
        nn_poly piece = {0};
        snprintf(w, sizeof w, "%s hull cell %zu", where, i);
        if (!check_keys(c, h, keys, w) && !read_rect(c, key(h, "rect"), &r, w) &&
            !read_rings(c, key(h, "piece"), &piece, w) && nn_layout_add_hull_cell(d->l, r, &piece))
            exit(2);
        nn_poly_free(&piece);
    }
}

/* The routed pipes: polylines of two or more [s, t], each inside the node,
 * each step along u or along v (pipes run on sub-panel edges, paper §3.5). */
static void read_pipes(checker *c, const cJSON *a, dnode *d, const char *where)
{
    char w[240];
    size_t i = 0;
    if (!cJSON_IsArray(a)) return bad(c, "%s: pipes is not an array", where);
    for (const cJSON *pipe = a->child; pipe; pipe = pipe->next, i++) {
        snprintf(w, sizeof w, "%s pipe %zu", where, i);
        int n = cJSON_IsArray(pipe) ? cJSON_GetArraySize(pipe) : 0, k = 0;
        if (n < 2) {
            bad(c, "%s: not a list of 2 or more points", w);
            continue;
        }
        double *xy = xcalloc(2 * (size_t)n, sizeof *xy);
        for (const cJSON *pt = pipe->child; pt; pt = pt->next, k++) {
            if (read_nums(c, pt, 2, xy + 2 * k, w)) break;
            double s = xy[2 * k], t = xy[2 * k + 1];
            if (s < -EPS || t < -EPS || s > d->size[0] + EPS || t > d->size[1] + EPS)
                bad(c, "%s: point %d (%g, %g) is outside the node", w, k, s, t);
            if (k && fabs(s - xy[2 * k - 2]) > EPS && fabs(t - xy[2 * k - 1]) > EPS)
                bad(c, "%s: step %d runs along neither u nor v", w, k);
        }
        if (k == n && nn_layout_add_pipe(d->l, xy, (size_t)n)) exit(2);
        free(xy);
    }
}

static void read_node(checker *c, const cJSON *j, int k, int *last_fi)
{
    static const char *const keys[] = {"name", "origin", "u", "v", "size", "partner", "cells", "pipes", NULL};
    static const char *const outlined_keys[] = {"name", "origin", "u", "v", "size", "partner", "outline",
                                                "hull_cells", "cells", "pipes", NULL};
    char where[160], cw[224];
    snprintf(where, sizeof where, "node %d", k);
    const cJSON *name = cJSON_IsObject(j) ? key(j, "name") : NULL;
    int fi = cJSON_IsString(name) ? nn_frame_find(c->f, name->valuestring) : -1;
    if (check_keys(c, j, fi >= 0 && c->f->nodes[fi].outline ? outlined_keys : keys, where)) return;
    if (fi < 0) {
        bad(c, "%s: name is not a node of the frame", where);
        return;
    }
    snprintf(where, sizeof where, "node %d '%s'", k, name->valuestring);
    if (c->of_frame[fi] >= 0) {
        bad(c, "%s: given twice", where);
        return;
    }
    if (fi < *last_fi) bad(c, "%s: out of frame order", where);
    *last_fi = fi;
    dnode *d = &c->nodes[c->n++];
    c->of_frame[fi] = c->n - 1;
    d->fi = fi;
    d->l = nn_layout_new(fi);
    if (!d->l) exit(2);
    check_header(c, j, &c->f->nodes[fi], d, where);
    if (c->f->nodes[fi].outline) read_hull_cells(c, key(j, "hull_cells"), d, where);
    const cJSON *cells = key(j, "cells");
    if (!cJSON_IsArray(cells)) {
        bad(c, "%s: cells is not an array", where);
        return;
    }
    size_t cap = 0, i = 0;
    for (const cJSON *cell = cells->child; cell; cell = cell->next, i++) {
        snprintf(cw, sizeof cw, "%s cell %zu", where, i);
        read_cell(c, cell, d, &cap, cw);
    }
    read_pipes(c, key(j, "pipes"), d, where);
}

/* 0, 1 for a dump that is not a layout at all, 2 when it cannot be read. */
static int read_dump(checker *c)
{
    size_t len = 0;
    char *text = read_text(c->o->dump, &len);
    if (!text) {
        fprintf(stderr, "layoutcheck: %s: cannot read: %s\n", c->o->dump, strerror(errno ? errno : EIO));
        return 2;
    }
    cJSON *root = cJSON_ParseWithLength(text, len);
    free(text);
    static const char *const keys[] = {"nurnie_layout", "nodes", NULL};
    if (!root) bad(c, "not JSON");
    else if (!check_keys(c, root, keys, "the top level")) {
        const cJSON *v = key(root, "nurnie_layout");
        cJSON *nodes = cJSON_GetObjectItemCaseSensitive(root, "nodes");
        if (!cJSON_IsNumber(v) || v->valuedouble != 1) bad(c, "nurnie_layout: not 1");
        if (!cJSON_IsArray(nodes)) bad(c, "nodes: not an array");
        int k = 0, last = -1;
        c->nodes = xcalloc((size_t)cJSON_GetArraySize(nodes) + 1, sizeof *c->nodes);
        /* Node by node, each freed once read: the tree of a big dump is large. */
        for (cJSON *j; cJSON_IsArray(nodes) && (j = cJSON_DetachItemFromArray(nodes, 0)) != NULL; k++) {
            read_node(c, j, k, &last);
            cJSON_Delete(j);
        }
    }
    cJSON_Delete(root);
    return 0;
}

/* ---- tiling -------------------------------------------------------------- */

typedef struct overlap_ctx {
    checker *c;
    const dnode *d;
    const nn_rect *r;
    const size_t *ids;   /* rectangle -> cell or panel number, for messages */
    const gidx *g;
    const char *what;
} overlap_ctx;

static void on_overlap(void *p, size_t a, size_t b, long i, long j)
{
    overlap_ctx *x = p;
    nn_rect ra = x->r[a], rb = x->r[b];
    double u0 = fmax(ra.u0, rb.u0), v0 = fmax(ra.v0, rb.v0);
    if (fmin(ra.u1, rb.u1) - u0 <= EPS || fmin(ra.v1, rb.v1) - v0 <= EPS) return;
    if (!gidx_owns(x->g, u0, v0, i, j)) return;
    bad(x->c, "node '%s': %s %zu and %zu overlap", node_name(x->c, x->d), x->what, x->ids[a], x->ids[b]);
}

static void find_overlaps(checker *c, const dnode *d, const nn_rect *r, const size_t *ids, size_t n, const char *what)
{
    gidx g;
    gidx_build(&g, r, n, 0);
    overlap_ctx x = {c, d, r, ids, &g, what};
    gidx_pairs(&g, on_overlap, &x);
    gidx_free(&g);
}

static int inside(nn_rect r, nn_rect box)
{
    return r.u0 >= box.u0 - EPS && r.v0 >= box.v0 - EPS && r.u1 <= box.u1 + EPS && r.v1 <= box.v1 + EPS;
}

static int same_rect(nn_rect a, nn_rect b, double tol)
{
    return fabs(a.u0 - b.u0) <= tol && fabs(a.v0 - b.v0) <= tol && fabs(a.u1 - b.u1) <= tol && fabs(a.v1 - b.v1) <= tol;
}

static int area_matches(double sum, double want) { return fabs(sum - want) <= 1e-6 * want + 1e-12; }

/* An outlined node (frame format 2): its cells lie wholly inside the outline,
 * the pieces of the cells it crosses inside their cells, and the cells and
 * pieces together cover exactly the outline less its holes. */
static void check_outlined(checker *c, const dnode *d, const nn_poly *outline)
{
    const nn_layout *l = d->l;
    double sum = nn_poly_area(&l->pieces);
    for (size_t i = 0; i < l->ncells; i++) {
        nn_rect cr = l->cells[i].r;
        nn_poly cell = {0}, in = {0};
        if (nn_poly_add_rect(&cell, cr.u0, cr.v0, cr.u1, cr.v1) || nn_clip(&cell, outline, NN_CLIP_AND, 0, &in)) exit(2);
        if (!area_matches(nn_poly_area(&in), nn_rect_area(cr)))
            bad(c, "node '%s' cell %zu: [%g, %g, %g, %g] is not wholly inside the outline", node_name(c, d), i, cr.u0,
                cr.v0, cr.u1, cr.v1);
        sum += nn_rect_area(cr);
        nn_poly_free(&cell);
        nn_poly_free(&in);
    }
    for (size_t k = 0; k < l->nhull; k++) {
        nn_rect hr = l->hull_rects[k];
        for (int r = k ? l->hull_ring_end[k - 1] : 0; r < l->hull_ring_end[k]; r++)
            for (size_t i = nn_poly_ring_start(&l->pieces, r); i < l->pieces.ring_end[r]; i++) {
                double s = l->pieces.xy[2 * i], t = l->pieces.xy[2 * i + 1];
                if (s < hr.u0 - EPS || s > hr.u1 + EPS || t < hr.v0 - EPS || t > hr.v1 + EPS)
                    bad(c, "node '%s' hull cell %zu: its piece leaves the cell at (%g, %g)", node_name(c, d), k, s, t);
            }
    }
    if (!area_matches(sum, nn_poly_area(outline)))
        bad(c, "node '%s': the cells and pieces cover %.9g of the outline's area %.9g", node_name(c, d), sum,
            nn_poly_area(outline));
}

/* Inside the node, areas summing to the node's and no two overlapping: the
 * cells cover the node exactly. Edge cells are those that touch its border. */
static void check_cells(checker *c, const dnode *d)
{
    if (c->f->nodes[d->fi].outline) return check_outlined(c, d, c->f->nodes[d->fi].outline);
    const nn_layout *l = d->l;
    nn_rect node = {0, 0, d->size[0], d->size[1]};
    nn_rect *r = xcalloc(l->ncells, sizeof *r);
    size_t *ids = xcalloc(l->ncells, sizeof *ids);
    double sum = 0;
    for (size_t i = 0; i < l->ncells; i++) {
        nn_rect cr = r[i] = l->cells[i].r;
        ids[i] = i;
        sum += nn_rect_area(cr);
        if (!inside(cr, node))
            bad(c, "node '%s' cell %zu: [%g, %g, %g, %g] is outside the node", node_name(c, d), i, cr.u0, cr.v0, cr.u1,
                cr.v1);
        int border = cr.u0 <= EPS || cr.v0 <= EPS || cr.u1 >= node.u1 - EPS || cr.v1 >= node.v1 - EPS;
        if (border != l->cells[i].edge)
            bad(c, "node '%s' cell %zu: edge is %s but it %s the node's border", node_name(c, d), i,
                l->cells[i].edge ? "true" : "false", border ? "touches" : "does not touch");
    }
    if (!area_matches(sum, nn_rect_area(node)))
        bad(c, "node '%s': the cells cover %.9g of its area %.9g", node_name(c, d), sum, nn_rect_area(node));
    find_overlaps(c, d, r, ids, l->ncells, "cells");
    free(r);
    free(ids);
}

/* A pattern cell: no panel, or one equal to the cell (either convention). */
static void check_pattern_panels(checker *c, const dnode *d, size_t i)
{
    const nn_layout_cell *cell = &d->l->cells[i];
    if (cell->count == 0) return;
    if (cell->count > 1 || !same_rect(d->l->panels[cell->first].r, cell->r, EPS))
        bad(c, "node '%s' cell %zu: a pattern cell has %zu panels (want none, or one equal to the cell)",
            node_name(c, d), i, cell->count);
}

static void check_min_panel(checker *c, const dnode *d, size_t i, size_t k)
{
    double x = c->o->min_panel, floor_x = x - 1e-9 - ROUND_SLACK;
    nn_rect cr = d->l->cells[i].r, pr = d->l->panels[k].r;
    if ((nn_rect_w(pr) < floor_x && nn_rect_w(cr) >= floor_x) || (nn_rect_h(pr) < floor_x && nn_rect_h(cr) >= floor_x))
        bad(c, "node '%s' cell %zu panel %zu: %g x %g has a side shorter than %g", node_name(c, d), i, k,
            nn_rect_w(pr), nn_rect_h(pr), x);
}

/* Sub-panels inside their cell and summing to its area; overlaps are looked
 * for across the whole node at once (cells are disjoint, so that is the same). */
static void check_panels(checker *c, const dnode *d)
{
    const nn_layout *l = d->l;
    for (size_t i = 0; i < l->ncells; i++) {
        const nn_layout_cell *cell = &l->cells[i];
        double sum = 0;
        for (size_t k = cell->first; k < cell->first + cell->count; k++) {
            sum += nn_rect_area(l->panels[k].r);
            if (!inside(l->panels[k].r, cell->r))
                bad(c, "node '%s' cell %zu panel %zu: outside its cell", node_name(c, d), i, k);
            if (c->o->min_panel > 0) check_min_panel(c, d, i, k);
        }
        if (cell->pattern) check_pattern_panels(c, d, i);
        else if (!area_matches(sum, nn_rect_area(cell->r)))
            bad(c, "node '%s' cell %zu: its %zu panels cover %.9g of its area %.9g", node_name(c, d), i, cell->count,
                sum, nn_rect_area(cell->r));
    }
    nn_rect *r = xcalloc(l->npanels, sizeof *r);
    size_t *ids = xcalloc(l->npanels, sizeof *ids);
    for (size_t k = 0; k < l->npanels; k++) {
        r[k] = l->panels[k].r;
        ids[k] = k;
    }
    find_overlaps(c, d, r, ids, l->npanels, "panels");
    free(r);
    free(ids);
}

/* ---- pattern cells: classes and clusters --------------------------------- */

typedef struct cluster_ctx {
    const nn_rect *r;
    const gidx *g;
    size_t *parent;
    int *mask;
} cluster_ctx;

static size_t find_root(size_t *parent, size_t i)
{
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

/* The direction (0 +u, 1 +v, 2 -u, 3 -v) in which b borders a along an edge,
 * or -1; (*x, *y) a point of the shared edge. */
static int shared_edge(nn_rect a, nn_rect b, double *x, double *y)
{
    double ov = fmin(a.v1, b.v1) - fmax(a.v0, b.v0), ou = fmin(a.u1, b.u1) - fmax(a.u0, b.u0);
    *x = fmax(a.u0, b.u0);
    *y = fmax(a.v0, b.v0);
    if (ov > EPS && fabs(a.u1 - b.u0) <= EPS) return *x = a.u1, 0;
    if (ov > EPS && fabs(b.u1 - a.u0) <= EPS) return *x = a.u0, 2;
    if (ou > EPS && fabs(a.v1 - b.v0) <= EPS) return *y = a.v1, 1;
    if (ou > EPS && fabs(b.v1 - a.v0) <= EPS) return *y = a.v0, 3;
    return -1;
}

static void on_neighbours(void *p, size_t a, size_t b, long i, long j)
{
    cluster_ctx *x = p;
    double px, py;
    int dir = shared_edge(x->r[a], x->r[b], &px, &py);
    if (dir < 0 || !gidx_owns(x->g, px, py, i, j)) return;
    x->mask[a] |= 1 << dir;
    x->mask[b] |= 1 << ((dir + 2) % 4);
    x->parent[find_root(x->parent, a)] = find_root(x->parent, b);
}

static void check_clusters(checker *c, const dnode *d, const size_t *cell_of, size_t n, size_t *parent)
{
    size_t *size = xcalloc(n, sizeof *size);
    for (size_t k = 0; k < n; k++) size[find_root(parent, k)]++;
    for (size_t k = 0; k < n; k++)
        if (parent[k] == k && size[k] != (size_t)c->o->nomino)
            bad(c, "node '%s': the cluster of pattern cells around cell %zu has %zu cells, not %d", node_name(c, d),
                cell_of[k], size[k], c->o->nomino);
    free(size);
}

/* A half's side on the mirror plane (0 +u, 1 +v, 2 -u, 3 -v), from the
 * frame's geometry: the edge whose two corners lie on the plane; -1 for none
 * (a whole node, or a tile of a half away from the plane). */
static int plane_side(const nn_frame *f, const nn_node *n)
{
    if (!n->half || f->symmetry == NN_SYM_NONE) return -1;
    double o[3] = {n->origin.x, n->origin.y, n->origin.z}, u[3] = {n->u.x, n->u.y, n->u.z},
           v[3] = {n->v.x, n->v.y, n->v.z};
    int a = f->symmetry;
    double w = n->size[0] * u[a], h = n->size[1] * v[a], at = o[a] - f->symmetry_at;
    double ends[4][2] = {{at + w, at + w + h}, {at + h, at + w + h}, {at, at + h}, {at, at + w}};
    double tol = 1e-9 * (1 + fabs(at) + fabs(w) + fabs(h));
    for (int d = 0; d < 4; d++)
        if (fabs(ends[d][0]) <= tol && fabs(ends[d][1]) <= tol) return d;
    return -1;
}

/* Neighbours found from the rectangles themselves: each pattern cell's class
 * must be the one its pattern neighbours give (nn_pattern_classify). On a
 * half, a pattern cell at the mirror plane has its own image across it for a
 * neighbour (the pair shares its cells). */
static void check_pattern(checker *c, const dnode *d, long *npattern)
{
    const nn_layout *l = d->l;
    size_t n = 0;
    for (size_t i = 0; i < l->ncells; i++) n += l->cells[i].pattern != 0;
    *npattern += (long)n;
    nn_rect *r = xcalloc(n, sizeof *r);
    size_t *cell_of = xcalloc(n, sizeof *cell_of), *parent = xcalloc(n, sizeof *parent);
    int *mask = xcalloc(n, sizeof *mask);
    for (size_t i = 0, k = 0; i < l->ncells; i++)
        if (l->cells[i].pattern) {
            parent[k] = k;
            cell_of[k] = i;
            r[k++] = l->cells[i].r;
        }
    gidx g;
    gidx_build(&g, r, n, 2 * EPS);
    cluster_ctx x = {r, &g, parent, mask};
    gidx_pairs(&g, on_neighbours, &x);
    int side = plane_side(c->f, &c->f->nodes[d->fi]);
    for (size_t k = 0; side >= 0 && k < n; k++) {
        double at[4] = {r[k].u1 - d->size[0], r[k].v1 - d->size[1], r[k].u0, r[k].v0};
        if (fabs(at[side]) <= EPS) mask[k] |= 1 << side;
    }
    for (size_t k = 0; k < n; k++) {
        int rot, cls = d->cls[cell_of[k]];
        enum nn_pattern_class t = nn_pattern_classify(mask[k], &rot);
        if (cls >= 0 && cls != (int)t * 4 + rot)
            bad(c, "node '%s' cell %zu: class %s/%d, but its pattern neighbours make it %s/%d", node_name(c, d),
                cell_of[k], nn_pattern_class_name((enum nn_pattern_class)(cls / 4)), cls % 4, nn_pattern_class_name(t), rot);
    }
    if (c->o->nomino > 0) check_clusters(c, d, cell_of, n, parent);
    gidx_free(&g);
    free(r);
    free(cell_of);
    free(parent);
    free(mask);
}

/* ---- mirror pairs -------------------------------------------------------- */

/* A rectangle of node a, reflected across the plane, in b's coordinates. */
static nn_vec3 reflect(const nn_frame *f, nn_vec3 p)
{
    nn_vec3 r = nn_v3_reflect(p, f->symmetry);
    if (f->symmetry_at == 0) return r;
    double shift = 2 * f->symmetry_at; /* the plane is axis = symmetry_at (format 2) */
    if (f->symmetry == NN_SYM_X) r.x += shift;
    else if (f->symmetry == NN_SYM_Y) r.y += shift;
    else r.z += shift;
    return r;
}

static nn_rect to_partner(const nn_frame *f, const nn_node *a, const nn_node *b, nn_rect r)
{
    nn_vec3 p0 = nn_v3_sub(reflect(f, nn_node_point(a, r.u0, r.v0, 0)), b->origin);
    nn_vec3 p1 = nn_v3_sub(reflect(f, nn_node_point(a, r.u1, r.v1, 0)), b->origin);
    double s0 = nn_v3_dot(p0, b->u), t0 = nn_v3_dot(p0, b->v), s1 = nn_v3_dot(p1, b->u), t1 = nn_v3_dot(p1, b->v);
    nn_rect out = {fmin(s0, s1), fmin(t0, t1), fmax(s0, s1), fmax(t0, t1)};
    return out;
}

/* Rectangles of a (already in b's coordinates) matched one to one with b's;
 * returns how many on either side found no match, *example one of them. */
static size_t unmatched(const nn_rect *a, size_t na, const nn_rect *b, size_t nb, nn_rect *example)
{
    nn_rect *corner = xcalloc(nb, sizeof *corner);
    for (size_t k = 0; k < nb; k++) corner[k] = (nn_rect){b[k].u0, b[k].v0, b[k].u0, b[k].v0};
    gidx g;
    gidx_build(&g, corner, nb, SYM_TOL);
    char *used = xcalloc(nb, 1);
    size_t matched = 0, missing = 0;
    for (size_t i = 0; i < na; i++) {
        int found = 0;
        if (nb) {
            nn_rect q = {a[i].u0, a[i].v0, a[i].u0, a[i].v0};
            span s = span_of(&g, q, SYM_TOL);
            for (long j = s.j0; j <= s.j1 && !found; j++)
                for (long x = s.i0; x <= s.i1 && !found; x++) {
                    size_t bid = (size_t)j * (size_t)g.nx + (size_t)x;
                    for (size_t e = g.start[bid]; e < g.start[bid + 1] && !found; e++) {
                        size_t k = g.item[e];
                        if (!used[k] && same_rect(a[i], b[k], SYM_TOL)) found = used[k] = 1;
                    }
                }
        }
        if (found) matched++;
        else if (missing++ == 0) *example = a[i];
    }
    for (size_t k = 0; k < nb && !missing && matched < nb; k++)
        if (!used[k]) {
            *example = b[k];
            break;
        }
    gidx_free(&g);
    free(used);
    free(corner);
    return missing + (nb - matched);
}

/* The rectangles of d's pattern cells (pattern_only) or of all its panels. */
static nn_rect *collect(const dnode *d, int pattern_only, size_t *n)
{
    const nn_layout *l = d->l;
    nn_rect *r = xcalloc(pattern_only ? l->ncells : l->npanels, sizeof *r);
    *n = 0;
    if (pattern_only) {
        for (size_t i = 0; i < l->ncells; i++)
            if (l->cells[i].pattern) r[(*n)++] = l->cells[i].r;
    } else {
        for (size_t k = 0; k < l->npanels; k++) r[(*n)++] = l->panels[k].r;
    }
    return r;
}

/* How many of a's rectangles, reflected, fail to match b's (or the reverse). */
static size_t compare_pair(checker *c, const dnode *a, const dnode *b, int pattern_only, nn_rect *example)
{
    size_t na, nb;
    nn_rect *ra = collect(a, pattern_only, &na), *rb = collect(b, pattern_only, &nb);
    const nn_node *pa = &c->f->nodes[a->fi], *pb = &c->f->nodes[b->fi];
    for (size_t i = 0; i < na; i++) ra[i] = to_partner(c->f, pa, pb, ra[i]);
    size_t miss = unmatched(ra, na, rb, nb, example);
    free(ra);
    free(rb);
    return miss;
}

static void check_pairs(checker *c)
{
    int pairs = 0, differ = 0;
    for (int k = 0; k < c->n; k++) {
        const dnode *a = &c->nodes[k];
        int q = c->f->nodes[a->fi].partner;
        if (q < a->fi || c->of_frame[q] < 0) continue; /* each pair once, both dumped */
        const dnode *b = &c->nodes[c->of_frame[q]];
        nn_rect ex = {0, 0, 0, 0};
        size_t miss = compare_pair(c, a, b, 1, &ex);
        if (miss)
            bad(c, "nodes '%s' and '%s': %zu pattern cells are not mirror images (e.g. [%g, %g, %g, %g] in '%s')",
                node_name(c, a), node_name(c, b), miss, ex.u0, ex.v0, ex.u1, ex.v1, node_name(c, b));
        pairs++;
        if (!c->o->mirror_exact && !c->o->mirror_differs) continue;
        miss = compare_pair(c, a, b, 0, &ex);
        differ += miss != 0;
        if (miss && c->o->mirror_exact)
            bad(c, "nodes '%s' and '%s': %zu sub-panels are not mirror images (e.g. [%g, %g, %g, %g] in '%s')",
                node_name(c, a), node_name(c, b), miss, ex.u0, ex.v0, ex.u1, ex.v1, node_name(c, b));
    }
    if (c->o->mirror_differs && !pairs) bad(c, "--mirror-differs: no mirror pair in the dump");
    else if (c->o->mirror_differs && !differ)
        bad(c, "--mirror-differs: every pair's sub-panels are exact mirror images");
}

/* ---- blocked panels and seams -------------------------------------------- */

static int concave(const nn_seam *s) { return s->angle < 180 - 1e-6; }

/* The seam as a segment in node fi's coordinates. */
static const double *seam_seg(const nn_seam *s, int fi) { return s->a == fi ? s->a_seg : s->b_seg; }

static double overlap_1d(double a0, double a1, double b0, double b1)
{
    return fmin(fmax(a0, a1), fmax(b0, b1)) - fmax(fmin(a0, a1), fmin(b0, b1));
}

/* One of the rectangle's edges lies along the segment (as the Lua side's
 * layout.touches has it). */
static int on_segment(nn_rect r, const double *seg)
{
    if (fabs(seg[0] - seg[2]) < EPS)
        return (fabs(r.u0 - seg[0]) < EPS || fabs(r.u1 - seg[0]) < EPS) && overlap_1d(r.v0, r.v1, seg[1], seg[3]) > EPS;
    if (fabs(seg[1] - seg[3]) < EPS)
        return (fabs(r.v0 - seg[1]) < EPS || fabs(r.v1 - seg[1]) < EPS) && overlap_1d(r.u0, r.u1, seg[0], seg[2]) > EPS;
    return 0;
}

/* Seams by node, so that a node's are found without a pass over all. */
typedef struct seam_index {
    int *start, *item;
} seam_index;

static seam_index index_seams(const nn_frame *f)
{
    seam_index x = {xcalloc((size_t)f->nnodes + 1, sizeof(int)), xcalloc(2 * (size_t)f->nseams, sizeof(int))};
    int *fill = xcalloc((size_t)f->nnodes + 1, sizeof(int));
    for (int i = 0; i < f->nseams; i++) {
        x.start[f->seams[i].a + 1]++;
        x.start[f->seams[i].b + 1]++;
    }
    for (int i = 0; i < f->nnodes; i++) x.start[i + 1] += x.start[i];
    memcpy(fill, x.start, (size_t)f->nnodes * sizeof(int));
    for (int i = 0; i < f->nseams; i++) {
        x.item[fill[f->seams[i].a]++] = i;
        x.item[fill[f->seams[i].b]++] = i;
    }
    free(fill);
    return x;
}

/* Whether node d gives way along seam s: a blocked panel lies on s and on no
 * other concave seam of d. A corner panel blocked for a neighbouring seam also
 * lies on s, but says nothing about s: the side that keeps its detail along a
 * valley still loses the corners it yields elsewhere. */
static int yields_on(const checker *c, const dnode *d, const seam_index *x, int si)
{
    const double *seg = seam_seg(&c->f->seams[si], d->fi);
    for (size_t k = 0; k < d->l->npanels; k++) {
        nn_rect r = d->l->panels[k].r;
        if (!d->l->panels[k].blocked || !on_segment(r, seg)) continue;
        int other = 0;
        for (int e = x->start[d->fi]; e < x->start[d->fi + 1] && !other; e++) {
            const nn_seam *t = &c->f->seams[x->item[e]];
            other = x->item[e] != si && concave(t) && on_segment(r, seam_seg(t, d->fi));
        }
        if (!other) return 1;
    }
    return 0;
}

static void check_blocked_node(checker *c, const dnode *d, const seam_index *x, long *nblocked)
{
    for (size_t k = 0; k < d->l->npanels; k++) {
        if (!d->l->panels[k].blocked) continue;
        ++*nblocked;
        int ok = 0;
        for (int e = x->start[d->fi]; e < x->start[d->fi + 1] && !ok; e++) {
            const nn_seam *s = &c->f->seams[x->item[e]];
            ok = concave(s) && on_segment(d->l->panels[k].r, seam_seg(s, d->fi));
        }
        if (!ok) {
            nn_rect r = d->l->panels[k].r;
            bad(c, "node '%s' panel %zu: blocked, but [%g, %g, %g, %g] lies on no concave seam", node_name(c, d), k,
                r.u0, r.v0, r.u1, r.v1);
        }
    }
}

static void check_blocked(checker *c, long *nblocked)
{
    seam_index x = index_seams(c->f);
    for (int k = 0; k < c->n; k++) check_blocked_node(c, &c->nodes[k], &x, nblocked);
    for (int i = 0; i < c->f->nseams; i++) {
        const nn_seam *s = &c->f->seams[i];
        int da = c->of_frame[s->a], db = c->of_frame[s->b];
        if (!concave(s) || da < 0 || db < 0) continue;
        if (yields_on(c, &c->nodes[da], &x, i) && yields_on(c, &c->nodes[db], &x, i))
            bad(c, "seam %d between '%s' and '%s' (%.6g degrees): blocked panels on both sides", i,
                c->f->nodes[s->a].name, c->f->nodes[s->b].name, s->angle);
    }
    free(x.start);
    free(x.item);
}

/* ---- main ---------------------------------------------------------------- */

static int usage(const char *why)
{
    if (why) fprintf(stderr, "layoutcheck: %s\n", why);
    fprintf(stderr, "usage: layoutcheck DUMP.json FRAME.json [--min-panel X] [--nomino N] [--mirror-exact] "
                    "[--mirror-differs] [--tile N]\n");
    return 2;
}

static int parse_args(int argc, char **argv, opts *o)
{
    memset(o, 0, sizeof *o);
    o->tile = NN_DEFAULT_TILE;
    int pos = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        char *end;
        if (!strcmp(a, "--min-panel") && i + 1 < argc) {
            o->min_panel = strtod(argv[++i], &end);
            if (*end || !(o->min_panel > 0) || !isfinite(o->min_panel))
                return usage("--min-panel wants a positive number");
        } else if (!strcmp(a, "--nomino") && i + 1 < argc) {
            long n = strtol(argv[++i], &end, 10);
            if (*end || n < 1 || n > 1000000) return usage("--nomino wants a positive whole number");
            o->nomino = (int)n;
        } else if (!strcmp(a, "--tile") && i + 1 < argc) {
            o->tile = strtod(argv[++i], &end);
            if (*end || !(o->tile >= 0) || !isfinite(o->tile)) return usage("--tile wants a number, 0 or more");
        } else if (!strcmp(a, "--mirror-exact")) {
            o->mirror_exact = 1;
        } else if (!strcmp(a, "--mirror-differs")) {
            o->mirror_differs = 1;
        } else if (a[0] == '-' && a[1]) {
            return usage("unknown option or missing value");
        } else if (pos == 0) {
            o->dump = a, pos++;
        } else if (pos == 1) {
            o->frame = a, pos++;
        } else {
            return usage("too many files");
        }
    }
    if (pos != 2) return usage("a dump and a frame, please");
    if (o->mirror_exact && o->mirror_differs) return usage("--mirror-exact and --mirror-differs contradict");
    return 0;
}

static void free_checker(checker *c)
{
    for (int k = 0; k < c->n; k++) {
        nn_layout_free(c->nodes[k].l);
        free(c->nodes[k].cls);
    }
    free(c->nodes);
    free(c->of_frame);
}

int main(int argc, char **argv)
{
    opts o;
    if (parse_args(argc, argv, &o)) return 2;
    nn_error err;
    nn_frame *f = nn_frame_load_tiled(o.frame, o.tile, &err);
    if (!f) {
        fprintf(stderr, "layoutcheck: %s\n", err.msg);
        return 2;
    }
    checker c = {&o, f, NULL, 0, xcalloc((size_t)f->nnodes, sizeof(int)), 0};
    for (int i = 0; i < f->nnodes; i++) c.of_frame[i] = -1;
    int rc = read_dump(&c);
    long cells = 0, panels = 0, pattern = 0, blocked = 0;
    if (rc == 0) {
        for (int k = 0; k < c.n; k++) {
            check_cells(&c, &c.nodes[k]);
            check_panels(&c, &c.nodes[k]);
            check_pattern(&c, &c.nodes[k], &pattern);
            cells += (long)c.nodes[k].l->ncells;
            panels += (long)c.nodes[k].l->npanels;
        }
        check_pairs(&c);
        check_blocked(&c, &blocked);
        if (c.violations > SHOW) fprintf(stderr, "layoutcheck: %s: ... %ld violations in all\n", o.dump, c.violations);
        printf("nodes=%d cells=%ld panels=%ld pattern=%ld blocked=%ld\n", c.n, cells, panels, pattern, blocked);
        rc = c.violations ? 1 : 0;
    }
    free_checker(&c);
    nn_frame_free(f);
    return rc;
}
