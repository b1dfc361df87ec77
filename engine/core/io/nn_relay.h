/* nn_relay: text from jobs running on many threads, into one file in job order.
 *
 * Owns: the order in which the jobs' bytes reach an nn_file (all of job 0's,
 * then all of job 1's, ...) whatever thread makes them and however they
 * interleave in time; the pieces held back for jobs whose turn has not come,
 * within a budget of bytes; and a running sum of per-job counts in job order,
 * for text that depends on what came before it (OBJ's face indices count the
 * vertices of every earlier chunk).
 *
 * The job whose turn it is writes straight into the file's buffer. The others
 * write into pieces that are held until their turn, and wait for it once the
 * held bytes pass the budget — so formatting runs on every thread while the
 * file is written in one order, and memory stays within the budget.
 *
 * Each job, numbered 0..njobs-1 and started in increasing order (as nn_pool
 * hands them out), calls nn_relay_begin, at most once nn_relay_count, any
 * number of room/wrote, and nn_relay_end exactly once — a job that failed
 * too, so that the jobs after it are not left waiting for their turn. */
#ifndef NN_RELAY_H
#define NN_RELAY_H

#include <stddef.h>
#include <stdint.h>

#include "nn_file.h"

enum { NN_RELAY_COUNTS = 2 };

typedef struct nn_relay nn_relay;

/* One job's writing end, owned by the thread running the job. */
typedef struct nn_relay_pen {
    nn_relay *r;
    int job;
    int direct;        /* it is this job's turn: bytes go into the file's buffer */
    int counted;
    struct nn_relay_piece *piece; /* else into this piece, held until the turn comes */
    size_t len;
} nn_relay_pen;

/* A relay into f (which it does not own) for njobs jobs, holding back at most
 * about `budget` bytes. NULL when out of memory. */
nn_relay *nn_relay_new(nn_file *f, int njobs, size_t budget);
void nn_relay_free(nn_relay *r);

void nn_relay_begin(nn_relay *r, int job, nn_relay_pen *p);

/* Adds this job's counts to the running sums, and returns in `before` the
 * sums over every earlier job; waits until the job before it has counted. */
void nn_relay_count(nn_relay_pen *p, const uint64_t add[NN_RELAY_COUNTS], uint64_t before[NN_RELAY_COUNTS]);

/* Room for n bytes (at most 1 MiB), then nn_relay_wrote with what was used,
 * as nn_file_room. NULL after the file failed or when out of memory; the
 * job should stop and end. */
char *nn_relay_room(nn_relay_pen *p, size_t n);
void nn_relay_wrote(nn_relay_pen *p, size_t n);

/* The job has made all its bytes. Its bytes, and those of the finished jobs
 * after it, are written if it is its turn; otherwise they wait for it. */
void nn_relay_end(nn_relay_pen *p);

/* 1 once a piece could not be allocated (the output is then incomplete). */
int nn_relay_out_of_memory(nn_relay *r);

#endif
