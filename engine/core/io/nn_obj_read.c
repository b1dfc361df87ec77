/* nn_obj_read: an OBJ read back into triangles (nn_tris.h), for previews —
 * what nurnie writes and what other tools write alike: v and f lines
 * (polygons as fans), usemtl names matched to Kd in the file's mtllib; and
 * the same triangles from a chunk in memory, as they will read back.
 *
 * The file is mapped and cut into ranges of whole lines, parsed on the worker
 * pool; each range's vertices, triangles and materials are its own until the
 * ranges are joined in file order, on the calling thread, which is where an
 * index gets its vertex count and a material its number. The ranges depend on
 * the file only, so the triangles are the same whatever the thread count. */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nn_file.h"
#include "nn_fmt.h"
#include "nn_keep.h"
#include "nn_numscan.h"
#include "nn_obj.h"
#include "nn_pool.h"

/* An unnamed material, and one its MTL leaves out: the renderer's grey. */
#define BASE_GREY 0.80f

#define MAX_MATERIALS 65535 /* triangle materials are 16 bits */

/* Bytes of text a range starts with (it ends at the next line's start): big
 * enough that joining ranges is cheap beside parsing them, small enough that
 * the ranges in flight (twice the threads) hold little memory. */
#define RANGE_BYTES ((size_t)8 << 20)

/* ---- the file's text --------------------------------------------------------- */

/* Reads a whole file, NUL-terminated (for the MTL, and for what cannot be
 * mapped: a pipe). NULL with err naming it. */
static char *slurp(const char *path, size_t *len, nn_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f) return nn_file_error(err, path, errno), NULL;
    char *buf = NULL;
    size_t n = 0, cap = 0;
    int e = 0;
    for (;;) {
        if (cap - n < 65536) {
            size_t nc = cap ? 2 * cap : (size_t)1 << 20;
            char *b = realloc(buf, nc + 1);
            if (!b) {
                e = ENOMEM;
                break;
            }
            buf = b, cap = nc;
        }
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0) {
            if (ferror(f)) e = errno ? errno : EIO;
            break;
        }
    }
    fclose(f);
    if (e) {
        free(buf);
        return nn_file_error(err, path, e), NULL;
    }
    buf[n] = 0;
    if (len) *len = n;
    return buf;
}

typedef struct text {
    const char *p;
    size_t len;
    int mapped; /* else malloc'd */
} text;

/* The OBJ mapped read-only, or read when it cannot be (a pipe); an empty file
 * is an empty text, which has no faces. */
static int text_open(text *t, const char *path, nn_error *err)
{
    memset(t, 0, sizeof *t);
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) return nn_file_error(err, path, errno);
    struct stat st;
    if (fstat(fd, &st) != 0) {
        int e = errno;
        close(fd);
        return nn_file_error(err, path, e);
    }
    if (S_ISDIR(st.st_mode)) {
        close(fd);
        return nn_file_error(err, path, EISDIR);
    }
    if (S_ISREG(st.st_mode) && st.st_size > 0) {
        void *p = mmap(NULL, (size_t)st.st_size, PROT_READ, MAP_PRIVATE, fd, 0);
        if (p != MAP_FAILED) {
            close(fd);
            /* Parsed front to back, each range by one thread. */
            posix_madvise(p, (size_t)st.st_size, POSIX_MADV_SEQUENTIAL);
            *t = (text){.p = p, .len = (size_t)st.st_size, .mapped = 1};
            return 0;
        }
    }
    close(fd);
    char *buf = slurp(path, &t->len, err);
    if (!buf) return -1;
    t->p = buf;
    return 0;
}

static void text_close(text *t)
{
    if (t->mapped) munmap((void *)t->p, t->len);
    else free((void *)t->p);
}

/* ---- one range of lines, on a worker ------------------------------------------- */

/* What a range holds, before it knows how many vertices come before it.
 * Indices are stored as the file's absolute ones (0-based); a negative one,
 * relative to the range's own vertices, is stored as that and listed in
 * `rel`, to get the range's first vertex number added at the join. */
