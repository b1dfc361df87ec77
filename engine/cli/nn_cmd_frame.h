/* nurnie frame: a hull mesh (OBJ, glb, ply) made into a version-2 frame file
 * (core/mesh_in/nn_hull), and what `nurnie run` needs to take a hull mesh
 * where a frame file goes: its options and the frame built in memory. */
#ifndef NN_CMD_FRAME_H
#define NN_CMD_FRAME_H

#include "nn_error.h"
#include "nn_frame.h"
#include "nn_hull.h"

/* argv as main's: argv[1] is "frame". Returns the exit status. */
int nn_cmd_frame(int argc, char **argv);

/* --angle, --symmetry or --scale at argv[*i] (moving *i past its value):
 * *matched 1 when it is one; 0, or 2 (bad input, message printed). */
int nn_hull_flag(int argc, char **argv, int *i, nn_hull_opts *o, int *matched);

/* The frame at path: a frame file, or a hull mesh (by its extension) made
 * into one in memory with opts; nodes tiled as nn_frame_load_tiled does.
 * NULL with err set. */
nn_frame *nn_cli_frame_load(const char *path, double tile, const nn_hull_opts *opts, nn_error *err);

#endif
