/* nurnie styles: every style that can be run by name — the built-in ones and
 * those the packs on the search path provide — with its one-line description
 * and where it came from. */
#ifndef NN_CMD_STYLES_H
#define NN_CMD_STYLES_H

/* argv as main's: argv[1] is "styles". Returns the exit status. */
int nn_cmd_styles(int argc, char **argv);

#endif
