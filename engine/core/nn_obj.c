#include "nn_obj.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nn_file.h"
#include "nn_fmt.h"
#include "nn_uv.h"

struct nn_obj_writer {
    char *path, *mtl_path; /* the outputs */
    const char *mtl_base;  /* the MTL's file name, inside mtl_path */
    nn_file *obj, *mtl;    /* being written or waiting to be installed, or NULL */
    int prec;
    uint64_t nverts;       /* vertices written: the offset of the next chunk's indices */
    uint64_t nuvs;         /* vt lines written, likewise */
    char **mats;           /* materials in first-seen order, for the MTL */
    float (*rgb)[3];       /* their colours, from the chunk that first used each */
    int nmats, cap_mats;
};

/* ---- names --------------------------------------------------------------- */

static char *str_dup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d) memcpy(d, s, n);
    return d;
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

/* Face lines are mostly indices: two digits per division halves the work. */
static int fmt_u64(char *p, uint64_t v)
{
    static const char pairs[] = "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
                                "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
                                "8081828384858687888990919293949596979899";
    char tmp[24];
    int at = 24;
    while (v >= 100) {
        unsigned d = (unsigned)(v % 100);
        v /= 100;
        tmp[--at] = pairs[2 * d + 1];
        tmp[--at] = pairs[2 * d];
    }
    if (v >= 10) {
        tmp[--at] = pairs[2 * v + 1];
        tmp[--at] = pairs[2 * v];
    } else tmp[--at] = (char)('0' + v);
    memcpy(p, tmp + at, (size_t)(24 - at));
    return 24 - at;
}

/* ---- the writer ---------------------------------------------------------- */

static void writer_free(nn_obj_writer *w)
{
    nn_file_abort(w->obj); /* removes whatever temporaries were not renamed */
    nn_file_abort(w->mtl);
    for (int i = 0; i < w->nmats; i++) free(w->mats[i]);
    free(w->mats);
    free(w->rgb);
    free(w->path);
    free(w->mtl_path);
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
    w->prec = precision;
    w->path = str_dup(path);
    w->mtl_path = mtl_path_for(path);
    if (!w->path || !w->mtl_path) {
        writer_free(w);
        return nn_error_set(err, "%s: out of memory", path), NULL;
    }
    w->mtl_base = base_name(w->mtl_path);
    if (!(w->obj = nn_file_open(w->path, err))) {
        writer_free(w);
        return NULL;
    }
    nn_file_puts(w->obj, "# nurnie\nmtllib ");
    nn_file_puts(w->obj, w->mtl_base);
    nn_file_putc(w->obj, '\n');
    return w;
}

/* Records material `id` of chunk m, with its colour, for the MTL; -1 when out
 * of memory. */
static int note_material(nn_obj_writer *w, const nn_mesh *m, int id)
{
    const char *name = m->materials[id];
    for (int i = 0; i < w->nmats; i++)
        if (strcmp(w->mats[i], name) == 0) return 0;
    if (w->nmats == w->cap_mats) {
        int cap = w->cap_mats ? 2 * w->cap_mats : 16;
        char **p = realloc(w->mats, (size_t)cap * sizeof *p);
        if (!p) return -1;
        w->mats = p;
        float(*c)[3] = realloc(w->rgb, (size_t)cap * sizeof *c);
        if (!c) return -1;
        w->rgb = c;
        w->cap_mats = cap;
    }
    nn_mesh_color(m, id, w->rgb[w->nmats]);
    w->mats[w->nmats] = str_dup(name);
    if (!w->mats[w->nmats]) return -1;
    w->nmats++;
    return 0;
}

/* ---- chunks, formatted ahead of their turn --------------------------------- */

struct nn_obj_chunk {
    const nn_mesh *m;
    nn_uv_table uv;
    char *text;
    size_t len, cap;
    int oom;
    size_t points_len;     /* the o, v and vt lines; faces follow */
    uint64_t vbase, tbase; /* the offsets the faces were formatted for */
    int *mats;             /* material ids in first-use order */
    int nmats;
};

/* Room for n more bytes at the end of the text, which lines are formatted
 * into in place; NULL when out of memory. */
static char *room(nn_obj_chunk *c, size_t n)
{
    if (c->oom) return NULL;
    if (c->len + n > c->cap) {
        size_t cap = c->cap ? c->cap : 4096;
        while (cap < c->len + n) cap += cap / 2;
        char *t = realloc(c->text, cap);
        if (!t) {
            c->oom = 1;
            return NULL;
        }
        c->text = t, c->cap = cap;
    }
    return c->text + c->len;
}

static void put(nn_obj_chunk *c, const char *s, size_t n)
{
    char *at = room(c, n);
    if (!at) return;
    memcpy(at, s, n);
    c->len += n;
}

static void puts_(nn_obj_chunk *c, const char *s) { put(c, s, strlen(s)); }

