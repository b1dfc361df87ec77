/* nn_hull_overlap: see nn_hull_overlap.h. */
#include "nn_hull_overlap.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

struct nn_hull_parts {
    const nn_hull_mesh *m;
    const nn_hull_topo *t;
    int n;         /* components */
    double *box;   /* 6 per component: lo, hi */
    int *start;    /* faces of component c: tris[start[c] .. start[c + 1]) */
    int *tris;
};

void nn_hull_parts_free(nn_hull_parts *p)
{
    if (!p) return;
    free(p->box);
    free(p->start);
    free(p->tris);
    free(p);
}

nn_hull_parts *nn_hull_parts_new(const nn_hull_mesh *m, const nn_hull_topo *t)
{
    nn_hull_parts *p = calloc(1, sizeof *p);
    if (!p) return NULL;
    p->m = m;
    p->t = t;
    p->n = t->ncomp;
    p->box = malloc(6 * (size_t)p->n * sizeof(double));
    p->start = calloc((size_t)p->n + 1, sizeof(int));
    p->tris = malloc(((size_t)m->ntris + 1) * sizeof(int));
    if (!p->box || !p->start || !p->tris) {
        nn_hull_parts_free(p);
        return NULL;
    }
    for (int c = 0; c < p->n; c++)
        for (int k = 0; k < 3; k++) p->box[6 * c + k] = INFINITY, p->box[6 * c + 3 + k] = -INFINITY;
    for (int f = 0; f < m->ntris; f++) {
        int c = t->comp[f];
        p->start[c + 1]++;
        for (int j = 0; j < 3; j++) {
            const double *q = m->pos + 3 * (size_t)m->tri[3 * (size_t)f + j];
            for (int k = 0; k < 3; k++) {
                if (q[k] < p->box[6 * c + k]) p->box[6 * c + k] = q[k];
                if (q[k] > p->box[6 * c + 3 + k]) p->box[6 * c + 3 + k] = q[k];
            }
        }
    }
    for (int c = 0; c < p->n; c++) p->start[c + 1] += p->start[c];
    int *fill = malloc(((size_t)p->n + 1) * sizeof(int));
    if (!fill) {
        nn_hull_parts_free(p);
        return NULL;
    }
    memcpy(fill, p->start, ((size_t)p->n + 1) * sizeof(int));
    for (int f = 0; f < m->ntris; f++) p->tris[fill[t->comp[f]]++] = f;
    free(fill);
    return p;
}

typedef struct seg {
    uint64_t from, to; /* the edges (lower vertex << 32 | upper) it starts and ends on */
    double a[2], b[2];
    int used;
} seg;

static int cmp_seg(const void *x, const void *y)
{
    const seg *p = x, *q = y;
    return p->from < q->from ? -1 : p->from > q->from;
}

static uint64_t edge_key(int a, int b) { return a < b ? (uint64_t)a << 32 | (uint32_t)b : (uint64_t)b << 32 | (uint32_t)a; }

/* Where the plane (signed distances da, db) crosses the edge a-b, computed
 * from the lower-numbered end so that both faces on the edge get the same
 * point. */
static void cross_point(const double *pa, const double *pb, double da, double db, int ia, int ib, double *out)
{
    if (ia > ib) {
        const double *t = pa;
        pa = pb, pb = t;
        double s = da;
        da = db, db = s;
    }
    double w = da / (da - db);
    for (int k = 0; k < 3; k++) out[k] = pa[k] + w * (pb[k] - pa[k]);
}

