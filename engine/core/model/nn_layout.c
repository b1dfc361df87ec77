#include "nn_layout.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "nn_file.h"
#include "nn_grid.h"

#define JSON_PREC 6 /* node-local units: a micrometre on a ship in metres */
#define SVG_PREC 2  /* pixels */

/* ---- storage ------------------------------------------------------------- */

nn_layout *nn_layout_new(int node)
{
    nn_layout *l = calloc(1, sizeof *l);
    if (l) l->node = node;
    return l;
}

void nn_layout_free(nn_layout *l)
{
    if (!l) return;
    free(l->cells);
    free(l->panels);
    free(l->pipe_pts);
    free(l->pipe_end);
    free(l->hull_rects);
    free(l->hull_ring_end);
    nn_poly_free(&l->pieces);
    free(l);
}

/* Room for one more element in *p (n used of *cap); doubling, with the size in
 * bytes checked before it can wrap. */
static int reserve(void **p, size_t *cap, size_t n, size_t elem)
{
    if (n < *cap) return 0;
    size_t want = *cap ? *cap : 64;
    if (*cap) {
        if (*cap > SIZE_MAX / 2 / elem) return -1;
        want = 2 * *cap;
    }
    void *q = realloc(*p, want * elem);
    if (!q) return -1;
    *p = q;
    *cap = want;
    return 0;
}

int nn_layout_add_cell(nn_layout *l, nn_rect r, int pattern, int edge, int mask)
{
    if (reserve((void **)&l->cells, &l->cap_cells, l->ncells, sizeof *l->cells)) return -1;
    nn_layout_cell *c = &l->cells[l->ncells++];
    c->r = r;
    c->pattern = pattern != 0;
    c->edge = edge != 0;
    c->mask = pattern ? mask & 0xf : 0;
    c->first = l->npanels;
    c->count = 0;
    return 0;
}

/* -1 also without a cell to hold the panel: it would belong nowhere. */
int nn_layout_add_panel(nn_layout *l, nn_rect r, int blocked)
{
    if (l->ncells == 0) return -1;
    if (reserve((void **)&l->panels, &l->cap_panels, l->npanels, sizeof *l->panels)) return -1;
    l->panels[l->npanels++] = (nn_layout_panel){r, blocked != 0};
    l->cells[l->ncells - 1].count++;
    return 0;
}

/* ---- mirroring ----------------------------------------------------------- */

int nn_layout_add_pipe(nn_layout *l, const double *pts, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        if (reserve((void **)&l->pipe_pts, &l->cap_pipe_pts, l->npipe_pts + 1, 2 * sizeof(double))) return -1;
        l->pipe_pts[2 * l->npipe_pts] = pts[2 * i];
        l->pipe_pts[2 * l->npipe_pts + 1] = pts[2 * i + 1];
        l->npipe_pts++;
    }
    if (reserve((void **)&l->pipe_end, &l->cap_pipes, l->npipes, sizeof(size_t))) return -1;
    l->pipe_end[l->npipes++] = l->npipe_pts;
    return 0;
}

int nn_layout_add_hull_cell(nn_layout *l, nn_rect r, const nn_poly *piece)
{
    if (l->nhull == l->cap_hull) {
        size_t cap = l->cap_hull ? 2 * l->cap_hull : 16;
        nn_rect *rects = realloc(l->hull_rects, cap * sizeof *rects);
        if (!rects) return -1;
        l->hull_rects = rects;
        int *ends = realloc(l->hull_ring_end, cap * sizeof *ends);
        if (!ends) return -1;
        l->hull_ring_end = ends;
        l->cap_hull = cap;
    }
    for (int k = 0; piece && k < piece->nrings; k++)
        if (nn_poly_add_ring(&l->pieces, piece->xy + 2 * nn_poly_ring_start(piece, k), nn_poly_ring_count(piece, k)))
            return -1;
    l->hull_rects[l->nhull] = r;
    l->hull_ring_end[l->nhull++] = l->pieces.nrings;
    return 0;
}

static nn_rect map_rect(const double m[6], nn_rect r)
{
    double a0 = m[0] * r.u0 + m[1] * r.v0 + m[2], b0 = m[3] * r.u0 + m[4] * r.v0 + m[5];
    double a1 = m[0] * r.u1 + m[1] * r.v1 + m[2], b1 = m[3] * r.u1 + m[4] * r.v1 + m[5];
    nn_rect out = {fmin(a0, a1), fmin(b0, b1), fmax(a0, a1), fmax(b0, b1)};
    return out;
}

/* Direction d of the primary through the map's linear part: a signed
 * permutation, so the image is again one of the four. */
