/* nn_bake: `nurnie bake` — runs the kitbash part scripts (kitbash/src, one .lua file a part) in
 * the sandbox and writes each part's OBJ and the library's manifest.json. */
#ifndef NN_BAKE_H
#define NN_BAKE_H

#include "nn_error.h"
#include "nn_job.h"

/* Bakes every .lua file of SRC_DIR into OUT_DIR/parts/NAME.obj and writes
 * OUT_DIR/manifest.json. 0; 2 when a part script is at fault (err, *trace);
 * 1 on an internal or I/O failure. */
int nn_bake_parts(const nn_run_config *cfg, const char *src_dir, const char *out_dir, nn_error *err,
                  char **trace);

#endif