typedef struct range {
    float *pos;
    size_t nverts, cap_pos;
    uint32_t *tri;
    uint16_t *mat; /* range materials: 0 is the one in use where the range starts */
    size_t ntris, cap_tri, cap_mat;
    size_t *rel; /* positions in tri of range-relative corners */
    size_t nrel, cap_rel;
    /* Every corner is valid when max_ahead < the vertices before the range and
     * min_back >= -(that): absolute corners' index minus the range's vertices
     * so far, and relative corners' range-relative index. */
    int64_t max_ahead, min_back;
    char **names; /* range material k + 1 */
    size_t nnames, cap_names;
    int cur;      /* the range material in use at its end */
    char *mtllib; /* the range's first mtllib, when has_mtllib */
    int has_mtllib;
    size_t lines; /* newlines in the range */
    int bad;      /* a line is wrong: the join parses the range again to name it */
    int oom;
} range;

/* What a line's check says, when the join parses a range again knowing the
 * vertices before it (`base`). */
typedef struct check {
    int64_t base;
    const char *why; /* the first wrong line's fault, else NULL */
    char detail[96];
} check;

static void range_free(range *r)
{
    free(r->pos);
    free(r->tri);
    free(r->mat);
    free(r->rel);
    for (size_t i = 0; i < r->nnames; i++) free(r->names[i]);
    free(r->names);
    free(r->mtllib);
    memset(r, 0, sizeof *r);
}

/* Grows *p (of elem-sized items) to hold at least `need`; -1 out of memory. */
static int grow(void *p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap) return 0;
    size_t nc = *cap ? *cap : 4096;
    while (nc < need) nc *= 2;
    void *q = realloc(*(void **)p, nc * elem);
    if (!q) return -1;
    *(void **)p = q;
    *cap = nc;
    return 0;
}

static int is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

static const char *skip_blank(const char *s, const char *e)
{
    while (s < e && is_blank(*s)) s++;
    return s;
}

/* `word` and a blank start [s, e): the rest, else NULL. */
static const char *keyword(const char *s, const char *e, const char *word, size_t n)
{
    if ((size_t)(e - s) <= n || memcmp(s, word, n) != 0) return NULL;
    return s[n] == ' ' || s[n] == '\t' ? s + n : NULL;
}

/* The rest of the line, trimmed, up to a comment, as a new string. */
static char *line_word(const char *s, const char *e)
{
    s = skip_blank(s, e);
    const char *hash = s < e ? memchr(s, '#', (size_t)(e - s)) : NULL;
    if (hash) e = hash;
    while (e > s && is_blank(e[-1])) e--;
    char *w = malloc((size_t)(e - s) + 1);
    if (w) memcpy(w, s, (size_t)(e - s)), w[e - s] = 0;
    return w;
}

/* A faulty line: with a check, its fault; -1 either way. */
static int fault(check *c, const char *why)
{
    if (c) c->why = why;
    return -1;
}

/* Where the line at s ends: its newline, or e. */
static const char *line_end(const char *s, const char *e)
{
    if (s < e && *s == '\n') return s;
    const char *nl = s < e ? memchr(s, '\n', (size_t)(e - s)) : NULL;
    return nl ? nl : e;
}

/* The v and f lines are parsed up to their newline, which they find
 * themselves (e may be further: the range's end), and *le is set to it. The
 * other lines are given their end. 0, -1 malformed, -2 out of memory (the same
 * below). */
static int parse_v(range *r, const char *s, const char *e, check *c, const char **le)
{
    float xyz[3];
    for (int k = 0; k < 3; k++) {
        s = skip_blank(s, e);
        if (s == e || *s == '#' || *s == '\n') return fault(c, "fewer than 3 coordinates");
        if (!(s = nn_scan_float(s, e, &xyz[k]))) return fault(c, "a coordinate is not a number");
        if (!isfinite(xyz[k])) return fault(c, "a coordinate is not a finite number");
    }
    *le = line_end(s, e); /* past a w, or anything: only 3 are read */
    if (grow(&r->pos, &r->cap_pos, 3 * (r->nverts + 1), sizeof(float))) return -2;
    memcpy(r->pos + 3 * r->nverts++, xyz, sizeof xyz);
    return 0;
}

/* A corner's index as stored, and whether it is range-relative. */
typedef struct corner {
    uint32_t ix;
    int rel;
} corner;

/* One face corner: "i", "i/t", "i//n" or "i/t/n"; a negative i counts back.
 * Without a check, what cannot be judged before the join is noted. */
