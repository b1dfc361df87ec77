#include "nn_out.h"

#include <stdlib.h>

#include "nn_lod.h"
#include "nn_progress.h"
#include "nn_keep.h"

struct nn_out_writer {
    const nn_format *f;
    void *inner;
    int precision, instances, compress;
    nn_tris_acc *keep; /* NULL: no triangles kept */
    /* Levels of detail in files of their own: inner is level[0], and level
     * k gets level k of every chunk; kept_from .. kept_to are committed. */
    void *level[NN_LOD_MAX + 1];
    int nlevels, kept_from, kept_to;
    double level_seconds[NN_LOD_MAX + 1]; /* writing each level (its views included) */
    int levels_in_file; /* levels in the one file (the row's own): no triangles kept */
};

nn_out_writer *nn_out_open(const char *path, const nn_format *f, const nn_format_opts *o, nn_error *err)
{
    const char *name = path ? path : "output";
    nn_format_opts d = {0};
    if (!o) o = &d;
    if (!f) return nn_error_set(err, "%s: no output format", name), NULL;
    if (o->precision < 0 || o->precision > 9)
        return nn_error_set(err, "%s: precision must be 0..9, got %d", name, o->precision), NULL;
    if (o->levels && !f->levels)
        return nn_error_set(err, "%s: only glb holds levels of detail in one file (%s: write them apart)", name, f->name),
               NULL;
    if (o->instances && !f->instances) {
        char list[64];
        return nn_error_set(err, "%s: only %s output keeps instances (%s writes every face)", name,
                            nn_format_list(list, sizeof list, NN_LIST_OR, 1), f->name),
               NULL;
    }
    if (o->compress && !f->compress) {
        char list[64];
        return nn_error_set(err, "%s: only %s output is compressed (%s has no compressed form)", name,
                            nn_format_list_compress(list, sizeof list, NN_LIST_OR), f->name),
               NULL;
    }
    nn_out_writer *w = calloc(1, sizeof *w);
    if (!w) return nn_error_set(err, "%s: out of memory", name), NULL;
    w->f = f;
    w->precision = o->precision, w->instances = o->instances, w->levels_in_file = o->levels;
    w->compress = o->compress;
    if (!(w->inner = f->open(path, o, err))) {
        free(w);
        return NULL;
    }
    return w;
}

nn_out_writer *nn_out_open_levels(const char *const *paths, int n, const nn_format *f, const nn_format_opts *o,
                                  nn_error *err)
{
    if (n < 1 || n > NN_LOD_MAX + 1) return nn_error_set(err, "%s: 1 to %d levels", paths[0], NN_LOD_MAX + 1), NULL;
    nn_format_opts one = o ? *o : (nn_format_opts){0};
    one.levels = 0;
    nn_out_writer *w = nn_out_open(paths[0], f, &one, err);
    if (!w) return NULL;
    w->level[0] = w->inner;
    w->nlevels = n, w->kept_from = 0, w->kept_to = n - 1;
    for (int k = 1; k < n; k++)
        if (!(w->level[k] = f->open(paths[k], &one, err))) return nn_out_abort(w), NULL;
    return w;
}

double nn_out_level_seconds(const nn_out_writer *w, int k)
{
    return k >= 0 && k < w->nlevels ? w->level_seconds[k] : 0;
}

void nn_out_keep_levels(nn_out_writer *w, int from, int to)
{
    if (w->nlevels) w->kept_from = from, w->kept_to = to;
    else if (w->f->keep_levels) w->f->keep_levels(w->inner, to);
}

const nn_format_chunks *nn_out_chunks(nn_out_writer *w, void **writer)
{
    /* Levels apart: each chunk goes to every file, on the writer's thread. */
    *writer = w->f->chunks && !w->nlevels ? w->inner : NULL;
    return w->nlevels ? NULL : w->f->chunks;
}

int nn_out_keep_tris(nn_out_writer *w, nn_tris_acc *a)
{
    /* Levels, and quantized positions (not the chunk's triangles as they
     * are): the preview reads the file back. */
    if (w->nlevels || w->levels_in_file || w->compress) return -1;
    w->keep = a;
    return 0;
}

/* Decimals below which an OBJ's rounding moves a solid's corners visibly off
 * its shape's placement: then its faces are kept, as the file has them. */
#define PLACE_PRECISION 3

/* An instanced glb's reader keeps the solids as placements too, and a row
 * without a keep of its own (ply) stores float positions as they are: both
 * are what nn_glb_keep keeps. */
static int keep(nn_out_writer *w, const nn_mesh *m, nn_error *err)
{
    int places = w->instances || w->f != &nn_format_obj || w->precision >= PLACE_PRECISION;
    if (!w->keep || nn_keep_chunk(w->keep, m, w->instances ? NULL : w->f->keep, w->precision, places) == 0)
        return 0;
    return nn_error_set(err, "out of memory keeping the triangles for the preview");
}

int nn_out_write_mesh(nn_out_writer *w, const nn_mesh *m, nn_error *err)
{
    /* level 0 too leaves out what only the coarsest level has */
    for (int k = 0; k < w->nlevels; k++) {
        double t0 = nn_progress_now();
        nn_mesh *v = nn_lod_view(m, k, NULL);
        int rc = v ? w->f->write_mesh(w->level[k], v, err) : nn_error_set(err, "out of memory");
        nn_mesh_free(v);
        w->level_seconds[k] += nn_progress_now() - t0;
        if (rc) return -1;
    }
    if (w->nlevels) return 0;
    if (w->f->write_mesh(w->inner, m, err)) return -1;
    return keep(w, m, err);
}

int nn_out_account(nn_out_writer *w, const nn_mesh *m, const uint64_t counts[NN_RELAY_COUNTS], nn_error *err)
{
    if (w->f->chunks->account(w->inner, m, counts, err)) return -1;
    return keep(w, m, err);
}

int nn_out_commit(nn_out_writer *w, nn_error *err)
{
    if (!w) return nn_error_set(err, "output: no writer to commit");
    if (!w->nlevels) {
        int rc = w->f->commit(w->inner, err);
        free(w);
        return rc;
    }
    int rc = 0;
    for (int k = 0; k < w->nlevels; k++) {
        if (k < w->kept_from || k > w->kept_to || rc) w->f->abort(w->level[k]);
        else rc = w->f->commit(w->level[k], err);
    }
    free(w);
    return rc;
}

void nn_out_abort(nn_out_writer *w)
{
    if (!w) return;
    w->f->abort(w->inner);
    for (int k = 1; k < w->nlevels; k++)
        if (w->level[k]) w->f->abort(w->level[k]);
    free(w);
}
