/* nn_chunks: the Lua files of a run, compiled once and shared by its jobs.
 *
 * Owns: a table of {path -> bytecode}, each the lua_dump (with debug info) of
 * a file compiled as text in a private state whose memory is capped, and the
 * mutex that lets the jobs of a pool share it. Every job, the first included,
 * loads a file from these bytes, so that what a job's state holds does not
 * depend on which job compiled it. Only bytes this module made from text are
 * ever loaded as binary: a binary chunk in a file is refused as before.
 *
 * One cache per run (a --watch re-run gets a new one, and so sees edits). */
#ifndef NN_CHUNKS_H
#define NN_CHUNKS_H

#include <stddef.h>

#include <lua.h>

typedef struct nn_chunks nn_chunks;

/* An empty cache; max_memory caps the state that compiles each file (0: the
 * sandbox default). NULL when out of memory. */
nn_chunks *nn_chunks_new(size_t max_memory);
void nn_chunks_free(nn_chunks *c);

/* Pushes the chunk of the Lua source file at path onto L's stack, as
 * nn_sandbox_loadfile does: LUA_OK, or its error status with the same message
 * on the stack (a missing file, a syntax error, a binary chunk refused, ...).
 * A file that fails to compile is not cached. c NULL: the file is read and
 * compiled in L, with no cache. */
int nn_chunks_load(nn_chunks *c, lua_State *L, const char *path);

#endif
