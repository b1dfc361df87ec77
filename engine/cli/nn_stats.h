/* nn_stats: what a run made — vertices, triangles, sub-panels, shapes by kind,
 * and per node — for --stats (a summary on stderr) and --stats-json FILE. */
#ifndef NN_STATS_H
#define NN_STATS_H

#include <stddef.h>
#include <stdio.h>

#include "nn_error.h"
#include "nn_frame.h"
#include "nn_layout.h"
#include "nn_lod.h"
#include "nn_mesh.h"

typedef struct nn_stats_kind {
    char *name;
    size_t count;
} nn_stats_kind;

typedef struct nn_stats_node {
    size_t panels, triangles, vertices;
    size_t level_triangles[NN_LOD_MAX + 1]; /* with levels: per level of detail */
} nn_stats_node;

typedef struct nn_stats_phase {
    char *name;
    double seconds;
} nn_stats_phase;

/* A socket of a chunk (nn_socket), the node it came from, and its number
 * among those of its kind (as the glb names it: socket_KIND_N). */
typedef struct nn_stats_socket {
    nn_socket s;
    int node;
    size_t no;
} nn_stats_socket;

typedef struct nn_stats {
    size_t vertices, triangles, faces, panels, objects;
    nn_stats_kind *kinds;   /* shapes by kind (material) */
    int nkinds;
    nn_stats_kind *rules;   /* rule applications by "pack.rule" */
    int nrules;
    size_t pipes;           /* pipe runs, and their total length */
    double pipe_length;
    nn_stats_node *nodes; /* one per frame node */
    int nnodes;
    nn_stats_phase *phases; /* seconds per phase, summed over jobs, in first-run order; */
    int nphases;            /* printed by --stats only: times never go into the JSON */
    double write_seconds;
    /* --lod: the coarser levels counted (vertices, triangles and faces above
     * are then level 0's), the triangles per level, and the levels written
     * (set once the run knows them; the JSON and the summary show those). */
    int levels, levels_kept;
    size_t level_triangles[NN_LOD_MAX + 1];
    double level_write_seconds[NN_LOD_MAX + 1]; /* levels apart: writing each (--stats only) */
    nn_stats_socket *sockets; /* in file order */
    size_t nsockets, cap_sockets;
    nn_stats_kind *socket_kinds; /* sockets by kind, in first-seen order */
    int nsocket_kinds;
} nn_stats;

int nn_stats_init(nn_stats *s, int nnodes);

/* Counts levels 0 .. levels of detail from now on (levels_kept too). */
void nn_stats_set_levels(nn_stats *s, int levels);

/* The triangles of the frame's surface, which every level has. */
void nn_stats_add_surface(nn_stats *s, size_t vertices, size_t triangles);
void nn_stats_free(nn_stats *s);

/* Adds a node's mesh and layout (either may be NULL). 0, or -1 out of memory. */
int nn_stats_add(nn_stats *s, int node, const nn_mesh *m, const nn_layout *l);

/* Adds a count to a rule's applications. 0, or -1 out of memory. */
int nn_stats_add_rule(nn_stats *s, const char *name, size_t count);

/* Adds seconds spent in a phase. 0, or -1 out of memory. */
int nn_stats_add_phase(nn_stats *s, const char *name, double seconds);

void nn_stats_print(const nn_stats *s, FILE *out);
int nn_stats_write_json(const nn_stats *s, const nn_frame *f, const char *path, nn_error *err);

#endif
