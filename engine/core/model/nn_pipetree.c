/* nn_pipetree: the pipe network over a planar map (paper §3.5).
 *
 * The paper adds the bend penalty to the edges perpendicular to the tree edge
 * by which a vertex was reached; done per vertex that is a heuristic (a vertex
 * reached cheaply the crooked way blocks the straight way). Here the search
 * runs over states (vertex, direction it was entered by), five per vertex with
 * "none", which makes the costs exact shortest paths of length + penalty per
 * bend. The destinations are then traced back and merged into one tree. */
#include <math.h>
#include <stdlib.h>

#include "nn_planar.h"

#define NSTATE 5   /* arriving directions E N W S, and none */
#define DIR_NONE 4

typedef struct heap_item {
    double cost;
    int state;
} heap_item;

typedef struct heap {
    heap_item *a;
    size_t n, cap;
} heap;

typedef struct search {
    const nn_planar *m;
    int *out;       /* per vertex and direction: the outgoing half-edge, or -1 */
    double *cost;   /* per state */
    int *from;      /* per state: the state before it, or -1 for a root */
    heap h;
} search;

/* Cost, then state index: equal costs pop in a fixed order, so the tree does
 * not depend on the heap's history. */
static int before(heap_item p, heap_item q) { return p.cost < q.cost || (p.cost == q.cost && p.state < q.state); }

static int heap_push(heap *h, double cost, int state)
{
    if (h->n == h->cap) {
        size_t cap = h->cap ? 2 * h->cap : 64;
        heap_item *a = realloc(h->a, sizeof *a * cap);
        if (!a) return -1;
        h->a = a;
        h->cap = cap;
    }
    size_t i = h->n++;
    h->a[i] = (heap_item){cost, state};
    while (i > 0 && before(h->a[i], h->a[(i - 1) / 2])) {
        heap_item t = h->a[i];
        h->a[i] = h->a[(i - 1) / 2];
        h->a[(i - 1) / 2] = t;
        i = (i - 1) / 2;
    }
    return 0;
}

static heap_item heap_pop(heap *h)
{
    heap_item top = h->a[0];
    h->a[0] = h->a[--h->n];
    for (size_t i = 0;;) {
        size_t l = 2 * i + 1, r = l + 1, s = i;
        if (l < h->n && before(h->a[l], h->a[s])) s = l;
        if (r < h->n && before(h->a[r], h->a[s])) s = r;
        if (s == i) break;
        heap_item t = h->a[i];
        h->a[i] = h->a[s];
        h->a[s] = t;
        i = s;
    }
    return top;
}

static int half_dir(const nn_planar *m, int h)
{
    int u = m->half[h].origin, v = m->half[m->half[h].twin].origin;
    if (m->vy[u] == m->vy[v]) return m->vx[v] > m->vx[u] ? 0 : 2;
    return m->vy[v] > m->vy[u] ? 1 : 3;
}

static double edge_len(const nn_planar *m, int e)
{
    int u = m->half[2 * e].origin, v = m->half[2 * e + 1].origin;
    return fabs(m->vx[v] - m->vx[u]) + fabs(m->vy[v] - m->vy[u]);
}

static int seed(search *s, int state)
{
    s->cost[state] = 0;
    return heap_push(&s->h, 0, state);
}

/* Relaxes the (at most four) moves out of state st. */
static int relax(search *s, int st, double c, double penalty)
{
    const nn_planar *m = s->m;
    int w = st / NSTATE, d = st % NSTATE;
    for (int dd = 0; dd < 4; dd++) {
        int h = s->out[4 * w + dd];
        if (h < 0 || m->excluded[m->half[h].edge]) continue;
        double nc = c + edge_len(m, m->half[h].edge) + (d != DIR_NONE && dd != d ? penalty : 0);
        int ns = m->half[m->half[h].twin].origin * NSTATE + dd;
        if (nc < s->cost[ns]) {
            s->cost[ns] = nc;
            s->from[ns] = st;
            if (heap_push(&s->h, nc, ns)) return -1;
        }
    }
    return 0;
}

/* Dijkstra over the states. Both ends of the source edge are roots, entered
 * along the source edge (the pipe comes out of it), so leaving straight on is
 * free and turning off it costs a bend. */
static int run(search *s, int source, double penalty)
{
    const nn_planar *m = s->m;
    int u = m->half[2 * source].origin, v = m->half[2 * source + 1].origin, d = half_dir(m, 2 * source);
    if (seed(s, v * NSTATE + d) || seed(s, u * NSTATE + (d + 2) % 4)) return -1;
    while (s->h.n > 0) {
        heap_item it = heap_pop(&s->h);
        if (it.cost > s->cost[it.state]) continue; /* a stale entry */
        if (relax(s, it.state, it.cost, penalty)) return -1;
    }
    return 0;
}

static int init_search(search *s, const nn_planar *m)
{
    size_t ns = (size_t)m->nverts * NSTATE;
    *s = (search){.m = m};
    s->out = malloc(sizeof *s->out * 4 * (size_t)m->nverts);
    s->cost = malloc(sizeof *s->cost * ns);
    s->from = malloc(sizeof *s->from * ns);
    if (!s->out || !s->cost || !s->from) return -1;
    for (size_t k = 0; k < 4 * (size_t)m->nverts; k++) s->out[k] = -1;
    for (int h = 0; h < 2 * m->nedges; h++) s->out[4 * m->half[h].origin + half_dir(m, h)] = h;
    for (size_t k = 0; k < ns; k++) {
        s->cost[k] = INFINITY;
        s->from[k] = -1;
    }
    return 0;
}

