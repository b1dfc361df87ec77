/* Check suite for nn_layout (cells, sub-panels, mirroring, the JSON dump and
 * the SVG drawing) and nn_file (the atomic output both share with nn_obj). */
/* _GNU_SOURCE: O_TMPFILE, for temps_way (scratch.h). */
#define _GNU_SOURCE
#include <check.h>
#include <cjson/cJSON.h>
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nn_file.h"
#include "nn_grid.h"
#include "nn_layout.h"

#include "scratch.h"

static nn_frame *parse_frame(const char *text)
{
    nn_error err = {{0}};
    nn_frame *f = nn_frame_parse(text, strlen(text), "test.json", &err);
    ck_assert_msg(f != NULL, "%s", err.msg);
    return f;
}

static nn_rect R(double u0, double v0, double u1, double v1)
{
    nn_rect r = {u0, v0, u1, v1};
    return r;
}

/* ---- storage ------------------------------------------------------------- */

START_TEST(adds_cells_and_panels)
{
    nn_layout *l = nn_layout_new(3);
    ck_assert_ptr_nonnull(l);
    ck_assert_int_eq(l->node, 3);
    ck_assert_int_eq(nn_layout_add_panel(l, R(0, 0, 1, 1), 0), -1); /* no cell to belong to */
    ck_assert_int_eq(nn_layout_add_cell(l, R(0, 0, 2, 2), 0, 1, 0xf), 0);
    ck_assert_int_eq(nn_layout_add_panel(l, R(0, 0, 1, 2), 1), 0);
    ck_assert_int_eq(nn_layout_add_panel(l, R(1, 0, 2, 2), 0), 0);
    ck_assert_int_eq(nn_layout_add_cell(l, R(2, 0, 4, 2), 1, 0, 0x5), 0);
    ck_assert_int_eq(nn_layout_add_cell(l, R(4, 0, 6, 2), 0, 0, 0), 0);
    ck_assert_int_eq(nn_layout_add_panel(l, R(4, 0, 6, 2), 0), 0);
    ck_assert_uint_eq(l->ncells, 3);
    ck_assert_uint_eq(l->npanels, 3);
    ck_assert_uint_eq(l->cells[0].first, 0);
    ck_assert_uint_eq(l->cells[0].count, 2);
    ck_assert_int_eq(l->cells[0].mask, 0); /* masks belong to pattern cells */
    ck_assert_int_eq(l->cells[0].edge, 1);
    ck_assert_uint_eq(l->cells[1].count, 0);
    ck_assert_int_eq(l->cells[1].pattern, 1);
    ck_assert_int_eq(l->cells[1].mask, 0x5);
    ck_assert_uint_eq(l->cells[2].first, 2);
    ck_assert_uint_eq(l->cells[2].count, 1);
    ck_assert_int_eq(l->panels[0].blocked, 1);
    ck_assert_double_eq(l->panels[1].r.u0, 1);
    /* Growth well past the first allocation keeps everything. */
    for (int i = 0; i < 5000; i++) {
        ck_assert_int_eq(nn_layout_add_cell(l, R(i, 2, i + 1, 3), 0, 0, 0), 0);
        for (int k = 0; k < 3; k++)
            ck_assert_int_eq(nn_layout_add_panel(l, R(i + k / 3.0, 2, i + (k + 1) / 3.0, 3), k == 1), 0);
    }
    ck_assert_uint_eq(l->ncells, 5003);
    ck_assert_uint_eq(l->npanels, 15003);
    for (size_t i = 3; i < l->ncells; i++) {
        if (l->cells[i].first != 3 + 3 * (i - 3) || l->cells[i].count != 3) ck_abort_msg("cell %zu", i);
        if (l->cells[i].r.u0 != (double)(i - 3)) ck_abort_msg("cell %zu rect", i);
    }
    ck_assert_int_eq(l->panels[l->npanels - 2].blocked, 1);
    nn_layout_free(l);
    nn_layout_free(NULL);
}
END_TEST

/* ---- mirroring ----------------------------------------------------------- */

/* Pairs across each plane, with the partner's corner and axes in different
 * orders; the expected maps are worked out by hand in the comments. */
static const char *const mirror_frames[] = {
    /* x, u along x on both: s' = 8 - s, t' = t. */
    ("{\"nurnie_frame\": 1, \"symmetry\": \"x\", \"nodes\": ["
    "{\"name\": \"l\", \"origin\": [-10, 0, 0], \"u\": [1, 0, 0], \"v\": [0, 0, 1], \"size\": [8, 4]},"
    "{\"name\": \"r\", \"origin\": [2, 0, 0], \"u\": [1, 0, 0], \"v\": [0, 0, 1], \"size\": [8, 4]}]}"),
    /* x, axes swapped: l has u along z, r has u along -x: s' = t, t' = s. */
    ("{\"nurnie_frame\": 1, \"symmetry\": \"x\", \"nodes\": ["
    "{\"name\": \"l\", \"origin\": [-10, 0, 0], \"u\": [0, 0, 1], \"v\": [1, 0, 0], \"size\": [4, 8]},"
    "{\"name\": \"r\", \"origin\": [10, 0, 0], \"u\": [-1, 0, 0], \"v\": [0, 0, 1], \"size\": [8, 4]}]}"),
    /* y, r runs down both axes: s' = s, t' = 3 - t. */
    ("{\"nurnie_frame\": 1, \"symmetry\": \"y\", \"nodes\": ["
    "{\"name\": \"l\", \"origin\": [0, -6, 0], \"u\": [0, 1, 0], \"v\": [0, 0, 1], \"size\": [4, 3]},"
    "{\"name\": \"r\", \"origin\": [0, 6, 3], \"u\": [0, -1, 0], \"v\": [0, 0, -1], \"size\": [4, 3]}]}"),
    /* z, r runs down both axes: s' = 5 - s, t' = t. */
    ("{\"nurnie_frame\": 1, \"symmetry\": \"z\", \"nodes\": ["
    "{\"name\": \"l\", \"origin\": [0, 0, -9], \"u\": [1, 0, 0], \"v\": [0, 0, 1], \"size\": [5, 4]},"
    "{\"name\": \"r\", \"origin\": [5, 0, 9], \"u\": [-1, 0, 0], \"v\": [0, 0, -1], \"size\": [5, 4]}]}"),
    /* x, one node cut in two by the plane: halves with the same axes. */
    ("{\"nurnie_frame\": 1, \"symmetry\": \"x\", \"nodes\": ["
    "{\"name\": \"deck\", \"origin\": [-10, 5, 0], \"u\": [1, 0, 0], \"v\": [0, 0, 1], \"size\": [20, 6]}]}"),
};