/* Component c sliced by the plane n . p = d + h, into rect's (s, t). */
static int slice(const nn_hull_parts *P, int c, const double *n, double d, const nn_hull_rect *rect, nn_poly *out)
{
    const nn_hull_mesh *m = P->m;
    int nf = P->start[c + 1] - P->start[c];
    seg *s = malloc(((size_t)nf + 1) * sizeof *s);
    if (!s) return -1;
    int ns = 0;
    for (int i = P->start[c]; i < P->start[c + 1]; i++) {
        int f = P->tris[i];
        const int *v = m->tri + 3 * (size_t)f;
        double dist[3];
        const double *q[3];
        for (int k = 0; k < 3; k++) {
            q[k] = m->pos + 3 * (size_t)v[k];
            dist[k] = n[0] * q[k][0] + n[1] * q[k][1] + n[2] * q[k][2] - d;
            /* A corner exactly on the plane counts as above it: no segment
             * ever ends at a corner. */
            if (dist[k] == 0) dist[k] = 1e-300;
        }
        int pos = (dist[0] > 0) + (dist[1] > 0) + (dist[2] > 0);
        if (pos == 0 || pos == 3) continue;
        /* The lone corner k; the segment crosses edges (k, k+1) and (k+2, k). */
        int k = 0;
        for (int j = 0; j < 3; j++)
            if ((dist[j] > 0) == (pos == 1)) k = j;
        int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        double p1[3], p2[3];
        cross_point(q[k], q[k1], dist[k], dist[k1], v[k], v[k1], p1);
        cross_point(q[k2], q[k], dist[k2], dist[k], v[k2], v[k], p2);
        /* Solid on the left: the face's normal points out of the solid, so
         * the segment runs along n x face normal. */
        double fn[3], e1[3] = {q[k1][0] - q[k][0], q[k1][1] - q[k][1], q[k1][2] - q[k][2]},
                      e2[3] = {q[k2][0] - q[k][0], q[k2][1] - q[k][1], q[k2][2] - q[k][2]};
        fn[0] = e1[1] * e2[2] - e1[2] * e2[1];
        fn[1] = e1[2] * e2[0] - e1[0] * e2[2];
        fn[2] = e1[0] * e2[1] - e1[1] * e2[0];
        double dir[3] = {n[1] * fn[2] - n[2] * fn[1], n[2] * fn[0] - n[0] * fn[2], n[0] * fn[1] - n[1] * fn[0]};
        double go = (p2[0] - p1[0]) * dir[0] + (p2[1] - p1[1]) * dir[1] + (p2[2] - p1[2]) * dir[2];
        seg *g = &s[ns++];
        uint64_t ka = edge_key(v[k], v[k1]), kb = edge_key(v[k2], v[k]);
        const double *from = go >= 0 ? p1 : p2, *to = go >= 0 ? p2 : p1;
        g->from = go >= 0 ? ka : kb;
        g->to = go >= 0 ? kb : ka;
        for (int j = 0; j < 2; j++) {
            const double *ax = j ? rect->v : rect->u;
            g->a[j] = (from[0] - rect->o[0]) * ax[0] + (from[1] - rect->o[1]) * ax[1] + (from[2] - rect->o[2]) * ax[2];
            g->b[j] = (to[0] - rect->o[0]) * ax[0] + (to[1] - rect->o[1]) * ax[1] + (to[2] - rect->o[2]) * ax[2];
        }
        g->used = 0;
    }
    qsort(s, (size_t)ns, sizeof *s, cmp_seg);
    double *xy = malloc(2 * ((size_t)ns + 1) * sizeof(double));
    if (!xy) {
        free(s);
        return -1;
    }
    for (int i = 0; i < ns; i++) {
        if (s[i].used) continue;
        int n2 = 0, cur = i;
        while (cur >= 0 && !s[cur].used) {
            s[cur].used = 1;
            xy[2 * n2] = s[cur].a[0], xy[2 * n2 + 1] = s[cur].a[1], n2++;
            int lo = 0, hi = ns;
            while (lo < hi) {
                int mid = (lo + hi) / 2;
                if (s[mid].from < s[cur].to) lo = mid + 1;
                else hi = mid;
            }
            cur = lo < ns && s[lo].from == s[cur].to ? lo : -1;
        }
        if (n2 >= 3 && nn_poly_add_ring(out, xy, (size_t)n2)) {
            free(xy), free(s);
            return -1;
        }
    }
    free(xy);
    free(s);
    return 0;
}

/* nn_clip, which Clipper fails when it has no subject: empty operands
 * answered here. */
static int clip(const nn_poly *a, const nn_poly *b, enum nn_clip_op op, nn_poly *out)
{
    if (a->nrings == 0) {
        nn_poly_clear(out);
        if (op == NN_CLIP_AND || op == NN_CLIP_MINUS || b->nrings == 0) return 0;
        nn_poly none = {0};
        return nn_clip(b, &none, NN_CLIP_OR, 0, out);
    }
    return nn_clip(a, b, op, 0, out);
}

