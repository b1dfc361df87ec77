#include "nn_framesrc.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "nn_framescript.h"
#include "nn_node_tiles.h"
#include "nn_paths.h"

typedef struct kind {
    const char *name;
    int (*takes)(const char *path);
    int seeded; /* a new frame for every seed */
    /* The frame's text: 0, or 2 (bad input) / 1 (out of memory) with err set. */
    int (*text)(const nn_framesrc *s, uint64_t seed, char **text, size_t *len, nn_error *err);
} kind;

static int script_text(const nn_framesrc *s, uint64_t seed, char **text, size_t *len, nn_error *err)
{
    nn_framescript_opts o = {.scripts_dir = s->scripts_dir, .max_steps = s->max_steps, .max_memory = s->max_memory,
                             .max_seconds = s->max_seconds};
    return nn_framescript_frame(s->path, seed, &o, text, len, err);
}

static int mesh_text(const nn_framesrc *s, uint64_t seed, char **text, size_t *len, nn_error *err)
{
    (void)seed;
    return nn_hull_frame(s->path, &s->hull, text, len, err) ? 2 : 0;
}

static int file_text(const nn_framesrc *s, uint64_t seed, char **text, size_t *len, nn_error *err)
{
    (void)seed;
    return nn_frame_read(s->path, text, len, err) ? 2 : 0;
}

static int any_file(const char *path)
{
    (void)path;
    return 1;
}

/* In order: the first that takes the path is its kind. */
static const kind kinds[] = {
    {.name = "frame script", .takes = nn_framescript_is_script, .seeded = 1, .text = script_text},
    {.name = "hull mesh", .takes = nn_hull_is_mesh, .text = mesh_text},
    {.name = "frame file", .takes = any_file, .text = file_text},
};

static const kind *kind_of(const nn_framesrc *s)
{
    size_t k = 0;
    while (k + 1 < sizeof kinds / sizeof kinds[0] && !kinds[k].takes(s->path)) k++;
    return &kinds[k];
}

/* A bare word that names no file was meant as a generator. */
static int unknown_generator(const char *path, nn_error *err)
{
    struct stat st;
    if (strpbrk(path, "/.") || stat(path, &st) == 0) return 0;
    nn_error_set(err, "%s: no such frame file or generator (see nurnie frames)", path);
    return 1;
}

void nn_framesrc_resolve(const char *data_dir, const char *arg, char *out, size_t n)
{
    struct stat st;
    if (stat(arg, &st) != 0 && nn_builtin_frame(data_dir, arg, out, n)) return;
    snprintf(out, n, "%s", arg);
}

const char *nn_framesrc_kind(const nn_framesrc *s) { return kind_of(s)->name; }

int nn_framesrc_is_script(const nn_framesrc *s) { return kind_of(s)->seeded; }

int nn_framesrc_text(const nn_framesrc *s, uint64_t seed, char **text, size_t *len, nn_error *err)
{
    if (unknown_generator(s->path, err)) return 2;
    return kind_of(s)->text(s, seed, text, len, err);
}

nn_frame *nn_framesrc_load(const nn_framesrc *s, uint64_t seed, nn_error *err)
{
    if (unknown_generator(s->path, err)) return NULL;
    /* A frame file is read by the loader itself (its size cap, its messages). */
    if (kind_of(s)->text == file_text) return nn_frame_load_tiled(s->path, s->tile, err);
    char *text;
    size_t len;
    if (nn_framesrc_text(s, seed, &text, &len, err) != 0) return NULL;
    nn_frame *f = nn_frame_parse_tiled(text, len, s->path, s->tile, err);
    free(text);
    return f;
}
