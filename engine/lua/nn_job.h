/* nn_job: one job — a node, or a mirror pair — run through a style in its own
 * sandboxed Lua state, giving one mesh chunk per node. */
#ifndef NN_JOB_H
#define NN_JOB_H

#include <stddef.h>
#include <stdint.h>

#include "nn_chunks.h"
#include "nn_error.h"
#include "nn_frame.h"
#include "nn_layout.h"
#include "nn_mesh.h"
#include "nn_part.h"

/* What a run's finished jobs have made so far, for the limits per run: the
 * one thing a run's jobs change, on any thread, so the config points to it. */
typedef struct nn_run_tally {
    _Atomic long long panels, triangles;
} nn_run_tally;

typedef struct nn_run_config {
    const char *style_path;
    const char *scripts_dir;        /* the engine's scripts/ */
    const char *const *pack_dirs;   /* rule pack folders, searched after the style's own */
    int npacks;
    uint64_t seed;
    const char *const *sets;        /* "key=value" overrides from --set */
    int nsets;
    uint64_t max_steps;             /* 0: the default */
    size_t max_memory;              /* bytes; 0: the default */
    long max_faces;                 /* per node; 0: the default */
    const nn_kitbash *kitbash;      /* the run's parts (read-only, shared); NULL: none */
    nn_chunks *chunks;              /* the run's Lua files, compiled once (shared); NULL: each job compiles */
    int time_phases;                /* 1: measure each phase's seconds (nn_job_result.phases) */
    double max_seconds;             /* wall clock a job's Lua state may run; 0: the default */
    long max_cells;                 /* cells of one node's grid; 0: the default */
    long long max_panels;           /* sub-panels of the whole run; 0: the default */
    long long max_triangles;        /* triangles of the whole run; 0: the default */
    nn_run_tally *tally;            /* the run's totals, zero at its start; NULL: each job alone */
    int lod_levels;                 /* coarser levels of detail the scripts cut (--lod); 0: none */
} nn_run_config;

#define NN_DEFAULT_MAX_FACES 20000000L
#define NN_DEFAULT_MAX_CELLS 1000000L
#define NN_DEFAULT_MAX_PANELS 10000000LL
#define NN_DEFAULT_MAX_TRIANGLES 500000000LL

typedef struct nn_count {
    char *name;
    size_t n;
} nn_count;

typedef struct nn_timing {
    char *name;                     /* a phase: "grid", "cuboids", ... or "phase N" */
    double seconds;
} nn_timing;

typedef struct nn_job_result {
    nn_mesh *mesh[2];               /* the node's, and its partner's or NULL */
    nn_layout *layout[2];           /* the same; the partner's in the node's coordinates */
    nn_count *rules;                /* applications per rule ("pack.rule"), sorted by name */
    int nrules;
    size_t pipes;                   /* pipe runs routed, and their total length */
    double pipe_length;
    nn_timing *phases;              /* with cfg->time_phases: in run order */
    int nphases;
} nn_job_result;

/* Runs the style on primary node `idx` of f. Returns 0; 2 when the style or
 * the frame is at fault (err holds one line, *trace a malloc'd traceback or
 * NULL); 1 on an internal failure. */
int nn_job_run(const nn_run_config *cfg, const nn_frame *f, int idx, nn_job_result *out,
               nn_error *err, char **trace);

void nn_job_result_free(nn_job_result *r);

/* Runs a Lua test file in the sandbox (scripts/ and the file's folder on the
 * require path). 0 when it ran to the end, 2 otherwise. */
int nn_run_lua_test(const nn_run_config *cfg, const char *path, nn_error *err, char **trace);

#endif
