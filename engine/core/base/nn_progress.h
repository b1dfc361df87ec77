/* nn_progress: a one-line progress bar on stderr.
 *
 * Owns: when to show it (stderr a terminal, the caller not asked to be quiet,
 * and the work already past half a second, so quick runs stay silent), how
 * often to redraw (ten times a second at most), and the elapsed time and the
 * estimate of what is left. Progress goes to stderr only, never to outputs.
 *
 * With NURNIE_PROGRESS_FD=N (N >= 3) in the environment, progress goes to
 * file descriptor N instead, as lines "LABEL FRACTION\n" (ten a second at
 * most, from the start, terminal or not): how `nurnie serve` follows the run
 * it started, whose stderr is a pipe. */
#ifndef NN_PROGRESS_H
#define NN_PROGRESS_H

typedef struct nn_progress {
    const char *label;
    int enabled, shown;
    int lines_fd; /* NURNIE_PROGRESS_FD, or 0: the bar on stderr */
    double start, last_draw;
} nn_progress;

/* `quiet` disables it; so does a stderr that is not a terminal. */
void nn_progress_start(nn_progress *p, const char *label, int quiet);

/* `done` in 0..1; `detail` (may be NULL) is printed after the bar. */
void nn_progress_update(nn_progress *p, double done, const char *detail);

/* Ends the line if a bar was drawn. */
void nn_progress_end(nn_progress *p);

/* Monotonic seconds, for callers timing their own work. */
double nn_progress_now(void);

#endif
