#include "nn_pool.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct pool {
    const nn_pool_spec *s;
    pthread_mutex_t mu;
    pthread_cond_t can_take, can_deliver;
    int window;
    int next;       /* the next job to hand out */
    int delivered;  /* jobs delivered so far */
    int stop;       /* hand out nothing more */
    int *done;      /* per slot: the job whose result it holds, or -1 */
    int *status;    /* per slot: what work returned */
    char *results;  /* window slots of result_size bytes */
} pool;

int nn_pool_cores(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? (int)n : 1;
}

static void *slot_of(pool *p, int job)
{
    return p->results + (size_t)(job % p->window) * p->s->result_size;
}

/* A job may be taken once every job a full window before it is delivered,
 * so that no slot is overwritten before its result has been consumed. */
static int take_job(pool *p)
{
    pthread_mutex_lock(&p->mu);
    while (!p->stop && p->next < p->s->njobs && p->next >= p->delivered + p->window)
        pthread_cond_wait(&p->can_take, &p->mu);
    int job = p->stop || p->next >= p->s->njobs ? -1 : p->next++;
    pthread_mutex_unlock(&p->mu);
    return job;
}

static void *worker(void *arg)
{
    pool *p = arg;
    for (int job; (job = take_job(p)) >= 0;) {
        void *r = slot_of(p, job);
        memset(r, 0, p->s->result_size);
        int st = p->s->work(p->s->ctx, job, r);
        pthread_mutex_lock(&p->mu);
        p->status[job % p->window] = st;
        p->done[job % p->window] = job;
        if (st) p->stop = 1; /* every job before this one is already taken */
        pthread_cond_broadcast(&p->can_deliver);
        pthread_mutex_unlock(&p->mu);
    }
    return NULL;
}

static int deliver_one(pool *p, int job)
{
    int slot = job % p->window;
    pthread_mutex_lock(&p->mu);
    while (p->done[slot] != job) pthread_cond_wait(&p->can_deliver, &p->mu);
    int st = p->status[slot];
    pthread_mutex_unlock(&p->mu);
    if (!st) st = p->s->deliver(p->s->ctx, job, slot_of(p, job));
    else if (p->s->discard) p->s->discard(p->s->ctx, job, slot_of(p, job));
    pthread_mutex_lock(&p->mu);
    p->done[slot] = -1;
    p->delivered = job + 1;
    if (st) p->stop = 1;
    pthread_cond_broadcast(&p->can_take);
    pthread_mutex_unlock(&p->mu);
    return st;
}

/* Results computed after the failure in job order are never delivered. */
static void discard_rest(pool *p)
{
    for (int slot = 0; slot < p->window; slot++) {
        int job = p->done[slot];
        if (job < 0) continue;
        if (p->s->discard) p->s->discard(p->s->ctx, job, slot_of(p, job));
        p->done[slot] = -1;
    }
}

static int run_inline(const nn_pool_spec *s)
{
    void *r = malloc(s->result_size ? s->result_size : 1);
    if (!r) return -1;
    int st = 0;
    for (int job = 0; job < s->njobs && !st; job++) {
        memset(r, 0, s->result_size);
        st = s->work(s->ctx, job, r);
        if (!st) st = s->deliver(s->ctx, job, r);
        else if (s->discard) s->discard(s->ctx, job, r);
    }
    free(r);
    return st;
}

static int pool_init(pool *p, const nn_pool_spec *s)
{
    memset(p, 0, sizeof *p);
    p->s = s;
    p->window = s->window > 0 ? s->window : 2 * s->threads;
    p->done = malloc(sizeof *p->done * (size_t)p->window);
    p->status = calloc((size_t)p->window, sizeof *p->status);
    p->results = malloc((size_t)p->window * (s->result_size ? s->result_size : 1));
    if (!p->done || !p->status || !p->results) return -1;
    for (int i = 0; i < p->window; i++) p->done[i] = -1;
    pthread_mutex_init(&p->mu, NULL);
    pthread_cond_init(&p->can_take, NULL);
    pthread_cond_init(&p->can_deliver, NULL);
    return 0;
}

static void pool_free(pool *p)
{
    pthread_mutex_destroy(&p->mu);
    pthread_cond_destroy(&p->can_take);
    pthread_cond_destroy(&p->can_deliver);
    free(p->done);
    free(p->status);
    free(p->results);
}

static void stop_all(pool *p)
{
    pthread_mutex_lock(&p->mu);
    p->stop = 1;
    pthread_cond_broadcast(&p->can_take);
    pthread_mutex_unlock(&p->mu);
}

int nn_pool_run(const nn_pool_spec *s)
{
    int threads = s->threads < s->njobs ? s->threads : s->njobs;
    if (threads <= 1) return run_inline(s);
    pool p;
    if (pool_init(&p, s) != 0) {
        free(p.done), free(p.status), free(p.results);
        return -1;
    }
    pthread_t *tid = malloc(sizeof *tid * (size_t)threads);
    int started = 0, st = tid ? 0 : -1;
    for (; tid && started < threads; started++)
        if (pthread_create(&tid[started], NULL, worker, &p) != 0) break;
    if (started == 0) st = -1;
    for (int job = 0; !st && job < s->njobs; job++) st = deliver_one(&p, job);
    stop_all(&p);
    for (int i = 0; i < started; i++) pthread_join(tid[i], NULL);
    discard_rest(&p);
    free(tid);
    pool_free(&p);
    return st;
}
