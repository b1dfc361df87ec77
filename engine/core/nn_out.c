#include "nn_out.h"

#include <stdlib.h>
#include <string.h>

#include "nn_glb.h"
#include "nn_obj.h"
#include "nn_ply.h"

static const char *const NAMES[NN_FORMATS] = {"obj", "glb", "ply"};
static const char *const EXTS[NN_FORMATS] = {".obj", ".glb", ".ply"};

struct nn_out_writer {
    int format;
    union {
        nn_obj_writer *obj;
        nn_glb_writer *glb;
        nn_ply_writer *ply;
    } w;
};

int nn_out_format_by_name(const char *name)
{
    for (int f = 0; name && f < NN_FORMATS; f++)
        if (strcmp(name, NAMES[f]) == 0) return f;
    return -1;
}

int nn_out_format_by_path(const char *path)
{
    size_t n = path ? strlen(path) : 0;
    const char *slash = path ? strrchr(path, '/') : NULL;
    size_t base = slash ? (size_t)(slash - path) + 1 : 0;
    for (int f = 0; f < NN_FORMATS; f++)
        if (n >= base + 5 && strcmp(path + n - 4, EXTS[f]) == 0) return f; /* a name before the extension */
    return -1;
}

const char *nn_out_format_name(int format) { return format >= 0 && format < NN_FORMATS ? NAMES[format] : "?"; }
const char *nn_out_format_ext(int format) { return format >= 0 && format < NN_FORMATS ? EXTS[format] : ""; }
const char *nn_out_format_names(void) { return "obj|glb|ply"; }

nn_out_writer *nn_out_open(const char *path, int format, int precision, nn_error *err)
{
    if (format < 0 || format >= NN_FORMATS)
        return nn_error_set(err, "%s: unknown output format %d", path ? path : "output", format), NULL;
    if (precision < 0 || precision > 9)
        return nn_error_set(err, "%s: precision must be 0..9, got %d", path ? path : "output", precision), NULL;
    nn_out_writer *w = calloc(1, sizeof *w);
    if (!w) return nn_error_set(err, "%s: out of memory", path ? path : "output"), NULL;
    w->format = format;
    void *inner = NULL;
    switch (format) {
    case NN_FORMAT_OBJ: inner = w->w.obj = nn_obj_open(path, precision, err); break;
    case NN_FORMAT_GLB: inner = w->w.glb = nn_glb_open(path, err); break;
    default: inner = w->w.ply = nn_ply_open(path, err); break;
    }
    if (!inner) {
        free(w);
        return NULL;
    }
    return w;
}

int nn_out_instances(nn_out_writer *w, const char *path, nn_error *err)
{
    if (w->format != NN_FORMAT_GLB)
        return nn_error_set(err, "%s: only glb output keeps instances (%s writes every face)", path,
                            NAMES[w->format]);
    nn_glb_set_instancing(w->w.glb, 1);
    return 0;
}

nn_obj_writer *nn_out_obj(nn_out_writer *w) { return w->format == NN_FORMAT_OBJ ? w->w.obj : NULL; }

int nn_out_write_mesh(nn_out_writer *w, const nn_mesh *m, nn_error *err)
{
    switch (w->format) {
    case NN_FORMAT_OBJ: return nn_obj_write_mesh(w->w.obj, m, err);
    case NN_FORMAT_GLB: return nn_glb_write_mesh(w->w.glb, m, err);
    default: return nn_ply_write_mesh(w->w.ply, m, err);
    }
}

int nn_out_commit(nn_out_writer *w, nn_error *err)
{
    if (!w) return nn_error_set(err, "output: no writer to commit");
    int rc;
    switch (w->format) {
    case NN_FORMAT_OBJ: rc = nn_obj_commit(w->w.obj, err); break;
    case NN_FORMAT_GLB: rc = nn_glb_commit(w->w.glb, err); break;
    default: rc = nn_ply_commit(w->w.ply, err); break;
    }
    free(w);
    return rc;
}

void nn_out_abort(nn_out_writer *w)
{
    if (!w) return;
    switch (w->format) {
    case NN_FORMAT_OBJ: nn_obj_abort(w->w.obj); break;
    case NN_FORMAT_GLB: nn_glb_abort(w->w.glb); break;
    default: nn_ply_abort(w->w.ply); break;
    }
    free(w);
}

int nn_out_render(const char *path, int format, const char *png, const nn_render_opts *o, nn_error *err)
{
    if (format == NN_FORMAT_OBJ) return nn_render_obj(path, png, o, err);
    nn_tris t;
    int rc = format == NN_FORMAT_GLB ? nn_glb_read(path, &t, err) : nn_ply_read(path, &t, err);
    if (rc) return rc;
    rc = nn_render_mesh(t.pos, t.nverts, t.tri, t.mat, t.ntris, (const float(*)[3])t.rgb, t.nmaterials, png, o, err);
    nn_tris_free(&t);
    return rc;
}