static int parse_corner(range *r, const char **sp, const char *e, corner *out, check *c)
{
    long long i;
    const char *s = nn_scan_llong(*sp, e, &i);
    if (!s || (s < e && *s != '/' && !is_blank(*s) && *s != '\n')) return fault(c, "a corner is not a vertex index");
    while (s < e && !is_blank(*s) && *s != '\n') s++;
    *sp = s;
    int64_t n = (int64_t)r->nverts; /* this range's vertices so far */
    if (c) {
        int64_t all = c->base + n;
        if (i < 0) i += all + 1;
        if (i < 1 || i > all) {
            snprintf(c->detail, sizeof c->detail, "index %lld with %lld vertices so far", i < 1 ? i - all - 1 : i,
                     (long long)all);
            return fault(c, "a corner's vertex is not there");
        }
    }
    if (i == 0 || i > (long long)UINT32_MAX - 1) return fault(c, "a corner's vertex is not there");
    if (i > 0) {
        int64_t ahead = (int64_t)(i - 1) - n;
        if (ahead > r->max_ahead) r->max_ahead = ahead;
        *out = (corner){(uint32_t)(i - 1), 0};
    } else {
        if (i < -(long long)UINT32_MAX) return fault(c, "a corner's vertex is not there");
        int64_t back = n + i;
        if (back < r->min_back) r->min_back = back;
        *out = (corner){(uint32_t)back, 1}; /* modulo 2^32: the join adds the base */
    }
    return 0;
}

static int add_tri(range *r, const corner *a, const corner *b, const corner *c)
{
    if (grow(&r->tri, &r->cap_tri, 3 * (r->ntris + 1), sizeof(uint32_t)) ||
        grow(&r->mat, &r->cap_mat, r->ntris + 1, sizeof(uint16_t)))
        return -2;
    uint32_t *t = r->tri + 3 * r->ntris;
    const corner *k[3] = {a, b, c};
    for (int j = 0; j < 3; j++) {
        t[j] = k[j]->ix;
        if (!k[j]->rel) continue;
        if (grow(&r->rel, &r->cap_rel, r->nrel + 1, sizeof *r->rel)) return -2;
        r->rel[r->nrel++] = 3 * r->ntris + (size_t)j;
    }
    r->mat[r->ntris++] = (uint16_t)r->cur;
    return 0;
}

/* Polygons become fans around their first corner. */
static int parse_f(range *r, const char *s, const char *e, check *c, const char **le)
{
    corner first = {0}, prev = {0}, cur;
    int n = 0;
    for (;; n++) {
        s = skip_blank(s, e);
        if (s == e || *s == '\n') break;
        if (*s == '#') {
            s = line_end(s, e);
            break;
        }
        int rc = parse_corner(r, &s, e, &cur, c);
        if (rc) return rc;
        if (n == 0) first = cur;
        else if (n >= 2 && (rc = add_tri(r, &first, &prev, &cur))) return rc;
        prev = cur;
    }
    *le = s;
    return n >= 3 ? 0 : fault(c, "fewer than 3 corners");
}

static int parse_usemtl(range *r, const char *s, const char *e, check *c)
{
    char *name = line_word(s, e);
    if (!name) return -2;
    for (size_t i = 0; i < r->nnames; i++)
        if (strcmp(r->names[i], name) == 0) {
            free(name);
            r->cur = (int)i + 1;
            return 0;
        }
    if (r->nnames >= MAX_MATERIALS) return free(name), fault(c, "more than 65535 materials");
    if (grow(&r->names, &r->cap_names, r->nnames + 1, sizeof *r->names)) return free(name), -2;
    r->names[r->nnames++] = name;
    r->cur = (int)r->nnames;
    return 0;
}

/* Any line but v and f, [s, e) without its newline. */
static int parse_other(range *r, const char *s, const char *e, check *c)
{
    const char *rest;
    switch (*s) {
    case 'u':
        return (rest = keyword(s, e, "usemtl", 6)) ? parse_usemtl(r, rest, e, c) : 0;
    case 'm':
        if (!(rest = keyword(s, e, "mtllib", 6)) || r->has_mtllib) return 0;
        r->has_mtllib = 1;
        return (r->mtllib = line_word(rest, e)) ? 0 : -2;
    default:
        return 0; /* vt, vn, o, g, s, l, comments: not needed for a preview */
    }
}

static const char NUL_FAULT[] = "a NUL byte: not a text OBJ file";