static int map_dir(const double m[6], int d)
{
    static const int dx[4] = {1, 0, -1, 0}, dy[4] = {0, 1, 0, -1};
    double x = m[0] * dx[d] + m[1] * dy[d], y = m[3] * dx[d] + m[4] * dy[d];
    if (fabs(x) >= fabs(y)) return x > 0 ? 0 : 2;
    return y > 0 ? 1 : 3;
}

static int map_mask(const double m[6], int mask)
{
    int out = 0;
    for (int d = 0; d < 4; d++)
        if (mask >> d & 1) out |= 1 << map_dir(m, d);
    return out;
}

static int mirror_pipes(const nn_layout *in, const double m[6], nn_layout *out)
{
    size_t start = 0;
    for (size_t k = 0; k < in->npipes; k++) {
        size_t end = in->pipe_end[k], n = end - start;
        double *pts = malloc(sizeof *pts * 2 * (n ? n : 1));
        if (!pts) return -1;
        for (size_t i = 0; i < n; i++) {
            double s = in->pipe_pts[2 * (start + i)], t = in->pipe_pts[2 * (start + i) + 1];
            pts[2 * i] = m[0] * s + m[1] * t + m[2];
            pts[2 * i + 1] = m[3] * s + m[4] * t + m[5];
        }
        int rc = nn_layout_add_pipe(out, pts, n);
        free(pts);
        if (rc) return -1;
        start = end;
    }
    return 0;
}

nn_layout *nn_layout_mirror(const nn_layout *in_primary, const nn_frame *f, int partner)
{
    if (!in_primary || !f || partner < 0 || partner >= f->nnodes) return NULL;
    int primary = f->nodes[partner].partner;
    if (primary < 0 || primary >= f->nnodes) return NULL;
    const double *m = f->nodes[primary].mirror_map;
    nn_layout *out = nn_layout_new(partner);
    if (!out) return NULL;
    for (size_t i = 0; i < in_primary->ncells; i++) {
        const nn_layout_cell *c = &in_primary->cells[i];
        if (nn_layout_add_cell(out, map_rect(m, c->r), c->pattern, c->edge, map_mask(m, c->mask))) goto oom;
        for (size_t k = c->first; k < c->first + c->count && k < in_primary->npanels; k++) {
            const nn_layout_panel *p = &in_primary->panels[k];
            if (nn_layout_add_panel(out, map_rect(m, p->r), p->blocked)) goto oom;
        }
    }
    if (mirror_pipes(in_primary, m, out)) goto oom;
    /* A mirror turns a ring round: each is reversed to stay counter-clockwise. */
    for (size_t k = 0, ring = 0; k < in_primary->nhull; k++) {
        nn_poly piece = {0};
        int rc = 0;
        for (; !rc && (int)ring < in_primary->hull_ring_end[k]; ring++) {
            const nn_poly *src = &in_primary->pieces;
            size_t a = nn_poly_ring_start(src, (int)ring), c = nn_poly_ring_count(src, (int)ring);
            double *xy = malloc(2 * (c ? c : 1) * sizeof *xy);
            if (!xy) rc = -1;
            for (size_t i = 0; !rc && i < c; i++) {
                double s = src->xy[2 * (a + c - 1 - i)], t = src->xy[2 * (a + c - 1 - i) + 1];
                xy[2 * i] = m[0] * s + m[1] * t + m[2];
                xy[2 * i + 1] = m[3] * s + m[4] * t + m[5];
            }
            if (!rc) rc = nn_poly_add_ring(&piece, xy, c);
            free(xy);
        }
        if (!rc) rc = nn_layout_add_hull_cell(out, map_rect(m, in_primary->hull_rects[k]), &piece);
        nn_poly_free(&piece);
        if (rc) goto oom;
    }
    return out;
oom:
    nn_layout_free(out);
    return NULL;
}

/* ---- what to write ------------------------------------------------------- */

/* The layouts by node index (NULL where none was given), so that output
 * follows frame order whatever order the jobs finished in. */
static const nn_layout **by_node(const char *path, const nn_frame *f, nn_layout *const *layouts, int n,
                                 nn_error *err)
{
    const nn_layout **map = calloc(f->nnodes > 0 ? (size_t)f->nnodes : 1, sizeof *map);
    if (!map) return nn_error_set(err, "%s: out of memory", path), NULL;
    for (int k = 0; k < n; k++) {
        const nn_layout *l = layouts[k];
        if (!l) continue;
        const char *why = l->node < 0 || l->node >= f->nnodes ? "is not a node of the frame"
                          : map[l->node]                      ? "has two layouts"
                                                              : NULL;
        if (why) {
            nn_error_set(err, "%s: layout %d: node %d %s", path, k, l->node, why);
            free(map);
            return NULL;
        }
        map[l->node] = l;
    }
    return map;
}

