/* nn_paths: where the engine's own scripts, rules and kitbash parts live —
 * beside an installed program, or in the source tree of a build. */
#ifndef NN_PATHS_H
#define NN_PATHS_H

#include <stddef.h>

/* Fills out with the data folder (holding scripts/, rules/, kitbash/):
 * $NURNIE_HOME, else <exe>/../share/nurnie, else the source tree the program was
 * built from, else the install prefix's. 0, or -1 when none holds the scripts. */
int nn_find_data_dir(char *out, size_t n);

/* The path of a built-in style given by name ("plates"), if it exists. */
int nn_builtin_style(const char *data_dir, const char *name, char *out, size_t n);

/* The path of a built-in frame generator given by name ("destroyer"):
 * scripts/frames/NAME.lua, if it exists. */
int nn_builtin_frame(const char *data_dir, const char *name, char *out, size_t n);

/* 1 when a and b are the same existing file (device and inode), so that an
 * output never replaces an input given under another name. */
int nn_same_file(const char *a, const char *b);

#endif
