/* O_TMPFILE is a Linux flag: <fcntl.h> declares it for _GNU_SOURCE only. */
#define _GNU_SOURCE
#include "nn_file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nn_fmt.h"
#include "nn_signal.h"
#include "nn_writeback.h"

/* Big enough that an output of many megabytes costs a few hundred write(2)
 * calls, small enough to keep one per thread. */
#define NN_FILE_BUF ((size_t)1 << 20)
#define NN_TEMP_TRIES 100

struct nn_file {
    char *path;  /* the target */
    char *tmp;   /* the named temporary, until renamed into place; then NULL */
    int slot;    /* tmp's place in nn_signal's list, or -1 */
    int fd;      /* open on the temporary; -1 once closed (an anonymous one stays open until installed) */
    int anon;    /* the temporary is an O_TMPFILE: it has no name until installed */
    int closed;  /* flushed: nothing more may be written */
    int installed;
    int werr;    /* errno of the first failed write, 0 while all is well */
    int in_place; /* a device or a pipe: written as it is, with nothing to rename */
    nn_writeback wb;
    char *buf;
    size_t len;
};

/* ---- errors -------------------------------------------------------------- */

int nn_file_error(nn_error *err, const char *path, int e)
{
    char buf[256];
    /* The GNU strerror_r (this file is _GNU_SOURCE): it returns the message,
     * in buf or in static storage. */
    const char *msg = strerror_r(e, buf, sizeof buf);
    return nn_error_set(err, "%s: %s", path, msg ? msg : "unknown error");
}

/* ---- temporary names ----------------------------------------------------- */

static const char *base_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

