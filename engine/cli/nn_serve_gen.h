/* nn_serve_gen: one generation of `nurnie serve`, a child process.
 *
 * Owns: starting `nurnie run` (this program, by /proc/self/exe) in a process
 * group of its own, with its stderr and its progress lines (NURNIE_PROGRESS_FD)
 * on pipes; reading them without blocking (the stderr kept up to a bound, for
 * the page to show the style's error); knowing when it ended and how; and
 * ending it at once when a newer request cancels it. A child is simpler to
 * cancel than a run in-process: the kill takes its threads, its Lua states and
 * its half-written files with it, and the sandbox limits apply as in any run. */
#ifndef NN_SERVE_GEN_H
#define NN_SERVE_GEN_H

#include <stddef.h>
#include <sys/types.h>

#include "nn_error.h"

#define NN_GEN_ERR_MAX (64 * 1024) /* the stderr kept; more is cut */

typedef struct nn_gen {
    pid_t pid;             /* 0: none running */
    int err_fd, prog_fd;   /* the read ends, -1 when closed */
    char err[NN_GEN_ERR_MAX + 1];
    size_t nerr;
    double progress;       /* 0..1, from the last progress line */
    char line[128];        /* a progress line being read */
    size_t nline;
} nn_gen;

/* Starts argv (argv[0] is ignored: the child is this program) with its
 * output in folder dir (its working folder). 0, or -1 with err set. */
int nn_gen_start(nn_gen *g, const char *const *argv, const char *dir, nn_error *err);

/* Waits up to timeout_ms for output of the child and reads it; 1 when it has
 * ended (its exit status, or 128 + the signal that ended it, in *status), 0
 * while it runs or when there is none. */
int nn_gen_poll(nn_gen *g, int timeout_ms, int *status);

/* Ends the child (SIGKILL to its group) and waits for it. Nothing if none. */
void nn_gen_kill(nn_gen *g);

#endif