/* Where a primary direction d (0 +u, 1 +v, 2 -u, 3 -v) points in the world. */
static nn_vec3 world_dir(const nn_node *n, int d)
{
    nn_vec3 e = d % 2 ? n->v : n->u;
    return d >= 2 ? nn_v3_scale(e, -1) : e;
}

static int near3(nn_vec3 a, nn_vec3 b, double tol)
{
    return fabs(a.x - b.x) <= tol && fabs(a.y - b.y) <= tol && fabs(a.z - b.z) <= tol;
}

/* Each corner of `in` on the primary, reflected, is a corner of `out` on the
 * partner. */
static void assert_rect_mirrored(const nn_frame *f, const nn_node *p, const nn_node *q, nn_rect in, nn_rect out)
{
    ck_assert(out.u0 < out.u1 && out.v0 < out.v1);
    double pu[2] = {in.u0, in.u1}, pv[2] = {in.v0, in.v1}, qu[2] = {out.u0, out.u1}, qv[2] = {out.v0, out.v1};
    for (int a = 0; a < 4; a++) {
        nn_vec3 w = nn_v3_reflect(nn_node_point(p, pu[a & 1], pv[a >> 1], 0), f->symmetry);
        int found = 0;
        for (int b = 0; b < 4; b++) found |= near3(w, nn_node_point(q, qu[b & 1], qv[b >> 1], 0), 1e-9);
        ck_assert_msg(found, "corner (%g, %g) of [%g %g %g %g] lands nowhere on the partner", pu[a & 1], pv[a >> 1],
                      in.u0, in.v0, in.u1, in.v1);
    }
}

/* Bit d of the primary's mask, its world direction reflected, is a bit of the
 * partner's mask, and no other bits are set. */
static void assert_mask_mirrored(const nn_frame *f, const nn_node *p, const nn_node *q, int in, int out)
{
    int want = 0;
    for (int d = 0; d < 4; d++) {
        if (!(in >> d & 1)) continue;
        nn_vec3 w = nn_v3_reflect(world_dir(p, d), f->symmetry);
        for (int e = 0; e < 4; e++)
            if (near3(w, world_dir(q, e), 1e-9)) want |= 1 << e;
    }
    ck_assert_int_eq(out, want);
}

/* A lopsided layout on the primary: rects with no symmetry of their own. */
static nn_layout *lopsided(const nn_node *p, int idx)
{
    double w = p->size[0], h = p->size[1];
    nn_layout *l = nn_layout_new(idx);
    ck_assert_int_eq(nn_layout_add_cell(l, R(0, 0, w / 2, h / 4), 0, 1, 0), 0);
    ck_assert_int_eq(nn_layout_add_panel(l, R(0, 0, w / 8, h / 4), 1), 0);
    ck_assert_int_eq(nn_layout_add_panel(l, R(w / 8, 0, w / 2, h / 4), 0), 0);
    for (int m = 0; m < 16; m++) {
        double u0 = w / 2 + m * (w / 2) / 16;
        ck_assert_int_eq(nn_layout_add_cell(l, R(u0, h / 4, u0 + w / 32, h), 1, m & 1, m), 0);
    }
    return l;
}

static void check_mirror_case(const char *text)
{
    nn_frame *f = parse_frame(text);
    ck_assert_int_eq(f->nnodes, 2);
    int pi = f->nodes[0].primary ? 0 : 1, qi = f->nodes[pi].partner;
    ck_assert_int_eq(qi, 1 - pi);
    const nn_node *p = &f->nodes[pi], *q = &f->nodes[qi];
    nn_layout *in = lopsided(p, pi);
    nn_layout *out = nn_layout_mirror(in, f, qi);
    ck_assert_ptr_nonnull(out);
    ck_assert_int_eq(out->node, qi);
    ck_assert_uint_eq(out->ncells, in->ncells);
    ck_assert_uint_eq(out->npanels, in->npanels);
    for (size_t i = 0; i < in->ncells; i++) {
        const nn_layout_cell *a = &in->cells[i], *b = &out->cells[i];
        ck_assert_int_eq(b->pattern, a->pattern);
        ck_assert_int_eq(b->edge, a->edge);
        ck_assert_uint_eq(b->first, a->first);
        ck_assert_uint_eq(b->count, a->count);
        assert_rect_mirrored(f, p, q, a->r, b->r);
        assert_mask_mirrored(f, p, q, a->mask, b->mask);
    }
    for (size_t k = 0; k < in->npanels; k++) {
        ck_assert_int_eq(out->panels[k].blocked, in->panels[k].blocked);
        assert_rect_mirrored(f, p, q, in->panels[k].r, out->panels[k].r);
    }
    /* Mirroring back gives the primary's layout again. */
    nn_layout *back = nn_layout_mirror(out, f, pi);
    ck_assert_ptr_nonnull(back);
    for (size_t i = 0; i < in->ncells; i++) {
        ck_assert_double_eq_tol(back->cells[i].r.u0, in->cells[i].r.u0, 1e-12);
        ck_assert_double_eq_tol(back->cells[i].r.v1, in->cells[i].r.v1, 1e-12);
        ck_assert_int_eq(back->cells[i].mask, in->cells[i].mask);
    }
    nn_layout_free(back);
    nn_layout_free(in);
    nn_layout_free(out);
    nn_frame_free(f);
}

START_TEST(mirror_every_kind_of_map)
{
    check_mirror_case(mirror_frames[_i]);
}
END_TEST

