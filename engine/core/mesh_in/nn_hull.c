/* nn_hull: the mesh-to-frame pipeline (nn_hull.h): read, clean, regions,
 * symmetry, a node or plain surface per region, overlapping parts, and the
 * frame's JSON text.
 *
 * Which regions carry detail: a region becomes a node when its rectangle is
 * at least MIN_SIDE across both ways, it is not a strip of a curved surface
 * (a region under CURVED_SIDE across whose boundary is mostly shared with
 * faces at a shallow angle, under SHALLOW_DEG: a cylinder's strips, an
 * organic mesh's faces), and its outline is one a frame accepts. Everything
 * else goes into the frame's `surface` as the mesh's own triangles rather
 * than into `hull: true` nodes: the triangles are exact (no plate can leave a
 * gap or bulge on a curve), cost the engine nothing per node, and need no
 * outline that could be refused. So every face is in a node's outline or in
 * `surface`, and the hull has no holes. */
#include "nn_hull.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_fmt.h"
#include "nn_text.h"
#include "nn_hull_clean.h"
#include "nn_hull_outline.h"
#include "nn_hull_overlap.h"
#include "nn_hull_read.h"
#include "nn_hull_region.h"
#include "nn_hull_sym.h"

#define MIN_SIDE 2.0
#define CURVED_SIDE 8.0
#define SHALLOW_DEG 25.0
#define MAX_NODES 100000
#define MAX_SURFACE 4194304 /* vertices, and triangles, a frame's surface holds (docs/frames.md) */

typedef struct buf {
    char *s;
    size_t n, cap;
    int oom;
} buf;

static void put(buf *b, const char *s, size_t n)
{
    if (b->oom) return;
    if (b->n + n + 1 > b->cap) {
        size_t c = b->cap ? b->cap : 4096;
        while (c < b->n + n + 1) c *= 2;
        char *q = realloc(b->s, c);
        if (!q) {
            b->oom = 1;
            return;
        }
        b->s = q;
        b->cap = c;
    }
    memcpy(b->s + b->n, s, n);
    b->n += n;
    b->s[b->n] = 0;
}
static void puts_(buf *b, const char *s) { put(b, s, strlen(s)); }
static void num(buf *b, double x)
{
    char t[40];
    int n = nn_fmt_fixed(t, x, 9);
    put(b, t, (size_t)n);
}
static void vec(buf *b, const double *v, int n)
{
    puts_(b, "[");
    for (int i = 0; i < n; i++) {
        if (i) puts_(b, ", ");
        num(b, v[i]);
    }
    puts_(b, "]");
}
/* A JSON string: text that is clean UTF-8 (nn_text_bad_byte) as it is, with
 * quotes and backslashes escaped; anything else cleaned to \xNN first. */
static void str(buf *b, const char *s)
{
    char clean[1024];
    if (nn_text_bad_byte(s, strlen(s)) >= 0) {
        nn_text_clean(clean, sizeof clean, s, strlen(s), 0);
        s = clean;
    }
    puts_(b, "\"");
    for (; *s; s++) {
        if (*s == '"' || *s == '\\') puts_(b, "\\");
        put(b, s, 1);
    }
    puts_(b, "\"");
}

static void ring(buf *b, const nn_poly *p, int r)
{
    size_t s = nn_poly_ring_start(p, r), n = nn_poly_ring_count(p, r);
    puts_(b, "[");
    for (size_t i = 0; i < n; i++) {
        if (i) puts_(b, ", ");
        vec(b, p->xy + 2 * (s + i), 2);
    }
    puts_(b, "]");
}

/* The file's base name, with its extension (for `source`) or without it
 * and cut to a node name's alphabet (A-Z a-z 0-9 _ . -, others as _, at most
 * 63), as frame names are ASCII and name the OBJ's objects. */
