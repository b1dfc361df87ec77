/* nn_cmd_frames: `nurnie frames`, the built-in frame generators with what
 * each makes. */
#ifndef NN_CMD_FRAMES_H
#define NN_CMD_FRAMES_H

int nn_cmd_frames(int argc, char **argv);

#endif
