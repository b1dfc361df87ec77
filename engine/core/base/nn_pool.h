/* nn_pool: an ordered parallel map over jobs 0..n-1.
 *
 * Owns: the worker threads, the bounded window of jobs in flight, and the
 * hand-over of results in job order. `work` runs on any thread, each job once;
 * `deliver` runs on the calling thread, strictly in job order, so that what it
 * writes is the same whatever the thread count. At most `window` results wait
 * at once, which bounds memory by the jobs in flight rather than by the run.
 *
 * A job that fails (work returns non-zero) stops the run at that job: jobs
 * after it are not delivered, and the status returned is the one of the
 * lowest failing job — the same failure a single thread would have met. */
#ifndef NN_POOL_H
#define NN_POOL_H

#include <stddef.h>

/* Computes job `job` into `result` (result_size bytes, zeroed). 0 on success. */
typedef int (*nn_pool_work)(void *ctx, int job, void *result);
/* Consumes the result of `job` (it must free what it owns); 0 to go on. */
typedef int (*nn_pool_deliver)(void *ctx, int job, void *result);
/* Frees a result that will never be delivered (after a failure). May be NULL. */
typedef void (*nn_pool_discard)(void *ctx, int job, void *result);

typedef struct nn_pool_spec {
    int njobs;
    int threads;        /* workers; <= 1 runs every job on the calling thread */
    int window;         /* results in flight; 0: twice the threads */
    size_t result_size;
    nn_pool_work work;
    nn_pool_deliver deliver;
    nn_pool_discard discard;
    void *ctx;
} nn_pool_spec;

/* 0 when every job was computed and delivered; else the non-zero status of
 * the first failure in job order (a work failure, or a deliver failure), or
 * -1 when the threads or memory could not be had. */
int nn_pool_run(const nn_pool_spec *spec);

/* The number of processors online, at least 1. */
int nn_pool_cores(void);

#endif
