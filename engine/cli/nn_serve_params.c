#include "nn_serve_params.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_packlua.h"
#include "nn_text.h"

/* A number without a range of its own may still not be absurd: past this
 * magnitude no frame unit means anything, and the run's own limits would
 * only meet it later, after a costly start. */
#define UNRANGED_MAX 1e9

static const struct {
    const char *name;
    int kind;
} KINDS[] = {
    {"number", NN_SP_NUMBER}, {"boolean", NN_SP_BOOLEAN}, {"string", NN_SP_STRING}, {"list", NN_SP_LIST},
};

static int kind_of(const char *s)
{
    for (size_t i = 0; i < sizeof KINDS / sizeof KINDS[0]; i++)
        if (!strcmp(s, KINDS[i].name)) return KINDS[i].kind;
    return -1;
}

static const char *kind_name(int k)
{
    static const char *const NAMES[] = {"a number", "true or false", "a string", "a list of numbers"};
    return NAMES[k];
}

static double num_or_inf(const cJSON *x) { return cJSON_IsNumber(x) ? x->valuedouble : INFINITY; }

/* One entry of the description into *sp; -1 when it is not what studio.lua writes. */
static int read_param(const cJSON *e, nn_sparam *sp)
{
    const cJSON *name = cJSON_GetObjectItemCaseSensitive(e, "name");
    const cJSON *kind = cJSON_GetObjectItemCaseSensitive(e, "kind");
    if (!cJSON_IsString(name) || !cJSON_IsString(kind) || strlen(name->valuestring) >= NN_SP_NAME_MAX) return -1;
    snprintf(sp->name, sizeof sp->name, "%s", name->valuestring);
    if ((sp->kind = kind_of(kind->valuestring)) < 0) return -1;
    sp->integer = cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(e, "integer"));
    const cJSON *def = cJSON_GetObjectItemCaseSensitive(e, "default");
    if (sp->kind == NN_SP_LIST) {
        sp->nlist = cJSON_GetArraySize(def);
        if (sp->nlist < 1 || sp->nlist > NN_SP_LIST_MAX) return -1;
    }
    const cJSON *range = cJSON_GetObjectItemCaseSensitive(e, "range");
    if (cJSON_GetArraySize(range) == 2) {
        sp->has_range = 1;
        sp->lo = cJSON_IsNumber(cJSON_GetArrayItem(range, 0)) ? cJSON_GetArrayItem(range, 0)->valuedouble : -INFINITY;
        sp->hi = num_or_inf(cJSON_GetArrayItem(range, 1));
    }
    const cJSON *c;
    cJSON_ArrayForEach(c, cJSON_GetObjectItemCaseSensitive(e, "choices"))
        if (cJSON_IsString(c) && nn_strs_add(&sp->choices, c->valuestring)) return -1;
    return 0;
}

static int parse_description(const char *json, nn_sparams *out, nn_error *err)
{
    cJSON *root = cJSON_Parse(json);
    const cJSON *list = cJSON_GetObjectItemCaseSensitive(root, "params");
    int n = cJSON_GetArraySize(list), rc = 0;
    out->v = calloc((size_t)n + 1, sizeof *out->v);
    if (!root || !out->v) rc = nn_error_set(err, "cannot read the style's parameters");
    const cJSON *e;
    cJSON_ArrayForEach(e, list)
    {
        if (rc) break;
        if (read_param(e, &out->v[out->n++]) != 0) rc = nn_error_set(err, "cannot read the style's parameters");
    }
    cJSON_Delete(root);
    return rc;
}

int nn_sparams_load(const char *scripts_dir, const char *const *dirs, int ndirs, const char *style,
                    nn_sparams *out, nn_error *err)
{
    memset(out, 0, sizeof *out);
    nn_strs json = {0}, error = {0};
    nn_packlua c = {.scripts_dir = scripts_dir, .dirs = dirs, .ndirs = ndirs, .module = "nurnie.studio",
                    .fn = "params", .chunk = style};
    nn_packlua_field fields[] = {{"json", &json}, {"error", &error}};
    int rc = nn_packlua_call(&c, fields, 2, err, NULL);
    if (rc == 0 && error.n) {
        nn_error_set(err, "%s", error.v[0]);
        rc = 2;
    } else if (rc == 0 && json.n != 1) {
        nn_error_set(err, "%s: no parameters", style);
        rc = 2;
    } else if (rc == 0) {
        rc = parse_description(json.v[0], out, err) ? 1 : 0;
        if (rc == 0 && !(out->json = strdup(json.v[0]))) rc = 1, nn_error_set(err, "out of memory");
    }
    nn_strs_free(&json);
    nn_strs_free(&error);
    if (rc) nn_sparams_free(out);
    return rc;
}

void nn_sparams_free(nn_sparams *p)
{
    for (int i = 0; p->v && i < p->n; i++) nn_strs_free(&p->v[i].choices);
    free(p->v);
    free(p->json);
    memset(p, 0, sizeof *p);
}

static const nn_sparam *find(const nn_sparams *p, const char *name)
{
    for (int i = 0; i < p->n; i++)
        if (!strcmp(p->v[i].name, name)) return &p->v[i];
    return NULL;
}

