/* nn_runner: the jobs of a run, on the thread pool, into the writer.
 *
 * Owns: one job per primary node (a node, or a mirror pair), run on any
 * thread; the hand-over to the writer, the statistics and the kept layouts in
 * frame order; on more than one thread, an OBJ's text formatted by each job on
 * its own thread and handed to the file in frame order through an nn_relay
 * (formatting is most of a run, so leaving it to the one writer kept two
 * threads from being much faster than one); the progress bar; and the failure
 * reported, which is the first in frame order whatever the threads. */
#ifndef NN_RUNNER_H
#define NN_RUNNER_H

#include "nn_frame.h"
#include "nn_job.h"
#include "nn_layout.h"
#include "nn_out.h"
#include "nn_stats.h"

typedef struct nn_runner_opts {
    int threads;
    int quiet;
    void (*report)(const nn_error *err, const char *trace); /* how a failing job is shown */
} nn_runner_opts;

/* Runs every job into w; layouts (NULL, or one slot per frame node) receives
 * each node's layout in its own coordinates. Returns 0, 2 (a job failed on
 * bad input; reported), or 1 (internal; reported). */
int nn_run_jobs(const nn_run_config *cfg, const nn_frame *f, nn_out_writer *w, nn_layout **layouts, nn_stats *st,
                const nn_runner_opts *o);

#endif
