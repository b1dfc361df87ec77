/* nn_cmd_frames: `nurnie frames`, the built-in frame generators with what
 * each makes, and `nurnie frame`, the frame a frame script builds, written
 * as a frame file. */
#ifndef NN_CMD_FRAMES_H
#define NN_CMD_FRAMES_H

int nn_cmd_frames(int argc, char **argv);
int nn_cmd_frame(int argc, char **argv);

#endif