static void base_name(const char *path, char *out, size_t cap, int keep_ext)
{
    const char *b = strrchr(path, '/');
    b = b ? b + 1 : path;
    size_t n = 0;
    const char *dot = keep_ext ? NULL : strrchr(b, '.');
    for (const char *s = b; *s && s != dot && n + 1 < cap && (keep_ext || n < 63); s++) {
        char c = *s;
        int ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
        out[n++] = keep_ext || ok ? c : '_';
    }
    out[n] = 0;
    if (!n) snprintf(out, cap, "hull");
}

/* What becomes of a region. */
/* R_BARE: surface, but as the triangles of what another part leaves of it
 * (poly), not the region's own faces. */
enum { R_SURFACE = 0, R_NODE, R_DROP, R_BARE };

typedef struct plan {
    int kind;
    nn_hull_rect rect;
    nn_poly poly;  /* the outline (with holes), in pieces when a part cut it */
    nn_poly quiet; /* where a part bulges over it: plain surface (hull-only nodes where it has holes) */
    int plain;     /* poly is the rectangle itself: no outline written */
    int cut;       /* another part cut poly (Clipper's points, its own rectangle) */
} plan;

static double shallow_fraction(const nn_hull_mesh *m, const nn_hull_topo *t, const nn_hull_regions *g, int ri)
{
    const nn_hull_region *r = &g->r[ri];
    double cs = cos(SHALLOW_DEG * M_PI / 180), all = 0, shallow = 0;
    for (int i = r->first; i < r->first + r->count; i++) {
        int f = g->tris[i];
        for (int k = 0; k < 3; k++) {
            int h = t->adj[3 * (size_t)f + k];
            if (h >= 0 && g->of[h] == ri) continue;
            const double *a = m->pos + 3 * (size_t)m->tri[3 * (size_t)f + k], *b = m->pos + 3 * (size_t)m->tri[3 * (size_t)f + (k + 1) % 3];
            double len = sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
            all += len;
            if (h >= 0) {
                const double *n = g->r[g->of[h]].n;
                if (n[0] * r->n[0] + n[1] * r->n[1] + n[2] * r->n[2] >= cs) shallow += len;
            }
        }
    }
    return all > 0 ? shallow / all : 0;
}

/* The outer ring `first` of p and its holes, alone. 0, or -1 out of memory. */
static int group_of(const nn_poly *p, int first, nn_poly *out)
{
    nn_poly_clear(out);
    for (int r = first; r < nn_poly_group_end(p, first); r++)
        if (nn_poly_add_ring(out, p->xy + 2 * nn_poly_ring_start(p, r), nn_poly_ring_count(p, r))) return -1;
    return 0;
}

/* 1 when every piece of p (an outer ring and its holes) is an outline a
 * frame takes, 0 when one is not, -1 out of memory. */
static int pieces_ok(const nn_poly *p)
{
    nn_poly one = {0};
    int ok = 1;
    for (int g0 = 0; g0 < p->nrings && ok == 1; g0 = nn_poly_group_end(p, g0)) {
        if (group_of(p, g0, &one)) ok = -1;
        else if (!nn_hull_poly_ok(&one)) ok = 0;
    }
    nn_poly_free(&one);
    return ok;
}

/* Region ri laid out in rectangle rect: its polygon, checked; R_SURFACE when
 * it cannot be a node. */
