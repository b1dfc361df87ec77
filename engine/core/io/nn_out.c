#include "nn_out.h"

#include <stdlib.h>

struct nn_out_writer {
    const nn_format *f;
    void *inner;
    int precision, instances, compress;
    nn_tris_acc *keep; /* NULL: no triangles kept */
};

nn_out_writer *nn_out_open(const char *path, const nn_format *f, const nn_format_opts *o, nn_error *err)
{
    const char *name = path ? path : "output";
    nn_format_opts d = {0};
    if (!o) o = &d;
    if (!f) return nn_error_set(err, "%s: no output format", name), NULL;
    if (o->precision < 0 || o->precision > 9)
        return nn_error_set(err, "%s: precision must be 0..9, got %d", name, o->precision), NULL;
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
    w->precision = o->precision, w->instances = o->instances, w->compress = o->compress;
    if (!(w->inner = f->open(path, o, err))) {
        free(w);
        return NULL;
    }
    return w;
}

const nn_format_chunks *nn_out_chunks(nn_out_writer *w, void **writer)
{
    *writer = w->f->chunks ? w->inner : NULL;
    return w->f->chunks;
}

int nn_out_keep_tris(nn_out_writer *w, nn_tris_acc *a)
{
    /* Instances and quantized positions are not the chunk's triangles as
     * they are: the preview reads the file back. */
    if (!w->f->keep || w->instances || w->compress) return -1;
    w->keep = a;
    return 0;
}

static int keep(nn_out_writer *w, const nn_mesh *m, nn_error *err)
{
    if (!w->keep || w->f->keep(w->keep, m, w->precision) == 0) return 0;
    return nn_error_set(err, "out of memory keeping the triangles for the preview");
}

int nn_out_write_mesh(nn_out_writer *w, const nn_mesh *m, nn_error *err)
{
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
    int rc = w->f->commit(w->inner, err);
    free(w);
    return rc;
}

void nn_out_abort(nn_out_writer *w)
{
    if (!w) return;
    w->f->abort(w->inner);
    free(w);
}