/* The hand-worked cases, spelled out. */
START_TEST(mirror_turns_masks)
{
    struct {
        int frame;
        nn_rect in, want;
        int mask, want_mask;
    } cases[] = {
        /* x-mirror with u along x: +u becomes -u, +v stays. */
        {0, {1, 0.5, 3, 1.5}, {5, 0.5, 7, 1.5}, 0x1, 0x4},
        {0, {1, 0.5, 3, 1.5}, {5, 0.5, 7, 1.5}, 0x3, 0x6},
        /* axes swapped: +u becomes +v, -v becomes -u. */
        {1, {1, 0.5, 3, 1.5}, {0.5, 1, 1.5, 3}, 0x9, 0x6},
        /* y-mirror, r running down: +v becomes -v. */
        {2, {1, 0.5, 3, 1.5}, {1, 1.5, 3, 2.5}, 0x2, 0x8},
        /* z-mirror, r running down: +u becomes -u; three neighbours. */
        {3, {1, 0.5, 3, 1.5}, {2, 0.5, 4, 1.5}, 0xb, 0xe},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        nn_frame *f = parse_frame(mirror_frames[cases[c].frame]);
        nn_layout *l = nn_layout_new(0);
        ck_assert_int_eq(nn_layout_add_cell(l, cases[c].in, 1, 0, cases[c].mask), 0);
        nn_layout *m = nn_layout_mirror(l, f, 1);
        ck_assert_ptr_nonnull(m);
        nn_rect got = m->cells[0].r, want = cases[c].want;
        ck_assert_msg(fabs(got.u0 - want.u0) < 1e-12 && fabs(got.v0 - want.v0) < 1e-12 &&
                          fabs(got.u1 - want.u1) < 1e-12 && fabs(got.v1 - want.v1) < 1e-12,
                      "case %zu: got [%g %g %g %g]", c, got.u0, got.v0, got.u1, got.v1);
        ck_assert_msg(m->cells[0].mask == cases[c].want_mask, "case %zu: mask %#x", c, m->cells[0].mask);
        nn_layout_free(m);
        nn_layout_free(l);
        nn_frame_free(f);
    }
}
END_TEST

START_TEST(mirror_refuses_unpaired)
{
    nn_frame *f = parse_frame("{\"nurnie_frame\": 1, \"nodes\": [{\"name\": \"a\", \"origin\": [0, 0, 0], "
                              "\"u\": [1, 0, 0], \"v\": [0, 1, 0], \"size\": [1, 1]}]}");
    nn_layout *l = nn_layout_new(0);
    ck_assert_ptr_null(nn_layout_mirror(l, f, 0));
    ck_assert_ptr_null(nn_layout_mirror(l, f, 5));
    ck_assert_ptr_null(nn_layout_mirror(l, f, -1));
    nn_layout_free(l);
    nn_frame_free(f);
}
END_TEST

/* ---- a frame and layouts to write ---------------------------------------- */

/* A pair across x (wall-l, wall-r) and a lone node (fin) in between. */
static const char *const trio_frame =
    "{\"nurnie_frame\": 1, \"name\": \"trio\", \"symmetry\": \"x\", \"nodes\": ["
    "{\"name\": \"wall-l\", \"origin\": [-10, 0, 0], \"u\": [0, 0, 1], \"v\": [1, 0, 0], \"size\": [3, 1]},"
    "{\"name\": \"fin\", \"origin\": [0, 0, 0], \"u\": [0, 1, 0], \"v\": [0, 0, 1], \"size\": [1, 2]},"
    "{\"name\": \"wall-r\", \"origin\": [10, 0, 0], \"u\": [-1, 0, 0], \"v\": [0, 0, 1], \"size\": [1, 3]}]}";

/* wall-l: three cells in a row; the middle one a pattern cell (mask +u and
 * +v: "adjacent"), the first split in two (one blocked), the last whole. */
static nn_layout *trio_wall(void)
{
    nn_layout *l = nn_layout_new(0);
    ck_assert_int_eq(nn_layout_add_cell(l, R(0, 0, 1, 1), 0, 1, 0), 0);
    ck_assert_int_eq(nn_layout_add_panel(l, R(0, 0, 1.0 / 3, 1), 1), 0);
    ck_assert_int_eq(nn_layout_add_panel(l, R(1.0 / 3, 0, 1, 1), 0), 0);
    ck_assert_int_eq(nn_layout_add_cell(l, R(1, 0, 2, 1), 1, 1, 0x3), 0);
    ck_assert_int_eq(nn_layout_add_cell(l, R(2, 0, 3, 1), 0, 1, 0), 0);
    ck_assert_int_eq(nn_layout_add_panel(l, R(2, 0, 3, 1), 0), 0);
    static const double pipe[] = {0, 0.5, 1.5, 0.5, 1.5, 1}; /* along u, then up v */
    ck_assert_int_eq(nn_layout_add_pipe(l, pipe, 3), 0);
    return l;
}

/* fin: two cells, bottom and top; the top a pattern cell (mask -v: "one",
 * rotation 3). */
static nn_layout *trio_fin(void)
{
    nn_layout *l = nn_layout_new(1);
    ck_assert_int_eq(nn_layout_add_cell(l, R(0, 0, 1, 1), 0, 1, 0), 0);
    ck_assert_int_eq(nn_layout_add_panel(l, R(0, 0, 0.5, 1), 0), 0);
    ck_assert_int_eq(nn_layout_add_panel(l, R(0.5, 0, 1, 1), 0), 0);
    ck_assert_int_eq(nn_layout_add_cell(l, R(0, 1, 1, 2), 1, 1, 0x8), 0);
    ck_assert_int_eq(nn_layout_add_panel(l, R(0, 1, 1, 2), 0), 0);
    return l;
}

/* ---- JSON ---------------------------------------------------------------- */

static const cJSON *get(const cJSON *o, const char *key)
{
    const cJSON *j = cJSON_GetObjectItemCaseSensitive(o, key);
    ck_assert_msg(j != NULL, "key '%s' missing", key);
    return j;
}

/* The object has exactly these keys, in this order. */
static void assert_keys(const cJSON *o, const char *const *keys)
{
    ck_assert(cJSON_IsObject(o));
    const cJSON *c = o->child;
    for (int i = 0; keys[i]; i++, c = c->next) {
        ck_assert_msg(c != NULL, "key '%s' missing", keys[i]);
        ck_assert_str_eq(c->string, keys[i]);
    }
    ck_assert_msg(c == NULL, "extra key '%s'", c ? c->string : "");
}

static void assert_nums(const cJSON *a, const double *want, int n)
{
    ck_assert(cJSON_IsArray(a));
    ck_assert_int_eq(cJSON_GetArraySize(a), n);
    for (int i = 0; i < n; i++) {
        const cJSON *x = cJSON_GetArrayItem(a, i);
        ck_assert(cJSON_IsNumber(x));
        ck_assert_double_eq_tol(x->valuedouble, want[i], 5e-7 + 1e-12);
    }
}

static void assert_rect(const cJSON *a, nn_rect r)
{
    double w[4] = {r.u0, r.v0, r.u1, r.v1};
    assert_nums(a, w, 4);
}

static void assert_vec(const cJSON *a, nn_vec3 v)
{
    double w[3] = {v.x, v.y, v.z};
    assert_nums(a, w, 3);
}

