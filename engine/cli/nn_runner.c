#include "nn_runner.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_pool.h"
#include "nn_progress.h"
#include "nn_relay.h"

enum { EXIT_INTERNAL = 1 };

/* The OBJ text held for jobs whose turn to be written has not come. Measured
 * on 2 threads at 10^5 sub-panels (mirror pairs of about 70 MB of text each):
 * 16, 32, 64 and 96 MiB ran in 4.32, 4.23, 4.30 and 5.01 s with peaks of 98,
 * 115, 144 and 160 MB; past a point, holding more only costs memory. */
#define RELAY_BUDGET ((size_t)32 << 20)

typedef struct run_state {
    const nn_run_config *cfg;
    const nn_frame *f;
    nn_out_writer *w;
    const nn_format_chunks *chunks; /* set when the jobs format their own chunks */
    void *cw;                       /* ... of this writer */
    nn_relay *relay;                /* ... and hand them to the file through this */
    nn_layout **layouts;
    nn_stats *st;
    const nn_runner_opts *o;
    int *primary;
    int njobs;
    size_t panels;
    nn_progress progress;
} run_state;

typedef struct job_out {
    nn_job_result r;
    int rc;
    nn_error err;
    char *trace;
    uint64_t counts[2][NN_RELAY_COUNTS]; /* per mesh, when formatted by the job */
    double write_seconds;
} job_out;

/* ---- work, on any thread ------------------------------------------------- */

/* The job's meshes in the output's format, on its own thread, through the relay. */
static int format_meshes(run_state *s, job_out *o, nn_relay_pen *pen)
{
    void *c[2] = {NULL, NULL};
    uint64_t add[NN_RELAY_COUNTS] = {0}, before[NN_RELAY_COUNTS];
    int rc = 0;
    for (int k = 0; k < 2; k++) {
        if (!o->r.mesh[k]) continue;
        if (!(c[k] = s->chunks->chunk_new(s->cw, o->r.mesh[k], o->counts[k]))) rc = -1;
        for (int i = 0; i < NN_RELAY_COUNTS; i++) add[i] += o->counts[k][i];
    }
    nn_relay_count(pen, add, before);
    for (int k = 0; k < 2; k++) {
        if (!c[k]) continue;
        if (rc == 0) rc = s->chunks->chunk_format(c[k], before, pen);
        for (int i = 0; i < NN_RELAY_COUNTS; i++) before[i] += o->counts[k][i];
        s->chunks->chunk_free(c[k]);
    }
    return rc;
}

/* A pen refused room: either a piece could not be had, or (when the pen was
 * writing into the file, which is then safe to read) the file failed. */
static void formatting_failed(run_state *s, job_out *o, const nn_relay_pen *pen)
{
    o->rc = EXIT_INTERNAL;
    if (!pen->direct || nn_file_check(s->chunks->file(s->cw), &o->err) == 0) nn_error_set(&o->err, "out of memory");
}

static int work_job(void *ctx, int job, void *out)
{
    run_state *s = ctx;
    job_out *o = out;
    o->rc = nn_job_run(s->cfg, s->f, s->primary[job], &o->r, &o->err, &o->trace);
    if (!s->relay) return 0;
    nn_relay_pen pen;
    nn_relay_begin(s->relay, job, &pen);
    double t0 = nn_progress_now();
    if (o->rc == 0 && format_meshes(s, o, &pen) != 0) formatting_failed(s, o, &pen);
    nn_relay_end(&pen);
    o->write_seconds = nn_progress_now() - t0;
    return 0;
}

/* ---- delivery, in frame order -------------------------------------------- */

/* A job's mesh into the writer; the text is already in the file when the
 * job formatted it. */
static int write_mesh(run_state *s, job_out *o, int k, nn_error *err)
{
    if (s->relay) return nn_out_account(s->w, o->r.mesh[k], o->counts[k], err);
    double t0 = nn_progress_now();
    int rc = nn_out_write_mesh(s->w, o->r.mesh[k], err);
    s->st->write_seconds += nn_progress_now() - t0;
    return rc;
}

static int write_result(run_state *s, int node, job_out *o, nn_error *err)
{
    const nn_job_result *r = &o->r;
    int nodes[2] = {node, s->f->nodes[node].partner};
    s->st->write_seconds += o->write_seconds; /* formatted by the job itself, when it did */
    for (int k = 0; k < 2; k++) {
        if (!r->mesh[k]) continue;
        if (write_mesh(s, o, k, err) != 0) return -1;
        if (nn_stats_add(s->st, nodes[k], r->mesh[k], r->layout[k]) != 0) return nn_error_set(err, "out of memory");
    }
    for (int i = 0; i < r->nrules; i++)
        if (nn_stats_add_rule(s->st, r->rules[i].name, r->rules[i].n) != 0) return nn_error_set(err, "out of memory");
    for (int i = 0; i < r->nphases; i++)
        if (nn_stats_add_phase(s->st, r->phases[i].name, r->phases[i].seconds) != 0)
            return nn_error_set(err, "out of memory");
    s->st->pipes += r->pipes;
    s->st->pipe_length += r->pipe_length;
    return 0;
}

