#include "nn_stats.h"

#include <stdlib.h>
#include <string.h>

#include "nn_file.h"

int nn_stats_init(nn_stats *s, int nnodes)
{
    memset(s, 0, sizeof *s);
    s->nodes = calloc((size_t)nnodes + 1, sizeof *s->nodes);
    s->nnodes = nnodes;
    return s->nodes ? 0 : -1;
}

void nn_stats_free(nn_stats *s)
{
    for (int i = 0; i < s->nkinds; i++) free(s->kinds[i].name);
    free(s->kinds);
    for (int i = 0; i < s->nrules; i++) free(s->rules[i].name);
    free(s->rules);
    free(s->nodes);
    for (int i = 0; i < s->nphases; i++) free(s->phases[i].name);
    free(s->phases);
    free(s->sockets);
    for (int i = 0; i < s->nsocket_kinds; i++) free(s->socket_kinds[i].name);
    free(s->socket_kinds);
    memset(s, 0, sizeof *s);
}

/* Counts stay sorted by name, so the JSON is the same whatever the job order. */
static int add_count(nn_stats_kind **list, int *n, const char *name, size_t count)
{
    int i = 0;
    while (i < *n && strcmp((*list)[i].name, name) < 0) i++;
    if (i < *n && strcmp((*list)[i].name, name) == 0) {
        (*list)[i].count += count;
        return 0;
    }
    nn_stats_kind *k = realloc(*list, sizeof *k * (size_t)(*n + 1));
    if (!k) return -1;
    *list = k;
    char *copy = strdup(name);
    if (!copy) return -1;
    memmove(k + i + 1, k + i, sizeof *k * (size_t)(*n - i));
    k[i].name = copy;
    k[i].count = count;
    (*n)++;
    return 0;
}

int nn_stats_add_rule(nn_stats *s, const char *name, size_t count)
{
    return add_count(&s->rules, &s->nrules, name, count);
}

int nn_stats_add_phase(nn_stats *s, const char *name, double seconds)
{
    for (int i = 0; i < s->nphases; i++)
        if (!strcmp(s->phases[i].name, name)) return s->phases[i].seconds += seconds, 0;
    nn_stats_phase *grown = realloc(s->phases, sizeof *grown * (size_t)(s->nphases + 1));
    if (!grown) return -1;
    s->phases = grown;
    if (!(grown[s->nphases].name = strdup(name))) return -1;
    grown[s->nphases++].seconds = seconds;
    return 0;
}

static size_t triangles_of(const nn_mesh *m)
{
    size_t t = 0;
    for (size_t i = 0; i < m->nfaces; i++) t += m->faces[i].count - 2u;
    return t;
}

void nn_stats_set_levels(nn_stats *s, int levels) { s->levels = s->levels_kept = levels; }

void nn_stats_add_surface(nn_stats *s, size_t vertices, size_t triangles)
{
    s->vertices += vertices;
    s->faces += triangles;
    s->triangles += triangles;
    s->objects++;
    for (int k = 0; k <= s->levels; k++) s->level_triangles[k] += triangles;
}

/* A chunk's levels; level 0 stands for the chunk in the other counts (the
 * coarsest level's merged plates are no part of it). */
static int add_levels(nn_stats *s, nn_stats_node *n, const nn_mesh *m, size_t *faces, size_t *tri, size_t *verts)
{
    for (int k = s->levels; k >= 0; k--) {
        uint64_t f, t, v;
        if (nn_lod_count(m, k, &f, &t, &v) != 0) return -1;
        n->level_triangles[k] += (size_t)t;
        s->level_triangles[k] += (size_t)t;
        *faces = (size_t)f, *tri = (size_t)t, *verts = (size_t)v;
    }
    return 0;
}

/* The mesh's sockets, numbered among those of their kind in file order. */
static int add_sockets(nn_stats *s, int node, const nn_mesh *m)
{
    for (size_t i = 0; i < m->nsockets; i++) {
        int k = 0;
        while (k < s->nsocket_kinds && strcmp(s->socket_kinds[k].name, m->sockets[i].kind)) k++;
        if (k == s->nsocket_kinds) {
            nn_stats_kind *q = realloc(s->socket_kinds, (size_t)(k + 1) * sizeof *q);
            if (!q) return -1;
            s->socket_kinds = q;
            if (!(q[k].name = strdup(m->sockets[i].kind))) return -1;
            q[k].count = 0;
            s->nsocket_kinds++;
        }
        if (s->nsockets == s->cap_sockets) {
            size_t c = s->cap_sockets ? 2 * s->cap_sockets : 16;
            nn_stats_socket *q = realloc(s->sockets, c * sizeof *q);
            if (!q) return -1;
            s->sockets = q, s->cap_sockets = c;
        }
        s->sockets[s->nsockets++] = (nn_stats_socket){.s = m->sockets[i], .node = node, .no = s->socket_kinds[k].count++};
    }
    return 0;
}

int nn_stats_add(nn_stats *s, int node, const nn_mesh *m, const nn_layout *l)
{
    nn_stats_node *n = &s->nodes[node];
    if (l) {
        n->panels += l->npanels;
        s->panels += l->npanels;
    }
    if (!m) return 0;
    size_t tri = triangles_of(m), faces = m->nfaces, verts = m->nverts;
    if (s->levels && add_levels(s, n, m, &faces, &tri, &verts) != 0) return -1;
    if (add_sockets(s, node, m)) return -1;
    n->triangles += tri;
    n->vertices += verts;
    s->triangles += tri;
    s->vertices += verts;
    s->faces += faces;
    s->objects += faces > 0;
    for (int i = 0; i < m->nmaterials; i++)
        if (m->shapes[i] && add_count(&s->kinds, &s->nkinds, m->materials[i], m->shapes[i]) != 0) return -1;
    return 0;
}

