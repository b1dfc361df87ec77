/* nn_fleet: one ship per seed into a folder (`nurnie run STYLE FRAME --seeds
 * 1-1000 --out-dir fleet/`), each a pure function of its inputs and seed, so
 * that a fleet may be made here in one go, resumed after an interruption, or
 * spread over machines by a batch scheduler (docs/fleets.md), and every way
 * gives the same files.
 *
 * Owns: the ships' file names (DIR/NAME-SEED.EXT), what counts as done (the
 * output is there: nurnie only ever renames a complete file into place, and a
 * temporary never has the output's name), the progress bar over ships, and
 * the summary line. */
#ifndef NN_FLEET_H
#define NN_FLEET_H

#include <stddef.h>
#include <stdint.h>

/* Makes the ship of `seed` into `output`: an exit status (0 done, 1 a write
 * failed, 2 bad input), its message already printed. */
typedef int (*nn_fleet_ship_fn)(void *arg, uint64_t seed, const char *output);

typedef struct nn_fleet_opts {
    const char *dir;       /* the folder; made if it is not there (its parent must be) */
    const char *name;      /* the ships' name: the frame's or generator's */
    const char *ext;       /* the output's extension, with its dot: ".glb" */
    const uint64_t *seeds;
    size_t nseeds;
    int quiet;
} nn_fleet_opts;

/* The file of one ship: DIR/NAME-SEED.EXT into out. 0, or -1 when it does
 * not fit. */
int nn_fleet_path(const nn_fleet_opts *o, uint64_t seed, char *out, size_t n);

/* Makes every ship whose output is not there yet, in the order of the seeds;
 * stops at the first failure (the ships made so far stay). The exit status. */
int nn_fleet_run(const nn_fleet_opts *o, nn_fleet_ship_fn fn, void *arg);

#endif
