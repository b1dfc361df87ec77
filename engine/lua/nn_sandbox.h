/* nn_sandbox: the Lua host every script runs in.
 *
 * Owns: a lua_State with only the safe parts of the standard library (no io,
 * no os but os.clock, no debug, no package, no dofile/loadfile, text-only load,
 * a locked string metatable, no __gc on a script's tables), `require` over a fixed list of folders, a step
 * budget and a memory cap that a script's own pcall cannot swallow, and the
 * protected call that turns any failure into a message and a traceback. */
#ifndef NN_SANDBOX_H
#define NN_SANDBOX_H

#include <stddef.h>
#include <stdint.h>

#include <lua.h>

#include "nn_chunks.h"
#include "nn_error.h"

#define NN_DEFAULT_MAX_STEPS 500000000ULL       /* Lua VM instructions per job */
#define NN_DEFAULT_MAX_MEMORY (512u << 20)      /* bytes per Lua state */
#define NN_DEFAULT_MAX_SECONDS 600.0            /* wall clock per Lua state */

typedef struct nn_sandbox_config {
    const char *const *dirs; /* where `require` looks, in order */
    int ndirs;
    uint64_t max_steps;
    size_t max_memory;
    double max_seconds; /* wall clock a state may run; 0: the default */
    nn_chunks *chunks;  /* where loaded files are compiled once (shared); NULL: each load compiles */
} nn_sandbox_config;

/* A fresh sandboxed state; NULL with err set when out of memory. */
lua_State *nn_sandbox_new(const nn_sandbox_config *cfg, nn_error *err);
void nn_sandbox_close(lua_State *L);

/* Loads a Lua source file (text only) as a chunk onto the stack. LUA_OK, or an
 * error status with the message on the stack, like luaL_loadfilex. With the
 * config's chunks, the file is compiled once for all the states that share them. */
int nn_sandbox_loadfile(lua_State *L, const char *path);

/* lua_pcall with a traceback handler. On failure returns the status, sets err
 * to the first line of the message (a limit's message names the flag that
 * raises it) and, if trace is not NULL, *trace to a malloc'd traceback. */
int nn_sandbox_pcall(lua_State *L, int nargs, int nresults, nn_error *err, char **trace);

/* Makes the value on top of the stack what `require(name)` returns; pops it. */
void nn_sandbox_preload(lua_State *L, const char *name);

/* 1 when the script hit the step budget, the memory cap, or a limit raised
 * through nn_sandbox_limit_error. */
int nn_sandbox_limit_hit(lua_State *L);

/* C work the count hook cannot see, in steps: one per this many bytes a C
 * function reads, writes or allocates (about what a Lua instruction costs). */
#define NN_SANDBOX_BYTES_PER_STEP 64
/* ... and this many for each new object (table, string, closure, coroutine):
 * allocating and later collecting one takes about as long as 30 instructions. */
#define NN_SANDBOX_STEPS_PER_OBJECT 32

/* Charges C work to the step budget: a binding whose one call can do work in
 * proportion to its input (a long string, a big table) pays for it, so that
 * a loop over it still meets --max-steps. Raises the step limit when spent. */
void nn_sandbox_charge(lua_State *L, uint64_t steps);

/* Raises a limit of the bindings' (faces, cells, ...): the message (printf
 * style; it should name the flag that raises the limit) becomes the job's
 * error, and from here on every instruction raises it again, so that a
 * script's own pcall cannot carry on past it. Does not return. */
int nn_sandbox_limit_error(lua_State *L, const char *fmt, ...) NN_PRINTF(2, 3);

#endif
