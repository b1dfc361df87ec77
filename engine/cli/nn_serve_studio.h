/* nn_serve_studio: the studio's state, shared by the HTTP thread
 * (nn_serve_http, through the calls of nn_serve.h) and the main loop of
 * `nurnie serve` (nn_serve.c).
 *
 * Owns: the style's parameters as the page sees them, the request waiting,
 * the run in progress (nn_serve_gen), the last good ship and its folder, the
 * exports made of it and the last error; and how each moves on — a request
 * queued, a newer view cancelling the run, a run started, a run ended (its
 * folder made the shown ship's, or its stderr the error). Every function
 * here but nn_studio_load_style runs under the state's lock. */
#ifndef NN_SERVE_STUDIO_H
#define NN_SERVE_STUDIO_H

#include <limits.h>
#include <pthread.h>
#include <stdint.h>

#include "nn_serve.h"
#include "nn_serve_gen.h"
#include "nn_serve_params.h"
#include "nn_strs.h"

#define NN_STUDIO_MAX_PASS 64  /* flags handed on to every run */
#define NN_STUDIO_MAX_PACKS 32

/* What a generation makes: the view (an instanced glb for the page, the
 * layout, the statistics) or one format of the shown ship for download. */
enum gen_kind { GEN_NONE, GEN_VIEW, GEN_OBJ, GEN_GLB, GEN_PLY };

/* A run asked for: its seed and the page's values (the JSON object, kept to
 * be checked again when the style changes). */
typedef struct ask {
    enum gen_kind kind;
    uint64_t id, seed;
    char *values; /* JSON text of the params object, or NULL */
} ask;

struct nn_studio {
    pthread_mutex_t lock;
    /* the command */
    const char *style, *frame, *data;
    char scripts[PATH_MAX + 16];
    const char *packs[NN_STUDIO_MAX_PACKS + 2];
    int npacks;
    const char *pass[2 * NN_STUDIO_MAX_PASS];
    int npass;
    char tmp[1024], base[128];
    /* the style */
    nn_sparams params;
    char *style_error; /* the style does not load (its params unknown) */
    unsigned style_version;
    nn_strs watched;
    /* the runs */
    uint64_t next_id;
    ask pending;       /* kind GEN_NONE: nothing waits */
    ask last;          /* the last view asked for (for a re-run on a save) */
    ask running;
    nn_gen gen;
    double progress;
    double started;    /* when the running run started (monotonic seconds) */
    ask shown;         /* the ship on the page; id 0: none yet */
    double shown_seconds; /* how long its run took, for the page's timings */
    char shown_dir[PATH_MAX];
    int exported[GEN_PLY + 1];
    uint64_t error_id;
    char *error;       /* the last failed run's stderr, cleaned */
    enum gen_kind error_kind;
};

void nn_studio_ask_free(ask *a);
int nn_studio_ask_copy(ask *to, const ask *from);
/* Queues a, replacing whatever waited (a is emptied). */
void nn_studio_queue(nn_studio *s, ask *a);
/* A view asked for again, with the last request's seed and values (a save). */
void nn_studio_rerun(nn_studio *s);
/* The running run has ended with status. */
void nn_studio_finish(nn_studio *s, int status);
/* A view waiting cancels the run in progress. */
void nn_studio_cancel_superseded(nn_studio *s);
/* Starts what waits, if nothing runs; the run's working folder is cwd. */
void nn_studio_start_pending(nn_studio *s, const char *cwd);
/* The style's parameters and the files to watch, read again; takes the lock
 * itself (the style's Lua runs outside it). */
void nn_studio_load_style(nn_studio *s);
/* Ends the run, removes the temporary folder, frees the state. */
void nn_studio_free(nn_studio *s);

#endif