static void assert_json_cell(const cJSON *j, const nn_layout *l, const nn_layout_cell *c)
{
    static const char *const keys[] = {"rect", "pattern", "edge", "class", "panels", NULL};
    static const char *const panel_keys[] = {"rect", "blocked", NULL};
    assert_keys(j, keys);
    assert_rect(get(j, "rect"), c->r);
    ck_assert(cJSON_IsBool(get(j, "pattern")) && cJSON_IsTrue(get(j, "pattern")) == c->pattern);
    ck_assert(cJSON_IsBool(get(j, "edge")) && cJSON_IsTrue(get(j, "edge")) == c->edge);
    const cJSON *cls = get(j, "class");
    if (c->pattern) {
        static const char *const class_keys[] = {"type", "rotation", NULL};
        int rot;
        enum nn_pattern_class t = nn_pattern_classify(c->mask, &rot);
        assert_keys(cls, class_keys);
        ck_assert_str_eq(get(cls, "type")->valuestring, nn_pattern_class_name(t));
        ck_assert(cJSON_IsNumber(get(cls, "rotation")));
        ck_assert_int_eq(get(cls, "rotation")->valueint, rot);
    } else {
        ck_assert(cJSON_IsNull(cls));
    }
    const cJSON *panels = get(j, "panels");
    ck_assert(cJSON_IsArray(panels));
    ck_assert_int_eq(cJSON_GetArraySize(panels), (int)c->count);
    for (size_t k = 0; k < c->count; k++) {
        const cJSON *p = cJSON_GetArrayItem(panels, (int)k);
        assert_keys(p, panel_keys);
        assert_rect(get(p, "rect"), l->panels[c->first + k].r);
        const cJSON *blocked = get(p, "blocked");
        ck_assert(cJSON_IsBool(blocked) && cJSON_IsTrue(blocked) == l->panels[c->first + k].blocked);
    }
}

/* "pipes": the layout's polylines, point for point, each a list of [s, t]. */
static void assert_json_pipes(const cJSON *pipes, const nn_layout *l)
{
    ck_assert(cJSON_IsArray(pipes));
    ck_assert_int_eq(cJSON_GetArraySize(pipes), (int)l->npipes);
    for (size_t k = 0, start = 0; k < l->npipes; start = l->pipe_end[k++]) {
        const cJSON *pipe = cJSON_GetArrayItem(pipes, (int)k);
        ck_assert(cJSON_IsArray(pipe));
        ck_assert_int_eq(cJSON_GetArraySize(pipe), (int)(l->pipe_end[k] - start));
        for (size_t i = start; i < l->pipe_end[k]; i++)
            assert_nums(cJSON_GetArrayItem(pipe, (int)(i - start)), l->pipe_pts + 2 * i, 2);
    }
}

static void assert_json_node(const cJSON *j, const nn_frame *f, const nn_layout *l)
{
    static const char *const keys[] = {"name", "origin", "u", "v", "size", "partner", "cells", "pipes", NULL};
    const nn_node *nd = &f->nodes[l->node];
    assert_keys(j, keys);
    ck_assert_str_eq(get(j, "name")->valuestring, nd->name);
    assert_vec(get(j, "origin"), nd->origin);
    assert_vec(get(j, "u"), nd->u);
    assert_vec(get(j, "v"), nd->v);
    assert_nums(get(j, "size"), nd->size, 2);
    const cJSON *partner = get(j, "partner");
    if (nd->partner >= 0) ck_assert_str_eq(partner->valuestring, f->nodes[nd->partner].name);
    else ck_assert(cJSON_IsNull(partner));
    const cJSON *cells = get(j, "cells");
    ck_assert(cJSON_IsArray(cells));
    ck_assert_int_eq(cJSON_GetArraySize(cells), (int)l->ncells);
    for (size_t i = 0; i < l->ncells; i++) assert_json_cell(cJSON_GetArrayItem(cells, (int)i), l, &l->cells[i]);
    assert_json_pipes(get(j, "pipes"), l);
}

static cJSON *read_json(const char *path)
{
    char *text = slurp(path, NULL);
    ck_assert_msg(text != NULL, "%s missing", path);
    cJSON *j = cJSON_Parse(text);
    ck_assert_msg(j != NULL, "%s does not parse", path);
    free(text);
    return j;
}

START_TEST(json_round_trips)
{
    nn_frame *f = parse_frame(trio_frame);
    ck_assert_int_eq(f->nodes[0].partner, 2);
    nn_layout *wall = trio_wall(), *fin = trio_fin();
    nn_layout *mirror = nn_layout_mirror(wall, f, 2);
    nn_layout *given[] = {mirror, fin, wall}; /* out of order: the file follows the frame */
    nn_error err = {{0}};
    ck_assert_msg(nn_layout_write_json(in_tmp("l.json"), f, given, 3, &err) == 0, "%s", err.msg);
    ck_assert_int_eq(count_hidden(), 0);

    char *text = slurp(in_tmp("l.json"), NULL);
    ck_assert_ptr_nonnull(strstr(text, "0.333333,")); /* six decimals, no more */
    ck_assert_ptr_null(strstr(text, "0.3333333"));
    free(text);

    cJSON *root = read_json(in_tmp("l.json"));
    static const char *const keys[] = {"nurnie_layout", "nodes", NULL};
    assert_keys(root, keys);
    ck_assert(cJSON_IsNumber(get(root, "nurnie_layout")));
    ck_assert_int_eq(get(root, "nurnie_layout")->valueint, 1);
    const cJSON *nodes = get(root, "nodes");
    ck_assert_int_eq(cJSON_GetArraySize(nodes), 3);
    const nn_layout *order[] = {wall, fin, mirror};
    for (int i = 0; i < 3; i++) assert_json_node(cJSON_GetArrayItem(nodes, i), f, order[i]);
    /* The classes, by hand: +u +v is "adjacent" unturned; -v is "one" turned
     * three quarters. */
    const cJSON *wc = get(cJSON_GetArrayItem(nodes, 0), "cells");
    ck_assert_str_eq(get(get(cJSON_GetArrayItem(wc, 1), "class"), "type")->valuestring, "adjacent");
    ck_assert_int_eq(get(get(cJSON_GetArrayItem(wc, 1), "class"), "rotation")->valueint, 0);
    const cJSON *fc = get(cJSON_GetArrayItem(nodes, 1), "cells");
    ck_assert_str_eq(get(get(cJSON_GetArrayItem(fc, 1), "class"), "type")->valuestring, "one");
    ck_assert_int_eq(get(get(cJSON_GetArrayItem(fc, 1), "class"), "rotation")->valueint, 3);
    ck_assert_str_eq(get(cJSON_GetArrayItem(nodes, 0), "partner")->valuestring, "wall-r");
    /* The pipe by hand, on wall-l and through the mirror map on wall-r; fin has none. */
    ck_assert_int_eq(cJSON_GetArraySize(get(cJSON_GetArrayItem(nodes, 0), "pipes")), 1);
    ck_assert_int_eq(cJSON_GetArraySize(get(cJSON_GetArrayItem(nodes, 1), "pipes")), 0);
    ck_assert_int_eq(mirror->npipes, 1);
    const double lp[] = {1.5, 1};
    assert_nums(cJSON_GetArrayItem(cJSON_GetArrayItem(get(cJSON_GetArrayItem(nodes, 0), "pipes"), 0), 2), lp, 2);
    cJSON_Delete(root);

    /* Only the layouts given; none at all is still a valid dump. */
    nn_layout *one[] = {fin};
    ck_assert_int_eq(nn_layout_write_json(in_tmp("one.json"), f, one, 1, &err), 0);
    root = read_json(in_tmp("one.json"));
    ck_assert_int_eq(cJSON_GetArraySize(get(root, "nodes")), 1);
    cJSON_Delete(root);
    ck_assert_int_eq(nn_layout_write_json(in_tmp("none.json"), f, NULL, 0, &err), 0);
    root = read_json(in_tmp("none.json"));
    ck_assert_int_eq(cJSON_GetArraySize(get(root, "nodes")), 0);
    cJSON_Delete(root);

    nn_layout_free(wall);
    nn_layout_free(fin);
    nn_layout_free(mirror);
    nn_frame_free(f);
}
END_TEST

