#include "nn_obj.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nn_file.h"
#include "nn_signal.h"
#include "nn_format.h"
#include "nn_fmt.h"
#include "nn_matlist.h"
#include "nn_relay.h"
#include "nn_uv.h"

struct nn_obj_writer {
    char *path, *mtl_path; /* the outputs */
    const char *mtl_base;  /* the MTL's file name, inside mtl_path */
    nn_file *obj, *mtl;    /* being written or waiting to be installed, or NULL */
    int prec;
    uint64_t nverts;       /* vertices written: the offset of the next chunk's indices */
    uint64_t nuvs;         /* vt lines written, likewise */
    nn_matlist mats;       /* first-seen order, with their colours */
};

/* ---- names --------------------------------------------------------------- */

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

/* ---- the writer ---------------------------------------------------------- */

static void writer_free(nn_obj_writer *w)
{
    nn_file_abort(w->obj); /* removes whatever temporaries were not renamed */
    nn_file_abort(w->mtl);
    nn_matlist_free(&w->mats);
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
    w->path = strdup(path);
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
    return nn_matlist_note(&w->mats, m, id) < 0 ? -1 : 0;
}

/* ---- a chunk's lines, formatted in place in the file's buffer ------------ */

/* Where a chunk's text goes: the writer's file on the writer's thread, or a
 * relay pen on the job's own (nn_obj_chunk_format). */
typedef struct chunk {
    const nn_mesh *m;
    nn_uv_table uv;
    int prec;
    uint64_t vbase, uvbase; /* vertices and vt lines before this chunk */
    nn_file *file;
    nn_relay_pen *pen;
    int failed;        /* the output refused room: an I/O error it keeps, or no memory */
} chunk;

static char *room(chunk *c, size_t n)
{
    char *at = c->failed ? NULL : c->pen ? nn_relay_room(c->pen, n) : nn_file_room(c->file, n);
    if (!at) c->failed = 1;
    return at;
}

static void wrote(chunk *c, size_t n)
{
    if (c->pen) nn_relay_wrote(c->pen, n);
    else nn_file_wrote(c->file, n);
}

static void put(chunk *c, const char *s, size_t n)
{
    char *at = room(c, n);
    if (!at) return;
    memcpy(at, s, n);
    wrote(c, n);
}

static void puts_(chunk *c, const char *s) { put(c, s, strlen(s)); }

/* `o <name>`: whitespace would end the name early in most readers, and '#'
 * starts a comment in some. */
static void put_object(chunk *c, const char *name)
{
    puts_(c, "o ");
    if (!*name) name = "mesh";
    for (const char *p = name; *p; p++) {
        char ch = (unsigned char)*p <= ' ' || *p == 0x7f || *p == '#' ? '_' : *p;
        put(c, &ch, 1);
    }
    put(c, "\n", 1);
}

/* A line of `n` numbers after `key`. Each number takes at most 32 bytes
 * (nn_fmt_fixed). */
static void put_numbers(chunk *c, const char *key, size_t klen, const float *x, int n, int prec)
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
    wrote(c, at);
}

static void put_vertices(chunk *c)
{
    const nn_mesh *m = c->m;
    for (size_t i = 0; i < m->nverts; i++) put_numbers(c, "v", 1, m->pos + 3 * i, 3, c->prec);
}

/* One vt per (vertex, projection) pair the faces use, in nn_uv_table order:
 * a plate's corners share theirs, a box corner gets one per side. With the
 * positions' decimals: at 4, a tenth of a texel of a 1024-texel texture over
 * one UV unit, and one more decimal would cost 7% more OBJ. */
static void put_texcoords(chunk *c)
{
    const nn_mesh *m = c->m;
    for (size_t v = 0; v < m->nverts; v++) {
        double sth[3];
        if (c->uv.used[v]) nn_uv_local(m, (uint32_t)v, sth);
        for (int proj = 0; proj < NN_UV_PROJS; proj++) {
            if (!(c->uv.used[v] >> proj & 1)) continue;
            float uv[2];
            nn_uv_map(sth, proj, uv);
            put_numbers(c, "vt", 2, uv, 2, c->prec);
        }
    }
}

static void put_face(chunk *c, const nn_face *f)
{
    char *line = room(c, 2 + 42 * (size_t)f->count); /* two 20-digit indices a corner */
    if (!line) return;
    int n = 0;
    line[n++] = 'f';
    for (int k = 0; k < f->count; k++) {
        uint32_t v = c->m->index[f->first + k];
        line[n++] = ' ';
        n += nn_fmt_uint(line + n, c->vbase + v + 1);
        line[n++] = '/';
        n += nn_fmt_uint(line + n, c->uvbase + nn_uv_table_index(&c->uv, v, f->uv) + 1);
    }
    line[n++] = '\n';
    wrote(c, (size_t)n);
}

static void put_faces(chunk *c)
{
    const nn_mesh *m = c->m;
    int cur = -1; /* every object starts with its own usemtl */
    for (size_t i = 0; i < m->nfaces && !c->failed; i++) {
        const nn_face *f = &m->faces[i];
        if (f->material != cur) {
            cur = f->material;
            puts_(c, "usemtl ");
            puts_(c, m->materials[cur]);
            put(c, "\n", 1);
        }
        put_face(c, f);
    }
}

static void put_chunk(chunk *c)
{
    put_object(c, c->m->name);
    put_vertices(c);
    put_texcoords(c);
    put_faces(c);
}

