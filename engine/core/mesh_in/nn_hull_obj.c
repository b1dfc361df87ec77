/* nn_hull_obj: Wavefront OBJ hulls, a strict reader of the geometry only.
 *
 * Reads `v x y z [w]` and `f` with any number of corners in the forms i, i/t,
 * i//n and i/t/n, indices 1-based or negative (relative to the vertices read
 * so far). Everything else (vt, vn, o, g, s, usemtl, mtllib, l, p, unknown
 * keywords) is skipped: a hull's shape is its positions and faces. A NUL byte
 * means it is not a text file. Messages give the line. */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_hull_read.h"

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

static int line_error(nn_hull_mesh *m, nn_error *err, long line, const char *what)
{
    char where[48];
    snprintf(where, sizeof where, "line %ld: ", line);
    return nn_error_at(err, m->path, where, "%s", what);
}

int nn_hull_read_obj(const char *data, size_t len, nn_hull_mesh *m, nn_error *err)
{
    if (memchr(data, 0, len)) return nn_error_at(err, m->path, "", "a NUL byte: not a text OBJ file");
    char *buf = NULL;
    size_t cap = 0;
    int *idx = NULL;
    size_t cap_idx = 0;
    long line = 0;
    int rc = 0;
    for (size_t at = 0; at < len && !rc;) {
        const char *nl = memchr(data + at, '\n', len - at);
        size_t n = nl ? (size_t)(nl - (data + at)) : len - at;
        line++;
        if (n + 1 > cap) {
            size_t c = cap ? cap : 256;
            while (c < n + 1) c *= 2;
            char *b = realloc(buf, c);
            if (!b) {
                rc = nn_error_at(err, m->path, "", "out of memory");
                break;
            }
            buf = b;
            cap = c;
        }
        memcpy(buf, data + at, n);
        buf[n] = 0;
        at += n + 1;
        char *s = buf;
        while (is_space(*s)) s++;
        if (s[0] == 'v' && is_space(s[1])) {
            double c[3];
            char *e = s + 1;
            for (int k = 0; k < 3; k++) {
                char *q = e;
                errno = 0;
                c[k] = strtod(q, &e);
                if (e == q) {
                    rc = line_error(m, err, line, "a vertex needs three numbers");
                    break;
                }
            }
            if (rc) break;
            if (nn_hull_mesh_vert(m, c[0], c[1], c[2], err)) rc = -1;
        } else if (s[0] == 'f' && is_space(s[1])) {
            size_t k = 0;
            char *e = s + 1;
            for (;;) {
                while (is_space(*e)) e++;
                if (!*e || *e == '#') break;
                char *q = e;
                errno = 0;
                long v = strtol(q, &e, 10);
                if (e == q || errno || v == 0 || v > INT_MAX || v < -(long)INT_MAX) {
                    rc = line_error(m, err, line, "a face corner must be a non-zero vertex index");
                    break;
                }
                /* Texture and normal indices are read past, not used. */
                while (*e && !is_space(*e)) {
                    if (*e != '/' && *e != '-' && (*e < '0' || *e > '9')) {
                        rc = line_error(m, err, line, "a face corner must be i, i/t, i//n or i/t/n");
                        break;
                    }
                    e++;
                }
                if (rc) break;
                long i = v > 0 ? v - 1 : m->nverts + v;
                if (i < 0) {
                    rc = line_error(m, err, line, "a negative index before that many vertices");
                    break;
                }
                if (k == cap_idx) {
                    size_t c = cap_idx ? cap_idx * 2 : 16;
                    int *p = realloc(idx, c * sizeof(int));
                    if (!p) {
                        rc = nn_error_at(err, m->path, "", "out of memory");
                        break;
                    }
                    idx = p;
                    cap_idx = c;
                }
                idx[k++] = (int)i;
                if (k > NN_HULL_MAX_TRIS) {
                    rc = line_error(m, err, line, "a face with too many corners");
                    break;
                }
            }
            if (rc) break;
            if (k < 3) {
                rc = line_error(m, err, line, "a face needs at least 3 corners");
                break;
            }
            if (nn_hull_mesh_face(m, idx, (int)k, err)) rc = -1;
        }
    }
    free(buf);
    free(idx);
    if (rc) return -1;
    return nn_hull_mesh_check(m, err);
}
