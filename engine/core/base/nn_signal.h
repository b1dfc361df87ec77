/* nn_signal: what SIGINT, SIGTERM and SIGHUP do to a run.
 *
 * Owns: the list of named temporaries the run has on disk (outputs being
 * written on a file system without O_TMPFILE, backups of files being
 * replaced) and the handler that removes them and exits with 128 + the
 * signal (130 for Ctrl-C, 143 for SIGTERM), so that an interrupted run leaves
 * the folder as it found it. The handler does only async-signal-safe things
 * (unlink, write, _exit) and may run on any thread.
 *
 * A short stretch that must not be cut in two (the renames that install an
 * OBJ and its MTL together) is held: the handler waits for it to end. A
 * watch loop that is between runs asks for a soft stop instead: the first
 * signal only sets a flag it polls. */
#ifndef NN_SIGNAL_H
#define NN_SIGNAL_H

/* Installs the handler for SIGINT, SIGTERM and SIGHUP, and ignores SIGXFSZ
 * (a write past `ulimit -f` then fails with EFBIG), once; later calls do
 * nothing. A process that never calls it keeps the default actions, and
 * nn_signal_track still works (it only keeps the list). */
void nn_signal_install(void);

/* Adds `path` (which must stay valid until untracked) to the temporaries
 * removed on a signal: a slot, or -1 when the list is full (the temporary is
 * then only removed by its owner, as without a signal). */
int nn_signal_track(const char *path);
/* Drops a slot from nn_signal_track (-1 is allowed): call it before the name
 * is freed or the file renamed. */
void nn_signal_untrack(int slot);

/* Between hold and release the calling thread takes no signal, and a handler
 * running on another thread waits for release before it cleans up and exits.
 * Holds nest (per thread); keep them short. */
void nn_signal_hold(void);
void nn_signal_release(void);

/* With soft on, a first signal sets the flag nn_signal_caught returns instead
 * of ending the process (a second one ends it as usual). */
void nn_signal_soft(int on);
int nn_signal_caught(void);

#endif