START_TEST(json_escapes_names)
{
    nn_frame *f = parse_frame(trio_frame);
    free(f->nodes[1].name);
    f->nodes[1].name = strdup("q\"b\\s\x01");
    nn_layout *fin = trio_fin();
    ck_assert_int_eq(nn_layout_write_json(in_tmp("e.json"), f, &fin, 1, NULL), 0);
    cJSON *root = read_json(in_tmp("e.json"));
    ck_assert_str_eq(get(cJSON_GetArrayItem(get(root, "nodes"), 0), "name")->valuestring, "q\"b\\s\x01");
    cJSON_Delete(root);
    nn_layout_free(fin);
    nn_frame_free(f);
}
END_TEST

typedef int (*writer_fn)(const char *, const nn_frame *, nn_layout *const *, int, nn_error *);
static const writer_fn writers[] = {nn_layout_write_json, nn_layout_write_svg};

/* Bad calls fail with a message and create nothing. */
START_TEST(refuses_bad_layouts)
{
    writer_fn write = writers[_i];
    nn_frame *f = parse_frame(trio_frame);
    nn_layout *a = trio_fin(), *b = trio_fin(), *stray = nn_layout_new(7);
    nn_error err = {{0}};
    nn_layout *twice[] = {a, b};
    ck_assert_int_eq(write(in_tmp("x"), f, twice, 2, &err), -1);
    ck_assert_ptr_nonnull(strstr(err.msg, "two layouts"));
    nn_layout *bad[] = {stray};
    ck_assert_int_eq(write(in_tmp("x"), f, bad, 1, &err), -1);
    ck_assert_ptr_nonnull(strstr(err.msg, "not a node"));
    ck_assert_int_eq(write("", f, bad, 1, &err), -1);
    ck_assert_int_eq(write(in_tmp("x"), NULL, bad, 1, &err), -1);
    ck_assert_int_eq(write(in_tmp(""), f, &a, 1, &err), -1); /* a directory */

    char missing[512];
    snprintf(missing, sizeof missing, "%s/no/such/x", tmpdir);
    ck_assert_int_eq(write(missing, f, &a, 1, &err), -1);
    ck_assert_msg(strstr(err.msg, missing) != NULL, "'%s' lacks the path", err.msg);
    ck_assert_ptr_nonnull(strstr(err.msg, strerror(ENOENT)));
    ck_assert_int_eq(access(in_tmp("x"), F_OK), -1);
    ck_assert_int_eq(count_hidden(), 0);
    nn_layout_free(a);
    nn_layout_free(b);
    nn_layout_free(stray);
    nn_frame_free(f);
}
END_TEST

/* Thousands of cells of hundreds of panels: tens of megabytes of output. */
static nn_layout *big_layout(int node)
{
    nn_layout *l = nn_layout_new(node);
    for (int i = 0; i < 100; i++)
        for (int j = 0; j < 100; j++) {
            ck_assert_int_eq(nn_layout_add_cell(l, R(i, j * 0.01, i + 1, (j + 1) * 0.01), 0, 0, 0), 0);
            for (int k = 0; k < 20; k++)
                ck_assert_int_eq(
                    nn_layout_add_panel(l, R(i + k / 20.0, j * 0.01, i + (k + 1) / 20.0, (j + 1) * 0.01), k % 2), 0);
        }
    return l;
}

/* A write that fails half way (the file size limit, which binds root too)
 * leaves the old file and no temporaries. */
START_TEST(failed_write_keeps_existing)
{
    writer_fn write = writers[_i];
    nn_frame *f = parse_frame("{\"nurnie_frame\": 1, \"nodes\": [{\"name\": \"big\", \"origin\": [0, 0, 0], "
                              "\"u\": [1, 0, 0], \"v\": [0, 1, 0], \"size\": [100, 1]}]}");
    nn_layout *l = big_layout(0);
    spit(in_tmp("out"), "old\n");
    struct rlimit old, lim;
    ck_assert_int_eq(getrlimit(RLIMIT_FSIZE, &old), 0);
    lim = old;
    lim.rlim_cur = 65536;
    signal(SIGXFSZ, SIG_IGN); /* EFBIG instead of a signal */
    nn_error err = {{0}};
    /* No ck_assert while the limit holds: Check writes its own files too. */
    int lim_rc = setrlimit(RLIMIT_FSIZE, &lim);
    int rc = write(in_tmp("out"), f, &l, 1, &err);
    int restore_rc = setrlimit(RLIMIT_FSIZE, &old);
    signal(SIGXFSZ, SIG_DFL);
    ck_assert_int_eq(lim_rc, 0);
    ck_assert_int_eq(restore_rc, 0);
    ck_assert_int_eq(rc, -1);
    ck_assert_msg(strstr(err.msg, in_tmp("out")) != NULL, "message '%s'", err.msg);
    ck_assert_ptr_nonnull(strstr(err.msg, strerror(EFBIG)));
    assert_file(in_tmp("out"), "old\n");
    ck_assert_int_eq(count_hidden(), 0);
    /* Without the limit the same layout goes through and replaces the file. */
    ck_assert_int_eq(write(in_tmp("out"), f, &l, 1, &err), 0);
    char *text = slurp(in_tmp("out"), NULL);
    ck_assert_uint_gt(strlen(text), 1u << 20);
    free(text);
    ck_assert_int_eq(count_hidden(), 0);
    nn_layout_free(l);
    nn_frame_free(f);
}
END_TEST

