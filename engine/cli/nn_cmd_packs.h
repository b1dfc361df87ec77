/* nurnie packs: what the pack search path holds — each pack's name, version,
 * description, folder and where that folder came from, what it provides — and
 * the clashes: a pack name in two folders (which one wins), a rule name given
 * by two packs one style uses. */
#ifndef NN_CMD_PACKS_H
#define NN_CMD_PACKS_H

/* argv as main's: argv[1] is "packs". Returns the exit status. */
int nn_cmd_packs(int argc, char **argv);

#endif