/* Where range k of the text begins: at a line's start, `bytes` apart. */
static size_t range_start(const text *t, size_t bytes, size_t k)
{
    if (k == 0) return 0;
    if (k > t->len / bytes) return t->len;
    size_t at = k * bytes;
    const char *nl = memchr(t->p + at - 1, '\n', t->len - at + 1);
    return nl ? (size_t)(nl - t->p) + 1 : t->len;
}

/* The line at s, up to e (its end, or further); *le set to its end. */
static int parse_line(range *r, const char *s, const char *e, check *c, const char **le)
{
    s = skip_blank(s, e);
    if (e - s > 1 && (s[1] == ' ' || s[1] == '\t')) {
        if (*s == 'v') return parse_v(r, s + 1, e, c, le);
        if (*s == 'f') return parse_f(r, s + 1, e, c, le);
    }
    *le = line_end(s, e);
    return s < *le ? parse_other(r, s, *le, c) : 0;
}

/* Parses range [b, e) of the text: 0, -1 a wrong line, -2 out of memory.
 * With a check, line by line, stopping at the first wrong line, whose number
 * within the range (from 1) is put in *line; without, a range with a NUL is
 * wrong whatever its lines. */
static int parse_range(range *r, const char *b, const char *e, check *c, size_t *line)
{
    r->max_ahead = INT64_MIN, r->min_back = INT64_MAX;
    const char *nul = memchr(b, 0, (size_t)(e - b));
    if (nul && !c) return -1;
    size_t n = 0;
    for (const char *s = b; s < e; n++) {
        const char *le, *stop = c ? line_end(s, e) : e;
        if (nul && stop >= nul) { /* a text file has none */
            *line = n + 1;
            return fault(c, NUL_FAULT);
        }
        int rc = parse_line(r, s, stop, c, &le);
        if (rc) {
            if (line) *line = n + 1;
            return rc;
        }
        if (le == e) break;
        s = le + 1;
        r->lines++;
    }
    return 0;
}

typedef struct reader {
    const text *t;
    size_t range_bytes, nranges;
    /* the join's running state */
    nn_tris_acc acc;      /* the triangles so far, materials by name */
    uint64_t nverts;      /* vertices of the ranges joined */
    size_t lines;         /* their newlines */
    int cur;              /* the material in use after them */
    char *mtllib;         /* the file's first mtllib, once seen */
    int has_mtllib;
    const char *path;
    nn_error *err;
} reader;

static int work_range(void *ctx, int job, void *out)
{
    reader *d = ctx;
    range *r = out;
    size_t b = range_start(d->t, d->range_bytes, (size_t)job), e = range_start(d->t, d->range_bytes, (size_t)job + 1);
    /* Room for what lines of 40 bytes would hold, so that a range of nurnie's
     * (120 bytes a vertex, 80 a triangle) need not grow. */
    size_t guess = (e - b) / 40 + 1;
    if (grow(&r->pos, &r->cap_pos, 3 * guess, sizeof(float)) || grow(&r->tri, &r->cap_tri, 3 * guess, sizeof(uint32_t)) ||
        grow(&r->mat, &r->cap_mat, guess, sizeof(uint16_t))) {
        r->oom = 1;
        return 0;
    }
    int rc = parse_range(r, d->t->p + b, d->t->p + e, NULL, NULL);
    if (rc == -2) r->oom = 1;
    else if (rc) r->bad = 1;
    return 0;
}

static void discard_range(void *ctx, int job, void *out)
{
    (void)ctx, (void)job;
    range_free(out);
}

/* The range parsed again, knowing the vertices before it, to name its first
 * wrong line. */
static int name_fault(reader *d, int job)
{
    range r;
    memset(&r, 0, sizeof r);
    check c = {.base = (int64_t)d->nverts};
    size_t b = range_start(d->t, d->range_bytes, (size_t)job), e = range_start(d->t, d->range_bytes, (size_t)job + 1), line = 0;
    int rc = parse_range(&r, d->t->p + b, d->t->p + e, &c, &line);
    range_free(&r);
    if (rc == -2 || !c.why) return nn_error_set(d->err, "%s: out of memory", d->path);
    const char *s = d->t->p + b; /* the line's first word, for the message */
    for (size_t i = 1; i < line; i++) s = memchr(s, '\n', (size_t)(d->t->p + e - s)) + 1;
    const char *le = memchr(s, '\n', (size_t)(d->t->p + e - s));
    s = skip_blank(s, le ? le : d->t->p + e);
    const char *kind = *s == 'v' ? "v" : *s == 'f' ? "f" : NULL;
    if (c.why == NUL_FAULT) kind = NULL; /* no line of any kind */
    char what[128];
    if (kind) snprintf(what, sizeof what, "malformed %s line: ", kind);
    else what[0] = 0;
    return nn_error_set(d->err, "%s:%zu: %s%s%s%s%s", d->path, d->lines + line, what, c.why, c.detail[0] ? " (" : "",
                        c.detail, c.detail[0] ? ")" : "");
}