static void free_search(search *s)
{
    free(s->out);
    free(s->cost);
    free(s->from);
    free(s->h.a);
}

/* Per vertex: its cheapest state (lowest direction on ties), its cost and the
 * vertex that state came from. */
static void vertex_best(const search *s, nn_pipe_tree *t, int *best)
{
    for (int v = 0; v < s->m->nverts; v++) {
        best[v] = v * NSTATE;
        for (int d = 1; d < NSTATE; d++)
            if (s->cost[v * NSTATE + d] < s->cost[best[v]]) best[v] = v * NSTATE + d;
        t->cost[v] = s->cost[best[v]];
        t->parent[v] = s->from[best[v]] >= 0 ? s->from[best[v]] / NSTATE : -1;
    }
}

/* The tree the paths have made so far: tparent per vertex (-1 at a root), and
 * whether the vertex is in it. */
typedef struct union_tree {
    int *tparent;
    unsigned char *in;
    int *scratch;   /* the new branch, destination first */
} union_tree;

static int depth(const union_tree *u, int v)
{
    int k = 0;
    for (; v >= 0; v = u->tparent[v]) k++;
    return k;
}

/* Traces the state path from state st back to the first vertex already in the
 * tree (or to a root), then follows the tree down to its root, and adds the
 * new branch to the tree. */
static int trace(const search *s, union_tree *u, int st, nn_pipe_path *p)
{
    int nb = 0, join = -1;
    for (; st >= 0; st = s->from[st]) {
        int v = st / NSTATE;
        if (u->in[v]) {
            join = v;
            break;
        }
        u->scratch[nb++] = v;
    }
    int nj = depth(u, join);
    p->n = nj + nb;
    p->verts = malloc(sizeof *p->verts * (size_t)p->n);
    if (!p->verts) return -1;
    int k = nj;
    for (int v = join; v >= 0; v = u->tparent[v]) p->verts[--k] = v;
    for (int i = nb - 1, prev = join; i >= 0; prev = u->scratch[i--]) {
        p->verts[p->n - 1 - i] = u->scratch[i];
        u->tparent[u->scratch[i]] = prev;
        u->in[u->scratch[i]] = 1;
    }
    return 0;
}

static int make_paths(const search *s, nn_pipe_tree *t, const int *best, const int *dest, int ndest)
{
    const nn_planar *m = s->m;
    union_tree u = {malloc(sizeof(int) * (size_t)m->nverts), calloc((size_t)m->nverts, 1),
                    malloc(sizeof(int) * (size_t)m->nverts)};
    int rc = (!u.tparent || !u.in || !u.scratch) ? -1 : 0;
    for (int i = 0; i < ndest && !rc; i++) {
        int a = m->half[2 * dest[i]].origin, b = m->half[2 * dest[i] + 1].origin;
        int end = t->cost[b] < t->cost[a] ? b : a;
        if (isfinite(t->cost[end])) rc = trace(s, &u, best[end], &t->paths[i]);
    }
    free(u.tparent);
    free(u.in);
    free(u.scratch);
    return rc;
}

static int check_args(const nn_planar *m, int source, const int *dest, int ndest, double penalty, nn_error *err)
{
    if (!m) return nn_error_set(err, "pipe tree: no map");
    if (source < 0 || source >= m->nedges)
        return nn_error_set(err, "pipe tree: source edge %d is not in 0..%d", source, m->nedges - 1);
    if (ndest < 0 || (ndest > 0 && !dest)) return nn_error_set(err, "pipe tree: bad destination list");
    for (int i = 0; i < ndest; i++)
        if (dest[i] < 0 || dest[i] >= m->nedges)
            return nn_error_set(err, "pipe tree: destination edge %d is not in 0..%d", dest[i], m->nedges - 1);
    if (!(penalty >= 0) || !isfinite(penalty))
        return nn_error_set(err, "pipe tree: the bend penalty must be finite and non-negative");
    return 0;
}

nn_pipe_tree *nn_planar_pipe_tree(const nn_planar *m, int source_edge, const int *dest_edges, int ndest,
                                  double bend_penalty, nn_error *err)
{
    if (check_args(m, source_edge, dest_edges, ndest, bend_penalty, err)) return NULL;
    search s;
    nn_pipe_tree *t = calloc(1, sizeof *t);
    int *best = malloc(sizeof *best * (size_t)m->nverts);
    int rc = init_search(&s, m) || !t || !best;
    if (!rc) {
        t->npaths = ndest;
        t->paths = calloc(ndest > 0 ? (size_t)ndest : 1, sizeof *t->paths);
        t->parent = malloc(sizeof *t->parent * (size_t)m->nverts);
        t->cost = malloc(sizeof *t->cost * (size_t)m->nverts);
        rc = !t->paths || !t->parent || !t->cost || run(&s, source_edge, bend_penalty);
    }
    if (!rc) {
        vertex_best(&s, t, best);
        rc = make_paths(&s, t, best, dest_edges, ndest);
    }
    free_search(&s);
    free(best);
    if (rc) {
        nn_pipe_tree_free(t);
        nn_error_set(err, "pipe tree: out of memory");
        return NULL;
    }
    return t;
}

void nn_pipe_tree_free(nn_pipe_tree *t)
{
    if (!t) return;
    for (int i = 0; t->paths && i < t->npaths; i++) free(t->paths[i].verts);
    free(t->paths);
    free(t->parent);
    free(t->cost);
    free(t);
}
