#include "nn_spool.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nn_signal.h"

#define NN_SPOOL_BUF ((size_t)1 << 20)

struct nn_spool {
    char *path; /* the output it serves, for messages */
    int fd;
    int werr;   /* errno of the first failure */
    uint64_t size;
    unsigned char *buf;
    size_t len;
};

/* "<dir>/.<base>.spool.XXXXXX": hidden like the writers' temporaries. */
static char *spool_template(const char *path)
{
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    size_t dir = (size_t)(base - path);
    size_t n = dir + 1 + strlen(base) + sizeof ".spool.XXXXXX";
    char *s = malloc(n);
    if (s) snprintf(s, n, "%.*s.%s.spool.XXXXXX", (int)dir, path, base);
    return s;
}

nn_spool *nn_spool_open(const char *path, nn_error *err)
{
    nn_spool *s = calloc(1, sizeof *s);
    char *tmpl = spool_template(path);
    if (s) s->fd = -1;
    if (!s || !tmpl || !(s->path = strdup(path)) || !(s->buf = malloc(NN_SPOOL_BUF))) {
        free(tmpl);
        nn_spool_free(s);
        return nn_error_set(err, "%s: out of memory", path), NULL;
    }
    nn_signal_hold(); /* no signal between the name and its unlink */
    s->fd = mkstemp(tmpl);
    int e = errno;
    if (s->fd >= 0) unlink(tmpl); /* anonymous from here on: gone when closed */
    nn_signal_release();
    free(tmpl);
    if (s->fd < 0) {
        nn_spool_free(s);
        return nn_file_error(err, path, e), NULL;
    }
    return s;
}

static void flush(nn_spool *s)
{
    if (!s->werr && s->len) s->werr = nn_file_write_all(s->fd, s->buf, s->len);
    s->len = 0;
}

void nn_spool_put(nn_spool *s, const void *p, size_t n)
{
    s->size += n;
    if (s->werr) return;
    if (s->len + n > NN_SPOOL_BUF) flush(s);
    if (n > NN_SPOOL_BUF) {
        if (!s->werr) s->werr = nn_file_write_all(s->fd, p, n);
        return;
    }
    memcpy(s->buf + s->len, p, n);
    s->len += n;
}

void nn_spool_u32(nn_spool *s, uint32_t x)
{
    unsigned char b[4] = {(unsigned char)x, (unsigned char)(x >> 8), (unsigned char)(x >> 16),
                          (unsigned char)(x >> 24)};
    if (s->len + 4 <= NN_SPOOL_BUF) {
        memcpy(s->buf + s->len, b, 4);
        s->len += 4;
        s->size += 4;
    } else nn_spool_put(s, b, 4);
}

void nn_spool_f32(nn_spool *s, float x)
{
    uint32_t u;
    memcpy(&u, &x, 4);
    nn_spool_u32(s, u);
}

void nn_spool_u8(nn_spool *s, uint8_t x) { nn_spool_put(s, &x, 1); }

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
/* The host's own layout is the file's: one copy for the lot. */
void nn_spool_u32s(nn_spool *s, const uint32_t *p, size_t n) { nn_spool_put(s, p, 4 * n); }
void nn_spool_f32s(nn_spool *s, const float *p, size_t n) { nn_spool_put(s, p, 4 * n); }
#else
void nn_spool_u32s(nn_spool *s, const uint32_t *p, size_t n)
{
    for (size_t i = 0; i < n; i++) nn_spool_u32(s, p[i]);
}
void nn_spool_f32s(nn_spool *s, const float *p, size_t n)
{
    for (size_t i = 0; i < n; i++) nn_spool_f32(s, p[i]);
}
#endif

uint64_t nn_spool_size(const nn_spool *s) { return s->size; }

int nn_spool_check(const nn_spool *s, nn_error *err)
{
    return s->werr ? nn_file_error(err, s->path, s->werr) : 0;
}

int nn_spool_copy(nn_spool *s, nn_file *out, nn_error *err)
{
    flush(s);
    if (nn_spool_check(s, err)) return -1;
    if (lseek(s->fd, 0, SEEK_SET) != 0) return nn_file_error(err, s->path, errno);
    for (uint64_t left = s->size; left > 0;) {
        ssize_t k = read(s->fd, s->buf, left < NN_SPOOL_BUF ? (size_t)left : NN_SPOOL_BUF);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) return nn_file_error(err, s->path, k < 0 ? errno : EIO);
        nn_file_put(out, (const char *)s->buf, (size_t)k);
        left -= (uint64_t)k;
    }
    return nn_file_check(out, err);
}

void nn_spool_free(nn_spool *s)
{
    if (!s) return;
    if (s->fd >= 0) close(s->fd);
    free(s->buf);
    free(s->path);
    free(s);
}