/* SplitMix64's finaliser: spreads a weak seed over all 64 bits. */
static uint64_t mix64(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

/* "<dir>/.<base>.XXXXXX" beside `target`, the X drawn from a seed that differs
 * per process, call, caller and attempt (no shared state between threads). */
static char *temp_name(const char *target, const void *who, int attempt)
{
    static const char alnum[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    uint64_t z = mix64((uint64_t)getpid() ^ ((uint64_t)ts.tv_nsec << 20) ^ (uint64_t)ts.tv_sec ^
                       (uint64_t)(uintptr_t)who ^ ((uint64_t)attempt << 48));
    char x[8] = ".XXXXXX";
    for (int i = 1; i < 7; i++, z /= 62) x[i] = alnum[z % 62];
    const char *base = base_name(target);
    size_t dir = (size_t)(base - target);
    char *s = malloc(dir + strlen(base) + sizeof x + 1);
    if (!s) return NULL;
    memcpy(s, target, dir);
    s[dir] = '.';
    strcpy(s + dir + 1, base);
    strcat(s, x);
    return s;
}

/* The folder a target is in, as open(2) takes it. */
static char *dir_of(const char *path)
{
    const char *base = base_name(path);
    if (base == path) return strdup(".");
    size_t n = (size_t)(base - path);
    char *d = malloc(n + 1);
    if (d) {
        memcpy(d, path, n);
        d[n] = 0;
    }
    return d;
}

/* An O_TMPFILE in the target's folder: a file with no name until it is
 * complete and linked in, so that nothing of it is left behind whatever ends
 * the run (SIGKILL or a power cut too). Linking it needs /proc/self/fd (or
 * CAP_DAC_READ_SEARCH); without /proc, or on a file system without O_TMPFILE,
 * the caller falls back to a named temporary (as it does with
 * NURNIE_NAMED_TEMPS set, for the tests of that path). */
static int create_anonymous(nn_file *f)
{
#ifdef O_TMPFILE
    if (getenv("NURNIE_NAMED_TEMPS") || access("/proc/self/fd", X_OK) != 0) return -1;
    char *dir = dir_of(f->path);
    if (!dir) return -1;
    f->fd = open(dir, O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
    free(dir);
    if (f->fd < 0) return -1;
    f->anon = 1;
    return 0;
#else
    (void)f;
    return -1;
#endif
}

/* open(2) with O_EXCL rather than mkstemp, so the file gets the usual
 * 0666 & ~umask mode instead of 0600: it becomes the user's output once
 * renamed. The name goes on nn_signal's list, so that an interrupted run
 * removes it. */
static int create_temp(nn_file *f, nn_error *err)
{
    if (create_anonymous(f) == 0) return 0;
    for (int attempt = 0; attempt < NN_TEMP_TRIES; attempt++) {
        char *s = temp_name(f->path, f, attempt);
        if (!s) return nn_error_set(err, "%s: out of memory", f->path);
        nn_signal_hold(); /* no signal between the file and its place on the list */
        int fd = open(s, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        int e = errno;
        if (fd >= 0) f->slot = nn_signal_track(s);
        nn_signal_release();
        if (fd >= 0) {
            f->tmp = s;
            f->fd = fd;
            return 0;
        }
        free(s);
        if (e != EEXIST) return nn_file_error(err, f->path, e);
    }
    return nn_file_error(err, f->path, EEXIST);
}

char *nn_file_backup(const char *path, int *none)
{
    *none = 0;
    for (int attempt = 0; attempt < NN_TEMP_TRIES; attempt++) {
        /* Offset the attempts so they never retrace a writer's own temporaries. */
        char *s = temp_name(path, path, attempt + NN_TEMP_TRIES);
        if (!s) return NULL;
        if (link(path, s) == 0) return s;
        int e = errno;
        free(s);
        if (e != EEXIST) {
            *none = e == ENOENT;
            return NULL;
        }
    }
    return NULL;
}

/* ---- opening and closing ------------------------------------------------- */

/* A device or a pipe (say /dev/stdout, or a FIFO another program reads) has
 * no contents to keep, and renaming a temporary onto it would replace the
 * device itself with a plain file. */
static int open_in_place(nn_file *f, const struct stat *st, nn_error *err)
{
    if (S_ISDIR(st->st_mode)) return nn_error_set(err, "%s: is a directory", f->path);
    f->fd = open(f->path, O_WRONLY | O_CLOEXEC);
    if (f->fd < 0) return nn_file_error(err, f->path, errno);
    f->in_place = 1;
    return 0;
}

nn_file *nn_file_open(const char *path, nn_error *err)
{
    if (!path || !*path) return nn_error_set(err, "output: the path is empty"), NULL;
    if (!*base_name(path)) return nn_error_set(err, "%s: not a file name (ends with '/')", path), NULL;
    nn_file *f = calloc(1, sizeof *f);
    if (!f) return nn_error_set(err, "%s: out of memory", path), NULL;
    f->fd = -1;
    f->slot = -1;
    f->path = strdup(path);
    f->buf = malloc(NN_FILE_BUF);
    if (!f->path || !f->buf) {
        nn_file_abort(f);
        return nn_error_set(err, "%s: out of memory", path), NULL;
    }
    struct stat st;
    int special = stat(path, &st) == 0 && !S_ISREG(st.st_mode);
    if (special ? open_in_place(f, &st, err) : create_temp(f, err)) {
        nn_file_abort(f);
        return NULL;
    }
    return f;
}

const char *nn_file_path(const nn_file *f) { return f->path; }

void nn_file_abort(nn_file *f)
{
    if (!f) return;
    if (f->fd >= 0) close(f->fd); /* an anonymous temporary is gone with it */
    if (f->tmp) unlink(f->tmp);
    nn_signal_untrack(f->slot);
    free(f->tmp);
    free(f->path);
    free(f->buf);
    free(f);
}

/* ---- buffered output ----------------------------------------------------- */

int nn_file_write_all(int fd, const void *data, size_t n)
{
    const char *p = data;
    while (n > 0) {
        ssize_t k = write(fd, p, n);
        if (k < 0 && errno == EINTR) continue;
        if (k < 0) return errno;
        if (k == 0) return EIO;
        p += k;
        n -= (size_t)k;
    }
    return 0;
}

static int write_out(nn_file *f, const char *p, size_t n)
{
    int e = nn_file_write_all(f->fd, p, n);
    if (!e && !f->in_place) nn_writeback_wrote(&f->wb, f->fd, n);
    return e;
}

/* The first failure sticks in werr; later output is dropped. */
static void flush(nn_file *f)
{
    if (!f->werr && f->len) f->werr = write_out(f, f->buf, f->len);
    f->len = 0;
}

void nn_file_put(nn_file *f, const char *s, size_t n)
{
    if (f->werr) return;
    if (f->closed) { /* misuse must not reach a recycled descriptor */
        f->werr = EBADF;
        return;
    }
    if (f->len + n > NN_FILE_BUF) flush(f);
    if (n > NN_FILE_BUF) {
        if (!f->werr) f->werr = write_out(f, s, n);
        return;
    }
    memcpy(f->buf + f->len, s, n);
    f->len += n;
}

void nn_file_puts(nn_file *f, const char *s) { nn_file_put(f, s, strlen(s)); }

char *nn_file_room(nn_file *f, size_t n)
{
    if (f->werr || n > NN_FILE_BUF) return NULL;
    if (f->closed) {
        f->werr = EBADF;
        return NULL;
    }
    if (f->len + n > NN_FILE_BUF) flush(f);
    return f->werr ? NULL : f->buf + f->len;
}

void nn_file_wrote(nn_file *f, size_t n) { f->len += n; }

/* The common case without the call: most output is single characters and
 * short numbers. */
void nn_file_putc(nn_file *f, char c)
{
    if (!f->closed && f->len < NN_FILE_BUF) f->buf[f->len++] = c;
    else nn_file_put(f, &c, 1);
}

void nn_file_fixed(nn_file *f, double x, int prec)
{
    char num[32];
    nn_file_put(f, num, (size_t)nn_fmt_fixed(num, x, prec));
}

int nn_file_check(const nn_file *f, nn_error *err)
{
    return f->werr ? nn_file_error(err, f->path, f->werr) : 0;
}

int nn_file_close(nn_file *f, nn_error *err)
{
    if (f->closed) return nn_file_check(f, err);
    flush(f);
    f->closed = 1;
    int e = f->werr;
    /* An anonymous temporary must stay open until it is linked in: closing it
     * would delete it. Its close comes at install. */
    if (!f->anon) {
        if (close(f->fd) != 0 && !e) e = errno; /* NFS reports some write errors only here */
        f->fd = -1;
    }
    free(f->buf); /* a writer may keep closed files until it installs them all */
    f->buf = NULL;
    if (e && !f->werr) f->werr = e;
    return e ? nn_file_error(err, f->path, e) : 0;
}

/* Gives the anonymous temporary a hidden name beside the target (linkat
 * cannot replace a file, rename can), then closes it. While held, no signal
 * can come between the link and the rename that follows. */
static int link_anonymous(nn_file *f, nn_error *err)
{
    char proc[64];
    snprintf(proc, sizeof proc, "/proc/self/fd/%d", f->fd);
    for (int attempt = 0; attempt < NN_TEMP_TRIES; attempt++) {
        char *s = temp_name(f->path, f, attempt);
        if (!s) return nn_error_set(err, "%s: out of memory", f->path);
        if (linkat(AT_FDCWD, proc, AT_FDCWD, s, AT_SYMLINK_FOLLOW) == 0) {
            f->tmp = s;
            f->slot = nn_signal_track(s); /* in case the rename fails and a signal comes before the abort */
            break;
        }
        int e = errno;
        free(s);
        if (e != EEXIST) return nn_file_error(err, f->path, e);
    }
    if (!f->tmp) return nn_file_error(err, f->path, EEXIST);
    int e = close(f->fd) != 0 ? errno : 0;
    f->fd = -1;
    return e ? nn_file_error(err, f->path, e) : 0;
}

int nn_file_install(nn_file *f, nn_error *err)
{
    if (f->in_place && f->closed) return 0;
    if (!f->closed || f->installed || (!f->tmp && !f->anon)) return nn_error_set(err, "%s: not ready to install", f->path);
    nn_signal_hold();
    int rc = f->anon && !f->tmp ? link_anonymous(f, err) : 0;
    if (rc == 0 && rename(f->tmp, f->path) != 0) rc = nn_file_error(err, f->path, errno);
    if (rc == 0) {
        nn_signal_untrack(f->slot);
        f->slot = -1;
        free(f->tmp);
        f->tmp = NULL;
        f->installed = 1;
    }
    nn_signal_release();
    return rc;
}

int nn_file_commit(nn_file *f, nn_error *err)
{
    if (!f) return nn_error_set(err, "output: no file to commit");
    int rc = nn_file_close(f, err);
    if (rc == 0) rc = nn_file_install(f, err);
    nn_file_abort(f); /* removes the temporary unless it was renamed */
    return rc;
}

int nn_file_lock_dir(const char *path)
{
    char *dir = dir_of(path);
    int fd = dir ? open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC) : -1;
    free(dir);
    if (fd < 0) return -1;
    while (flock(fd, LOCK_EX) != 0) {
        if (errno != EINTR) {
            close(fd);
            return -1;
        }
    }
    return fd;
}

void nn_file_unlock_dir(int fd)
{
    if (fd >= 0) close(fd); /* the lock goes with it */
}
