/* nn_plan: what a style will use, found before its run — the kitbash folders
 * of the packs it lists (a pack's `parts`), and every file the run reads (the
 * style, the modules it and its packs require, the packs' files), for --watch.
 *
 * It looks at the style in the sandbox the way a job would, but leaves every
 * problem with the style for the run itself to report; only a pack whose parts
 * folder is missing is an error here. */
#ifndef NN_PLAN_H
#define NN_PLAN_H

#include <stddef.h>
#include <stdint.h>

#include "nn_error.h"
#include "nn_strs.h"

typedef struct nn_plan {
    nn_strs parts;  /* kitbash folders, in the order the style lists its packs */
    nn_strs files;  /* what the run reads */
} nn_plan;

/* The plan of the style at `style`, whose packs are looked for in dirs (the
 * run's pack search path), under the run's limits (0: the defaults). 0; or 2
 * with err set when a pack's parts folder is missing or the style hit a limit
 * (then *trace may hold a malloc'd traceback; the run would hit it too); or 1
 * out of memory. The plan is filled either way; free it. */
int nn_plan_style(const char *data_dir, const char *style, const char *const *dirs, int ndirs,
                  uint64_t max_steps, size_t max_memory, double max_seconds, nn_plan *plan, nn_error *err,
                  char **trace);
void nn_plan_free(nn_plan *plan);

#endif