/* a op b into a (b unchanged). */
static int apply(nn_poly *a, const nn_poly *b, enum nn_clip_op op)
{
    nn_poly out = {0};
    if (clip(a, b, op, &out)) {
        nn_poly_free(&out);
        return -1;
    }
    nn_poly_free(a);
    *a = out;
    return 0;
}

int nn_hull_overlap_cut(const nn_hull_parts *P, const nn_hull_regions *g, int ri, const nn_hull_rect *rect, nn_poly *poly,
                        nn_poly *quiet, int *cut)
{
    static const double slab[NN_HULL_SLAB_CUTS] = NN_HULL_SLAB;
    *cut = 0;
    if (quiet) nn_poly_clear(quiet);
    const nn_hull_region *r = &g->r[ri];
    double eps = P->t->diag * 1e-5, reach = quiet ? slab[NN_HULL_SLAB_CUTS - 1] : 0;
    /* The region's own box (and the slab over it), to skip parts nowhere near it. */
    double lo[3], hi[3];
    for (int k = 0; k < 3; k++) {
        double c[4] = {rect->o[k], rect->o[k] + rect->size[0] * rect->u[k], rect->o[k] + rect->size[1] * rect->v[k],
                       rect->o[k] + rect->size[0] * rect->u[k] + rect->size[1] * rect->v[k]};
        lo[k] = fmin(fmin(c[0], c[1]), fmin(c[2], c[3])) - eps - reach;
        hi[k] = fmax(fmax(c[0], c[1]), fmax(c[2], c[3])) + eps + reach;
    }
    nn_poly sec = {0}, hid = {0}, over = {0}, none = {0};
    int rc = 0;
    for (int c = 0; c < P->n && !rc; c++) {
        if (c == r->comp || !P->t->closed[c]) continue;
        const double *b = P->box + 6 * c;
        int apart = 0;
        for (int k = 0; k < 3; k++) apart |= b[k] > hi[k] || b[3 + k] < lo[k];
        if (apart) continue;
        /* Just above the plane: where the part covers the face. Just below
         * too when the part is the lower-numbered: a face flush with one of
         * its own is the part's to keep. */
        nn_poly_clear(&sec);
        if (slice(P, c, r->n, r->d + eps, rect, &sec) || (c < r->comp && slice(P, c, r->n, r->d - eps, rect, &sec)) ||
            clip(&sec, &none, NN_CLIP_OR, &over) || apply(&hid, &over, NN_CLIP_OR)) {
            rc = -1;
            break;
        }
        if (!quiet) continue;
        for (int h = 0; h < NN_HULL_SLAB_CUTS && !rc; h++) {
            nn_poly_clear(&sec);
            if (slice(P, c, r->n, r->d + slab[h], rect, &sec) || clip(&sec, &none, NN_CLIP_OR, &over) ||
                apply(quiet, &over, NN_CLIP_OR))
                rc = -1;
        }
    }
    if (!rc && hid.nrings) {
        double before = nn_poly_area(poly);
        nn_poly left = {0};
        if (nn_poly_copy(&left, poly) || apply(&left, &hid, NN_CLIP_MINUS)) rc = -1;
        else if (fabs(nn_poly_area(&left) - before) > 1e-9 * (before > 1 ? before : 1)) {
            *cut = 1;
            nn_poly_free(poly);
            *poly = left;
            left = (nn_poly){0};
        }
        nn_poly_free(&left);
    }
    if (!rc && quiet && quiet->nrings) {
        /* What is left under the slab's cross-sections: plates only. */
        if (apply(quiet, poly, NN_CLIP_AND)) rc = -1;
        else if (nn_poly_area(quiet) > 1e-9 * (nn_poly_area(poly) > 1 ? nn_poly_area(poly) : 1)) {
            if (apply(poly, quiet, NN_CLIP_MINUS)) rc = -1;
            *cut = 1;
        } else {
            nn_poly_clear(quiet);
        }
    }
    nn_poly_free(&sec);
    nn_poly_free(&hid);
    nn_poly_free(&over);
    return rc;
}