static int check_args(const char *path, const nn_frame *f, nn_layout *const *layouts, int n, nn_error *err)
{
    if (!path || !*path) return nn_error_set(err, "layout output: the path is empty");
    if (!f) return nn_error_set(err, "%s: no frame", path);
    if (n > 0 && !layouts) return nn_error_set(err, "%s: no layouts", path);
    return 0;
}

/* The panels of a cell, clamped to what the layout holds. */
static size_t cell_panels(const nn_layout *l, const nn_layout_cell *c)
{
    if (c->first >= l->npanels) return 0;
    return c->count < l->npanels - c->first ? c->count : l->npanels - c->first;
}

/* ---- JSON ---------------------------------------------------------------- */

/* Non-finite numbers have no JSON spelling; null keeps the file parseable. */
static void json_num(nn_file *o, double x)
{
    if (isfinite(x)) nn_file_fixed(o, x, JSON_PREC);
    else nn_file_puts(o, "null");
}

static void json_nums(nn_file *o, const double *x, int n)
{
    nn_file_putc(o, '[');
    for (int i = 0; i < n; i++) {
        if (i) nn_file_puts(o, ", ");
        json_num(o, x[i]);
    }
    nn_file_putc(o, ']');
}

static void json_vec(nn_file *o, nn_vec3 v)
{
    double x[3] = {v.x, v.y, v.z};
    json_nums(o, x, 3);
}

static void json_rect(nn_file *o, nn_rect r)
{
    double x[4] = {r.u0, r.v0, r.u1, r.v1};
    json_nums(o, x, 4);
}

/* Node names are plain ASCII by the frame's rules; escaping anyway keeps the
 * file valid whatever a name holds. */
static void json_str(nn_file *o, const char *s)
{
    static const char hex[] = "0123456789abcdef";
    nn_file_putc(o, '"');
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\') {
            nn_file_putc(o, '\\');
            nn_file_putc(o, (char)c);
        } else if (c < 0x20) {
            char esc[6] = {'\\', 'u', '0', '0', hex[c >> 4], hex[c & 15]};
            nn_file_put(o, esc, sizeof esc);
        } else {
            nn_file_putc(o, (char)c);
        }
    }
    nn_file_putc(o, '"');
}

static void json_bool(nn_file *o, const char *key, int b)
{
    nn_file_puts(o, key);
    nn_file_puts(o, b ? "true" : "false");
}

static void json_class(nn_file *o, const nn_layout_cell *c)
{
    if (!c->pattern) {
        nn_file_puts(o, "null");
        return;
    }
    int rot;
    enum nn_pattern_class t = nn_pattern_classify(c->mask, &rot);
    char r[2] = {(char)('0' + (rot & 3)), 0};
    nn_file_puts(o, "{\"type\": ");
    json_str(o, nn_pattern_class_name(t));
    nn_file_puts(o, ", \"rotation\": ");
    nn_file_puts(o, r);
    nn_file_putc(o, '}');
}

static void json_cell(nn_file *o, const nn_layout *l, const nn_layout_cell *c)
{
    nn_file_puts(o, "{\"rect\": ");
    json_rect(o, c->r);
    json_bool(o, ", \"pattern\": ", c->pattern);
    json_bool(o, ", \"edge\": ", c->edge);
    nn_file_puts(o, ", \"class\": ");
    json_class(o, c);
    nn_file_puts(o, ", \"panels\": [");
    size_t np = cell_panels(l, c);
    for (size_t k = 0; k < np; k++) {
        const nn_layout_panel *p = &l->panels[c->first + k];
        nn_file_puts(o, k ? ", {\"rect\": " : "{\"rect\": ");
        json_rect(o, p->r);
        json_bool(o, ", \"blocked\": ", p->blocked);
        nn_file_putc(o, '}');
    }
    nn_file_puts(o, "]}");
}

static void json_rings(nn_file *o, const nn_poly *p, int first, int end)
{
    nn_file_putc(o, '[');
    for (int r = first; r < end; r++) {
        nn_file_puts(o, r > first ? ", [" : "[");
        size_t a = nn_poly_ring_start(p, r), c = nn_poly_ring_count(p, r);
        for (size_t i = 0; i < c; i++) {
            if (i) nn_file_puts(o, ", ");
            json_nums(o, p->xy + 2 * (a + i), 2);
        }
        nn_file_putc(o, ']');
    }
    nn_file_putc(o, ']');
}

