/* nn_spool: a scratch file for a writer whose output must begin with what it
 * learns only at the end (glb's JSON, ply's counts): the bulk goes here as
 * chunks arrive, and is copied after the header at commit.
 *
 * Owns: an anonymous file beside the output (created, then unlinked at once,
 * so nothing is left behind whatever happens, and it is on the output's disk,
 * not in memory), buffered writes that keep the first error, and the copy into
 * an nn_file. Errors name the output. */
#ifndef NN_SPOOL_H
#define NN_SPOOL_H

#include <stddef.h>
#include <stdint.h>

#include "nn_error.h"
#include "nn_file.h"

typedef struct nn_spool nn_spool;

/* A spool for the output `path`. NULL with err set on failure. */
nn_spool *nn_spool_open(const char *path, nn_error *err);

void nn_spool_put(nn_spool *s, const void *p, size_t n);
/* Little-endian, whatever the host. */
void nn_spool_u32(nn_spool *s, uint32_t x);
void nn_spool_f32(nn_spool *s, float x);
void nn_spool_u8(nn_spool *s, uint8_t x);
/* n floats or n 32-bit integers, little-endian. */
void nn_spool_f32s(nn_spool *s, const float *p, size_t n);
void nn_spool_u32s(nn_spool *s, const uint32_t *p, size_t n);

/* Bytes put so far. */
uint64_t nn_spool_size(const nn_spool *s);

/* 0 while every write so far succeeded, else -1 with err set. */
int nn_spool_check(const nn_spool *s, nn_error *err);

/* Appends everything spooled to `out`. 0, or -1 with err set. */
int nn_spool_copy(nn_spool *s, nn_file *out, nn_error *err);

/* Closes and frees; NULL is allowed. */
void nn_spool_free(nn_spool *s);

#endif