void nn_stats_print(const nn_stats *s, FILE *out)
{
    fprintf(out, "nurnie: %zu vertices, %zu triangles (%zu faces), %zu sub-panels\n", s->vertices, s->triangles,
            s->faces, s->panels);
    fprintf(out, "nurnie: shapes:");
    for (int i = 0; i < s->nkinds; i++) fprintf(out, " %s %zu%s", s->kinds[i].name, s->kinds[i].count,
                                                i + 1 < s->nkinds ? "," : "\n");
    if (!s->nkinds) fprintf(out, " none\n");
    size_t applied = 0;
    for (int i = 0; i < s->nrules; i++) applied += s->rules[i].count;
    fprintf(out, "nurnie: rules: %zu applications of %d rules\n", applied, s->nrules);
    fprintf(out, "nurnie: pipes: %zu runs, %.1f long\n", s->pipes, s->pipe_length);
    if (s->levels) {
        fprintf(out, "nurnie: triangles by level:");
        for (int k = 0; k <= s->levels_kept; k++)
            fprintf(out, " LOD%d %zu%s", k, s->level_triangles[k], k < s->levels_kept ? "," : "\n");
    }
    if (!s->nphases) return;
    fprintf(out, "nurnie: seconds by phase (summed over jobs):");
    for (int i = 0; i < s->nphases; i++) fprintf(out, " %s %.3f,", s->phases[i].name, s->phases[i].seconds);
    fprintf(out, " write %.3f\n", s->write_seconds);
    if (s->levels && s->level_write_seconds[0] > 0) {
        fprintf(out, "nurnie: write seconds by level:");
        for (int k = 0; k <= s->levels_kept; k++)
            fprintf(out, " LOD%d %.3f%s", k, s->level_write_seconds[k], k < s->levels_kept ? "," : "\n");
    }
}


static void put_count(nn_file *f, const char *key, size_t n, const char *after)
{
    char buf[128];
    snprintf(buf, sizeof buf, "\"%s\": %zu%s", key, n, after);
    nn_file_puts(f, buf);
}

static void put_counts(nn_file *f, const nn_stats_kind *list, int n)
{
    for (int i = 0; i < n; i++) put_count(f, list[i].name, list[i].count, i + 1 < n ? ", " : "");
}

int nn_stats_write_json(const nn_stats *s, const nn_frame *f, const char *path, nn_error *err)
{
    nn_file *out = nn_file_open(path, err);
    if (!out) return -1;
    nn_file_puts(out, "{");
    put_count(out, "vertices", s->vertices, ", ");
    put_count(out, "triangles", s->triangles, ", ");
    put_count(out, "panels", s->panels, ",\n ");
    if (s->levels) {
        nn_file_puts(out, "\"level_triangles\": [");
        for (int k = 0; k <= s->levels_kept; k++) {
            char buf[32];
            snprintf(buf, sizeof buf, "%s%zu", k ? ", " : "", s->level_triangles[k]);
            nn_file_puts(out, buf);
        }
        nn_file_puts(out, "],\n ");
    }
    nn_file_puts(out, "\"kinds\": {");
    put_counts(out, s->kinds, s->nkinds);
    nn_file_puts(out, "},\n \"rules\": {");
    put_counts(out, s->rules, s->nrules);
    nn_file_puts(out, "},\n ");
    put_count(out, "pipes", s->pipes, ", \"pipe_length\": ");
    nn_file_fixed(out, s->pipe_length, 3);
    nn_file_puts(out, ",\n \"nodes\": [");
    for (int i = 0; i < s->nnodes; i++) {
        nn_file_puts(out, i ? ",\n  {\"name\": \"" : "\n  {\"name\": \"");
        nn_file_puts(out, f->nodes[i].name); /* names are [A-Za-z0-9_.+-]: nothing to escape */
        nn_file_puts(out, "\", ");
        put_count(out, "panels", s->nodes[i].panels, ", ");
        put_count(out, "triangles", s->nodes[i].triangles, s->levels ? ", \"level_triangles\": [" : "}");
        for (int k = 0; s->levels && k <= s->levels_kept; k++) {
            char buf[32];
            snprintf(buf, sizeof buf, "%s%zu%s", k ? ", " : "", s->nodes[i].level_triangles[k],
                     k == s->levels_kept ? "]}" : "");
            nn_file_puts(out, buf);
        }
    }
    /* Positions as the glb writes them: every digit of the float. */
    nn_file_puts(out, "\n],\n \"sockets\": [");
    for (size_t i = 0; i < s->nsockets; i++) {
        const nn_stats_socket *k = &s->sockets[i];
        char buf[256];
        snprintf(buf, sizeof buf, "%s\n  {\"name\": \"socket_%s_%zu\", \"kind\": \"%s\", \"node\": \"", i ? "," : "",
                 k->s.kind, k->no, k->s.kind);
        nn_file_puts(out, buf);
        nn_file_puts(out, f->nodes[k->node].name);
        snprintf(buf, sizeof buf, "\", \"position\": [%.17g, %.17g, %.17g], \"direction\": [%.17g, %.17g, %.17g], \"size\": %.9g}",
                 (double)k->s.pos[0], (double)k->s.pos[1], (double)k->s.pos[2], (double)k->s.dir[0],
                 (double)k->s.dir[1], (double)k->s.dir[2], (double)k->s.size);
        nn_file_puts(out, buf);
    }
    nn_file_puts(out, s->nsockets ? "\n]}\n" : "]}\n");
    return nn_file_commit(out, err);
}
