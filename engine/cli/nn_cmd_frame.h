/* nn_cmd_frame: `nurnie frame`, the frame a frame script (or built-in
 * generator) builds for a seed, or a hull mesh (OBJ, glb, ply) makes,
 * written as a frame file (docs/frames.md) to look at or edit; and the
 * flags a hull mesh takes, which `nurnie run` shares. */
#ifndef NN_CMD_FRAME_H
#define NN_CMD_FRAME_H

#include "nn_hull.h"

/* argv as main's: argv[1] is "frame". Returns the exit status. */
int nn_cmd_frame(int argc, char **argv);

/* --angle, --symmetry or --scale at argv[*i] (moving *i past its value):
 * *matched 1 when it is one; 0, or 2 (bad input, message printed). */
int nn_hull_flag(int argc, char **argv, int *i, nn_hull_opts *o, int *matched);

#endif