/* A directory in the way of the rename: the write fails, the directory stays. */
START_TEST(failed_rename_leaves_nothing)
{
    writer_fn write = writers[_i];
    nn_frame *f = parse_frame(trio_frame);
    nn_layout *fin = trio_fin();
    ck_assert_int_eq(mkdir(in_tmp("out"), 0755), 0);
    nn_error err = {{0}};
    ck_assert_int_eq(write(in_tmp("out"), f, &fin, 1, &err), -1);
    ck_assert_ptr_nonnull(strstr(err.msg, "out: "));
    struct stat st;
    ck_assert_int_eq(stat(in_tmp("out"), &st), 0);
    ck_assert(S_ISDIR(st.st_mode));
    ck_assert_int_eq(count_hidden(), 0);
    nn_layout_free(fin);
    nn_frame_free(f);
}
END_TEST

/* ---- SVG ----------------------------------------------------------------- */

/* Every tag closed in order, nothing after the root: well-formed enough. */
static void assert_tags_balance(const char *s)
{
    const char *stack[64];
    size_t len[64];
    int depth = 0, roots = 0;
    for (const char *p = strchr(s, '<'); p; p = strchr(p + 1, '<')) {
        const char *end = strchr(p, '>');
        ck_assert_ptr_nonnull(end);
        if (p[1] == '/') {
            ck_assert_int_gt(depth, 0);
            depth--;
            ck_assert_msg(strncmp(p + 2, stack[depth], len[depth]) == 0, "</%.*s> closes <%.*s>", (int)(end - p - 2),
                          p + 2, (int)len[depth], stack[depth]);
        } else if (end[-1] != '/') {
            ck_assert_int_lt(depth, 64);
            if (depth == 0) roots++;
            stack[depth] = p + 1;
            len[depth] = strcspn(p + 1, " >");
            depth++;
        }
    }
    ck_assert_int_eq(depth, 0);
    ck_assert_int_eq(roots, 1);
}

/* The text of the group with that class, up to its </g>. */
static char *group(const char *svg, const char *cls, int nth)
{
    char key[64];
    snprintf(key, sizeof key, "<g class=\"%s\"", cls);
    const char *p = svg;
    for (int i = 0; i <= nth; i++) {
        p = strstr(p, key);
        ck_assert_msg(p != NULL, "group %s #%d missing", cls, nth);
        p += strlen(key);
    }
    const char *end = strstr(p, "</g>");
    ck_assert_ptr_nonnull(end);
    return strndup(p, (size_t)(end - p));
}

static int count(const char *s, const char *what)
{
    int n = 0;
    for (const char *p = strstr(s, what); p; p = strstr(p + 1, what)) n++;
    return n;
}

static double attr(const char *s, const char *key)
{
    char k[32];
    snprintf(k, sizeof k, " %s=\"", key);
    const char *p = strstr(s, k);
    ck_assert_msg(p != NULL, "no %s", key);
    return strtod(p + strlen(k), NULL);
}

START_TEST(svg_draws_figure_1)
{
    nn_frame *f = parse_frame(trio_frame);
    free(f->nodes[1].name);
    f->nodes[1].name = strdup("fin<&>\"'");
    nn_layout *wall = trio_wall(), *fin = trio_fin();
    nn_layout *mirror = nn_layout_mirror(wall, f, 2);
    nn_layout *given[] = {wall, fin, mirror};
    nn_error err = {{0}};
    ck_assert_msg(nn_layout_write_svg(in_tmp("l.svg"), f, given, 3, &err) == 0, "%s", err.msg);
    ck_assert_int_eq(count_hidden(), 0);
    char *svg = slurp(in_tmp("l.svg"), NULL);
    ck_assert_int_eq(strncmp(svg, "<svg", 4), 0);
    ck_assert_ptr_nonnull(strstr(svg, "xmlns=\"http://www.w3.org/2000/svg\""));
    ck_assert_ptr_nonnull(strstr(svg, "version=\"1.1\""));
    ck_assert_ptr_nonnull(strstr(svg, "viewBox=\"0 0 "));
    assert_tags_balance(svg);
    /* Labels: escaped, paired nodes with their partner. */
    ck_assert_ptr_nonnull(strstr(svg, ">fin&lt;&amp;&gt;&quot;&apos;</text>"));
    ck_assert_ptr_null(strstr(svg, "fin<"));
    ck_assert_ptr_nonnull(strstr(svg, ">wall-l \xe2\x86\x94 wall-r</text>"));
    ck_assert_ptr_nonnull(strstr(svg, ">wall-r \xe2\x86\x94 wall-l</text>"));
    /* Figure 1(a): a blue fill for the pattern cell, red for the two other
     * edge cells (the pattern cell is an edge cell too: blue wins). */
    char *g = group(svg, "pattern", 0);
    ck_assert_ptr_nonnull(strstr(g, "fill=\"#3b6fe0\""));
    ck_assert_ptr_nonnull(strstr(g, "fill-opacity="));
    ck_assert_int_eq(count(g, "<rect"), 1);
    free(g);
    g = group(svg, "edge", 0);
    ck_assert_ptr_nonnull(strstr(g, "fill=\"#e03b3b\""));
    ck_assert_int_eq(count(g, "<rect"), 2);
    free(g);
    /* Figure 1(b): the sub-panels outlined, blocked ones hatched. */
    ck_assert_ptr_nonnull(strstr(svg, "<pattern id=\"hatch\""));
    g = group(svg, "blocked", 0);
    ck_assert_ptr_nonnull(strstr(g, "fill=\"url(#hatch)\""));
    ck_assert_int_eq(count(g, "<rect"), 1);
    free(g);
    g = group(svg, "panels", 0);
    ck_assert_ptr_nonnull(strstr(g, "stroke=\"#505050\""));
    ck_assert_int_eq(count(g, "<rect"), 3);
    free(g);
    g = group(svg, "cells", 1);
    ck_assert_int_eq(count(g, "<rect"), 2);
    free(g);
    ck_assert_ptr_nonnull(strstr(svg, "<g class=\"legend\">"));
    double w = attr(svg, "width");
    ck_assert(w >= 1500 && w <= 1700);
    free(svg);
    /* Nothing to draw is still a drawing: the legend alone. */
    ck_assert_int_eq(nn_layout_write_svg(in_tmp("none.svg"), f, NULL, 0, &err), 0);
    svg = slurp(in_tmp("none.svg"), NULL);
    assert_tags_balance(svg);
    ck_assert_ptr_nonnull(strstr(svg, "<g class=\"legend\">"));
    free(svg);
    nn_layout_free(wall);
    nn_layout_free(fin);
    nn_layout_free(mirror);
    nn_frame_free(f);
}
END_TEST