/* An outlined node's outline and the cells it crosses, with their pieces. */
static void json_outline(nn_file *o, const nn_node *nd, const nn_layout *l)
{
    nn_file_puts(o, ", \"outline\": ");
    json_rings(o, nd->outline, 0, nd->outline->nrings);
    nn_file_puts(o, ", \"hull_cells\": [");
    for (size_t k = 0; k < l->nhull; k++) {
        nn_file_puts(o, k ? ",\n  {\"rect\": " : "\n  {\"rect\": ");
        json_rect(o, l->hull_rects[k]);
        nn_file_puts(o, ", \"piece\": ");
        json_rings(o, &l->pieces, k ? l->hull_ring_end[k - 1] : 0, l->hull_ring_end[k]);
        nn_file_putc(o, '}');
    }
    nn_file_puts(o, l->nhull ? "\n]" : "]");
}

/* The routed pipes, one per line, each the polyline the SVG draws (Figure
 * 1g) as a list of [s, t]: "the same as data" holds for pipes too. */
static void json_pipes(nn_file *o, const nn_layout *l)
{
    nn_file_puts(o, ", \"pipes\": [");
    for (size_t k = 0, start = 0; k < l->npipes; start = l->pipe_end[k++]) {
        nn_file_puts(o, k ? ",\n  [" : "\n  [");
        for (size_t i = start; i < l->pipe_end[k]; i++) {
            if (i > start) nn_file_puts(o, ", ");
            json_nums(o, l->pipe_pts + 2 * i, 2);
        }
        nn_file_putc(o, ']');
    }
    nn_file_puts(o, l->npipes ? "\n]" : "]");
}

/* One node per block, one cell per line: diffable, and greppable by name. */
static void json_node(nn_file *o, const nn_frame *f, const nn_layout *l)
{
    const nn_node *nd = &f->nodes[l->node];
    nn_file_puts(o, "{\"name\": ");
    json_str(o, nd->name);
    nn_file_puts(o, ", \"origin\": ");
    json_vec(o, nd->origin);
    nn_file_puts(o, ", \"u\": ");
    json_vec(o, nd->u);
    nn_file_puts(o, ", \"v\": ");
    json_vec(o, nd->v);
    nn_file_puts(o, ", \"size\": ");
    json_nums(o, nd->size, 2);
    nn_file_puts(o, ", \"partner\": ");
    if (nd->partner >= 0 && nd->partner < f->nnodes) json_str(o, f->nodes[nd->partner].name);
    else nn_file_puts(o, "null");
    if (nd->outline) json_outline(o, nd, l);
    nn_file_puts(o, ", \"cells\": [");
    for (size_t i = 0; i < l->ncells; i++) {
        nn_file_puts(o, i ? ",\n  " : "\n  ");
        json_cell(o, l, &l->cells[i]);
    }
    nn_file_puts(o, l->ncells ? "\n]" : "]");
    json_pipes(o, l);
    nn_file_putc(o, '}');
}

/* Streams node after node and gives up at the first node that failed to go
 * out: a layout may hold millions of panels, too many for a cJSON tree. */
static int json_body(nn_file *o, const nn_frame *f, const nn_layout **map, nn_error *err)
{
    int any = 0;
    nn_file_puts(o, "{\"nurnie_layout\": 1, \"nodes\": [");
    for (int i = 0; i < f->nnodes; i++) {
        if (!map[i]) continue;
        nn_file_puts(o, any ? ",\n" : "\n");
        json_node(o, f, map[i]);
        any = 1;
        if (nn_file_check(o, err)) return -1;
    }
    nn_file_puts(o, any ? "\n]}\n" : "]}\n");
    return 0;
}

int nn_layout_write_json(const char *path, const nn_frame *f, nn_layout *const *layouts, int n, nn_error *err)
{
    if (check_args(path, f, layouts, n, err)) return -1;
    const nn_layout **map = by_node(path, f, layouts, n, err);
    if (!map) return -1;
    nn_file *o = nn_file_open(path, err);
    int rc = o ? json_body(o, f, map, err) : -1;
    if (o) rc = rc == 0 ? nn_file_commit(o, err) : (nn_file_abort(o), -1);
    free(map);
    return rc;
}

/* ---- SVG: placement ------------------------------------------------------ */

