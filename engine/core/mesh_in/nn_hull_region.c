/* nn_hull_region: see nn_hull_region.h. */
#include "nn_hull_region.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void nn_hull_regions_free(nn_hull_regions *g)
{
    free(g->r);
    free(g->of);
    free(g->tris);
    memset(g, 0, sizeof *g);
}

double nn_hull_tri_normal(const nn_hull_mesh *m, int i, double *n)
{
    const int *v = m->tri + 3 * (size_t)i;
    const double *a = m->pos + 3 * (size_t)v[0], *b = m->pos + 3 * (size_t)v[1], *c = m->pos + 3 * (size_t)v[2];
    double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    n[0] = u[1] * w[2] - u[2] * w[1];
    n[1] = u[2] * w[0] - u[0] * w[2];
    n[2] = u[0] * w[1] - u[1] * w[0];
    double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (l > 0) n[0] /= l, n[1] /= l, n[2] /= l;
    return l;
}

int nn_hull_regions_find(const nn_hull_mesh *m, const nn_hull_topo *t, double angle, nn_hull_regions *g, nn_error *err)
{
    memset(g, 0, sizeof *g);
    int nt = m->ntris, cap = 0;
    g->of = malloc((size_t)nt * sizeof(int));
    g->tris = malloc((size_t)nt * sizeof(int));
    if (!g->of || !g->tris) goto oom;
    for (int i = 0; i < nt; i++) g->of[i] = -1;
    /* The plane tolerance is a hundred-thousandth of the diagonal, so that a
     * node's plane is the hull's within a hair; beyond 1 degree it grows with
     * the angle, so that --angle merges what it says (a 24-sided cylinder's
     * strips at 20 degrees). The seed's normal bounds the drift along a curve. */
    double cosa = cos(angle * M_PI / 180);
    double ptol = t->diag * (1e-5 + (angle > 1 ? 0.05 * (sin(angle * M_PI / 180) - sin(M_PI / 180)) : 0));
    int qt = 0;
    for (int seed = 0; seed < nt; seed++) {
        if (g->of[seed] >= 0) continue;
        if (g->n == cap) {
            cap = cap ? 2 * cap : 256;
            nn_hull_region *r = realloc(g->r, (size_t)cap * sizeof *r);
            if (!r) goto oom;
            g->r = r;
        }
        int id = g->n++;
        nn_hull_region *r = &g->r[id];
        memset(r, 0, sizeof *r);
        double ns[3];
        nn_hull_tri_normal(m, seed, ns);
        const double *p0 = m->pos + 3 * (size_t)m->tri[3 * (size_t)seed];
        double ds = ns[0] * p0[0] + ns[1] * p0[1] + ns[2] * p0[2];
        r->first = qt;
        r->comp = t->comp[seed];
        g->of[seed] = id;
        g->tris[qt++] = seed;
        /* The queue is the region's own slice of tris. */
        for (int qh = r->first; qh < qt; qh++) {
            int f = g->tris[qh];
            for (int k = 0; k < 3; k++) {
                int h = t->adj[3 * (size_t)f + k];
                if (h < 0 || g->of[h] >= 0) continue;
                double nh[3];
                nn_hull_tri_normal(m, h, nh);
                if (nh[0] * ns[0] + nh[1] * ns[1] + nh[2] * ns[2] < cosa) continue;
                int flat = 1;
                for (int j = 0; j < 3 && flat; j++) {
                    const double *p = m->pos + 3 * (size_t)m->tri[3 * (size_t)h + j];
                    flat = fabs(ns[0] * p[0] + ns[1] * p[1] + ns[2] * p[2] - ds) <= ptol;
                }
                if (!flat) continue;
                g->of[h] = id;
                g->tris[qt++] = h;
            }
        }
        r->count = qt - r->first;
        double N[3] = {0, 0, 0}, C[3] = {0, 0, 0}, A = 0;
        for (int i = r->first; i < qt; i++) {
            double n[3];
            int f = g->tris[i];
            double a2 = nn_hull_tri_normal(m, f, n);
            const int *v = m->tri + 3 * (size_t)f;
            for (int k = 0; k < 3; k++) {
                N[k] += n[k] * a2;
                C[k] += a2 * (m->pos[3 * (size_t)v[0] + k] + m->pos[3 * (size_t)v[1] + k] + m->pos[3 * (size_t)v[2] + k]) / 3;
            }
            A += a2;
        }
        double l = sqrt(N[0] * N[0] + N[1] * N[1] + N[2] * N[2]);
        for (int k = 0; k < 3; k++) {
            r->n[k] = l > 0 ? N[k] / l : ns[k];
            r->c[k] = A > 0 ? C[k] / A : p0[k];
        }
        r->area = A / 2;
        r->d = r->n[0] * r->c[0] + r->n[1] * r->c[1] + r->n[2] * r->c[2];
    }
    return 0;
oom:
    nn_hull_regions_free(g);
    return nn_error_at(err, m->path, "", "out of memory");
}