/* The MTL lists materials in the order the faces first use them. */
static int note_materials(nn_obj_writer *w, const nn_mesh *m, nn_error *err)
{
    int cur = -1;
    for (size_t i = 0; i < m->nfaces; i++) {
        if (m->faces[i].material == cur) continue;
        cur = m->faces[i].material;
        if (note_material(w, m, cur)) return nn_error_set(err, "%s: out of memory", w->path);
    }
    return 0;
}

/* Formatted straight into the file's buffer, so memory stays what the mesh
 * takes whatever its size. */
int nn_obj_write_mesh(nn_obj_writer *w, const nn_mesh *m, nn_error *err)
{
    if (nn_file_check(w->obj, err)) return -1;
    if (m->nfaces == 0) return 0;
    chunk c = {m, {0}, w->prec, w->nverts, w->nuvs, w->obj, NULL, 0};
    if (nn_uv_table_build(&c.uv, m)) return nn_error_set(err, "%s: out of memory", w->path);
    put_chunk(&c);
    w->nverts += m->nverts;
    w->nuvs += c.uv.count;
    nn_uv_table_free(&c.uv);
    if (note_materials(w, m, err)) return -1;
    return nn_file_check(w->obj, err);
}

/* ---- chunks formatted on the jobs' threads ------------------------------- */

struct nn_obj_chunk {
    chunk c;
};

nn_obj_chunk *nn_obj_chunk_new(const nn_mesh *m, int precision, uint64_t counts[NN_OBJ_COUNTS])
{
    nn_obj_chunk *oc = calloc(1, sizeof *oc);
    if (!oc) return NULL;
    oc->c.m = m;
    oc->c.prec = precision;
    if (m->nfaces && nn_uv_table_build(&oc->c.uv, m)) {
        free(oc);
        return NULL;
    }
    counts[0] = m->nfaces ? m->nverts : 0;
    counts[1] = m->nfaces ? oc->c.uv.count : 0;
    return oc;
}

int nn_obj_chunk_format(nn_obj_chunk *oc, const uint64_t before[NN_OBJ_COUNTS], nn_relay_pen *pen)
{
    chunk *c = &oc->c;
    if (!c->m->nfaces) return 0;
    c->vbase = before[0], c->uvbase = before[1];
    c->pen = pen;
    put_chunk(c);
    return c->failed ? -1 : 0;
}

void nn_obj_chunk_free(nn_obj_chunk *oc)
{
    if (!oc) return;
    nn_uv_table_free(&oc->c.uv);
    free(oc);
}

int nn_obj_account(nn_obj_writer *w, const nn_mesh *m, const uint64_t counts[NN_OBJ_COUNTS], nn_error *err)
{
    w->nverts += counts[0];
    w->nuvs += counts[1];
    return note_materials(w, m, err);
}

nn_file *nn_obj_file(nn_obj_writer *w) { return w->obj; }

int nn_obj_precision(const nn_obj_writer *w) { return w->prec; }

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
    for (int i = 0; i < w->mats.n; i++) {
        const float *rgb = w->mats.rgb[i];
        nn_file_puts(out, "\nnewmtl ");
        nn_file_puts(out, w->mats.names[i]);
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
 * hard link keeps the old MTL, to put back if the OBJ cannot follow. The
 * folder's lock keeps a concurrent run from installing its MTL between our
 * two renames, and the hold keeps a signal from ending us there. */
static int install(nn_obj_writer *w, nn_error *err)
{
    int lock = nn_file_lock_dir(w->path);
    nn_signal_hold();
    int none;
    char *bak = nn_file_backup(w->mtl_path, &none);
    int rc = nn_file_install(w->mtl, err);
    if (rc == 0 && (rc = nn_file_install(w->obj, err)) != 0) restore_mtl(w, bak, none);
    if (bak) {
        unlink(bak); /* already gone if it was renamed back */
        free(bak);
    }
    nn_signal_release();
    nn_file_unlock_dir(lock);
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

/* ---- the format's row (nn_format.h) ----------------------------------------- */

static void *row_open(const char *path, const nn_format_opts *o, nn_error *err)
{
    return nn_obj_open(path, o->precision, err);
}
static int row_write(void *w, const nn_mesh *m, nn_error *err) { return nn_obj_write_mesh(w, m, err); }
static int row_commit(void *w, nn_error *err) { return nn_obj_commit(w, err); }
static void row_abort(void *w) { nn_obj_abort(w); }
static void *row_chunk_new(void *w, const nn_mesh *m, uint64_t counts[NN_RELAY_COUNTS])
{
    return nn_obj_chunk_new(m, nn_obj_precision(w), counts);
}
static int row_chunk_format(void *c, const uint64_t before[NN_RELAY_COUNTS], nn_relay_pen *pen)
{
    return nn_obj_chunk_format(c, before, pen);
}
static void row_chunk_free(void *c) { nn_obj_chunk_free(c); }
static int row_account(void *w, const nn_mesh *m, const uint64_t counts[NN_RELAY_COUNTS], nn_error *err)
{
    return nn_obj_account(w, m, counts, err);
}
static nn_file *row_file(void *w) { return nn_obj_file(w); }

static const nn_format_chunks OBJ_CHUNKS = {
    .chunk_new = row_chunk_new,
    .chunk_format = row_chunk_format,
    .chunk_free = row_chunk_free,
    .account = row_account,
    .file = row_file,
};

const nn_format nn_format_obj = {
    .name = "obj",
    .ext = ".obj",
    .help = "Wavefront OBJ text, with OUT.mtl beside it",
    .open = row_open,
    .write_mesh = row_write,
    .commit = row_commit,
    .abort = row_abort,
    .read = nn_obj_read,
    .keep = nn_obj_keep,
    .chunks = &OBJ_CHUNKS,
};
