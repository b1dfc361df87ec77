/* nn_framescript: a frame built by a Lua script (docs/frame-scripts.md).
 *
 * Owns: running a frame script in the sandbox, under the limits a style runs
 * under (steps, memory, wall clock), with `require` over the engine's
 * scripts/ (for nurnie.hull) and the script's own folder, and one random
 * stream keyed by (seed, "frame", the script's base name); checking the frame
 * table it returns, bounded before anything is built (node count, finite and
 * modest numbers, names, tags, params); and writing it as frame JSON text that
 * nn_frame_parse reads exactly as it would read a file. */
#ifndef NN_FRAMESCRIPT_H
#define NN_FRAMESCRIPT_H

#include <stddef.h>
#include <stdint.h>

#include "nn_error.h"

/* The largest coordinate or size a frame script may give (frame units). */
#define NN_FRAMESCRIPT_MAX_COORD 1e6
/* The most text a frame script's frame may make, as the frame file cap. */
#define NN_FRAMESCRIPT_MAX_TEXT ((size_t)16 << 20)

typedef struct nn_framescript_opts {
    const char *scripts_dir; /* the engine's scripts/ (holds nurnie/hull.lua) */
    uint64_t max_steps;      /* 0: the sandbox defaults, as for a style */
    size_t max_memory;
    double max_seconds;
} nn_framescript_opts;

/* 1 when a FRAME argument names a frame script (it ends in ".lua"). */
int nn_framescript_is_script(const char *path);

/* Runs the frame script at path for seed. The script returns a frame table,
 * or a function(seed, rng) that returns one. On success 0, *json the frame's
 * text (malloc'd, NUL-terminated) and *len its length. On failure *json is
 * NULL and err holds one line naming the script (a Lua error with its line):
 * 2 when the script is at fault, 1 out of memory outside the script. */
int nn_framescript_frame(const char *path, uint64_t seed, const nn_framescript_opts *o, char **json, size_t *len,
                         nn_error *err);

#endif
