#include "nn_framesrc.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "nn_framescript.h"
#include "nn_node_tiles.h"
#include "nn_paths.h"

void nn_framesrc_resolve(const char *data_dir, const char *arg, char *out, size_t n)
{
    struct stat st;
    if (stat(arg, &st) != 0 && nn_builtin_frame(data_dir, arg, out, n)) return;
    snprintf(out, n, "%s", arg);
}

int nn_framesrc_is_script(const nn_framesrc *s) { return nn_framescript_is_script(s->path); }

int nn_framesrc_text(const nn_framesrc *s, uint64_t seed, char **text, size_t *len, nn_error *err)
{
    if (!nn_framesrc_is_script(s)) return nn_frame_read(s->path, text, len, err) ? 2 : 0;
    nn_framescript_opts o = {.scripts_dir = s->scripts_dir, .max_steps = s->max_steps, .max_memory = s->max_memory,
                             .max_seconds = s->max_seconds};
    return nn_framescript_frame(s->path, seed, &o, text, len, err);
}

/* A bare word that names no file was meant as a generator. */
static int unknown_generator(const char *path)
{
    struct stat st;
    return !strpbrk(path, "/.") && stat(path, &st) != 0;
}

nn_frame *nn_framesrc_load(const nn_framesrc *s, uint64_t seed, nn_error *err)
{
    if (unknown_generator(s->path))
        return nn_error_set(err, "%s: no such frame file or generator (see nurnie frames)", s->path), NULL;
    if (!nn_framesrc_is_script(s)) return nn_frame_load_tiled(s->path, s->tile, err);
    char *text;
    size_t len;
    if (nn_framesrc_text(s, seed, &text, &len, err) != 0) return NULL;
    nn_frame *f = nn_frame_parse_tiled(text, len, s->path, s->tile, err);
    free(text);
    return f;
}
