/* nn_packlua: one call into the Lua half of the pack commands
 * (scripts/nurnie/packs.lua, scripts/nurnie/check.lua), each in a fresh
 * sandbox with the require path the caller gives — the way a job's state is
 * made, so a pack or a style behaves here as it will in a run.
 *
 * The interface is deliberately narrow: strings in, and a table of string
 * lists out ({key = {"...", ...}}), read back by key. */
#ifndef NN_PACKLUA_H
#define NN_PACKLUA_H

#include <stddef.h>
#include <stdint.h>

#include "nn_error.h"
#include "nn_part.h"
#include "nn_strs.h"

typedef struct nn_packlua {
    const char *scripts_dir;       /* the engine's scripts/, first on the require path */
    const char *const *dirs;       /* then these folders, in order */
    int ndirs;
    const nn_kitbash *kitbash;     /* what nurnie.parts() sees; NULL: no parts */
    const char *module, *fn;       /* calls require(module)[fn](...) */
    const char *chunk;             /* a Lua file loaded (text only) and passed first, then its
                                    * load error or nil; NULL: neither is passed */
    const char *const *args;       /* then these strings */
    int nargs;
    uint64_t max_steps;            /* 0: the defaults */
    size_t max_memory;
    double max_seconds;
} nn_packlua;

typedef struct nn_packlua_field {
    const char *key;
    nn_strs *out;                  /* the strings of result[key], appended */
} nn_packlua_field;

/* 0 when the function returned; else 2 with err set to one line (and *trace
 * to a malloc'd traceback, if trace is not NULL), or 1 out of memory. */
int nn_packlua_call(const nn_packlua *c, const nn_packlua_field *fields, int nfields, nn_error *err,
                    char **trace);

/* The search folders with `first` (if not NULL) in front: the require path of
 * a style in that folder. *out is malloc'd; free it. */
const char **nn_packlua_dirs(const char *first, const char *const *dirs, int ndirs, int *n);

#endif