#define SVG_WIDTH 1600.0 /* the drawing's target width */
#define SVG_MARGIN 20.0
#define SVG_GAP 24.0     /* between nodes, across and down */
#define SVG_FONT 13.0
#define SVG_LABEL 20.0   /* the band above a node that holds its name */
#define SVG_LEGEND 44.0
#define SVG_ASPECT 1.6   /* width : height the packing aims for */
#define SVG_MIN_PX 2.0   /* the smallest node's shorter side, at least */
#define SVG_MAX_ZOOM 4.0 /* how far that may widen the drawing */
#define SVG_AVAIL (SVG_WIDTH - 2 * SVG_MARGIN)
/* With this many nodes a row's gaps take at most half its width. */
#define SVG_ROW_MAX ((int)(SVG_AVAIL / (2 * SVG_GAP)) + 1)

typedef struct svg_item {
    const nn_layout *l;
    const nn_node *nd;
    double x, y;    /* top left of the node's rectangle, px */
    double slot;    /* the width it takes in its row, label included */
} svg_item;

typedef struct svg_plan {
    svg_item *items;
    int n;
    double scale;   /* px per node-local unit */
    double width, height, legend_y;
} svg_plan;

/* The label's width guessed from its characters (UTF-8 continuation bytes do
 * not count): sans-serif averages about 0.6 em. */
static double label_px(const char *name, const char *partner)
{
    size_t chars = 0;
    for (const char *s = name; *s; s++) chars += ((unsigned char)*s & 0xc0) != 0x80;
    if (partner)
        for (const char *s = partner; *s; s++) chars += ((unsigned char)*s & 0xc0) != 0x80;
    return 0.6 * SVG_FONT * (double)(chars + (partner ? 3 : 0));
}

/* Shelf-packs the nodes in world units into rows about SVG_ASPECT times as wide
 * as the drawing is tall, then takes the scale that fits the widest row (its
 * gaps included) into SVG_AVAIL. */
static double fit_scale(const svg_item *it, int n)
{
    double area = 0, max_w = 0, min_side = INFINITY;
    for (int i = 0; i < n; i++) {
        const double *sz = it[i].nd->size;
        area += sz[0] * sz[1];
        max_w = fmax(max_w, sz[0]);
        min_side = fmin(min_side, fmin(sz[0], sz[1]));
    }
    if (n == 0 || !(max_w > 0)) return 1;
    double budget = fmax(max_w, sqrt(SVG_ASPECT * area)), scale = INFINITY, row = 0;
    int k = 0;
    for (int i = 0; i <= n; i++) {
        double w = i < n ? it[i].nd->size[0] : 0;
        if (k && (i == n || row + w > budget || k == SVG_ROW_MAX)) {
            scale = fmin(scale, (SVG_AVAIL - SVG_GAP * (k - 1)) / row);
            row = 0;
            k = 0;
        }
        row += w;
        k++;
    }
    /* Keep the smallest node visible, but not at any cost in width. */
    double visible = SVG_MIN_PX / min_side;
    if (scale < visible) scale = fmin(visible, scale * SVG_MAX_ZOOM);
    return scale;
}

/* Lays the nodes out at that scale, left to right in frame order, wrapping
 * when a node (or its label) would pass the right margin. */
static void place(svg_plan *p)
{
    double x = SVG_MARGIN, y = SVG_MARGIN, row_h = 0, right = SVG_MARGIN;
    for (int i = 0; i < p->n; i++) {
        svg_item *it = &p->items[i];
        double w = p->scale * it->nd->size[0], h = p->scale * it->nd->size[1];
        if (x > SVG_MARGIN && x + it->slot > SVG_MARGIN + SVG_AVAIL) {
            x = SVG_MARGIN;
            y += row_h + SVG_GAP;
            row_h = 0;
        }
        it->x = x;
        it->y = y + SVG_LABEL;
        x += it->slot + SVG_GAP;
        right = fmax(right, it->x + fmax(w, it->slot));
        row_h = fmax(row_h, SVG_LABEL + h);
    }
    p->legend_y = y + row_h + (p->n ? SVG_GAP : 0);
    p->width = ceil(fmax(SVG_WIDTH, right + SVG_MARGIN));
    p->height = ceil(p->legend_y + SVG_LEGEND + SVG_MARGIN);
}

static int plan(svg_plan *p, const nn_frame *f, const nn_layout **map)
{
    memset(p, 0, sizeof *p);
    p->items = calloc(f->nnodes > 0 ? (size_t)f->nnodes : 1, sizeof *p->items);
    if (!p->items) return -1;
    for (int i = 0; i < f->nnodes; i++)
        if (map[i]) p->items[p->n++] = (svg_item){map[i], &f->nodes[i], 0, 0, 0};
    p->scale = fit_scale(p->items, p->n);
    for (int i = 0; i < p->n; i++) {
        svg_item *it = &p->items[i];
        int q = it->nd->partner;
        const char *partner = q >= 0 && q < f->nnodes ? f->nodes[q].name : NULL;
        it->slot = fmax(p->scale * it->nd->size[0], label_px(it->nd->name, partner));
    }
    place(p);
    return 0;
}

