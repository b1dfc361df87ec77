/* nn_hull_ply: PLY hulls, ascii and binary (little and big endian), as
 * Blender, MeshLab and others write them.
 *
 * Reads the header's elements and properties of every type; takes x, y, z of
 * `vertex` and the list `vertex_indices` (or `vertex_index`) of `face`, and
 * reads past every other element and property. Counts are checked against
 * the limits and against what the data could hold before anything is
 * allocated, so a header that declares 10^8 faces costs nothing. */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_hull_read.h"

#define MAX_HEADER 65536
#define MAX_ELEMS 64
#define MAX_PROPS 64
#define MAX_OTHER ((unsigned long long)1 << 26) /* rows of an element we only skip */

enum fmt { ASCII, LE, BE };
enum ty { T_NONE, T_I8, T_U8, T_I16, T_U16, T_I32, T_U32, T_F32, T_F64 };

typedef struct prop {
    int type;       /* of the value, or of a list's items */
    int count_type; /* a list's count, T_NONE for a scalar */
    char name[64];
} prop;

typedef struct elem {
    char name[64];
    unsigned long long count;
    prop props[MAX_PROPS];
    int nprops;
} elem;

typedef struct rd {
    const unsigned char *p, *end;
    int fmt;
    nn_hull_mesh *m;
    nn_error *err;
} rd;

static int ty_of(const char *s)
{
    static const struct { const char *name; int ty; } T[] = {
        {"char", T_I8},    {"int8", T_I8},     {"uchar", T_U8},   {"uint8", T_U8},     {"short", T_I16},
        {"int16", T_I16},  {"ushort", T_U16},  {"uint16", T_U16}, {"int", T_I32},      {"int32", T_I32},
        {"uint", T_U32},   {"uint32", T_U32},  {"float", T_F32},  {"float32", T_F32},  {"double", T_F64},
        {"float64", T_F64},
    };
    for (size_t i = 0; i < sizeof T / sizeof T[0]; i++)
        if (!strcmp(s, T[i].name)) return T[i].ty;
    return T_NONE;
}

static int ty_size(int t)
{
    static const int S[] = {0, 1, 1, 2, 2, 4, 4, 4, 8};
    return S[t];
}

static int fail(rd *r, const char *what)
{
    return nn_error_at(r->err, r->m->path, "", "%s", what);
}

/* One value as a double; for ascii, one whitespace-separated token. */
static int value(rd *r, int t, double *out)
{
    if (r->fmt == ASCII) {
        while (r->p < r->end && (*r->p == ' ' || *r->p == '\t' || *r->p == '\r' || *r->p == '\n')) r->p++;
        char tok[64];
        size_t n = 0;
        while (r->p < r->end && !(*r->p == ' ' || *r->p == '\t' || *r->p == '\r' || *r->p == '\n')) {
            if (n + 1 >= sizeof tok) return fail(r, "a number too long in the data");
            tok[n++] = (char)*r->p++;
        }
        if (!n) return fail(r, "the data ends before the header's counts are read");
        tok[n] = 0;
        char *e;
        *out = strtod(tok, &e);
        if (*e) return fail(r, "not a number in the data");
        return 0;
    }
    int sz = ty_size(t);
    if (r->end - r->p < sz) return fail(r, "the data ends before the header's counts are read");
    unsigned char b[8];
    for (int i = 0; i < sz; i++) b[i] = r->p[r->fmt == LE ? i : sz - 1 - i];
    r->p += sz;
    switch (t) {
    case T_I8: *out = (int8_t)b[0]; break;
    case T_U8: *out = b[0]; break;
    case T_I16: { int16_t v; memcpy(&v, b, 2); *out = v; break; }
    case T_U16: { uint16_t v; memcpy(&v, b, 2); *out = v; break; }
    case T_I32: { int32_t v; memcpy(&v, b, 4); *out = v; break; }
    case T_U32: { uint32_t v; memcpy(&v, b, 4); *out = v; break; }
    case T_F32: { float v; memcpy(&v, b, 4); *out = v; break; }
    default: { double v; memcpy(&v, b, 8); *out = v; break; }
    }
    return 0;
}

/* The least bytes one row of e takes, to check a count against the data. */
static unsigned long long row_min(const elem *e, int fmt)
{
    unsigned long long n = 0;
    for (int i = 0; i < e->nprops; i++)
        n += fmt == ASCII ? 2 : (unsigned long long)ty_size(e->props[i].count_type ? e->props[i].count_type : e->props[i].type);
    return n;
}