/* `o <name>`: whitespace would end the name early in most readers, and '#'
 * starts a comment in some. */
static void put_object(nn_obj_chunk *c, const char *name)
{
    puts_(c, "o ");
    if (!*name) name = "mesh";
    for (const char *p = name; *p; p++) {
        char ch = (unsigned char)*p <= ' ' || *p == 0x7f || *p == '#' ? '_' : *p;
        put(c, &ch, 1);
    }
    put(c, "\n", 1);
}

/* A line of `n` numbers after `key`, into the text. Each number takes at most
 * 32 bytes (nn_fmt_fixed). */
static void put_numbers(nn_obj_chunk *c, const char *key, size_t klen, const float *x, int n, int prec)
{
    char *line = room(c, klen + 33 * (size_t)n + 1);
    if (!line) return;
    memcpy(line, key, klen);
    size_t at = klen;
    for (int k = 0; k < n; k++) {
        line[at++] = ' ';
        at += (size_t)nn_fmt_fixed(line + at, x[k], prec);
    }
    line[at++] = '\n';
    c->len += at;
}

static void put_vertices(nn_obj_chunk *c, int prec)
{
    const nn_mesh *m = c->m;
    for (size_t i = 0; i < m->nverts; i++) put_numbers(c, "v", 1, m->pos + 3 * i, 3, prec);
}

/* One vt per (vertex, projection) pair the faces use, in nn_uv_table order:
 * a plate's corners share theirs, a box corner gets one per side. With the
 * positions' decimals: at 4, a tenth of a texel of a 1024-texel texture over
 * one UV unit, and one more decimal would cost 7% more OBJ. */
static void put_texcoords(nn_obj_chunk *c, int prec)
{
    const nn_mesh *m = c->m;
    for (size_t v = 0; v < m->nverts; v++) {
        double sth[3];
        if (c->uv.used[v]) nn_uv_local(m, (uint32_t)v, sth);
        for (int proj = 0; proj < NN_UV_PROJS; proj++) {
            if (!(c->uv.used[v] >> proj & 1)) continue;
            float uv[2];
            nn_uv_map(sth, proj, uv);
            put_numbers(c, "vt", 2, uv, 2, prec);
        }
    }
}

static int note_chunk_material(nn_obj_chunk *c, int id)
{
    for (int i = 0; i < c->nmats; i++)
        if (c->mats[i] == id) return 0;
    int *grown = realloc(c->mats, sizeof *grown * (size_t)(c->nmats + 1));
    if (!grown) return -1;
    c->mats = grown;
    c->mats[c->nmats++] = id;
    return 0;
}

void nn_obj_chunk_free(nn_obj_chunk *c)
{
    if (!c) return;
    nn_uv_table_free(&c->uv);
    free(c->text);
    free(c->mats);
    free(c);
}

nn_obj_chunk *nn_obj_chunk_new(const nn_mesh *m, int precision, nn_error *err)
{
    nn_obj_chunk *c = calloc(1, sizeof *c);
    if (!c) return nn_error_set(err, "out of memory formatting '%s'", m->name), NULL;
    c->m = m;
    if (m->nfaces && nn_uv_table_build(&c->uv, m)) {
        free(c);
        return nn_error_set(err, "out of memory formatting '%s'", m->name), NULL;
    }
    if (m->nfaces) {
        /* About what the lines take at 4 decimals, so that the text is rarely
         * moved as it grows. */
        room(c, m->nverts * 28 + c->uv.count * 18 + m->nfaces * 44 + 256);
        put_object(c, m->name);
        put_vertices(c, precision);
        put_texcoords(c, precision);
    }
    c->points_len = c->len;
    if (c->oom) return nn_obj_chunk_free(c), nn_error_set(err, "out of memory formatting '%s'", m->name), NULL;
    return c;
}

void nn_obj_chunk_counts(const nn_obj_chunk *c, uint64_t *nverts, uint64_t *nuvs)
{
    *nverts = c->m->nfaces ? c->m->nverts : 0;
    *nuvs = c->m->nfaces ? c->uv.count : 0;
}

int nn_obj_chunk_faces(nn_obj_chunk *c, uint64_t vbase, uint64_t tbase, nn_error *err)
{
    const nn_mesh *m = c->m;
    int cur = -1; /* every object starts with its own usemtl */
    c->len = c->points_len; /* faces may be formatted again, for other offsets */
    c->nmats = 0;
    for (size_t i = 0; i < m->nfaces; i++) {
        const nn_face *f = &m->faces[i];
        if (f->material != cur) {
            cur = f->material;
            if (note_chunk_material(c, cur)) c->oom = 1;
            puts_(c, "usemtl ");
            puts_(c, m->materials[cur]);
            put(c, "\n", 1);
        }
        char *line = room(c, 2 + 42 * (size_t)f->count); /* two 20-digit indices a corner */
        if (!line) break;
        int n = 0;
        line[n++] = 'f';
        for (int k = 0; k < f->count; k++) {
            uint32_t v = m->index[f->first + k];
            line[n++] = ' ';
            n += fmt_u64(line + n, vbase + v + 1);
            line[n++] = '/';
            n += fmt_u64(line + n, tbase + nn_uv_table_index(&c->uv, v, f->uv) + 1);
        }
        line[n++] = '\n';
        c->len += (size_t)n;
    }
    c->vbase = vbase, c->tbase = tbase;
    if (c->oom) return nn_error_set(err, "out of memory formatting '%s'", m->name);
    return 0;
}