static int grey_material(nn_tris_acc *a, const char *name)
{
    static const float grey[3] = {BASE_GREY, BASE_GREY, BASE_GREY};
    return nn_tris_acc_material(a, name, grey);
}

/* Range `job` appended to the triangles so far, in file order. */
static int join_range(void *ctx, int job, void *out)
{
    reader *d = ctx;
    range *r = out;
    int rc = 0;
    if (r->oom) rc = nn_error_set(d->err, "%s: out of memory", d->path);
    else if (r->bad || r->max_ahead >= (int64_t)d->nverts || r->min_back < -(int64_t)d->nverts)
        rc = name_fault(d, job);
    else if (d->nverts + r->nverts >= UINT32_MAX || d->acc.t.ntris + r->ntris >= UINT32_MAX)
        rc = nn_error_set(d->err, "%s: more than 2^32 vertices or triangles", d->path);
    /* The range's materials, numbered in the order the file names them. */
    uint16_t *ids = rc ? NULL : malloc(sizeof *ids * (r->nnames + 1));
    if (!rc && !ids) rc = nn_error_set(d->err, "%s: out of memory", d->path);
    if (!rc) ids[0] = (uint16_t)d->cur;
    for (size_t i = 0; !rc && i < r->nnames; i++) {
        int id = grey_material(&d->acc, r->names[i]);
        if (id < 0) rc = nn_error_set(d->err, "%s: out of memory or more than 65535 materials", d->path);
        else ids[i + 1] = (uint16_t)id;
    }
    uint32_t first;
    uint16_t *mat = NULL;
    float *pos = NULL;
    uint32_t *tri = NULL;
    if (!rc && ((r->nverts && !(pos = nn_tris_acc_verts(&d->acc, r->nverts, &first))) ||
                (r->ntris && !(tri = nn_tris_acc_tris(&d->acc, r->ntris, &mat)))))
        rc = nn_error_set(d->err, "%s: out of memory", d->path);
    if (!rc) {
        if (pos) memcpy(pos, r->pos, sizeof(float) * 3 * r->nverts);
        if (tri) memcpy(tri, r->tri, sizeof(uint32_t) * 3 * r->ntris);
        for (size_t i = 0; i < r->nrel; i++) tri[r->rel[i]] += (uint32_t)d->nverts;
        for (size_t i = 0; i < r->ntris; i++) mat[i] = ids[r->mat[i]];
        d->cur = ids[r->cur];
        d->nverts += r->nverts;
        d->lines += r->lines;
        if (!d->has_mtllib && r->has_mtllib) {
            d->has_mtllib = 1;
            d->mtllib = r->mtllib;
            r->mtllib = NULL;
        }
    }
    free(ids);
    range_free(r);
    return rc ? -1 : 0;
}

/* ---- MTL: Kd of the materials the OBJ uses --------------------------------- */

/* The mtllib path, relative to the OBJ's folder. */
static char *mtl_path(const char *obj_path, const char *lib)
{
    const char *slash = strrchr(obj_path, '/');
    size_t dir = lib[0] == '/' || !slash ? 0 : (size_t)(slash - obj_path) + 1;
    char *p = malloc(dir + strlen(lib) + 1);
    if (p) memcpy(p, obj_path, dir), strcpy(p + dir, lib);
    return p;
}

static int find_material(const nn_tris_acc *a, const char *name)
{
    for (int i = 0; i < a->t.nmaterials; i++)
        if (strcmp(a->names[i], name) == 0) return i;
    return -1;
}