static int parse_header(const unsigned char *data, size_t len, elem *el, int *nel, int *fmt, size_t *body, nn_hull_mesh *m,
                        nn_error *err)
{
    size_t hl = len < MAX_HEADER ? len : MAX_HEADER;
    if (hl < 4 || memcmp(data, "ply", 3) || (data[3] != '\n' && data[3] != '\r'))
        return nn_error_at(err, m->path, "", "not a PLY file (no 'ply' line)");
    char line[256];
    size_t at = 0;
    int lineno = 0, have_fmt = 0;
    *nel = 0;
    for (;;) {
        size_t n = 0;
        while (at < hl && data[at] != '\n') {
            if (n + 1 < sizeof line) line[n++] = (char)data[at];
            at++;
        }
        if (at >= hl) return nn_error_at(err, m->path, "", "no 'end_header' in the first %d bytes", MAX_HEADER);
        at++;
        lineno++;
        if (n && line[n - 1] == '\r') n--;
        line[n] = 0;
        char where[32];
        snprintf(where, sizeof where, "header line %d: ", lineno);
        char w[4][64] = {{0}};
        int nw = sscanf(line, "%63s %63s %63s %63s", w[0], w[1], w[2], w[3]);
        if (lineno == 1) continue;
        if (nw <= 0 || !strcmp(w[0], "comment") || !strcmp(w[0], "obj_info")) continue;
        if (!strcmp(w[0], "end_header")) break;
        if (!strcmp(w[0], "format")) {
            if (!strcmp(w[1], "ascii")) *fmt = ASCII;
            else if (!strcmp(w[1], "binary_little_endian")) *fmt = LE;
            else if (!strcmp(w[1], "binary_big_endian")) *fmt = BE;
            else return nn_error_at(err, m->path, where, "unknown format '%s'", w[1]);
            have_fmt = 1;
        } else if (!strcmp(w[0], "element")) {
            if (*nel >= MAX_ELEMS) return nn_error_at(err, m->path, where, "more than %d elements", MAX_ELEMS);
            elem *e = &el[(*nel)++];
            memset(e, 0, sizeof *e);
            char *end;
            errno = 0;
            e->count = strtoull(w[2], &end, 10);
            if (nw < 3 || *end || errno || w[2][0] == '-')
                return nn_error_at(err, m->path, where, "an element needs a name and a count");
            snprintf(e->name, sizeof e->name, "%s", w[1]);
        } else if (!strcmp(w[0], "property")) {
            if (!*nel) return nn_error_at(err, m->path, where, "a property before any element");
            elem *e = &el[*nel - 1];
            if (e->nprops >= MAX_PROPS) return nn_error_at(err, m->path, where, "more than %d properties", MAX_PROPS);
            prop *p = &e->props[e->nprops++];
            memset(p, 0, sizeof *p);
            if (!strcmp(w[1], "list")) {
                if (nw < 4 || !(p->count_type = ty_of(w[2])) || !(p->type = ty_of(w[3])) || p->count_type >= T_F32)
                    return nn_error_at(err, m->path, where, "a list property needs an integer count type and an item type");
                char name[64] = {0};
                if (sscanf(line, "%*s %*s %*s %*s %63s", name) != 1)
                    return nn_error_at(err, m->path, where, "a list property needs a name");
                snprintf(p->name, sizeof p->name, "%s", name);
            } else {
                if (nw < 3 || !(p->type = ty_of(w[1])))
                    return nn_error_at(err, m->path, where, "unknown property type '%s'", w[1]);
                snprintf(p->name, sizeof p->name, "%s", w[2]);
            }
        } else {
            return nn_error_at(err, m->path, where, "unknown header keyword '%s'", w[0]);
        }
    }
    if (!have_fmt) return nn_error_at(err, m->path, "", "no 'format' line in the header");
    *body = at;
    return 0;
}

