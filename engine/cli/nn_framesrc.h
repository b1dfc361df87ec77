/* nn_framesrc: the frame a FRAME argument gives for a seed — a frame file
 * (the same whatever the seed), a frame script (FRAME.lua), or a built-in
 * generator named by its name (scripts/frames/NAME.lua, as `nurnie frames`
 * lists them). */
#ifndef NN_FRAMESRC_H
#define NN_FRAMESRC_H

#include <stddef.h>
#include <stdint.h>

#include "nn_error.h"
#include "nn_frame.h"

typedef struct nn_framesrc {
    const char *path;        /* as nn_framesrc_resolve gave it */
    const char *scripts_dir; /* the engine's scripts/ */
    uint64_t max_steps;      /* a script's limits, as a style's; 0: the defaults */
    size_t max_memory;
    double max_seconds;
    double tile;             /* --tile */
} nn_framesrc;

/* The file FRAME names: itself, unless it is the name of a generator (no '/'
 * or '.') and no such file is here, then the generator's script. */
void nn_framesrc_resolve(const char *data_dir, const char *arg, char *out, size_t n);

/* 1 when the frame is built by a script, so differs from seed to seed. */
int nn_framesrc_is_script(const nn_framesrc *s);

/* The frame's JSON text for seed (a script's; a file's own text). 0, or 2
 * (the input is at fault) or 1 (out of memory) with err set. */
int nn_framesrc_text(const nn_framesrc *s, uint64_t seed, char **text, size_t *len, nn_error *err);

/* The frame for seed, parsed and tiled. NULL with err set. */
nn_frame *nn_framesrc_load(const nn_framesrc *s, uint64_t seed, nn_error *err);

#endif
