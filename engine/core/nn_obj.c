#include "nn_obj.h"

#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "nn_fmt.h"

/* Big enough that a ship of millions of vertices costs a few hundred write(2)
 * calls, small enough to keep one per thread. */
#define NN_OBJ_BUF ((size_t)1 << 20)
#define NN_TEMP_TRIES 100

struct nn_obj_writer {
    char *path, *mtl_path; /* the outputs */
    char *tmp_obj, *tmp_mtl; /* temporaries not yet renamed into place, or NULL */
    const char *mtl_base;  /* the MTL's file name, inside mtl_path */
    int fd;                /* the file being written, or -1 */
    int prec;
    int werr;              /* errno of the first failed write, 0 while all is well */
    char *buf;
    size_t len;
    uint64_t nverts;       /* vertices written: the offset of the next chunk's indices */
    char **mats;           /* materials in first-seen order, for the MTL */
    int nmats, cap_mats;
};

/* ---- errors -------------------------------------------------------------- */

static int io_error(nn_error *err, const char *path, int e)
{
    char msg[256];
    if (strerror_r(e, msg, sizeof msg) != 0) snprintf(msg, sizeof msg, "error %d", e);
    return nn_error_set(err, "%s: %s", path, msg);
}

/* ---- names --------------------------------------------------------------- */

static char *str_cat3(const char *a, const char *b, const char *c)
{
    size_t na = strlen(a), nb = strlen(b), nc = strlen(c);
    char *s = malloc(na + nb + nc + 1);
    if (!s) return NULL;
    memcpy(s, a, na);
    memcpy(s + na, b, nb);
    memcpy(s + na + nb, c, nc + 1);
    return s;
}

static const char *base_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

/* path with a trailing ".obj" replaced by ".mtl", or ".mtl" appended. */
static char *mtl_path_for(const char *path)
{
    size_t n = strlen(path);
    char *s = malloc(n + 5);
    if (!s) return NULL;
    memcpy(s, path, n + 1);
    if (n > 4 && strcmp(path + n - 4, ".obj") == 0) n -= 4;
    memcpy(s + n, ".mtl", 5);
    return s;
}

