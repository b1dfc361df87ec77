/* nn_serve_params: the style's parameters as `nurnie serve` knows them, and
 * the check of a request's values against them.
 *
 * Owns: the table of a style's parameters (name, kind, default, range or
 * choices), read from the style in the sandbox by scripts/nurnie/studio.lua
 * (the JSON the page builds its panel from), and the turning of a request's
 * JSON values into the --set arguments of a run. A value is refused, with a
 * one-line message, unless it names a parameter, has its kind, is finite and
 * lies in its range (or is one of its choices): the server answers 400 with
 * that message and no run starts. */
#ifndef NN_SERVE_PARAMS_H
#define NN_SERVE_PARAMS_H

#include <stddef.h>

#include "nn_error.h"
#include "nn_strs.h"

enum { NN_SP_NUMBER, NN_SP_BOOLEAN, NN_SP_STRING, NN_SP_LIST };

#define NN_SP_NAME_MAX 64
#define NN_SP_LIST_MAX 8
#define NN_SP_TEXT_MAX 256 /* the longest string value a request may set */

typedef struct nn_sparam {
    char name[NN_SP_NAME_MAX];
    int kind, integer, nlist; /* nlist: a list's length */
    int has_range;
    double lo, hi;            /* the range, when has_range (hi may be +inf) */
    nn_strs choices;          /* a string's choices; empty: any text */
} nn_sparam;

typedef struct nn_sparams {
    nn_sparam *v;
    int n;
    char *json; /* the description, as the page reads it */
} nn_sparams;

/* The parameters of the style file `style`, loaded in the sandbox with the
 * engine's scripts and the search folders dirs on the require path. 0; or 2
 * with err set to the style's own error (it does not load); 1 out of memory. */
int nn_sparams_load(const char *scripts_dir, const char *const *dirs, int ndirs, const char *style,
                    nn_sparams *out, nn_error *err);
void nn_sparams_free(nn_sparams *p);

/* The --set arguments ("name=value") for a request's values, the parsed
 * JSON object (a cJSON *) {"name": value, ...}, appended to sets; 0, or -1
 * with err set to why the request is refused. */
int nn_sparams_sets(const nn_sparams *p, const void *values, nn_strs *sets, nn_error *err);

#endif
