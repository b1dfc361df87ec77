/* nurnie check PACK_OR_STYLE: loads a pack folder or a style in the sandbox
 * and reports every problem it finds, one line each naming the file, without
 * generating a ship (the work is in scripts/nurnie/check.lua; the files and
 * folders a manifest names are looked at here). Exit 0 and an "ok" line when
 * clean, 2 when there are problems. */
#ifndef NN_CMD_CHECK_H
#define NN_CMD_CHECK_H

/* argv as main's: argv[1] is "check". Returns the exit status. */
int nn_cmd_check(int argc, char **argv);

#endif