/* v runs up: fin's bottom cell is drawn below its top cell; to scale: the
 * cells are as wide as they are tall. */
START_TEST(svg_flips_v)
{
    nn_frame *f = parse_frame(trio_frame);
    nn_layout *fin = trio_fin();
    ck_assert_int_eq(nn_layout_write_svg(in_tmp("l.svg"), f, &fin, 1, NULL), 0);
    char *svg = slurp(in_tmp("l.svg"), NULL);
    char *g = group(svg, "cells", 0);
    const char *second = strstr(strstr(g, "<rect") + 1, "<rect");
    double y_bottom = attr(g, "y"), y_top = attr(second, "y");
    ck_assert_double_gt(y_bottom, y_top);
    ck_assert_double_eq_tol(y_bottom - y_top, attr(g, "height"), 0.02);
    ck_assert_double_eq_tol(attr(g, "width"), attr(g, "height"), 0.02);
    free(g);
    free(svg);
    nn_layout_free(fin);
    nn_frame_free(f);
}
END_TEST

/* A node two thousand times smaller than the hull is still drawn a few
 * pixels wide, and the drawing stays within bounds. */
START_TEST(svg_keeps_small_nodes_visible)
{
    nn_frame *f = parse_frame("{\"nurnie_frame\": 1, \"nodes\": ["
                              "{\"name\": \"hull\", \"origin\": [0, 0, 0], \"u\": [1, 0, 0], \"v\": [0, 1, 0], "
                              "\"size\": [400, 100]},"
                              "{\"name\": \"tiny\", \"origin\": [0, 0, 5], \"u\": [1, 0, 0], \"v\": [0, 1, 0], "
                              "\"size\": [0.5, 0.2]}]}");
    nn_layout *a = nn_layout_new(0), *b = nn_layout_new(1);
    ck_assert_int_eq(nn_layout_add_cell(a, R(0, 0, 400, 100), 0, 1, 0), 0);
    ck_assert_int_eq(nn_layout_add_cell(b, R(0, 0, 0.5, 0.2), 0, 1, 0), 0);
    nn_layout *given[] = {a, b};
    ck_assert_int_eq(nn_layout_write_svg(in_tmp("l.svg"), f, given, 2, NULL), 0);
    char *svg = slurp(in_tmp("l.svg"), NULL);
    assert_tags_balance(svg);
    /* The node outlines are the rects drawn 1.5 px wide. */
    const char *hull = strstr(svg, "stroke-width=\"1.5\"");
    const char *tiny = strstr(hull + 1, "stroke-width=\"1.5\"");
    ck_assert_ptr_nonnull(tiny);
    const char *tiny_rect = tiny;
    while (strncmp(tiny_rect, "<rect", 5) != 0) tiny_rect--;
    ck_assert_double_ge(attr(tiny_rect, "height"), 2 - 0.01);
    ck_assert_double_le(attr(svg, "width"), 4 * 1600 + 40);
    free(svg);
    nn_layout_free(a);
    nn_layout_free(b);
    nn_frame_free(f);
}
END_TEST

/* ---- nn_file ------------------------------------------------------------- */

START_TEST(file_commit_and_abort)
{
    int hidden = temps_way(_i);
    spit(in_tmp("t"), "old\n");
    nn_error err = {{0}};
    nn_file *o = nn_file_open(in_tmp("t"), &err);
    ck_assert_msg(o != NULL, "%s", err.msg);
    ck_assert_str_eq(nn_file_path(o), in_tmp("t"));
    nn_file_puts(o, "new ");
    nn_file_fixed(o, 2.0 / 3, 3);
    nn_file_putc(o, '\n');
    ck_assert_int_eq(count_hidden(), hidden);
    assert_file(in_tmp("t"), "old\n"); /* nothing shows until the commit */
    ck_assert_int_eq(nn_file_check(o, &err), 0);
    ck_assert_int_eq(nn_file_commit(o, &err), 0);
    assert_file(in_tmp("t"), "new 0.667\n");
    ck_assert_int_eq(count_hidden(), 0);

    o = nn_file_open(in_tmp("t"), &err);
    nn_file_puts(o, "dropped\n");
    nn_file_abort(o);
    assert_file(in_tmp("t"), "new 0.667\n");
    ck_assert_int_eq(count_hidden(), 0);
    nn_file_abort(NULL);
    ck_assert_int_eq(nn_file_commit(NULL, &err), -1);
}
END_TEST

/* Writes bigger than the buffer, and many small ones across its edge, arrive
 * whole and in order. */
START_TEST(file_large_writes)
{
    size_t n = 3u << 20;
    char *big = malloc(n);
    for (size_t i = 0; i < n; i++) big[i] = (char)('a' + i % 26);
    nn_file *o = nn_file_open(in_tmp("big"), NULL);
    ck_assert_ptr_nonnull(o);
    for (size_t i = 0; i < 100000; i++) nn_file_putc(o, (char)('A' + i % 26));
    nn_file_put(o, big, n);
    for (size_t i = 0; i < (1u << 20) + 7; i++) nn_file_putc(o, 'z');
    ck_assert_int_eq(nn_file_commit(o, NULL), 0);
    char *got = slurp(in_tmp("big"), NULL);
    size_t len = strlen(got);
    ck_assert_uint_eq(len, 100000 + n + (1u << 20) + 7);
    for (size_t i = 0; i < 100000; i++)
        if (got[i] != (char)('A' + i % 26)) ck_abort_msg("byte %zu", i);
    ck_assert(memcmp(got + 100000, big, n) == 0);
    ck_assert_int_eq(got[len - 1], 'z');
    free(got);
    free(big);
}
END_TEST