/* ---- SVG: drawing -------------------------------------------------------- */

/* XML 1.0 forbids most control characters even escaped; they become '?'. */
static void xml_str(nn_file *o, const char *s)
{
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        switch (c) {
        case '&': nn_file_puts(o, "&amp;"); break;
        case '<': nn_file_puts(o, "&lt;"); break;
        case '>': nn_file_puts(o, "&gt;"); break;
        case '"': nn_file_puts(o, "&quot;"); break;
        case '\'': nn_file_puts(o, "&apos;"); break;
        default: nn_file_putc(o, c < 0x20 && c != '\t' && c != '\n' && c != '\r' ? '?' : (char)c);
        }
    }
}

static void svg_attr(nn_file *o, const char *key, double x)
{
    nn_file_puts(o, key);
    nn_file_fixed(o, x, SVG_PREC);
    nn_file_putc(o, '"');
}

static void svg_box(nn_file *o, double x, double y, double w, double h)
{
    svg_attr(o, "<rect x=\"", x);
    svg_attr(o, " y=\"", y);
    svg_attr(o, " width=\"", w);
    svg_attr(o, " height=\"", h);
}

/* A node-local rectangle in px: u to the right, v up (SVG's y runs down). */
static void svg_rect(nn_file *o, const svg_plan *p, const svg_item *it, nn_rect r)
{
    double s = p->scale, top = it->y + s * it->nd->size[1];
    svg_box(o, it->x + s * r.u0, top - s * r.v1, s * nn_rect_w(r), s * nn_rect_h(r));
    nn_file_puts(o, "/>\n");
}

enum svg_cells { SVG_PATTERN, SVG_EDGE, SVG_ALL };

static void svg_cells(nn_file *o, const svg_plan *p, const svg_item *it, enum svg_cells which)
{
    for (size_t i = 0; i < it->l->ncells; i++) {
        const nn_layout_cell *c = &it->l->cells[i];
        int take = which == SVG_ALL || (which == SVG_PATTERN ? c->pattern : c->edge && !c->pattern);
        if (take) svg_rect(o, p, it, c->r);
    }
}

static void svg_panels(nn_file *o, const svg_plan *p, const svg_item *it, int blocked_only)
{
    const nn_layout *l = it->l;
    for (size_t i = 0; i < l->ncells; i++) {
        const nn_layout_cell *c = &l->cells[i];
        size_t np = cell_panels(l, c);
        for (size_t k = 0; k < np; k++)
            if (!blocked_only || l->panels[c->first + k].blocked) svg_rect(o, p, it, l->panels[c->first + k].r);
    }
}

/* Outlines thin enough not to bury small cells: an eighth of the smallest
 * cell's side, capped at `max` px. */
static double stroke_for(const svg_plan *p, const nn_layout *l, double max)
{
    double side = INFINITY;
    for (size_t i = 0; i < l->ncells; i++) side = fmin(side, fmin(nn_rect_w(l->cells[i].r), nn_rect_h(l->cells[i].r)));
    double w = isfinite(side) ? p->scale * side / 8 : max;
    return fmin(max, fmax(0.05, w));
}

static void svg_group(nn_file *o, const char *attrs, double stroke)
{
    nn_file_puts(o, "<g ");
    nn_file_puts(o, attrs);
    if (stroke > 0) svg_attr(o, " stroke-width=\"", stroke);
    nn_file_puts(o, ">\n");
}

static void svg_label(nn_file *o, const nn_frame *f, const svg_item *it)
{
    svg_attr(o, "<text x=\"", it->x);
    svg_attr(o, " y=\"", it->y - 0.4 * SVG_FONT);
    nn_file_puts(o, ">");
    xml_str(o, it->nd->name);
    int q = it->nd->partner;
    if (q >= 0 && q < f->nnodes) {
        nn_file_puts(o, " \xe2\x86\x94 "); /* U+2194 LEFT RIGHT ARROW */
        xml_str(o, f->nodes[q].name);
    }
    nn_file_puts(o, "</text>\n");
}

