#include "nn_watch.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "nn_signal.h"
#include "nn_stamps.h"

#define POLL_MS 200
#define SETTLE_MS 150
#define SETTLE_TRIES 20

/* Between runs a Ctrl-C ends the watch after the current wait (nn_signal's
 * soft stop); during a run it ends the run as it would any other, leaving
 * nothing behind (nn_signal). */
static int stopping(void) { return nn_signal_caught(); }

static void sleep_ms(int ms)
{
    struct timespec t = {ms / 1000, (long)(ms % 1000) * 1000000L};
    nanosleep(&t, NULL); /* a signal cuts it short, which is what we want */
}

static int before(struct timespec a, struct timespec b)
{
    return a.tv_sec < b.tv_sec || (a.tv_sec == b.tv_sec && a.tv_nsec < b.tv_nsec);
}

/* A file saved while the run was reading it: modified at or after t0 (but not
 * in the future, which a skewed clock could make of every file). -1 if none. */
static int touched_since(const nn_strs *files, const nn_stamp *stamps, struct timespec t0)
{
    struct timespec now;
    clock_gettime(CLOCK_REALTIME, &now);
    now.tv_sec += 1;
    for (int i = 0; i < files->n; i++)
        if (stamps[i].exists && !before(stamps[i].mtime, t0) && before(stamps[i].mtime, now)) return i;
    return -1;
}

/* Waits for a change; the index of the file that changed, or -1 on a signal. */
static int wait_for_change(const nn_strs *files, nn_stamp *stamps)
{
    while (!stopping()) {
        sleep_ms(POLL_MS);
        int which = nn_stamps_changed(files, stamps);
        if (which < 0) continue;
        /* an editor may write in several steps: wait until nothing moves */
        for (int k = 0; k < SETTLE_TRIES && !stopping(); k++) {
            sleep_ms(SETTLE_MS);
            if (nn_stamps_changed(files, stamps) < 0) break;
        }
        return stopping() ? -1 : which;
    }
    return -1;
}

int nn_watch(nn_watch_fn fn, void *arg, int quiet)
{
    for (int round = 1; !stopping(); round++) {
        nn_strs files = {0};
        struct timespec t0;
        clock_gettime(CLOCK_REALTIME, &t0);
        nn_signal_soft(0);
        int rc = fn(arg, &files);
        nn_signal_soft(1);
        nn_stamp *stamps = calloc((size_t)files.n + 1, sizeof *stamps);
        if (!stamps) {
            nn_strs_free(&files);
            fprintf(stderr, "nurnie: out of memory\n");
            return 1;
        }
        nn_stamps_take(&files, stamps);
        if (!quiet && round == 1)
            fprintf(stderr, "nurnie: watching %d files for changes (Ctrl-C to stop)\n", files.n);
        else if (!quiet && rc != 0) fprintf(stderr, "nurnie: still watching\n");
        int which = touched_since(&files, stamps, t0);
        if (which < 0) which = wait_for_change(&files, stamps);
        if (which >= 0 && !quiet) fprintf(stderr, "nurnie: %s changed: running again (%d)\n", files.v[which], round + 1);
        free(stamps);
        nn_strs_free(&files);
    }
    if (!quiet) fprintf(stderr, "nurnie: stopped watching\n");
    return 0;
}