static int make_node(const nn_hull_mesh *m, const nn_hull_regions *g, nn_hull_parts *parts, int ri,
                     const nn_hull_loops *l, plan *p)
{
    if (p->rect.size[0] < MIN_SIDE || p->rect.size[1] < MIN_SIDE) return R_SURFACE;
    if (nn_hull_loops_poly(m, l, &p->rect, &p->poly)) return -1;
    if (!nn_hull_poly_ok(&p->poly)) return R_SURFACE;
    double ra = p->rect.size[0] * p->rect.size[1];
    p->plain = p->poly.nrings == 1 && fabs(g->r[ri].area - ra) <= 1e-7 * ra;
    int cut = 0;
    nn_poly keep = {0};
    if (nn_poly_copy(&keep, &p->poly) || nn_hull_overlap_cut(parts, g, ri, &p->rect, &p->poly, &p->quiet, &cut)) {
        nn_poly_free(&keep);
        return -1;
    }
    int quiet_ok = pieces_ok(&p->quiet);
    if (quiet_ok < 0) {
        nn_poly_free(&keep);
        return -1;
    }
    if (!quiet_ok) {
        /* Plates-only stretches a frame would not take: detail there after all. */
        nn_poly_free(&p->poly);
        p->poly = keep;
        keep = (nn_poly){0};
        nn_poly_free(&p->quiet);
        if (nn_hull_overlap_cut(parts, g, ri, &p->rect, &p->poly, NULL, &cut)) return -1;
    }
    nn_poly_free(&keep);
    p->cut = cut;
    if (!cut) return R_NODE;
    /* Wholly inside other parts: invisible. Cut into a shape a frame
     * refuses: the region's own faces, hidden parts and all. */
    if ((p->poly.nrings == 0 || nn_poly_area(&p->poly) <= 1e-9 * ra) && p->quiet.nrings == 0) return R_DROP;
    p->plain = 0;
    int ok = pieces_ok(&p->poly);
    return ok < 0 ? -1 : ok ? R_NODE : R_SURFACE;
}

/* Triangles made here for the surface (the bare stretches under a bulging
 * part), after the mesh's own. */
typedef struct extra {
    double *pos;
    int nverts, cap_verts;
    int *tri;
    int ntris, cap_tris;
} extra;

static int extra_piece(extra *x, const nn_poly *piece, const nn_hull_rect *rect)
{
    int n = (int)nn_poly_ring_count(piece, 0);
    int *tri = malloc(3 * (size_t)n * sizeof(int));
    if (!tri) return -1;
    int nt = nn_hull_ear_clip(piece->xy, n, tri);
    if (nt < 0 || x->nverts > MAX_SURFACE || x->ntris > MAX_SURFACE) {
        free(tri);
        return -1;
    }
    if (x->nverts + n > x->cap_verts) {
        int c = x->cap_verts ? 2 * x->cap_verts : 256;
        while (c < x->nverts + n) c *= 2;
        double *q = realloc(x->pos, 3 * (size_t)c * sizeof(double));
        if (!q) return free(tri), -1;
        x->pos = q, x->cap_verts = c;
    }
    if (x->ntris + nt > x->cap_tris) {
        int c = x->cap_tris ? 2 * x->cap_tris : 256;
        while (c < x->ntris + nt) c *= 2;
        int *q = realloc(x->tri, 3 * (size_t)c * sizeof(int));
        if (!q) return free(tri), -1;
        x->tri = q, x->cap_tris = c;
    }
    for (int i = 0; i < n; i++)
        for (int k = 0; k < 3; k++)
            x->pos[3 * (size_t)(x->nverts + i) + k] = rect->o[k] + piece->xy[2 * i] * rect->u[k] + piece->xy[2 * i + 1] * rect->v[k];
    for (int i = 0; i < 3 * nt; i++) x->tri[3 * (size_t)x->ntris + i] = x->nverts + tri[i];
    x->nverts += n;
    x->ntris += nt;
    free(tri);
    return 0;
}

/* The nodes of one region: a node per piece of poly (a region cut by another
 * part may be in pieces, each then with its own tight rectangle); `hull`
 * marks plates-only nodes. 0, or -1 out of memory. */
