#include "nn_signal.h"

#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* One per output being written at once, and a backup each: threads times a
 * few files; a full list only costs the cleanup of the ones left out. */
#define NN_SIGNAL_SLOTS 256

static const char *_Atomic slots[NN_SIGNAL_SLOTS];
static atomic_int dying;     /* a handler has begun: no slot may be reused */
static atomic_int holding;   /* threads inside hold/release */
static atomic_int soft, caught;
static atomic_int installed;
static _Thread_local int depth;
static _Thread_local sigset_t saved;

static void pause_forever(void)
{
    struct timespec t = {1, 0};
    for (;;) nanosleep(&t, NULL);
}

int nn_signal_track(const char *path)
{
    for (int i = 0; i < NN_SIGNAL_SLOTS; i++) {
        const char *none = NULL;
        if (atomic_compare_exchange_strong(&slots[i], &none, path)) return i;
    }
    return -1;
}

/* Once a handler has begun it may be reading the name this slot held, so the
 * owner must not free it: it waits here for the handler's _exit. */
void nn_signal_untrack(int slot)
{
    if (slot < 0) return;
    atomic_store(&slots[slot], NULL);
    if (atomic_load(&dying)) pause_forever();
}

static void say(const char *s) { (void)!write(2, s, strlen(s)); }

static void on_signal(int sig)
{
    if (atomic_load(&soft) && !atomic_exchange(&caught, 1)) return;
    if (atomic_exchange(&dying, 1)) pause_forever(); /* another thread is cleaning up */
    struct timespec t = {0, 1000000};
    while (atomic_load(&holding) > 0) nanosleep(&t, NULL);
    for (int i = 0; i < NN_SIGNAL_SLOTS; i++) {
        const char *path = atomic_load(&slots[i]);
        if (path) unlink(path);
    }
    say(sig == SIGINT ? "nurnie: interrupted\n" : sig == SIGTERM ? "nurnie: terminated\n" : "nurnie: hung up\n");
    _exit(128 + sig);
}

void nn_signal_install(void)
{
    if (atomic_exchange(&installed, 1)) return;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    /* Past `ulimit -f` a write should fail with EFBIG, reported like a full
     * disk, rather than SIGXFSZ ending the run with a core dump and a
     * temporary left behind. */
    signal(SIGXFSZ, SIG_IGN);
    static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
        struct sigaction old;
        /* A signal the caller ignores (nohup, a background job) stays ignored. */
        if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        sigaction(sigs[i], &sa, NULL);
    }
}

void nn_signal_hold(void)
{
    if (depth++ > 0) return;
    sigset_t block;
    sigemptyset(&block);
    sigaddset(&block, SIGINT);
    sigaddset(&block, SIGTERM);
    sigaddset(&block, SIGHUP);
    pthread_sigmask(SIG_BLOCK, &block, &saved);
    atomic_fetch_add(&holding, 1);
    /* A handler on another thread may have looked at `holding` before we
     * raised it: it is removing the temporaries and will _exit, so nothing
     * may be created or renamed from here on. */
    if (atomic_load(&dying)) {
        atomic_fetch_sub(&holding, 1);
        pause_forever();
    }
}

void nn_signal_release(void)
{
    if (depth <= 0 || --depth > 0) return;
    atomic_fetch_sub(&holding, 1);
    pthread_sigmask(SIG_SETMASK, &saved, NULL);
}

void nn_signal_soft(int on)
{
    atomic_store(&caught, 0);
    atomic_store(&soft, on);
}

int nn_signal_caught(void) { return atomic_load(&caught); }