/* Figure 1(g): the routed pipes over everything else. */
static void svg_pipes(nn_file *o, const svg_plan *p, const svg_item *it, double width)
{
    const nn_layout *l = it->l;
    double s = p->scale, top = it->y + s * it->nd->size[1];
    size_t start = 0;
    svg_group(o, "class=\"pipes\" fill=\"none\" stroke=\"#e08a1e\" stroke-linejoin=\"round\"", width);
    for (size_t k = 0; k < l->npipes; k++) {
        nn_file_puts(o, "<polyline points=\"");
        for (size_t i = start; i < l->pipe_end[k]; i++) {
            nn_file_fixed(o, it->x + s * l->pipe_pts[2 * i], SVG_PREC);
            nn_file_putc(o, ',');
            nn_file_fixed(o, top - s * l->pipe_pts[2 * i + 1], SVG_PREC);
            nn_file_putc(o, ' ');
        }
        nn_file_puts(o, "\"/>\n");
        start = l->pipe_end[k];
    }
    nn_file_puts(o, "</g>\n");
}

/* Rings of p as one path in px (even-odd fill, so holes stay open). */
static void svg_path(nn_file *o, const svg_plan *p, const svg_item *it, const nn_poly *poly, int first, int end)
{
    double s = p->scale, top = it->y + s * it->nd->size[1];
    nn_file_puts(o, "<path d=\"");
    for (int r = first; r < end; r++) {
        size_t a = nn_poly_ring_start(poly, r), c = nn_poly_ring_count(poly, r);
        for (size_t i = 0; i < c; i++) {
            nn_file_putc(o, i ? 'L' : 'M');
            nn_file_fixed(o, it->x + s * poly->xy[2 * (a + i)], SVG_PREC);
            nn_file_putc(o, ',');
            nn_file_fixed(o, top - s * poly->xy[2 * (a + i) + 1], SVG_PREC);
        }
        nn_file_putc(o, 'Z');
    }
    nn_file_puts(o, "\"/>\n");
}

/* The cells an outline crosses (their pieces filled, their rectangles
 * dashed), under everything; the outline itself goes over everything. */
static void svg_hull_cells(nn_file *o, const svg_plan *p, const svg_item *it, double stroke)
{
    const nn_layout *l = it->l;
    svg_group(o, "class=\"hull\" fill=\"#5aa05a\" fill-opacity=\"0.35\" fill-rule=\"evenodd\"", 0);
    for (size_t k = 0; k < l->nhull; k++)
        svg_path(o, p, it, &l->pieces, k ? l->hull_ring_end[k - 1] : 0, l->hull_ring_end[k]);
    nn_file_puts(o, "</g>\n");
    svg_group(o, "class=\"hull-cells\" fill=\"none\" stroke=\"#5aa05a\" stroke-dasharray=\"2,2\"", stroke);
    for (size_t k = 0; k < l->nhull; k++) svg_rect(o, p, it, l->hull_rects[k]);
    nn_file_puts(o, "</g>\n");
}

/* Figure 1(a) and (b) in one: fills under outlines, cells over panels. */
static void svg_node(nn_file *o, const nn_frame *f, const svg_plan *p, const svg_item *it)
{
    double cw = stroke_for(p, it->l, 1.0);
    nn_file_puts(o, "<g>\n");
    svg_label(o, f, it);
    svg_box(o, it->x, it->y, p->scale * it->nd->size[0], p->scale * it->nd->size[1]);
    nn_file_puts(o, " fill=\"#ffffff\"/>\n");
    if (it->nd->outline) svg_hull_cells(o, p, it, cw / 2);
    svg_group(o, "class=\"pattern\" fill=\"#3b6fe0\" fill-opacity=\"0.35\"", 0);
    svg_cells(o, p, it, SVG_PATTERN);
    nn_file_puts(o, "</g>\n");
    svg_group(o, "class=\"edge\" fill=\"#e03b3b\" fill-opacity=\"0.3\"", 0);
    svg_cells(o, p, it, SVG_EDGE);
    nn_file_puts(o, "</g>\n");
    svg_group(o, "class=\"blocked\" fill=\"url(#hatch)\"", 0);
    svg_panels(o, p, it, 1);
    nn_file_puts(o, "</g>\n");
    svg_group(o, "class=\"panels\" fill=\"none\" stroke=\"#505050\"", cw / 2);
    svg_panels(o, p, it, 0);
    nn_file_puts(o, "</g>\n");
    svg_group(o, "class=\"cells\" fill=\"none\" stroke=\"#000000\"", cw);
    svg_cells(o, p, it, SVG_ALL);
    nn_file_puts(o, "</g>\n");
    svg_pipes(o, p, it, 3 * cw);
    if (it->nd->outline) {
        svg_group(o, "class=\"outline\" fill=\"none\" stroke=\"#1a7a1a\"", 1.5);
        svg_path(o, p, it, it->nd->outline, 0, it->nd->outline->nrings);
        nn_file_puts(o, "</g>\n");
    }
    svg_box(o, it->x, it->y, p->scale * it->nd->size[0], p->scale * it->nd->size[1]);
    nn_file_puts(o, " fill=\"none\" stroke=\"#000000\" stroke-width=\"1.5\"/>\n</g>\n");
}