START_TEST(file_two_step_install)
{
    nn_error err = {{0}};
    nn_file *o = nn_file_open(in_tmp("a"), &err);
    nn_file_puts(o, "a\n");
    ck_assert_int_eq(nn_file_install(o, &err), -1); /* still open */
    ck_assert_int_eq(nn_file_close(o, &err), 0);
    ck_assert_int_eq(access(in_tmp("a"), F_OK), -1);
    nn_file_putc(o, 'x'); /* after close: refused, never written anywhere */
    ck_assert_int_eq(nn_file_check(o, &err), -1);
    ck_assert_int_eq(nn_file_install(o, &err), 0);
    assert_file(in_tmp("a"), "a\n");
    ck_assert_int_eq(nn_file_install(o, &err), -1); /* only once */
    nn_file_abort(o); /* installed: stays */
    assert_file(in_tmp("a"), "a\n");
    /* Closed but never installed: abort removes the temporary. */
    o = nn_file_open(in_tmp("b"), &err);
    ck_assert_int_eq(nn_file_close(o, &err), 0);
    nn_file_abort(o);
    ck_assert_int_eq(access(in_tmp("b"), F_OK), -1);
    ck_assert_int_eq(count_hidden(), 0);
}
END_TEST

START_TEST(file_open_failures)
{
    nn_error err = {{0}};
    ck_assert_ptr_null(nn_file_open("", &err));
    ck_assert_ptr_null(nn_file_open(NULL, &err));
    ck_assert_ptr_null(nn_file_open(in_tmp(""), &err));
    ck_assert_ptr_nonnull(strstr(err.msg, "not a file name"));
    ck_assert_ptr_null(nn_file_open(in_tmp("no/x"), &err));
    ck_assert_ptr_nonnull(strstr(err.msg, in_tmp("no/x")));
    ck_assert_ptr_nonnull(strstr(err.msg, strerror(ENOENT)));
    ck_assert_int_eq(count_hidden(), 0);
}
END_TEST

START_TEST(file_mode_follows_umask)
{
    mode_t old = umask(027);
    nn_file *o = nn_file_open(in_tmp("m"), NULL);
    ck_assert_int_eq(nn_file_commit(o, NULL), 0);
    umask(old);
    struct stat st;
    ck_assert_int_eq(stat(in_tmp("m"), &st), 0);
    ck_assert_int_eq(st.st_mode & 0777, 0640);
}
END_TEST

/* The first failed write is the one reported; later output is dropped. */
START_TEST(file_keeps_first_error)
{
    spit(in_tmp("t"), "old\n");
    nn_file *o = nn_file_open(in_tmp("t"), NULL);
    ck_assert_ptr_nonnull(o);
    char *chunk = calloc(1, 1u << 21);
    struct rlimit old, lim;
    ck_assert_int_eq(getrlimit(RLIMIT_FSIZE, &old), 0);
    lim = old;
    lim.rlim_cur = 4096;
    signal(SIGXFSZ, SIG_IGN);
    nn_error err = {{0}};
    int lim_rc = setrlimit(RLIMIT_FSIZE, &lim);
    nn_file_put(o, chunk, 1u << 21);
    int check_rc = nn_file_check(o, &err);
    nn_file_puts(o, "more");
    int rc = nn_file_commit(o, &err);
    int restore_rc = setrlimit(RLIMIT_FSIZE, &old);
    signal(SIGXFSZ, SIG_DFL);
    ck_assert_int_eq(lim_rc, 0);
    ck_assert_int_eq(restore_rc, 0);
    ck_assert_int_eq(check_rc, -1);
    ck_assert_int_eq(rc, -1);
    ck_assert_ptr_nonnull(strstr(err.msg, strerror(EFBIG)));
    assert_file(in_tmp("t"), "old\n");
    ck_assert_int_eq(count_hidden(), 0);
    free(chunk);
}
END_TEST

START_TEST(file_backup_links)
{
    int none = -1;
    ck_assert_ptr_null(nn_file_backup(in_tmp("absent"), &none));
    ck_assert_int_eq(none, 1);
    spit(in_tmp("t"), "kept\n");
    char *bak = nn_file_backup(in_tmp("t"), &none);
    ck_assert_ptr_nonnull(bak);
    ck_assert_int_eq(none, 0);
    ck_assert_int_eq(count_hidden(), 1);
    ck_assert_int_eq(unlink(in_tmp("t")), 0);
    assert_file(bak, "kept\n");
    ck_assert_int_eq(unlink(bak), 0);
    free(bak);
}
END_TEST

/* ---- the suite ----------------------------------------------------------- */

static Suite *layout_suite(void)
{
    Suite *s = suite_create("layout");
    TCase *tc = tcase_create("layout");
    tcase_add_checked_fixture(tc, make_tmpdir, remove_tmpdir);
    tcase_add_test(tc, adds_cells_and_panels);
    tcase_add_loop_test(tc, mirror_every_kind_of_map, 0, (int)(sizeof mirror_frames / sizeof mirror_frames[0]));
    tcase_add_test(tc, mirror_turns_masks);
    tcase_add_test(tc, mirror_refuses_unpaired);
    tcase_add_test(tc, json_round_trips);
    tcase_add_test(tc, json_escapes_names);
    tcase_add_loop_test(tc, refuses_bad_layouts, 0, 2);
    tcase_add_loop_test(tc, failed_write_keeps_existing, 0, 2);
    tcase_add_loop_test(tc, failed_rename_leaves_nothing, 0, 2);
    tcase_add_test(tc, svg_draws_figure_1);
    tcase_add_test(tc, svg_flips_v);
    tcase_add_test(tc, svg_keeps_small_nodes_visible);
    tcase_set_timeout(tc, 120);
    suite_add_tcase(s, tc);
    TCase *tf = tcase_create("file");
    tcase_add_checked_fixture(tf, make_tmpdir, remove_tmpdir);
    tcase_add_loop_test(tf, file_commit_and_abort, 0, 2); /* named, then O_TMPFILE */
    tcase_add_test(tf, file_large_writes);
    tcase_add_test(tf, file_two_step_install);
    tcase_add_test(tf, file_open_failures);
    tcase_add_test(tf, file_mode_follows_umask);
    tcase_add_test(tf, file_keeps_first_error);
    tcase_add_test(tf, file_backup_links);
    tcase_set_timeout(tf, 60);
    suite_add_tcase(s, tf);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(layout_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
