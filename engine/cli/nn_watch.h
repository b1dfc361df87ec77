/* nn_watch: `nurnie run --watch` — run, then run again whenever a file the
 * run read changes, until Ctrl-C.
 *
 * Files are polled (their size, modification time and inode, so an editor's
 * save-by-rename counts too); a change is taken once the files have settled,
 * so one save gives one run. A failed run is reported by the run itself and
 * the watch goes on; the first SIGINT or SIGTERM ends it after the current
 * run, a second one at once. */
#ifndef NN_WATCH_H
#define NN_WATCH_H

#include "nn_strs.h"

/* One run: its exit status; it appends every file it read to `files`. */
typedef int (*nn_watch_fn)(void *arg, nn_strs *files);

/* Runs fn until a signal stops the watch; returns 0 then. quiet: no lines of
 * its own (the runs still print theirs). */
int nn_watch(nn_watch_fn fn, void *arg, int quiet);

#endif
