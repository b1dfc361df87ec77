/* nn_sheet: the contact sheet of `nurnie run --seeds A-B --sheet OUT.png`.
 *
 * Owns: generating the ship once per seed (seeds in parallel, each seed's
 * jobs in frame order), a thumbnail of each rendered from the meshes in
 * memory (the solids kept as placements of their unit shapes, as --preview
 * keeps them, nn_keep.h: a seed costs memory and BVH for its shapes and
 * solids, not for their triangles), and the labelled grid they are laid out
 * in, written as one PNG. No mesh file is written. The sheet is the same
 * bytes for any thread count. */
#ifndef NN_SHEET_H
#define NN_SHEET_H

#include <stdint.h>

#include "nn_frame.h"
#include "nn_job.h"

#define NN_SHEET_MAX_SEEDS 256

/* Parses "1-16", "3,7,9" or "1-4,10" into seeds (at most NN_SHEET_MAX_SEEDS).
 * Returns the count, or -1 with a message in err. */
int nn_sheet_parse_seeds(const char *text, uint64_t *seeds, nn_error *err);

typedef struct nn_sheet_opts {
    int threads;      /* seeds generated at once */
    int quiet;
    int thumb_w, thumb_h, samples;
    void (*report)(const nn_error *err, const char *trace); /* how a failure is shown */
    /* When set, each seed's own frame (a frame script's), freed after its
     * seed; f is then not used. NULL with err set: the seed fails (exit 2). */
    nn_frame *(*frame_for)(void *ctx, uint64_t seed, nn_error *err);
    void *frame_ctx;
} nn_sheet_opts;

/* Runs cfg (its seed replaced by each of seeds) on f (or o->frame_for's
 * frame of each seed) and writes the sheet.
 * Returns the exit status: 0, 2 (the style or frame failed on a seed: the
 * first failing seed in the list is reported on stderr), 1 internal. */
int nn_sheet_run(const nn_run_config *cfg, const nn_frame *f, const uint64_t *seeds, int nseeds, const char *png,
                 const nn_sheet_opts *o);

#endif
