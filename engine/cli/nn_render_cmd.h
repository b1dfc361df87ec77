/* nurnie render: an ambient-occlusion preview of an OBJ, as a PNG. */
#ifndef NN_RENDER_CMD_H
#define NN_RENDER_CMD_H

/* argv as main's: argv[1] is "render". Returns the exit status (0, or 2 with
 * one line "nurnie: ..." on stderr). */
int nn_cmd_render(int argc, char **argv);

#endif
