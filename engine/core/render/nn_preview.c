#include "nn_preview.h"

#include "nn_format.h"
#include "nn_tris.h"

int nn_preview_file(const char *path, const char *png, const nn_render_opts *o, nn_error *err)
{
    if (nn_render_check(o, png, err)) return -1; /* a bad option should not wait for a big file */
    const nn_format *f = nn_format_by_path(path);
    if (!f) f = &nn_format_obj;
    if (!f->read) return nn_error_set(err, "%s: %s files cannot be read back", path, f->name);
    int level = o ? o->level : 0; /* NULL options: the defaults */
    if (level && !f->read_level)
        return nn_error_set(err, "%s: %s files hold one level of detail (--lod-files writes one per level)", path,
                            f->name);
    nn_tris t;
    if (level ? f->read_level(path, level, &t, err)
                 : (f->read_placed ? f->read_placed : f->read)(path, &t, err))
        return -1;
    int rc = nn_render_tris(&t, png, o, err);
    nn_tris_free(&t);
    return rc;
}