static void svg_head(nn_file *o, const nn_frame *f, const svg_plan *p)
{
    nn_file_puts(o, "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\"");
    svg_attr(o, " width=\"", p->width);
    svg_attr(o, " height=\"", p->height);
    nn_file_puts(o, " viewBox=\"0 0 ");
    nn_file_fixed(o, p->width, SVG_PREC);
    nn_file_putc(o, ' ');
    nn_file_fixed(o, p->height, SVG_PREC);
    nn_file_puts(o, "\" font-family=\"sans-serif\"");
    svg_attr(o, " font-size=\"", SVG_FONT);
    nn_file_puts(o, ">\n<title>nurnie layout: ");
    xml_str(o, f->name ? f->name : "frame");
    nn_file_puts(o, "</title>\n<defs>\n"
                    "<pattern id=\"hatch\" patternUnits=\"userSpaceOnUse\" width=\"6\" height=\"6\">\n"
                    "<rect width=\"6\" height=\"6\" fill=\"#b0b0b0\"/>\n"
                    "<path d=\"M-1,1 l2,-2 M0,6 l6,-6 M5,7 l2,-2\" stroke=\"#404040\" stroke-width=\"1\"/>\n"
                    "</pattern>\n</defs>\n");
    svg_box(o, 0, 0, p->width, p->height);
    nn_file_puts(o, " fill=\"#f4f4f4\"/>\n");
}

static void legend_item(nn_file *o, double x, double y, const char *paint, const char *text)
{
    svg_box(o, x, y, 14, 14);
    nn_file_putc(o, ' ');
    nn_file_puts(o, paint);
    nn_file_puts(o, "/>\n");
    svg_attr(o, "<text x=\"", x + 20);
    svg_attr(o, " y=\"", y + 11.5);
    nn_file_putc(o, '>');
    nn_file_puts(o, text);
    nn_file_puts(o, "</text>\n");
}

static void svg_legend(nn_file *o, const svg_plan *p)
{
    static const char *const paint[] = {
        "fill=\"#3b6fe0\" fill-opacity=\"0.35\" stroke=\"#000000\"",
        "fill=\"#e03b3b\" fill-opacity=\"0.3\" stroke=\"#000000\"",
        "fill=\"#ffffff\" stroke=\"#000000\"",
        "fill=\"none\" stroke=\"#505050\" stroke-width=\"0.5\"",
        "fill=\"url(#hatch)\" stroke=\"#505050\" stroke-width=\"0.5\"",
    };
    static const char *const text[] = {"pattern cell", "edge cell", "cell", "sub-panel", "blocked sub-panel"};
    double y = p->legend_y + 8;
    nn_file_puts(o, "<g class=\"legend\">\n");
    for (int i = 0; i < 5; i++) legend_item(o, SVG_MARGIN + 150 * i, y, paint[i], text[i]);
    svg_attr(o, "<text x=\"", SVG_MARGIN + 750);
    svg_attr(o, " y=\"", y + 11.5);
    nn_file_puts(o, ">1 unit = ");
    nn_file_fixed(o, p->scale, 4);
    nn_file_puts(o, " px; u right, v up</text>\n</g>\n");
}

static int svg_body(nn_file *o, const nn_frame *f, const svg_plan *p, nn_error *err)
{
    svg_head(o, f, p);
    for (int i = 0; i < p->n; i++) {
        svg_node(o, f, p, &p->items[i]);
        if (nn_file_check(o, err)) return -1;
    }
    svg_legend(o, p);
    nn_file_puts(o, "</svg>\n");
    return 0;
}

int nn_layout_write_svg(const char *path, const nn_frame *f, nn_layout *const *layouts, int n, nn_error *err)
{
    if (check_args(path, f, layouts, n, err)) return -1;
    const nn_layout **map = by_node(path, f, layouts, n, err);
    if (!map) return -1;
    svg_plan p;
    int rc = plan(&p, f, map);
    free(map);
    if (rc) {
        free(p.items);
        return nn_error_set(err, "%s: out of memory", path);
    }
    nn_file *o = nn_file_open(path, err);
    rc = o ? svg_body(o, f, &p, err) : -1;
    if (o) rc = rc == 0 ? nn_file_commit(o, err) : (nn_file_abort(o), -1);
    free(p.items);
    return rc;
}