/* "unknown parameter 'x' (did you mean 'y'?)", the name cleaned for showing. */
static int unknown(const nn_sparams *p, const char *name, nn_error *err)
{
    char shown[96];
    nn_text_clean(shown, sizeof shown, name, strnlen(name, 64), 0);
    const char *best = NULL;
    int best_d = 0, len = (int)strlen(name);
    for (int i = 0; i < p->n; i++) {
        int d = nn_text_distance(name, p->v[i].name);
        if (d <= (len / 3 > 2 ? len / 3 : 2) && (!best || d < best_d)) best = p->v[i].name, best_d = d;
    }
    if (best) return nn_error_set(err, "unknown parameter '%s' (did you mean '%s'?)", shown, best);
    return nn_error_set(err, "unknown parameter '%s'", shown);
}

/* A number as the run reads it back: exactly (%.17g), and with a decimal
 * point when the default is not an integer, so that Lua gives it the
 * default's type (8 stays an integer, 1.0 a float), as --set from the shell. */
static void format_number(char *out, size_t n, double x, int integer)
{
    if (integer && x == floor(x) && fabs(x) < 9007199254740992.0) {
        snprintf(out, n, "%.0f", x);
        return;
    }
    snprintf(out, n, "%.17g", x);
    if (!strpbrk(out, ".en")) strncat(out, ".0", n - strlen(out) - 1);
}

static int check_number(const nn_sparam *sp, const cJSON *v, char *out, size_t n, nn_error *err)
{
    if (!cJSON_IsNumber(v)) return nn_error_set(err, "params.%s: must be a number", sp->name);
    double x = v->valuedouble;
    if (!isfinite(x)) return nn_error_set(err, "params.%s: must be a finite number", sp->name);
    if (sp->has_range && (x < sp->lo || x > sp->hi)) {
        if (isinf(sp->hi)) return nn_error_set(err, "params.%s: %g is out of range (%g or more)", sp->name, x, sp->lo);
        return nn_error_set(err, "params.%s: %g is out of range (%g to %g)", sp->name, x, sp->lo, sp->hi);
    }
    if (!sp->has_range && fabs(x) > UNRANGED_MAX)
        return nn_error_set(err, "params.%s: %g is out of range (-%g to %g)", sp->name, x, UNRANGED_MAX, UNRANGED_MAX);
    format_number(out, n, x, sp->integer);
    return 0;
}

static int check_string(const nn_sparam *sp, const cJSON *v, char *out, size_t n, nn_error *err)
{
    if (!cJSON_IsString(v)) return nn_error_set(err, "params.%s: must be a string", sp->name);
    size_t len = strlen(v->valuestring);
    if (len > NN_SP_TEXT_MAX) return nn_error_set(err, "params.%s: longer than %d bytes", sp->name, NN_SP_TEXT_MAX);
    if (nn_text_bad_byte(v->valuestring, len) >= 0)
        return nn_error_set(err, "params.%s: not one line of UTF-8 text", sp->name);
    if (sp->choices.n && !nn_strs_has(&sp->choices, v->valuestring))
        return nn_error_set(err, "params.%s: must be one of its choices (\"%s\", ...)", sp->name, sp->choices.v[0]);
    snprintf(out, n, "%s", v->valuestring);
    return 0;
}

static int check_value(const nn_sparam *sp, const cJSON *v, char *out, size_t n, nn_error *err)
{
    switch (sp->kind) {
    case NN_SP_NUMBER: return check_number(sp, v, out, n, err);
    case NN_SP_STRING: return check_string(sp, v, out, n, err);
    case NN_SP_BOOLEAN:
        if (!cJSON_IsBool(v)) return nn_error_set(err, "params.%s: must be %s", sp->name, kind_name(sp->kind));
        snprintf(out, n, "%s", cJSON_IsTrue(v) ? "true" : "false");
        return 0;
    default: break;
    }
    if (!cJSON_IsArray(v) || cJSON_GetArraySize(v) != sp->nlist)
        return nn_error_set(err, "params.%s: must be a list of %d numbers", sp->name, sp->nlist);
    size_t used = 0;
    out[0] = 0;
    for (int i = 0; i < sp->nlist; i++) {
        char one[64];
        if (check_number(sp, cJSON_GetArrayItem(v, i), one, sizeof one, err)) return -1;
        used += (size_t)snprintf(out + used, n - used, "%s%s", i ? "," : "", one);
        if (used >= n) return nn_error_set(err, "params.%s: too long", sp->name);
    }
    return 0;
}

int nn_sparams_sets(const nn_sparams *p, const void *values, nn_strs *sets, nn_error *err)
{
    const cJSON *obj = values, *v;
    if (obj && !cJSON_IsObject(obj)) return nn_error_set(err, "params: must be an object of name: value");
    cJSON_ArrayForEach(v, obj)
    {
        const nn_sparam *sp = v->string ? find(p, v->string) : NULL;
        if (!sp) return unknown(p, v->string ? v->string : "", err);
        char text[NN_SP_TEXT_MAX + 1 + NN_SP_LIST_MAX * 32];
        if (check_value(sp, v, text, sizeof text, err)) return -1;
        if (nn_strs_addf(sets, "%s=%s", sp->name, text)) return nn_error_set(err, "out of memory");
    }
    return 0;
}