int nn_obj_write_chunk(nn_obj_writer *w, const nn_obj_chunk *c, nn_error *err)
{
    if (nn_file_check(w->obj, err)) return -1;
    if (c->m->nfaces == 0) return 0;
    if (c->vbase != w->nverts || c->tbase != w->nuvs)
        return nn_error_set(err, "%s: chunk '%s' formatted for other offsets", w->path, c->m->name);
    for (int i = 0; i < c->nmats; i++)
        if (note_material(w, c->m, c->mats[i])) return nn_error_set(err, "%s: out of memory", w->path);
    nn_file_put(w->obj, c->text, c->len);
    uint64_t nv, nt;
    nn_obj_chunk_counts(c, &nv, &nt);
    w->nverts += nv;
    w->nuvs += nt;
    return nn_file_check(w->obj, err);
}


int nn_obj_write_mesh(nn_obj_writer *w, const nn_mesh *m, nn_error *err)
{
    if (nn_file_check(w->obj, err)) return -1;
    if (m->nfaces == 0) return 0;
    nn_obj_chunk *c = nn_obj_chunk_new(m, w->prec, err);
    int rc = c ? nn_obj_chunk_faces(c, w->nverts, w->nuvs, err) : -1;
    if (rc == 0) rc = nn_obj_write_chunk(w, c, err);
    nn_obj_chunk_free(c);
    return rc;
}

static void put_rgb(nn_file *out, const char *key, const float rgb[3])
{
    char line[128];
    int n = (int)strlen(key);
    memcpy(line, key, (size_t)n);
    for (int k = 0; k < 3; k++) {
        line[n++] = ' ';
        n += nn_fmt_fixed(line + n, rgb[k], 4);
    }
    line[n++] = '\n';
    nn_file_put(out, line, (size_t)n);
}

static int write_mtl(nn_obj_writer *w, nn_error *err)
{
    nn_file *out = w->mtl = nn_file_open(w->mtl_path, err);
    if (!out) return -1;
    nn_file_puts(out, "# nurnie\n");
    for (int i = 0; i < w->nmats; i++) {
        const float *rgb = w->rgb[i];
        nn_file_puts(out, "\nnewmtl ");
        nn_file_puts(out, w->mats[i]);
        nn_file_putc(out, '\n');
        put_rgb(out, "Kd", rgb);
        float ambient[3] = {rgb[0] * 0.2f, rgb[1] * 0.2f, rgb[2] * 0.2f}; /* a full Ka washes viewers out */
        put_rgb(out, "Ka", ambient);
        nn_file_puts(out, "Ks 0 0 0\nd 1\nillum 1\n");
    }
    return nn_file_close(out, err);
}

/* Undoes the MTL's rename when the OBJ could not follow. Best effort (we are
 * failing anyway); without a link to the old MTL the new one is kept rather
 * than leave no MTL where there was one. */
static void restore_mtl(nn_obj_writer *w, const char *bak, int none)
{
    if (bak) rename(bak, w->mtl_path);
    else if (none) unlink(w->mtl_path);
}

/* MTL first, so that whoever sees the new OBJ also finds its materials; a
 * hard link keeps the old MTL, to put back if the OBJ cannot follow. */
static int install(nn_obj_writer *w, nn_error *err)
{
    int none;
    char *bak = nn_file_backup(w->mtl_path, &none);
    int rc = nn_file_install(w->mtl, err);
    if (rc == 0 && (rc = nn_file_install(w->obj, err)) != 0) restore_mtl(w, bak, none);
    if (bak) {
        unlink(bak); /* already gone if it was renamed back */
        free(bak);
    }
    return rc;
}

int nn_obj_commit(nn_obj_writer *w, nn_error *err)
{
    if (!w) return nn_error_set(err, "OBJ output: no writer to commit");
    int rc = nn_file_close(w->obj, err);
    if (rc == 0) rc = write_mtl(w, err);
    if (rc == 0) rc = install(w, err);
    writer_free(w); /* unlinks whatever temporaries were not renamed */
    return rc;
}

void nn_obj_abort(nn_obj_writer *w)
{
    if (w) writer_free(w);
}