static int emit(buf *b, int *first, int ri, const nn_poly *poly, const nn_hull_rect *rect0, int plain0, int hull, int cut,
                extra *x)
{
    nn_poly piece = {0};
    int npieces = 0;
    for (int g0 = 0; g0 < poly->nrings; g0 = nn_poly_group_end(poly, g0)) npieces++;
    for (int g0 = 0, k = 0; g0 < poly->nrings; g0 = nn_poly_group_end(poly, g0), k++) {
        if (group_of(poly, g0, &piece)) {
            nn_poly_free(&piece);
            return -1;
        }
        /* A bare stretch with no holes is plain surface: nothing at all, not
         * even a plate, grows under the part above it. */
        if (hull && piece.nrings == 1 && nn_poly_ring_count(&piece, 0) <= NN_HULL_EAR2D_MAX) {
            if (extra_piece(x, &piece, rect0)) {
                nn_poly_free(&piece);
                return -1;
            }
            continue;
        }
        nn_hull_rect rect = *rect0;
        int plain = plain0;
        if (cut && npieces == 1 && !hull) {
            /* A region another part cut keeps its rectangle (the row of cells
             * along the cut is then plates, which keeps nurnies off the part
             * it meets); Clipper's points are clamped into it. */
            for (size_t q = 0; q < piece.npts; q++) {
                piece.xy[2 * q] = fmin(fmax(piece.xy[2 * q], 0), rect.size[0]);
                piece.xy[2 * q + 1] = fmin(fmax(piece.xy[2 * q + 1], 0), rect.size[1]);
            }
        } else if (npieces > 1 || hull) {
            /* A piece of a cut region: its own rectangle, tight round it
             * (and Clipper's points clamped into it). */
            double s0 = INFINITY, t0 = INFINITY, s1 = -INFINITY, t1 = -INFINITY;
            for (size_t q = 0; q < nn_poly_ring_count(&piece, 0); q++) {
                s0 = fmin(s0, piece.xy[2 * q]), s1 = fmax(s1, piece.xy[2 * q]);
                t0 = fmin(t0, piece.xy[2 * q + 1]), t1 = fmax(t1, piece.xy[2 * q + 1]);
            }
            for (size_t q = 0; q < piece.npts; q++) {
                piece.xy[2 * q] = fmin(fmax(piece.xy[2 * q] - s0, 0), s1 - s0);
                piece.xy[2 * q + 1] = fmin(fmax(piece.xy[2 * q + 1] - t0, 0), t1 - t0);
            }
            for (int c = 0; c < 3; c++) rect.o[c] += s0 * rect.u[c] + t0 * rect.v[c];
            rect.size[0] = s1 - s0;
            rect.size[1] = t1 - t0;
            double ra = rect.size[0] * rect.size[1];
            plain = piece.nrings == 1 && fabs(nn_poly_area(&piece) - ra) <= 1e-9 * ra;
        }
        char nm[48];
        if (hull) snprintf(nm, sizeof nm, "region-%d.q%d", ri, k + 1);
        else if (npieces > 1) snprintf(nm, sizeof nm, "region-%d.%d", ri, k + 1);
        else snprintf(nm, sizeof nm, "region-%d", ri);
        puts_(b, *first ? "\n    {\"name\": " : ",\n    {\"name\": ");
        *first = 0;
        str(b, nm);
        puts_(b, ", \"origin\": ");
        vec(b, rect.o, 3);
        puts_(b, ", \"u\": ");
        vec(b, rect.u, 3);
        puts_(b, ", \"v\": ");
        vec(b, rect.v, 3);
        puts_(b, ", \"size\": ");
        vec(b, rect.size, 2);
        if (hull) puts_(b, ", \"hull\": true");
        if (!plain) {
            puts_(b, ",\n      \"outline\": ");
            ring(b, &piece, 0);
            if (piece.nrings > 1) {
                puts_(b, ",\n      \"holes\": [");
                for (int r = 1; r < piece.nrings; r++) {
                    if (r > 1) puts_(b, ", ");
                    ring(b, &piece, r);
                }
                puts_(b, "]");
            }
        }
        puts_(b, "}");
    }
    nn_poly_free(&piece);
    return 0;
}

