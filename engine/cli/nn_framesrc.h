/* nn_framesrc: the frame a FRAME argument gives for a seed. One table of the
 * kinds of source (nn_framesrc.c): a frame script (FRAME.lua, or a built-in
 * generator named by its name, scripts/frames/NAME.lua, as `nurnie frames`
 * lists them), whose frame differs from seed to seed; a hull mesh (.obj,
 * .glb, .ply: core/mesh_in); and a frame file, the rest. A new kind of
 * source is one row. */
#ifndef NN_FRAMESRC_H
#define NN_FRAMESRC_H

#include <stddef.h>
#include <stdint.h>

#include "nn_error.h"
#include "nn_frame.h"
#include "nn_hull.h"

typedef struct nn_framesrc {
    const char *path;        /* as nn_framesrc_resolve gave it */
    const char *scripts_dir; /* the engine's scripts/ */
    uint64_t max_steps;      /* a script's limits, as a style's; 0: the defaults */
    size_t max_memory;
    double max_seconds;
    double tile;             /* --tile */
    nn_hull_opts hull;       /* a mesh's --angle, --symmetry, --scale */
} nn_framesrc;

/* The file FRAME names: itself, unless it is the name of a generator (no '/'
 * or '.') and no such file is here, then the generator's script. */
void nn_framesrc_resolve(const char *data_dir, const char *arg, char *out, size_t n);

/* What kind of source it is: "frame script", "hull mesh" or "frame file". */
const char *nn_framesrc_kind(const nn_framesrc *s);

/* 1 when the frame is built by a script, so differs from seed to seed. */
int nn_framesrc_is_script(const nn_framesrc *s);

/* The frame's JSON text for seed (a script's, a mesh's, a file's own text).
 * 0, or 2 (the input is at fault) or 1 (out of memory) with err set. */
int nn_framesrc_text(const nn_framesrc *s, uint64_t seed, char **text, size_t *len, nn_error *err);

/* The frame for seed, parsed and tiled. NULL with err set. */
nn_frame *nn_framesrc_load(const nn_framesrc *s, uint64_t seed, nn_error *err);

#endif
