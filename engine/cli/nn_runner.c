#include "nn_runner.h"

#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_obj.h"
#include "nn_pool.h"
#include "nn_progress.h"

enum { EXIT_INTERNAL = 1 };

/* What each job adds to an OBJ, published as soon as it is made, and the
 * offsets of every job whose predecessors have all published. */
typedef struct offsets {
    pthread_mutex_t mu;
    pthread_cond_t known;
    uint64_t *add_v, *add_t, *base_v, *base_t;
    char *published;
    int upto; /* the offsets of jobs [0, upto) are known */
    int njobs;
    uint64_t sum_v, sum_t;
} offsets;

typedef struct run_state {
    const nn_run_config *cfg;
    const nn_frame *f;
    nn_out_writer *w;
    nn_obj_writer *obj; /* w's OBJ writer, when the chunks are formatted ahead */
    nn_layout **layouts;
    nn_stats *st;
    const nn_runner_opts *o;
    int *primary;
    int njobs;
    size_t panels;
    nn_progress progress;
    offsets off;
} run_state;

typedef struct job_out {
    nn_job_result r;
    nn_obj_chunk *chunk[2];
    int rc;
    nn_error err;
    char *trace;
} job_out;

/* ---- offsets ------------------------------------------------------------- */

static int offsets_init(offsets *o, int njobs)
{
    memset(o, 0, sizeof *o);
    o->njobs = njobs;
    size_t n = (size_t)(njobs ? njobs : 1);
    o->add_v = calloc(n, sizeof *o->add_v), o->add_t = calloc(n, sizeof *o->add_t);
    o->base_v = calloc(n, sizeof *o->base_v), o->base_t = calloc(n, sizeof *o->base_t);
    o->published = calloc(n, 1);
    if (!o->add_v || !o->add_t || !o->base_v || !o->base_t || !o->published) return -1;
    pthread_mutex_init(&o->mu, NULL);
    pthread_cond_init(&o->known, NULL);
    return 0;
}

static void offsets_free(offsets *o, int inited)
{
    if (inited) pthread_mutex_destroy(&o->mu), pthread_cond_destroy(&o->known);
    free(o->add_v), free(o->add_t), free(o->base_v), free(o->base_t), free(o->published);
}

static void publish(offsets *o, int job, uint64_t v, uint64_t t)
{
    pthread_mutex_lock(&o->mu);
    o->add_v[job] = v, o->add_t[job] = t, o->published[job] = 1;
    for (; o->upto < o->njobs && o->published[o->upto]; o->upto++) {
        o->base_v[o->upto] = o->sum_v, o->base_t[o->upto] = o->sum_t;
        o->sum_v += o->add_v[o->upto], o->sum_t += o->add_t[o->upto];
    }
    pthread_cond_broadcast(&o->known);
    pthread_mutex_unlock(&o->mu);
}

/* Jobs are taken in order and publish before they wait, so every job before
 * this one is running or done and the wait ends. */
static void wait_base(offsets *o, int job, uint64_t *v, uint64_t *t)
{
    pthread_mutex_lock(&o->mu);
    while (o->upto <= job) pthread_cond_wait(&o->known, &o->mu);
    *v = o->base_v[job], *t = o->base_t[job];
    pthread_mutex_unlock(&o->mu);
}

/* ---- work, on any thread ------------------------------------------------- */

/* The v and vt lines first (no offsets needed), then the faces once every
 * earlier job has said how many vertices it adds. */
static void format_chunks(run_state *s, int job, job_out *o)
{
    uint64_t add_v = 0, add_t = 0, cv[2] = {0}, ct[2] = {0};
    for (int k = 0; o->rc == 0 && k < 2; k++) {
        if (!o->r.mesh[k]) continue;
        if (!(o->chunk[k] = nn_obj_chunk_new(o->r.mesh[k], s->o->precision, &o->err))) o->rc = EXIT_INTERNAL;
        else nn_obj_chunk_counts(o->chunk[k], &cv[k], &ct[k]);
    }
    if (o->rc == 0) add_v = cv[0] + cv[1], add_t = ct[0] + ct[1];
    publish(&s->off, job, add_v, add_t); /* a failed job adds nothing, and the run stops at it */
    if (o->rc) return;
    uint64_t v, t;
    wait_base(&s->off, job, &v, &t);
    for (int k = 0; o->rc == 0 && k < 2; k++) {
        if (o->chunk[k] && nn_obj_chunk_faces(o->chunk[k], v, t, &o->err) != 0) o->rc = EXIT_INTERNAL;
        v += cv[k], t += ct[k];
    }
}

static int work_job(void *ctx, int job, void *out)
{
    run_state *s = ctx;
    job_out *o = out;
    o->rc = nn_job_run(s->cfg, s->f, s->primary[job], &o->r, &o->err, &o->trace);
    if (s->obj) format_chunks(s, job, o);
    return 0;
}

/* ---- delivery, in frame order -------------------------------------------- */

static int write_mesh(run_state *s, job_out *o, int k, nn_error *err)
{
    if (s->obj && o->chunk[k]) return nn_obj_write_chunk(s->obj, o->chunk[k], err);
    return nn_out_write_mesh(s->w, o->r.mesh[k], err);
}

static int write_result(run_state *s, int node, job_out *o, nn_error *err)
{
    const nn_job_result *r = &o->r;
    int nodes[2] = {node, s->f->nodes[node].partner};
    for (int k = 0; k < 2; k++) {
        if (!r->mesh[k]) continue;
        double t0 = nn_progress_now();
        if (write_mesh(s, o, k, err) != 0) return -1;
        s->st->write_seconds += nn_progress_now() - t0;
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
    for (int k = 0; k < 2; k++) nn_obj_chunk_free(o->chunk[k]);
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

int nn_run_jobs(const nn_run_config *cfg, const nn_frame *f, nn_out_writer *w, nn_layout **layouts, nn_stats *st,
                const nn_runner_opts *o)
{
    run_state s;
    memset(&s, 0, sizeof s);
    s.cfg = cfg, s.f = f, s.w = w, s.obj = nn_out_obj(w), s.layouts = layouts, s.st = st, s.o = o;
    s.primary = malloc(sizeof(int) * (size_t)(f->nnodes + 1));
    for (int i = 0; s.primary && i < f->nnodes; i++)
        if (f->nodes[i].primary) s.primary[s.njobs++] = i;
    int inited = s.primary && offsets_init(&s.off, s.njobs) == 0;
    if (!inited) {
        offsets_free(&s.off, 0), free(s.primary);
        return fprintf(stderr, "nurnie: out of memory\n"), EXIT_INTERNAL;
    }
    nn_progress_start(&s.progress, "nurnie", o->quiet);
    nn_pool_spec spec = {s.njobs, o->threads, 0, sizeof(job_out), work_job, deliver_job, discard_job, &s};
    int rc = nn_pool_run(&spec);
    nn_progress_end(&s.progress);
    offsets_free(&s.off, 1);
    free(s.primary);
    if (rc < 0) return fprintf(stderr, "nurnie: cannot start %d threads\n", o->threads), EXIT_INTERNAL;
    return rc;
}
