#include "nn_relay.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

/* Big enough that nn_file_put hands a held piece to write(2) as it is, with no
 * copy into the file's buffer (which is 1 MiB). */
enum { PIECE = 4 << 20, ROOM_MAX = 1 << 20 };

typedef struct nn_relay_piece {
    struct nn_relay_piece *next;
    size_t len;
    char data[];
} piece;

typedef struct job_slot {
    piece *first, *last; /* held, in the order written */
    int ended;
} job_slot;

struct nn_relay {
    nn_file *f;
    pthread_mutex_t mu;
    pthread_cond_t turn;    /* head moved, or held bytes went down */
    pthread_cond_t counted; /* ncounted moved */
    int njobs;
    int head;               /* every byte of the jobs before it is in the file */
    size_t budget, held;
    job_slot *jobs;
    uint64_t sums[NN_RELAY_COUNTS];
    int ncounted;           /* jobs whose counts are in sums */
    piece *spare;           /* written pieces, for reuse: fresh ones cost page faults */
    int oom;
};

nn_relay *nn_relay_new(nn_file *f, int njobs, size_t budget)
{
    nn_relay *r = calloc(1, sizeof *r);
    if (!r) return NULL;
    r->jobs = calloc(njobs > 0 ? (size_t)njobs : 1, sizeof *r->jobs);
    if (!r->jobs) return free(r), NULL;
    r->f = f;
    r->njobs = njobs;
    r->budget = budget < PIECE ? PIECE : budget;
    pthread_mutex_init(&r->mu, NULL);
    pthread_cond_init(&r->turn, NULL);
    pthread_cond_init(&r->counted, NULL);
    return r;
}

static void free_list(piece *p)
{
    while (p) {
        piece *next = p->next;
        free(p);
        p = next;
    }
}

void nn_relay_free(nn_relay *r)
{
    if (!r) return;
    for (int i = 0; i < r->njobs; i++) free_list(r->jobs[i].first);
    free_list(r->spare);
    pthread_mutex_destroy(&r->mu);
    pthread_cond_destroy(&r->turn);
    pthread_cond_destroy(&r->counted);
    free(r->jobs);
    free(r);
}

int nn_relay_out_of_memory(nn_relay *r)
{
    pthread_mutex_lock(&r->mu);
    int oom = r->oom;
    pthread_mutex_unlock(&r->mu);
    return oom;
}

void nn_relay_begin(nn_relay *r, int job, nn_relay_pen *p)
{
    memset(p, 0, sizeof *p);
    p->r = r;
    p->job = job;
}

/* ---- counts -------------------------------------------------------------- */

void nn_relay_count(nn_relay_pen *p, const uint64_t add[NN_RELAY_COUNTS], uint64_t before[NN_RELAY_COUNTS])
{
    nn_relay *r = p->r;
    pthread_mutex_lock(&r->mu);
    while (r->ncounted < p->job) pthread_cond_wait(&r->counted, &r->mu);
    for (int k = 0; k < NN_RELAY_COUNTS; k++) {
        before[k] = r->sums[k];
        r->sums[k] += add[k];
    }
    r->ncounted++;
    pthread_cond_broadcast(&r->counted);
    pthread_mutex_unlock(&r->mu);
    p->counted = 1;
}

/* ---- pieces (under the lock) --------------------------------------------- */

static piece *take_piece(nn_relay *r)
{
    piece *p = r->spare;
    if (p) r->spare = p->next;
    else if (!(p = malloc(sizeof *p + PIECE))) r->oom = 1;
    if (p) p->next = NULL, p->len = 0;
    return p;
}

static void hold(nn_relay *r, int job, piece *p)
{
    job_slot *s = &r->jobs[job];
    if (s->last) s->last->next = p;
    else s->first = p;
    s->last = p;
    r->held += p->len;
}

static piece *unhold(nn_relay *r, int job)
{
    job_slot *s = &r->jobs[job];
    piece *list = s->first;
    s->first = s->last = NULL;
    return list;
}

/* Writes a job's held pieces while its turn is held by the caller, then gives
 * them back for reuse. Enters and leaves with the lock held. */
static void write_held(nn_relay *r, piece *list)
{
    if (!list) return;
    pthread_mutex_unlock(&r->mu);
    size_t bytes = 0;
    piece *last = list;
    for (piece *p = list; p; p = p->next) {
        nn_file_put(r->f, p->data, p->len);
        bytes += p->len;
        last = p;
    }
    pthread_mutex_lock(&r->mu);
    last->next = r->spare;
    r->spare = list;
    r->held -= bytes;
    pthread_cond_broadcast(&r->turn);
}

/* The head job is done: the turn passes on, and the jobs after it that had
 * already ended are written by this thread, since nobody else will. */
static void advance(nn_relay *r)
{
    r->head++;
    while (r->head < r->njobs && r->jobs[r->head].ended) {
        write_held(r, unhold(r, r->head));
        r->head++;
    }
    pthread_cond_broadcast(&r->turn);
}

/* ---- writing ------------------------------------------------------------- */

/* The piece the pen was filling joins its job's held ones (under the lock; an
 * empty one goes back to the spares when they are written). */
static void hold_pen(nn_relay_pen *p)
{
    if (!p->piece) return;
    p->piece->len = p->len;
    hold(p->r, p->job, p->piece);
    p->piece = NULL;
}

/* Called with the lock held when the pen's job has the turn: what it held goes
 * out first, then it writes into the file itself. */
static void go_direct(nn_relay_pen *p)
{
    hold_pen(p);
    write_held(p->r, unhold(p->r, p->job));
    p->direct = 1;
}

static char *room_slow(nn_relay_pen *p, size_t n)
{
    nn_relay *r = p->r;
    if (n > ROOM_MAX) return NULL;
    pthread_mutex_lock(&r->mu);
    hold_pen(p);
    while (r->head != p->job && r->held + PIECE > r->budget) pthread_cond_wait(&r->turn, &r->mu);
    if (r->head == p->job) go_direct(p);
    else if ((p->piece = take_piece(r))) p->len = 0;
    pthread_mutex_unlock(&r->mu);
    if (p->direct) return nn_file_room(r->f, n);
    return p->piece ? p->piece->data : NULL;
}

char *nn_relay_room(nn_relay_pen *p, size_t n)
{
    if (p->direct) return nn_file_room(p->r->f, n);
    if (p->piece && p->len + n <= PIECE) return p->piece->data + p->len;
    return room_slow(p, n);
}

void nn_relay_wrote(nn_relay_pen *p, size_t n)
{
    if (p->direct) nn_file_wrote(p->r->f, n);
    else p->len += n;
}

void nn_relay_end(nn_relay_pen *p)
{
    nn_relay *r = p->r;
    if (!p->counted) {
        uint64_t none[NN_RELAY_COUNTS] = {0}, before[NN_RELAY_COUNTS];
        nn_relay_count(p, none, before);
    }
    pthread_mutex_lock(&r->mu);
    if (!p->direct && r->head == p->job) go_direct(p);
    if (p->direct) advance(r);
    else {
        hold_pen(p);
        r->jobs[p->job].ended = 1;
    }
    pthread_mutex_unlock(&r->mu);
}