/* Best effort: a missing or odd MTL leaves the model grey, as promised. */
static void read_mtl(nn_tris_acc *a, const char *obj_path, const char *lib)
{
    if (!lib || !*lib) return;
    char *path = mtl_path(obj_path, lib);
    size_t len = 0;
    char *text = path ? slurp(path, &len, NULL) : NULL;
    const char *end = text + len;
    int cur = -1;
    for (const char *s = text; s && s < end;) {
        const char *nl = memchr(s, '\n', (size_t)(end - s)), *le = nl ? nl : end;
        const char *l = skip_blank(s, le), *rest;
        if ((rest = keyword(l, le, "newmtl", 6))) {
            char *name = line_word(rest, le);
            cur = name ? find_material(a, name) : -1;
            free(name);
        } else if ((rest = keyword(l, le, "Kd", 2)) && cur >= 0) {
            float kd[3];
            int k = 0;
            for (; k < 3; k++) {
                rest = skip_blank(rest, le);
                if (rest == le || *rest == '#' || !(rest = nn_scan_float(rest, le, &kd[k])) || !isfinite(kd[k])) break;
            }
            for (int j = 0; k == 3 && j < 3; j++) a->t.rgb[cur][j] = fminf(fmaxf(kd[j], 0.0f), 1.0f);
        }
        s = nl ? nl + 1 : end;
    }
    free(text);
    free(path);
}

int nn_obj_read_split(const char *path, int threads, size_t range_bytes, nn_tris *t, nn_error *err)
{
    memset(t, 0, sizeof *t);
    if (!path || !*path) return nn_error_set(err, "render: no input file");
    text tx;
    if (text_open(&tx, path, err)) return -1;
    nn_error why = {{0}}; /* err may be NULL */
    if (range_bytes < 1) range_bytes = 1;
    reader d = {.t = &tx, .range_bytes = range_bytes, .nranges = tx.len / range_bytes + 1, .path = path, .err = &why};
    int rc = grey_material(&d.acc, "") < 0 ? nn_error_set(&why, "%s: out of memory", path) : 0;
    if (!rc && d.nranges > INT32_MAX) rc = nn_error_set(&why, "%s: too big", path);
    if (!rc) {
        nn_pool_spec spec = {.njobs = (int)d.nranges,
                             .threads = threads < 1 ? 1 : threads,
                             .result_size = sizeof(range),
                             .work = work_range,
                             .deliver = join_range,
                             .discard = discard_range,
                             .ctx = &d};
        int st = nn_pool_run(&spec);
        if (st && !why.msg[0]) nn_error_set(&why, "%s: out of memory", path);
        rc = st ? -1 : 0;
    }
    text_close(&tx);
    if (!rc && d.acc.t.ntris == 0) rc = nn_error_set(&why, "%s: no faces to render", path);
    if (rc) nn_error_set(err, "%s", why.msg);
    if (!rc) {
        read_mtl(&d.acc, path, d.mtllib);
        *t = d.acc.t; /* the triangles are the caller's; the names are not */
        for (int i = 0; i < t->nmaterials; i++) free(d.acc.names[i]);
        free(d.acc.names);
        d.acc = (nn_tris_acc){0};
    }
    nn_tris_acc_free(&d.acc);
    free(d.mtllib);
    return rc;
}

int nn_obj_read_threads(const char *path, int threads, nn_tris *t, nn_error *err)
{
    return nn_obj_read_split(path, threads, RANGE_BYTES, t, err);
}

int nn_obj_read(const char *path, nn_tris *t, nn_error *err)
{
    return nn_obj_read_threads(path, nn_pool_cores(), t, err);
}

/* ---- the same triangles, from a chunk in memory --------------------------- */

/* A number as the file has it and strtof reads it back. */
static float as_written(float x, int prec)
{
    char buf[32];
    nn_fmt_fixed(buf, x, prec);
    return strtof(buf, NULL);
}

/* A colour's channel as the MTL's Kd has it (4 decimals) and the reader
 * clamps it. */
static float kd_as_written(float c, int precision)
{
    (void)precision;
    return fminf(fmaxf(as_written(c, 4), 0.0f), 1.0f);
}

/* What nn_obj_read gives back for chunk m written at `precision`: material
 * 0 the unnamed default, then the usemtl names in first-seen order with the
 * MTL's Kd, every vertex as its v line reads, faces as fans in file order. */
int nn_obj_keep(nn_tris_acc *a, const nn_mesh *m, int precision)
{
    if (a->t.nmaterials == 0 && grey_material(a, "") < 0) return -1;
    return nn_keep_fans(a, m, precision, as_written, kd_as_written);
}