/* Keeps a job's layouts, in each node's own coordinates, when they are wanted. */
static int keep_layouts(run_state *s, int node, nn_job_result *r, nn_error *err)
{
    if (!s->layouts) return 0;
    s->layouts[node] = r->layout[0];
    r->layout[0] = NULL;
    int partner = s->f->nodes[node].partner;
    if (partner >= 0 && r->layout[1]) {
        s->layouts[partner] = nn_layout_mirror(r->layout[1], s->f, partner);
        if (!s->layouts[partner]) return nn_error_set(err, "out of memory");
    }
    return 0;
}

static void free_out(job_out *o)
{
    nn_job_result_free(&o->r);
    free(o->trace);
}

static void show_progress(run_state *s, int job)
{
    char detail[64];
    snprintf(detail, sizeof detail, "%d/%d jobs, %zu sub-panels", job + 1, s->njobs, s->panels);
    nn_progress_update(&s->progress, (double)(job + 1) / s->njobs, detail);
}

/* A failure is kept with the job and reported when its turn to be written
 * comes, so that the error shown is the one a single thread would meet. */
static int deliver_job(void *ctx, int job, void *out)
{
    run_state *s = ctx;
    job_out *o = out;
    int node = s->primary[job], rc = o->rc;
    for (int k = 0; k < 2; k++) s->panels += o->r.layout[k] ? o->r.layout[k]->npanels : 0;
    if (rc == 0 && (write_result(s, node, o, &o->err) != 0 || keep_layouts(s, node, &o->r, &o->err) != 0))
        rc = EXIT_INTERNAL;
    if (rc != 0) nn_progress_end(&s->progress), s->o->report(&o->err, o->trace);
    free_out(o);
    if (rc == 0) show_progress(s, job);
    return rc;
}

static void discard_job(void *ctx, int job, void *out)
{
    (void)ctx, (void)job;
    free_out(out);
}

/* The frame's "surface" (format version 2): its triangles as they are, one
 * object in the hull material, after every node's, so that no job's output
 * moves and the bytes are the same whatever the thread count. */
static int write_surface(const nn_frame *f, nn_out_writer *w, nn_stats *st, nn_error *err)
{
    if (!f->surface_ntris) return 0;
    nn_mesh *m = nn_mesh_new("surface");
    int mat = m ? nn_mesh_material(m, "hull") : -1, rc = mat < 0 ? -1 : 0;
    for (size_t i = 0; !rc && i < f->surface_nverts; i++) {
        const double *p = f->surface_xyz + 3 * i;
        rc = nn_mesh_vertex(m, p[0], p[1], p[2]) < 0;
    }
    for (size_t k = 0; !rc && k < f->surface_ntris; k++) {
        const unsigned *t = f->surface_tri + 3 * k;
        long idx[3] = {(long)t[0], (long)t[1], (long)t[2]};
        rc = nn_mesh_face(m, mat, 3, idx);
    }
    if (!rc) nn_mesh_count_shape(m, mat);
    rc = rc ? nn_error_set(err, "out of memory") : nn_out_write_mesh(w, m, err);
    if (!rc) nn_stats_add_surface(st, m->nverts, m->nfaces); /* the totals only: the surface is no node's */
    nn_mesh_free(m);
    return rc;
}

int nn_run_jobs(const nn_run_config *cfg, const nn_frame *f, nn_out_writer *w, nn_layout **layouts, nn_stats *st,
                const nn_runner_opts *o)
{
    run_state s;
    memset(&s, 0, sizeof s);
    s.cfg = cfg, s.f = f, s.w = w, s.layouts = layouts, s.st = st, s.o = o;
    s.primary = malloc(sizeof(int) * (size_t)(f->nnodes + 1));
    if (!s.primary) return fprintf(stderr, "nurnie: out of memory\n"), EXIT_INTERNAL;
    for (int i = 0; i < f->nnodes; i++)
        if (f->nodes[i].primary) s.primary[s.njobs++] = i;
    if (o->threads > 1 && s.njobs > 1 && (s.chunks = nn_out_chunks(w, &s.cw))) {
        if (!(s.relay = nn_relay_new(s.chunks->file(s.cw), s.njobs, RELAY_BUDGET)))
            return free(s.primary), fprintf(stderr, "nurnie: out of memory\n"), EXIT_INTERNAL;
    }
    nn_progress_start(&s.progress, "nurnie", o->quiet);
    nn_pool_spec spec = {.njobs = s.njobs, .threads = o->threads, .result_size = sizeof(job_out), .work = work_job,
                         .deliver = deliver_job, .discard = discard_job, .ctx = &s};
    int rc = nn_pool_run(&spec);
    nn_progress_end(&s.progress);
    nn_relay_free(s.relay);
    free(s.primary);
    if (rc < 0) return fprintf(stderr, "nurnie: cannot start %d threads\n", o->threads), EXIT_INTERNAL;
    if (rc == 0) {
        nn_error err = {{0}};
        if (write_surface(f, w, st, &err) != 0) o->report(&err, NULL), rc = EXIT_INTERNAL;
    }
    return rc;
}