/* SplitMix64's finaliser: spreads a weak seed over all 64 bits. */
static uint64_t mix64(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

/* "<dir>/.<base>.XXXXXX" beside `target`, the X drawn from a seed that differs
 * per process, call, writer and attempt (no shared state between threads). */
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

/* Creates a fresh temporary beside `target`. open(2) with O_EXCL rather than
 * mkstemp, so the file gets the usual 0666 & ~umask mode instead of 0600: it
 * becomes the user's output once renamed. */
static int create_temp(const char *target, const void *who, char **name, nn_error *err)
{
    for (int attempt = 0; attempt < NN_TEMP_TRIES; attempt++) {
        char *s = temp_name(target, who, attempt);
        if (!s) return nn_error_set(err, "%s: out of memory", target);
        int fd = open(s, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            *name = s;
            return fd;
        }
        int e = errno;
        free(s);
        if (e != EEXIST) return io_error(err, target, e);
    }
    return io_error(err, target, EEXIST);
}

/* ---- buffered output ----------------------------------------------------- */

static int write_all(int fd, const char *p, size_t n)
{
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

/* The first failure sticks in werr; later output is dropped until someone
 * reports it, so callers check once per chunk rather than once per line. */
static void flush(nn_obj_writer *w)
{
    if (!w->werr && w->len) w->werr = write_all(w->fd, w->buf, w->len);
    w->len = 0;
}

static void put(nn_obj_writer *w, const char *s, size_t n)
{
    if (w->len + n > NN_OBJ_BUF) flush(w);
    if (n > NN_OBJ_BUF) {
        if (!w->werr) w->werr = write_all(w->fd, s, n);
        return;
    }
    memcpy(w->buf + w->len, s, n);
    w->len += n;
}

static void put_str(nn_obj_writer *w, const char *s) { put(w, s, strlen(s)); }

static int fmt_u64(char *p, uint64_t v)
{
    char tmp[24];
    int n = 0;
    do tmp[n++] = (char)('0' + v % 10), v /= 10;
    while (v);
    for (int i = 0; i < n; i++) p[i] = tmp[n - 1 - i];
    return n;
}

/* Closes the file being written, reporting a failed write or close. */
static int finish_file(nn_obj_writer *w, const char *path, nn_error *err)
{
    flush(w);
    int e = w->werr;
    if (close(w->fd) != 0 && !e) e = errno;
    w->fd = -1;
    return e ? io_error(err, path, e) : 0;
}

/* ---- the writer ---------------------------------------------------------- */

static void writer_free(nn_obj_writer *w)
{
    if (w->fd >= 0) close(w->fd);
    if (w->tmp_obj) unlink(w->tmp_obj);
    if (w->tmp_mtl) unlink(w->tmp_mtl);
    for (int i = 0; i < w->nmats; i++) free(w->mats[i]);
    free(w->mats);
    free(w->tmp_obj);
    free(w->tmp_mtl);
    free(w->path);
    free(w->mtl_path);
    free(w->buf);
    free(w);
}

static int check_open_args(const char *path, int precision, nn_error *err)
{
    if (!path || !*path) return nn_error_set(err, "OBJ output: the path is empty");
    if (precision < 0 || precision > 9)
        return nn_error_set(err, "%s: precision must be 0..9, got %d", path, precision);
    if (!*base_name(path)) return nn_error_set(err, "%s: not a file name (ends with '/')", path);
    return 0;
}

nn_obj_writer *nn_obj_open(const char *path, int precision, nn_error *err)
{
    if (check_open_args(path, precision, err)) return NULL;
    nn_obj_writer *w = calloc(1, sizeof *w);
    if (!w) return nn_error_set(err, "%s: out of memory", path), NULL;
    w->fd = -1;
    w->prec = precision;
    w->path = str_cat3(path, "", "");
    w->mtl_path = mtl_path_for(path);
    w->buf = malloc(NN_OBJ_BUF);
    if (!w->path || !w->mtl_path || !w->buf) {
        writer_free(w);
        return nn_error_set(err, "%s: out of memory", path), NULL;
    }
    w->mtl_base = base_name(w->mtl_path);
    w->fd = create_temp(w->path, w, &w->tmp_obj, err);
    if (w->fd < 0) {
        writer_free(w);
        return NULL;
    }
    put_str(w, "# nurnie\nmtllib ");
    put_str(w, w->mtl_base);
    put_str(w, "\n");
    return w;
}

/* Records a material for the MTL; -1 when out of memory. */
static int note_material(nn_obj_writer *w, const char *name)
{
    for (int i = 0; i < w->nmats; i++)
        if (strcmp(w->mats[i], name) == 0) return 0;
    if (w->nmats == w->cap_mats) {
        int cap = w->cap_mats ? 2 * w->cap_mats : 16;
        char **p = realloc(w->mats, (size_t)cap * sizeof *p);
        if (!p) return -1;
        w->mats = p;
        w->cap_mats = cap;
    }
    w->mats[w->nmats] = str_cat3(name, "", "");
    if (!w->mats[w->nmats]) return -1;
    w->nmats++;
    return 0;
}

/* `o <name>`: whitespace would end the name early in most readers, and '#'
 * starts a comment in some. */
static void put_object(nn_obj_writer *w, const char *name)
{
    put_str(w, "o ");
    if (!*name) name = "mesh";
    for (const char *p = name; *p; p++) {
        char c = *p;
        if ((unsigned char)c <= ' ' || c == 0x7f || c == '#') c = '_';
        put(w, &c, 1);
    }
    put(w, "\n", 1);
}

static void put_vertices(nn_obj_writer *w, const nn_mesh *m)
{
    char line[128];
    for (size_t i = 0; i < m->nverts; i++) {
        const float *p = m->pos + 3 * i;
        int n = 0;
        line[n++] = 'v';
        for (int k = 0; k < 3; k++) {
            line[n++] = ' ';
            n += nn_fmt_fixed(line + n, p[k], w->prec);
        }
        line[n++] = '\n';
        put(w, line, (size_t)n);
    }
}

static int put_faces(nn_obj_writer *w, const nn_mesh *m, nn_error *err)
{
    char line[128];
    int cur = -1; /* every object starts with its own usemtl */
    for (size_t i = 0; i < m->nfaces; i++) {
        const nn_face *f = &m->faces[i];
        if (f->material != cur) {
            cur = f->material;
            if (note_material(w, m->materials[cur])) return nn_error_set(err, "%s: out of memory", w->path);
            put_str(w, "usemtl ");
            put_str(w, m->materials[cur]);
            put(w, "\n", 1);
        }
        int n = 0;
        line[n++] = 'f';
        for (int k = 0; k < f->count; k++) {
            line[n++] = ' ';
            n += fmt_u64(line + n, w->nverts + m->index[f->first + k] + 1);
        }
        line[n++] = '\n';
        put(w, line, (size_t)n);
    }
    return 0;
}

int nn_obj_write_mesh(nn_obj_writer *w, const nn_mesh *m, nn_error *err)
{
    if (w->werr) return io_error(err, w->path, w->werr);
    if (m->nfaces == 0) return 0;
    put_object(w, m->name);
    put_vertices(w, m);
    if (put_faces(w, m, err)) return -1;
    w->nverts += m->nverts;
    return w->werr ? io_error(err, w->path, w->werr) : 0;
}

static void put_rgb(nn_obj_writer *w, const char *key, const float rgb[3])
{
    char line[128];
    int n = (int)strlen(key);
    memcpy(line, key, (size_t)n);
    for (int k = 0; k < 3; k++) {
        line[n++] = ' ';
        n += nn_fmt_fixed(line + n, rgb[k], 4);
    }
    line[n++] = '\n';
    put(w, line, (size_t)n);
}

static int write_mtl(nn_obj_writer *w, nn_error *err)
{
    w->fd = create_temp(w->mtl_path, w, &w->tmp_mtl, err);
    if (w->fd < 0) return -1;
    put_str(w, "# nurnie\n");
    for (int i = 0; i < w->nmats; i++) {
        float rgb[3];
        nn_material_color(w->mats[i], rgb);
        put_str(w, "\nnewmtl ");
        put_str(w, w->mats[i]);
        put(w, "\n", 1);
        put_rgb(w, "Kd", rgb);
        float ambient[3] = {rgb[0] * 0.2f, rgb[1] * 0.2f, rgb[2] * 0.2f}; /* a full Ka washes viewers out */
        put_rgb(w, "Ka", ambient);
        put_str(w, "Ks 0 0 0\nd 1\nillum 1\n");
    }
    return finish_file(w, w->mtl_path, err);
}

/* A hard link to the existing MTL, so that it can be put back if the OBJ
 * cannot follow it into place. NULL when there is none to keep; `none` tells
 * whether there was no MTL at all (rather than a link that could not be made,
 * say on a file system without hard links). */
static char *backup_mtl(nn_obj_writer *w, int *none)
{
    *none = 0;
    for (int attempt = 0; attempt < NN_TEMP_TRIES; attempt++) {
        char *s = temp_name(w->mtl_path, w, attempt + NN_TEMP_TRIES);
        if (!s) return NULL;
        if (link(w->mtl_path, s) == 0) return s;
        int e = errno;
        free(s);
        if (e != EEXIST) {
            *none = e == ENOENT;
            return NULL;
        }
    }
    return NULL;
}

/* Undoes the MTL's rename when the OBJ could not follow. Best effort (we are
 * failing anyway); without a link to the old MTL the new one is kept rather
 * than leave no MTL where there was one. */
static void restore_mtl(nn_obj_writer *w, const char *bak, int none)
{
    if (bak) rename(bak, w->mtl_path);
    else if (none) unlink(w->mtl_path);
}

/* MTL first, so that whoever sees the new OBJ also finds its materials. */
static int install(nn_obj_writer *w, nn_error *err)
{
    int none;
    char *bak = backup_mtl(w, &none);
    int rc = 0;
    if (rename(w->tmp_mtl, w->mtl_path) != 0) {
        rc = io_error(err, w->mtl_path, errno);
    } else {
        free(w->tmp_mtl);
        w->tmp_mtl = NULL;
        if (rename(w->tmp_obj, w->path) != 0) {
            rc = io_error(err, w->path, errno);
            restore_mtl(w, bak, none);
        } else {
            free(w->tmp_obj);
            w->tmp_obj = NULL;
        }
    }
    if (bak) {
        unlink(bak); /* already gone if it was renamed back */
        free(bak);
    }
    return rc;
}

int nn_obj_commit(nn_obj_writer *w, nn_error *err)
{
    if (!w) return nn_error_set(err, "OBJ output: no writer to commit");
    int rc = finish_file(w, w->path, err);
    if (rc == 0) rc = write_mtl(w, err);
    if (rc == 0) rc = install(w, err);
    writer_free(w); /* unlinks whatever temporaries were not renamed */
    return rc;
}

void nn_obj_abort(nn_obj_writer *w)
{
    if (w) writer_free(w);
}