int nn_hull_frame(const char *path, const nn_hull_opts *opts, char **json, size_t *len, nn_error *err)
{
    nn_hull_opts o = opts ? *opts : (nn_hull_opts){0};
    double angle = o.angle > 0 ? o.angle : 1, scale = o.scale != 0 ? o.scale : 1;
    if (!(angle > 0 && angle < 90)) return nn_error_at(err, path, "", "angle %g: must be between 0 and 90 degrees", angle);
    if (!(scale > 0 && isfinite(scale))) return nn_error_at(err, path, "", "scale %g: must be a positive number", scale);
    if (o.symmetry < 0 || o.symmetry > NN_HULL_SYM_NONE) return nn_error_at(err, path, "", "unknown symmetry %d", o.symmetry);
    nn_hull_mesh m = {.path = path};
    nn_hull_topo t = {0};
    nn_hull_regions g = {0};
    plan *plans = NULL;
    extra ex = {0};
    nn_hull_parts *parts = NULL;
    int *mate = NULL, rc = -1;
    buf b = {0};
    if (nn_hull_read(path, &m, err)) return -1;
    m.path = path;
    if (scale != 1 && nn_hull_mesh_scale(&m, scale, err)) goto done;
    if (nn_hull_clean(&m, &t, err)) goto done;
    if (nn_hull_regions_find(&m, &t, angle, &g, err)) goto done;
    plans = calloc((size_t)g.n, sizeof *plans);
    mate = malloc((size_t)g.n * sizeof(int));
    parts = nn_hull_parts_new(&m, &t);
    if (!plans || !mate || !parts) goto oom;
    int axis = -1;
    double at = 0;
    if (o.symmetry >= NN_HULL_SYM_X && o.symmetry <= NN_HULL_SYM_Z) {
        /* Asked for: kept even where the mesh is not quite symmetric. */
        axis = o.symmetry - 1;
        at = (t.lo[axis] + t.hi[axis]) / 2;
        if (fabs(at) < t.diag * 1e-9) at = 0;
        if (nn_hull_sym_match(&g, &t, axis, at, mate) < 0) goto oom;
    } else if (nn_hull_sym_choose(&g, &t, o.symmetry, &axis, &at, mate)) {
        goto oom;
    }
    if (axis < 0)
        for (int i = 0; i < g.n; i++) mate[i] = -1;
    int nnodes = 0;
    for (int i = 0; i < g.n; i++) {
        plan *p = &plans[i];
        int j = mate[i];
        /* A mirror pair is decided by its first region; the second follows. */
        if (j >= 0 && j < i && mate[j] == i) continue;
        nn_hull_loops li = {0}, lj = {0};
        if (nn_hull_loops_find(&m, &t, &g, i, &li)) goto oom;
        const nn_hull_region *r = &g.r[i];
        double ax[3] = {0, 0, 0};
        if (axis >= 0) ax[axis] = 1;
        int cut = j == i && axis >= 0 && fabs(r->n[axis]) < 1e-6;
        nn_hull_rect_find(&m, r, &li, cut ? ax : NULL, &p->rect);
        int kind = R_SURFACE;
        double sh = shallow_fraction(&m, &t, &g, i);
        int curved = sh > 0.5 && fmin(p->rect.size[0], p->rect.size[1]) < CURVED_SIDE;
        if (!curved && nnodes < MAX_NODES) kind = make_node(&m, &g, parts, i, &li, p);
        if (kind < 0) {
            nn_hull_loops_free(&li);
            goto oom;
        }
        if (kind != R_SURFACE && j >= 0 && j != i && mate[j] == i) {
            /* The mirror image's edges are this one's, mirrored and swapped,
             * so its outline is this outline mirrored. */
            plan *q = &plans[j];
            double u[3], v[3];
            memcpy(u, p->rect.v, sizeof u);
            memcpy(v, p->rect.u, sizeof v);
            u[axis] = -u[axis];
            v[axis] = -v[axis];
            if (nn_hull_loops_find(&m, &t, &g, j, &lj)) {
                nn_hull_loops_free(&li);
                goto oom;
            }
            nn_hull_rect_fit(&m, &g.r[j], &lj, u, v, &q->rect);
            int k2 = make_node(&m, &g, parts, j, &lj, q);
            nn_hull_loops_free(&lj);
            if (k2 < 0) {
                nn_hull_loops_free(&li);
                goto oom;
            }
            /* A pair is two nodes or none (the engine pairs them by
             * geometry); what is hidden stays dropped either way. */
            if (k2 == R_SURFACE && kind == R_NODE) kind = R_SURFACE;
            if (kind == R_SURFACE && k2 == R_NODE) k2 = R_SURFACE;
            q->kind = k2;
            nnodes += k2 == R_NODE;
        }
        p->kind = kind;
        nnodes += kind == R_NODE;
        nn_hull_loops_free(&li);
    }
    /* Second regions of pairs whose first did not become a node. */
    for (int i = 0; i < g.n; i++)
        if (plans[i].kind == R_NODE && mate[i] >= 0 && mate[i] != i && mate[mate[i]] == i && plans[mate[i]].kind == R_SURFACE)
            plans[i].kind = R_SURFACE;
    /* Surface regions inside other parts: hidden faces dropped, and a region
     * another part cuts becomes the triangles of what is left. A region whose
     * outline a frame would not take, or whose remains have holes, keeps its
     * own faces (hidden parts and all). */
    for (int i = 0; i < g.n; i++) {
        plan *p = &plans[i];
        if (p->kind != R_SURFACE || t.ncomp < 2) continue;
        nn_hull_loops l = {0};
        if (nn_hull_loops_find(&m, &t, &g, i, &l)) goto oom;
        nn_hull_rect_find(&m, &g.r[i], &l, NULL, &p->rect);
        int rc2 = nn_hull_loops_poly(&m, &l, &p->rect, &p->poly);
        nn_hull_loops_free(&l);
        if (rc2) goto oom;
        int cut = 0;
        if (!nn_hull_poly_ok(&p->poly)) continue;
        if (nn_hull_overlap_cut(parts, &g, i, &p->rect, &p->poly, NULL, &cut)) goto oom;
        if (!cut) continue;
        if (p->poly.nrings == 0) {
            p->kind = R_DROP;
            continue;
        }
        int bare = 1;
        for (int g0 = 0; g0 < p->poly.nrings && bare; g0 = nn_poly_group_end(&p->poly, g0))
            bare = nn_poly_group_end(&p->poly, g0) == g0 + 1 && nn_poly_ring_count(&p->poly, g0) <= NN_HULL_EAR2D_MAX;
        if (bare) p->kind = R_BARE;
    }
    for (int i = 0; i < g.n; i++) {
        if (plans[i].kind != R_BARE) continue;
        nn_poly piece = {0};
        for (int g0 = 0; g0 < plans[i].poly.nrings; g0 = nn_poly_group_end(&plans[i].poly, g0))
            if (group_of(&plans[i].poly, g0, &piece) || extra_piece(&ex, &piece, &plans[i].rect)) {
                nn_poly_free(&piece);
                goto oom;
            }
        nn_poly_free(&piece);
    }
    /* A frame must have a node: a hull all of whose faces stay plain (curved
     * all over, or modelled at a scale where no face is a couple of metres
     * across) has nothing for a style to do, and says so. */
    int nodes = 0;
    for (int i = 0; i < g.n; i++) nodes += plans[i].kind == R_NODE;
    if (nodes == 0) {
        double size = fmax(t.hi[0] - t.lo[0], fmax(t.hi[1] - t.lo[1], t.hi[2] - t.lo[2]));
        nn_error_at(err, path, "",
                    "no flat part of the hull is large enough to carry detail (one must be %g units across "
                    "both ways; the hull is %.3g units long, and one unit is about a metre: model it at ship "
                    "scale, or pass --scale)",
                    MIN_SIDE, size);
        goto done;
    }
    char name[256], file[256];
    base_name(path, name, sizeof name, 0);
    base_name(path, file, sizeof file, 1);
    static const char *SYM[] = {"x", "y", "z"};
    static const char *WANT[] = {"auto", "x", "y", "z", "none"};
    puts_(&b, "{\n  \"nurnie_frame\": 2,\n  \"name\": ");
    str(&b, name);
    if (axis >= 0) {
        puts_(&b, ",\n  \"symmetry\": \"");
        puts_(&b, SYM[axis]);
        puts_(&b, "\", \"symmetry_at\": ");
        num(&b, at);
    }
    puts_(&b, ",\n  \"source\": {\"mesh\": ");
    str(&b, file);
    puts_(&b, ", \"angle\": ");
    num(&b, angle);
    puts_(&b, ", \"symmetry\": \"");
    puts_(&b, WANT[o.symmetry]);
    puts_(&b, "\", \"scale\": ");
    num(&b, scale);
    puts_(&b, "},\n  \"nodes\": [");
    int first = 1;
    for (int i = 0; i < g.n; i++) {
        plan *p = &plans[i];
        if (p->kind != R_NODE) continue;
        /* extra's vertices come after the mesh's in the surface. */
        if (emit(&b, &first, i, &p->poly, &p->rect, p->plain, 0, p->cut, &ex) ||
            emit(&b, &first, i, &p->quiet, &p->rect, 0, 1, 1, &ex))
            goto oom;
    }
    puts_(&b, "\n  ]");
    /* The surface: every face of a region that is no node, its vertices in
     * the order they are first used. */
    int *remap = malloc((size_t)m.nverts * sizeof(int));
    if (!remap) goto oom;
    for (int i = 0; i < m.nverts; i++) remap[i] = -1;
    int nsv = 0, nst = 0;
    for (int f = 0; f < m.ntris; f++)
        if (plans[g.of[f]].kind == R_SURFACE) {
            nst++;
            for (int k = 0; k < 3; k++) {
                int v = m.tri[3 * (size_t)f + k];
                if (remap[v] < 0) remap[v] = nsv++;
            }
        }
    if (nst + ex.ntris > MAX_SURFACE || nsv + ex.nverts > MAX_SURFACE) {
        free(remap);
        nn_error_at(err, path, "", "%d faces (%d vertices) would be plain surface, more than the %d a frame holds",
                    nst + ex.ntris, nsv + ex.nverts, MAX_SURFACE);
        goto done;
    }
    if (nst + ex.ntris) {
        puts_(&b, ",\n  \"surface\": {\n    \"vertices\": [");
        int *order = malloc((size_t)(nsv ? nsv : 1) * sizeof(int));
        if (!order) {
            free(remap);
            goto oom;
        }
        for (int v = 0; v < m.nverts; v++)
            if (remap[v] >= 0) order[remap[v]] = v;
        for (int i = 0; i < nsv; i++) {
            puts_(&b, i ? ", " : "");
            vec(&b, m.pos + 3 * (size_t)order[i], 3);
        }
        for (int i = 0; i < ex.nverts; i++) {
            puts_(&b, nsv + i ? ", " : "");
            vec(&b, ex.pos + 3 * (size_t)i, 3);
        }
        free(order);
        puts_(&b, "],\n    \"triangles\": [");
        int k = 0;
        char t3[80];
        for (int f = 0; f < m.ntris; f++)
            if (plans[g.of[f]].kind == R_SURFACE) {
                const int *v = m.tri + 3 * (size_t)f;
                snprintf(t3, sizeof t3, "%s[%d, %d, %d]", k++ ? ", " : "", remap[v[0]], remap[v[1]], remap[v[2]]);
                puts_(&b, t3);
            }
        for (int i = 0; i < ex.ntris; i++) {
            const int *v = ex.tri + 3 * (size_t)i;
            snprintf(t3, sizeof t3, "%s[%d, %d, %d]", k++ ? ", " : "", nsv + v[0], nsv + v[1], nsv + v[2]);
            puts_(&b, t3);
        }
        puts_(&b, "]\n  }");
    }
    free(remap);
    puts_(&b, "\n}\n");
    if (b.oom) goto oom;
    if (first && !nst && !ex.ntris) {
        nn_error_at(err, path, "", "no surface left once hidden faces are dropped");
        goto done;
    }
    *json = b.s;
    *len = b.n;
    b.s = NULL;
    rc = 0;
    goto done;
oom:
    nn_error_at(err, path, "", "out of memory");
done:
    if (plans)
        for (int i = 0; i < g.n; i++) nn_poly_free(&plans[i].poly), nn_poly_free(&plans[i].quiet);
    free(plans);
    free(mate);
    free(ex.pos);
    free(ex.tri);
    nn_hull_parts_free(parts);
    free(b.s);
    nn_hull_regions_free(&g);
    nn_hull_topo_free(&t);
    nn_hull_mesh_free(&m);
    return rc;
}
