/* nn_packcmd: what the pack commands (`nurnie packs`, `styles`, `check`)
 * share — their options, and what a pack or a style says of itself, read in
 * the sandbox by scripts/nurnie/packs.lua. */
#ifndef NN_PACKCMD_H
#define NN_PACKCMD_H

#include "nn_packdir.h"
#include "nn_part.h"
#include "nn_strs.h"

#define NN_PACKCMD_MAX_FLAGS 32

typedef struct nn_packcmd_args {
    const char *packs[NN_PACKCMD_MAX_FLAGS];   /* --pack DIR */
    const char *kitbash[NN_PACKCMD_MAX_FLAGS]; /* --kitbash DIR (check only) */
    const char *pos[4];                        /* positional arguments */
    int npacks, nkitbash, npos;
    unsigned long long max_steps, max_memory_mb; /* --max-steps, --max-memory (check only; 0: default) */
    unsigned long long max_seconds;              /* --max-seconds (check only; 0: default) */
} nn_packcmd_args;

/* Parses argv[2..]: --pack DIR (repeatable), --kitbash DIR, --max-steps N,
 * --max-memory MB and --max-seconds N when with_kitbash,
 * -h (prints usage, exits 0), and up to maxpos positional arguments. 0, or 2
 * after printing a one-line error. */
int nn_packcmd_parse(int argc, char **argv, int with_kitbash, int maxpos, const char *usage, nn_packcmd_args *a);

/* The data folder and the search path of the parsed --pack flags; 0, or the
 * exit status after printing the error. */
int nn_packcmd_setup(const nn_packcmd_args *a, char *data, size_t n, nn_search *s);

/* The search folders as a plain list with `first` (if not NULL) in front;
 * malloc'd (NULL out of memory). */
const char **nn_packcmd_path(const nn_search *s, const char *first, int *n);

typedef struct nn_pack_info {
    nn_strs name, version, description, engine, parts, rules, styles, error;
} nn_pack_info;

/* Reads the manifest of the pack in folder d (with d's search folder first
 * on the require path, so a hidden pack reads as itself). A broken manifest
 * is not a failure: its problems are in info->error. 0, or 1 out of memory. */
int nn_pack_info_load(const char *data_dir, const nn_search *s, const nn_pack_dir *d, nn_pack_info *info);
void nn_pack_info_free(nn_pack_info *info);

typedef struct nn_style_info {
    nn_strs name, description, packs, error;
} nn_style_info;

/* Loads the style file in the sandbox (its own folder first on the require
 * path, then the search path) for its description and the packs it uses. */
int nn_style_info_load(const char *data_dir, const nn_search *s, const char *path, nn_style_info *info);
void nn_style_info_free(nn_style_info *info);

#endif