int nn_hull_read_ply(const unsigned char *data, size_t len, nn_hull_mesh *m, nn_error *err)
{
    elem *els = calloc(MAX_ELEMS, sizeof *els); /* large; kept off the stack */
    if (!els) return nn_error_at(err, m->path, "", "out of memory");
    int nel = 0, fmt = ASCII, rc = 0;
    size_t body = 0;
    int *idx = NULL;
    if (parse_header(data, len, els, &nel, &fmt, &body, m, err)) {
        free(els);
        return -1;
    }
    /* Counts against the limits and against the bytes there are, before anything is allocated. */
    unsigned long long room = len - body;
    int have_v = 0, have_f = 0;
    for (int i = 0; i < nel && !rc; i++) {
        elem *e = &els[i];
        int is_v = !strcmp(e->name, "vertex"), is_f = !strcmp(e->name, "face");
        unsigned long long lim = is_v ? NN_HULL_MAX_VERTS : is_f ? NN_HULL_MAX_TRIS : MAX_OTHER;
        if (e->count > lim)
            rc = nn_error_at(err, m->path, "", "element '%s': %llu rows, more than the limit of %llu", e->name, e->count, lim);
        else if (e->count && !e->nprops)
            rc = nn_error_at(err, m->path, "", "element '%s': rows with no properties", e->name);
        else if (e->count * row_min(e, fmt) > room)
            rc = nn_error_at(err, m->path, "", "element '%s': %llu rows declared, more than the data holds", e->name, e->count);
        have_v |= is_v;
        have_f |= is_f;
    }
    if (!rc && (!have_v || !have_f)) rc = nn_error_at(err, m->path, "", "no %s element: not a mesh", have_v ? "face" : "vertex");
    rd r = {.p = data + body, .end = data + len, .fmt = fmt, .m = m, .err = err};
    size_t cap_idx = 0;
    for (int i = 0; i < nel && !rc; i++) {
        elem *e = &els[i];
        int is_v = !strcmp(e->name, "vertex"), is_f = !strcmp(e->name, "face");
        int px = -1, py = -1, pz = -1, pl = -1;
        for (int k = 0; k < e->nprops; k++) {
            const prop *p = &e->props[k];
            if (is_v && !p->count_type && !strcmp(p->name, "x")) px = k;
            if (is_v && !p->count_type && !strcmp(p->name, "y")) py = k;
            if (is_v && !p->count_type && !strcmp(p->name, "z")) pz = k;
            if (is_f && p->count_type && (!strcmp(p->name, "vertex_indices") || !strcmp(p->name, "vertex_index"))) pl = k;
        }
        if (is_v && (px < 0 || py < 0 || pz < 0)) {
            rc = nn_error_at(err, m->path, "", "element 'vertex' has no x, y and z");
            break;
        }
        if (is_f && pl < 0) {
            rc = nn_error_at(err, m->path, "", "element 'face' has no list 'vertex_indices'");
            break;
        }
        for (unsigned long long row = 0; row < e->count && !rc; row++) {
            double xyz[3] = {0};
            for (int k = 0; k < e->nprops && !rc; k++) {
                const prop *p = &e->props[k];
                double v;
                if (!p->count_type) {
                    if (value(&r, p->type, &v)) { rc = -1; break; }
                    if (k == px) xyz[0] = v;
                    if (k == py) xyz[1] = v;
                    if (k == pz) xyz[2] = v;
                    continue;
                }
                if (value(&r, p->count_type, &v)) { rc = -1; break; }
                if (!(v >= 0) || v > (double)(r.end - r.p) / (fmt == ASCII ? 2 : ty_size(p->type)) || v > NN_HULL_MAX_TRIS) {
                    rc = fail(&r, "a list longer than the data holds");
                    break;
                }
                size_t n = (size_t)v;
                if (k == pl && n > cap_idx) {
                    int *q = realloc(idx, n * sizeof(int));
                    if (!q) { rc = fail(&r, "out of memory"); break; }
                    idx = q;
                    cap_idx = n;
                }
                for (size_t j = 0; j < n && !rc; j++) {
                    if (value(&r, p->type, &v)) { rc = -1; break; }
                    if (k == pl) {
                        if (!(v >= 0 && v < NN_HULL_MAX_VERTS) || v != (double)(long long)v) {
                            char where[48];
                            snprintf(where, sizeof where, "face %llu: ", row + 1);
                            rc = nn_error_at(err, m->path, where, "vertex index %g out of range", v);
                            break;
                        }
                        idx[j] = (int)v;
                    }
                }
                /* Points and edges written as faces carry no surface. */
                if (!rc && k == pl && n >= 3 && nn_hull_mesh_face(m, idx, (int)n, err)) rc = -1;
            }
            if (!rc && is_v && nn_hull_mesh_vert(m, xyz[0], xyz[1], xyz[2], err)) rc = -1;
        }
    }
    free(idx);
    free(els);
    if (rc) return -1;
    return nn_hull_mesh_check(m, err);
}
