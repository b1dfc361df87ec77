#include "nn_frame.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "nn_clip.h"
#include "nn_frame_geom.h"
#include "nn_outline.h"
#include "nn_text.h"

#define FILE_LIMIT (16L * 1024 * 1024)
#define MAX_NODES 100000
#define MAX_DEPTH 5    /* version 1 */
#define MAX_DEPTH_V2 6 /* frame, nodes, node, holes, hole, point */
#define COORD_LIMIT 1e6
#define PERP_TOL 1e-6
#define SHOW_MAX 40
#define SHOW_BUF (4 * SHOW_MAX + 8)
#define SNIPPET 12 /* bytes of text shown after a syntax error */

#define NAME_RULE "use 1 to 63 of the characters A-Z a-z 0-9 _ . -"

typedef struct ctx {
    const char *path;
    nn_error *err;
    char where[128]; /* "node 3 'wing': " while a node is read */
    int version;     /* the file's nurnie_frame, once read */
    double tol;      /* lengths closer than this are equal (from the nodes' extent) */
} ctx;

/* ---- messages ---- */

#define fail(c, ...) nn_error_at((c)->err, (c)->path, (c)->where, __VA_ARGS__)

static int fail_oom(ctx *c) { return nn_error_set(c->err, "%s: out of memory", c->path); }

static void line_col(const char *text, size_t pos, int *line, int *col)
{
    size_t start = 0;
    *line = 1;
    for (size_t i = 0; i < pos; i++)
        if (text[i] == '\n') {
            ++*line;
            start = i + 1;
        }
    *col = (int)(pos - start) + 1;
}

static int fail_at(ctx *c, const char *text, size_t pos, const char *fmt, ...) NN_PRINTF(4, 5);
static int fail_at(ctx *c, const char *text, size_t pos, const char *fmt, ...)
{
    char what[NN_ERROR_MAX];
    int line, col;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    line_col(text, pos, &line, &col);
    return nn_error_set(c->err, "%s:%d:%d: %s", c->path, line, col, what);
}

/* User text inside a message, between `quote` characters: it must stay one line
 * of ASCII and short, whatever bytes the file holds. `out` holds SHOW_BUF bytes. */
static const char *show_bytes(char *out, const char *s, size_t len, char quote)
{
    char *o = out;
    size_t i;
    for (i = 0; i < len && i < SHOW_MAX; i++) {
        unsigned char ch = (unsigned char)s[i];
        if (ch == '\n' || ch == '\t' || ch == (unsigned char)quote || ch == '\\') {
            *o++ = '\\';
            *o++ = ch == '\n' ? 'n' : ch == '\t' ? 't' : (char)ch;
        } else if (ch < 32 || ch > 126) {
            o += sprintf(o, "\\x%02x", ch);
        } else {
            *o++ = (char)ch;
        }
    }
    if (i < len) {
        memcpy(o, "...", 3);
        o += 3;
    }
    *o = '\0';
    return out;
}

/* For '%s' in a message; show_q for "%s". */
static const char *show(char *out, const char *s) { return show_bytes(out, s, strlen(s), '\''); }
static const char *show_q(char *out, const char *s) { return show_bytes(out, s, strlen(s), '"'); }

static const char *kind(const cJSON *j)
{
    if (cJSON_IsString(j)) return j->valuestring[0] ? "a string" : "an empty string";
    if (cJSON_IsNumber(j)) return "a number";
    if (cJSON_IsBool(j)) return "a boolean";
    if (cJSON_IsNull(j)) return "null";
    if (cJSON_IsArray(j)) return "a list";
    if (cJSON_IsObject(j)) return "an object";
    return "an unknown value";
}

/* ---- small helpers ---- */

static int json_space(char ch) { return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r'; }

static int name_char(char ch)
{
    return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') ||
           ch == '_' || ch == '.' || ch == '-';
}

static int valid_name(const char *s)
{
    size_t i;
    for (i = 0; s[i]; i++)
        if (i >= NN_FRAME_NAME_MAX || !name_char(s[i])) return 0;
    return i > 0;
}

static const cJSON *get(const cJSON *obj, const char *key)
{
    return cJSON_GetObjectItemCaseSensitive(obj, key);
}

static int count_items(const cJSON *list)
{
    int n = 0;
    for (const cJSON *it = list->child; it; it = it->next) n++;
    return n;
}

/* ---- keys: duplicates and unknown names ---- */

typedef struct keyref {
    const char *key;
    int pos;
} keyref;

static int keyref_cmp(const void *pa, const void *pb)
{
    const keyref *a = pa, *b = pb;
    int d = strcmp(a->key, b->key);
    return d ? d : (a->pos > b->pos) - (a->pos < b->pos);
}

/* Sorts the keys and returns the index, in the sorted array, of the repeat that
 * comes first in the file (keys[r - 1] is what it repeats), or -1. Sorting keeps
 * a params object with many keys O(n log n). */
static int first_repeat(keyref *keys, int n)
{
    int best = -1;
    qsort(keys, (size_t)n, sizeof *keys, keyref_cmp);
    for (int i = 1; i < n; i++)
        if (!strcmp(keys[i].key, keys[i - 1].key) && (best < 0 || keys[i].pos < keys[best].pos)) best = i;
    return best;
}

static int check_repeats(ctx *c, const cJSON *obj, const char *field)
{
    int n = count_items(obj), i = 0;
    if (n < 2) return 0;
    keyref *keys = malloc((size_t)n * sizeof *keys);
    if (!keys) return fail_oom(c);
    for (const cJSON *it = obj->child; it; it = it->next, i++)
        keys[i] = (keyref){it->string ? it->string : "", i};
    int r = first_repeat(keys, n);
    char b[SHOW_BUF];
    if (r >= 0) fail(c, "%sduplicate key '%s'", field, show(b, keys[r].key));
    free(keys);
    return r >= 0 ? -1 : 0;
}


typedef struct keyset {
    const char *const *keys;
    int v2;                     /* keys[v2] is the first of version 2 */
    const char *list, *list_v2; /* for the message */
} keyset;

/* Version 2's keys come after version 1's, from `v2` on. */
static const char *const frame_key_names[] = {"nurnie_frame", "name", "symmetry", "nodes",
                                              "symmetry_at", "source", "surface", NULL};
static const char *const node_key_names[] = {"name", "origin", "u", "v", "size", "params", "tags",
                                             "outline", "holes", "hull", NULL};
static const keyset frame_keys = {frame_key_names, 4,
                                  "a frame's keys are nurnie_frame, name, symmetry, nodes",
                                  "a frame's keys are nurnie_frame, name, symmetry, symmetry_at, nodes, source, surface"};
static const keyset node_keys = {node_key_names, 7, "a node's keys are name, origin, u, v, size, params, tags",
                                 "a node's keys are name, origin, u, v, size, params, tags, outline, holes, hull"};

/* Within 2 edits, and not a replacement of the whole word ('w' is not a typo of 'u'). */
static const char *closest_key(const char *key, const keyset *ks)
{
    const char *best = NULL;
    int best_d = 3;
    size_t klen = strlen(key);
    for (const char *const *k = ks->keys; *k; k++) {
        int d = nn_text_distance(key, *k);
        size_t longer = klen > strlen(*k) ? klen : strlen(*k);
        if (d < best_d && (size_t)d < longer) {
            best_d = d;
            best = *k;
        }
    }
    return best;
}

static int known_key(const char *key, const keyset *ks)
{
    for (const char *const *k = ks->keys; *k; k++)
        if (!strcmp(key, *k)) return 1;
    return 0;
}

/* A version 1 frame knows only the first keys of the set: a key of version 2
 * in it is named as such. */
static int check_unknown(ctx *c, const cJSON *obj, const keyset *ks)
{
    for (const cJSON *it = obj->child; it; it = it->next) {
        const char *key = it->string ? it->string : "";
        if (known_key(key, ks)) {
            for (int k = ks->v2; c->version < 2 && ks->keys[k]; k++)
                if (!strcmp(key, ks->keys[k]))
                    return fail(c, "%s: needs \"nurnie_frame\": 2 (a version 1 frame has no '%s')", key, key);
            continue;
        }
        char b[SHOW_BUF];
        const char *near = closest_key(key, ks);
        if (near) return fail(c, "unknown key '%s' (did you mean '%s'?)", show(b, key), near);
        return fail(c, "unknown key '%s' (%s)", show(b, key), c->version < 2 ? ks->list : ks->list_v2);
    }
    return 0;
}

/* ---- text and JSON ---- */

static int blank(const char *s, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!json_space(s[i])) return 0;
    return 1;
}

/* cJSON would accept deep nesting (up to 1000) and recurse; a frame never needs
 * more than frame > nodes > node > params > list (and a version 2 frame one
 * level more, a hole's points), and the scan can say where. Before the parse
 * the version is unknown: past six levels the place shown is where the fifth
 * was passed, as for version 1. */
static int check_depth(ctx *c, const char *text, size_t len, int max_depth)
{
    int depth = 0, in_string = 0;
    size_t past5 = 0;
    for (size_t i = 0; i < len; i++) {
        char ch = text[i];
        if (in_string) {
            if (ch == '\\') i++;
            else if (ch == '"') in_string = 0;
        } else if (ch == '"') {
            in_string = 1;
        } else if (ch == '{' || ch == '[') {
            if (++depth == MAX_DEPTH + 1 && !past5) past5 = i;
            if (depth > max_depth)
                return max_depth == MAX_DEPTH
                           ? fail_at(c, text, i, "nested too deeply: a frame file has at most %d levels "
                                     "(frame, nodes, node, params, list)", MAX_DEPTH)
                           : fail_at(c, text, past5, "nested too deeply: a frame file has at most %d levels "
                                     "(frame, nodes, node, params, list; %d for a hole's points in version 2)",
                                     MAX_DEPTH, MAX_DEPTH_V2);
        } else if ((ch == '}' || ch == ']') && depth > 0) {
            depth--;
        }
    }
    return 0;
}

static int syntax_error(ctx *c, const char *text, size_t len, size_t pos)
{
    char b[SHOW_BUF];
    if (pos > len) pos = len;
    size_t n = len - pos < SNIPPET ? len - pos : SNIPPET;
    return fail_at(c, text, pos, "JSON syntax error near '%s'", show_bytes(b, text + pos, n, '\''));
}

/* cJSON reports a string it could not read (an unterminated one, or a key
 * without quotes) one byte past where it starts. */
static size_t error_pos(const char *text, size_t pos)
{
    if (pos == 0 || json_space(text[pos - 1])) return pos;
    size_t q = pos - 1, k = q;
    while (k > 0 && json_space(text[k - 1])) k--;
    int key_place = k > 0 && (text[k - 1] == '{' || text[k - 1] == ',');
    return key_place || text[q] == '"' ? q : pos;
}

/* `text` is NUL-terminated at len (a guard should cJSON ever read past the end). */
static cJSON *parse_json(ctx *c, const char *text, size_t len)
{
    const char *end = NULL;
    cJSON *root = cJSON_ParseWithLengthOpts(text, len, &end, 0);
    size_t pos = end ? (size_t)(end - text) : 0;
    if (root) {
        while (pos < len && json_space(text[pos])) pos++;
        if (pos == len) return root;
        cJSON_Delete(root);
    } else {
        pos = error_pos(text, pos < len ? pos : len);
    }
    syntax_error(c, text, len, pos);
    return NULL;
}

/* ---- top level ---- */

static int check_version(ctx *c, const cJSON *root)
{
    const cJSON *v = get(root, "nurnie_frame");
    if (!v)
        return fail(c, "missing key 'nurnie_frame' (a frame file is a JSON object with \"nurnie_frame\": 1)");
    if (!cJSON_IsNumber(v))
        return fail(c, "nurnie_frame: must be the version number 1 or 2, got %s", kind(v));
    if (v->valuedouble != 1 && v->valuedouble != 2)
        return fail(c, "nurnie_frame: version %g is not supported (this nurnie reads versions 1 and 2)",
                    v->valuedouble);
    c->version = (int)v->valuedouble;
    return 0;
}

static int check_name(ctx *c, const cJSON *j)
{
    char b[SHOW_BUF];
    if (!cJSON_IsString(j)) return fail(c, "name: must be a string, got %s (%s)", kind(j), NAME_RULE);
    const char *s = j->valuestring;
    size_t len = strlen(s);
    if (valid_name(s)) return 0;
    if (len == 0) return fail(c, "name: must not be empty (%s)", NAME_RULE);
    if (len > NN_FRAME_NAME_MAX) return fail(c, "name: \"%s\" is %zu bytes long (%s)", show_q(b, s), len, NAME_RULE);
    return fail(c, "name: \"%s\" has a character that is not allowed (%s)", show_q(b, s), NAME_RULE);
}

/* The file's base name without its extension, made into a valid name. */
static char *default_name(const char *path)
{
    const char *base = strrchr(path, '/') ? strrchr(path, '/') + 1 : path;
    const char *dot = strrchr(base, '.');
    size_t len = dot && dot != base ? (size_t)(dot - base) : strlen(base);
    if (len > NN_FRAME_NAME_MAX) len = NN_FRAME_NAME_MAX;
    if (len == 0) return strdup("frame");
    char *s = malloc(len + 1);
    if (!s) return NULL;
    for (size_t i = 0; i < len; i++) s[i] = name_char(base[i]) ? base[i] : '_';
    s[len] = '\0';
    return s;
}

static int read_frame_name(ctx *c, nn_frame *f, const cJSON *root)
{
    const cJSON *j = get(root, "name");
    if (j && check_name(c, j)) return -1;
    f->name = j ? strdup(j->valuestring) : default_name(c->path);
    return f->name ? 0 : fail_oom(c);
}

static int read_symmetry(ctx *c, nn_frame *f, const cJSON *root)
{
    static const char *const axes[] = {"x", "y", "z"};
    const cJSON *j = get(root, "symmetry");
    f->symmetry = NN_SYM_NONE;
    if (!j) return 0;
    if (cJSON_IsString(j)) {
        for (int a = 0; a < 3; a++)
            if (!strcmp(j->valuestring, axes[a])) {
                f->symmetry = a;
                return 0;
            }
        if (!strcmp(j->valuestring, "none")) return 0;
    }
    char b[SHOW_BUF], got[SHOW_BUF + 2];
    if (cJSON_IsString(j)) snprintf(got, sizeof got, "\"%s\"", show_q(b, j->valuestring));
    else snprintf(got, sizeof got, "%s", kind(j));
    return fail(c, "symmetry: must be one of \"x\", \"y\", \"z\", \"none\", got %s", got);
}

/* ---- nodes ---- */

void nn_frame_node_clear(nn_node *n)
{
    free(n->name);
    for (int i = 0; i < n->ntags; i++) free(n->tags[i]);
    free(n->tags);
    cJSON_Delete(n->params);
    if (n->outline) nn_poly_free(n->outline);
    free(n->outline);
}

static void node_defaults(nn_node *n, int index)
{
    static const double identity[6] = {1, 0, 0, 0, 1, 0};
    memset(n, 0, sizeof *n);
    n->src_index = index;
    n->partner = -1;
    n->primary = 1;
    memcpy(n->mirror_map, identity, sizeof identity);
}

static void set_where(ctx *c, int index, const cJSON *j)
{
    const cJSON *name = cJSON_IsObject(j) ? get(j, "name") : NULL;
    if (cJSON_IsString(name) && valid_name(name->valuestring))
        snprintf(c->where, sizeof c->where, "node %d '%s': ", index, name->valuestring);
    else
        snprintf(c->where, sizeof c->where, "node %d: ", index);
}

/* A list of n finite numbers; limit > 0 also bounds their magnitude. */
static int read_numbers(ctx *c, const cJSON *node, const char *key, int n, double limit, double *out)
{
    const cJSON *j = get(node, key);
    if (!j) return fail(c, "missing key '%s'", key);
    if (!cJSON_IsArray(j)) return fail(c, "%s: must be a list of %d numbers, got %s", key, n, kind(j));
    int count = count_items(j), i = 0;
    if (count != n)
        return fail(c, "%s: must be a list of %d numbers, got a list of %d", key, n, count);
    for (const cJSON *it = j->child; it; it = it->next, i++) {
        double x = it->valuedouble;
        if (!cJSON_IsNumber(it))
            return fail(c, "%s: must be a list of %d numbers, but item %d is %s", key, n, i, kind(it));
        if (!isfinite(x)) return fail(c, "%s: item %d must be a finite number, got %g", key, i, x);
        if (limit > 0 && fabs(x) > limit)
            return fail(c, "%s: item %d is %g, larger than %g in magnitude", key, i, x, limit);
        out[i] = x;
    }
    return 0;
}

static int read_direction(ctx *c, const cJSON *node, const char *key, nn_vec3 *out)
{
    double x[3];
    if (read_numbers(c, node, key, 3, 0, x)) return -1;
    /* Scaling by the largest component first keeps 1e-200 or 1e300 from
     * underflowing or overflowing the length. */
    double m = fmax(fabs(x[0]), fmax(fabs(x[1]), fabs(x[2])));
    if (m == 0) return fail(c, "%s: must not be zero-length, got [%g, %g, %g]", key, x[0], x[1], x[2]);
    *out = nn_v3_norm(nn_v3(x[0] / m, x[1] / m, x[2] / m));
    return 0;
}

static int read_geometry(ctx *c, const cJSON *j, nn_node *out)
{
    double o[3];
    if (read_numbers(c, j, "origin", 3, COORD_LIMIT, o) || read_direction(c, j, "u", &out->u) ||
        read_direction(c, j, "v", &out->v))
        return -1;
    double d = nn_v3_dot(out->u, out->v);
    if (fabs(d) > PERP_TOL)
        return fail(c, "v: must be perpendicular to u (after normalising, u.v = %.3g; at most %g is allowed)",
                    d, PERP_TOL);
    if (read_numbers(c, j, "size", 2, COORD_LIMIT, out->size)) return -1;
    if (!(out->size[0] > 0 && out->size[1] > 0))
        return fail(c, "size: must be two positive numbers, got [%g, %g]", out->size[0], out->size[1]);
    out->origin = nn_v3(o[0], o[1], o[2]);
    out->n = nn_v3_norm(nn_v3_cross(out->u, out->v));
    return 0;
}

/* A string a style will see (a tag, a params key or value) must be text: no
 * stray bytes that would turn into garbage in a message or an output. Fills
 * `why` ("byte 3 is 0xff") and returns 1 when it is not. */
static int not_text(const char *s, char *why, size_t n)
{
    long at = nn_text_bad_byte(s, strlen(s));
    if (at < 0) return 0;
    snprintf(why, n, "byte %ld is 0x%02x", at, (unsigned char)s[at]);
    return 1;
}

static int check_param_text(ctx *c, const cJSON *p, const char *key)
{
    char why[48];
    if (not_text(p->string ? p->string : "", why, sizeof why))
        return fail(c, "params: the key '%s' is not printable UTF-8 text (%s)", key, why);
    if (cJSON_IsString(p) && not_text(p->valuestring, why, sizeof why))
        return fail(c, "params: '%s' is not printable UTF-8 text (%s)", key, why);
    int i = 0;
    for (const cJSON *e = cJSON_IsArray(p) ? p->child : NULL; e; e = e->next, i++)
        if (cJSON_IsString(e) && not_text(e->valuestring, why, sizeof why))
            return fail(c, "params: '%s': item %d is not printable UTF-8 text (%s)", key, i, why);
    return 0;
}

static int check_param(ctx *c, const cJSON *p)
{
    char b[SHOW_BUF];
    const char *key = show(b, p->string ? p->string : "");
    if (check_param_text(c, p, key)) return -1;
    if (cJSON_IsNumber(p) && !isfinite(p->valuedouble))
        return fail(c, "params: '%s' must be a finite number, got %g", key, p->valuedouble);
    if (cJSON_IsNumber(p) || cJSON_IsBool(p) || cJSON_IsString(p)) return 0;
    if (!cJSON_IsArray(p))
        return fail(c, "params: '%s' must be a number, boolean, string or list of numbers and strings, got %s",
                    key, kind(p));
    int i = 0;
    for (const cJSON *e = p->child; e; e = e->next, i++) {
        if (cJSON_IsString(e)) continue;
        if (!cJSON_IsNumber(e))
            return fail(c, "params: '%s': item %d must be a number or a string, got %s", key, i, kind(e));
        if (!isfinite(e->valuedouble))
            return fail(c, "params: '%s': item %d must be a finite number, got %g", key, i, e->valuedouble);
    }
    return 0;
}

/* The params object moves out of the parsed tree: the node owns it from here. */
static int read_params(ctx *c, cJSON *j, nn_node *out)
{
    const cJSON *p = get(j, "params");
    if (!p) return 0;
    if (!cJSON_IsObject(p)) return fail(c, "params: must be an object, got %s", kind(p));
    if (check_repeats(c, p, "params: ")) return -1;
    for (const cJSON *it = p->child; it; it = it->next)
        if (check_param(c, it)) return -1;
    out->params = cJSON_DetachItemFromObjectCaseSensitive(j, "params");
    return 0;
}

static int read_tags(ctx *c, const cJSON *j, nn_node *out)
{
    const cJSON *t = get(j, "tags");
    if (!t) return 0;
    if (!cJSON_IsArray(t)) return fail(c, "tags: must be a list of strings, got %s", kind(t));
    int n = count_items(t), i = 0;
    char why[48];
    for (const cJSON *it = t->child; it; it = it->next, i++) {
        if (!cJSON_IsString(it) || !it->valuestring[0])
            return fail(c, "tags: item %d must be a non-empty string, got %s", i, kind(it));
        if (not_text(it->valuestring, why, sizeof why))
            return fail(c, "tags: item %d is not printable UTF-8 text (%s)", i, why);
    }
    if (n == 0) return 0;
    if (!(out->tags = calloc((size_t)n, sizeof *out->tags))) return fail_oom(c);
    for (const cJSON *it = t->child; it; it = it->next, out->ntags++)
        if (!(out->tags[out->ntags] = strdup(it->valuestring))) return fail_oom(c);
    return 0;
}

/* ---- version 2: outlines ---- */

/* A ring: a list of [s, t] points, appended to p. `field` names it in messages
 * ("outline", "holes: item 2"). */
static int read_ring(ctx *c, const cJSON *j, const char *field, nn_poly *p)
{
    if (!cJSON_IsArray(j))
        return fail(c, "%s: must be a list of [s, t] points, got %s", field, kind(j));
    int n = count_items(j), i = 0;
    if (n < 3) return fail(c, "%s: has %d points, a polygon needs at least 3", field, n);
    if ((size_t)n + p->npts > NN_OUTLINE_MAX_POINTS)
        return fail(c, "%s: more than %d points with the holes (the limit)", field, NN_OUTLINE_MAX_POINTS);
    double *xy = malloc(2 * (size_t)n * sizeof *xy);
    if (!xy) return fail_oom(c);
    for (const cJSON *it = j->child; it; it = it->next, i++) {
        const cJSON *s = cJSON_IsArray(it) ? it->child : NULL, *t = s ? s->next : NULL;
        if (!s || !t || t->next || !cJSON_IsNumber(s) || !cJSON_IsNumber(t)) {
            free(xy);
            return fail(c, "%s: point %d must be a list of two numbers [s, t], got %s", field, i, kind(it));
        }
        if (!isfinite(s->valuedouble) || !isfinite(t->valuedouble) || fabs(s->valuedouble) > COORD_LIMIT ||
            fabs(t->valuedouble) > COORD_LIMIT) {
            free(xy);
            return fail(c, "%s: point %d must be two finite numbers of at most %g, got [%g, %g]", field, i,
                        COORD_LIMIT, s->valuedouble, t->valuedouble);
        }
        xy[2 * i] = s->valuedouble;
        xy[2 * i + 1] = t->valuedouble;
    }
    int rc = nn_poly_add_ring(p, xy, (size_t)n);
    free(xy);
    return rc ? fail_oom(c) : 0;
}

static int read_outline(ctx *c, const cJSON *j, nn_node *out)
{
    const cJSON *o = get(j, "outline"), *h = get(j, "holes");
    if (!o) return h ? fail(c, "holes: a node has holes only in an outline (add \"outline\")") : 0;
    if (!(out->outline = calloc(1, sizeof *out->outline))) return fail_oom(c);
    if (read_ring(c, o, "outline", out->outline)) return -1;
    if (h && !cJSON_IsArray(h)) return fail(c, "holes: must be a list of polygons, got %s", kind(h));
    int i = 0;
    for (const cJSON *it = h ? h->child : NULL; it; it = it->next, i++) {
        char field[32];
        snprintf(field, sizeof field, "holes: item %d", i);
        if (read_ring(c, it, field, out->outline)) return -1;
    }
    char why[NN_ERROR_MAX / 2];
    if (nn_outline_check(out->outline, out->size[0], out->size[1], c->tol, why, sizeof why))
        return fail(c, "outline: %s", why);
    return 0;
}

static int read_hull(ctx *c, const cJSON *j, nn_node *out)
{
    const cJSON *h = get(j, "hull");
    if (!h) return 0;
    if (!cJSON_IsBool(h)) return fail(c, "hull: must be true or false, got %s", kind(h));
    out->hull_only = cJSON_IsTrue(h);
    return 0;
}

static int read_node(ctx *c, cJSON *j, int index, nn_node *out)
{
    node_defaults(out, index);
    set_where(c, index, j);
    if (!cJSON_IsObject(j)) return fail(c, "must be an object, got %s", kind(j));
    if (check_repeats(c, j, "") || check_unknown(c, j, &node_keys)) return -1;
    const cJSON *name = get(j, "name");
    if (!name) return fail(c, "missing key 'name'");
    if (check_name(c, name)) return -1;
    if (!(out->name = strdup(name->valuestring))) return fail_oom(c);
    if (read_geometry(c, j, out) || read_params(c, j, out) || read_tags(c, j, out)) return -1;
    return 0;
}

static int check_unique_names(ctx *c, const nn_node *nodes, int n)
{
    keyref *keys = malloc((size_t)n * sizeof *keys);
    if (!keys) return fail_oom(c);
    for (int i = 0; i < n; i++) keys[i] = (keyref){nodes[i].name, i};
    int r = first_repeat(keys, n);
    const nn_node *dup = r >= 0 ? &nodes[keys[r].pos] : NULL, *first = r >= 0 ? &nodes[keys[r - 1].pos] : NULL;
    free(keys);
    if (!dup) return 0;
    return nn_error_set(c->err, "%s: node %d '%s': name: duplicate of node %d '%s'", c->path, dup->src_index,
                        dup->name, first->src_index, first->name);
}

static int read_nodes(ctx *c, nn_frame *f, cJSON *root)
{
    cJSON *list = cJSON_GetObjectItemCaseSensitive(root, "nodes");
    if (!list) return fail(c, "missing key 'nodes'");
    if (!cJSON_IsArray(list)) return fail(c, "nodes: must be a non-empty list of nodes, got %s", kind(list));
    int n = count_items(list), i = 0;
    if (n == 0) return fail(c, "nodes: must be a non-empty list of nodes, got an empty list");
    if (n > MAX_NODES) return fail(c, "nodes: %d nodes is more than the limit of %d", n, MAX_NODES);
    if (!(f->nodes = calloc((size_t)n, sizeof *f->nodes))) return fail_oom(c);
    for (cJSON *it = list->child; it; it = it->next, i++) {
        f->nnodes = i + 1;
        if (read_node(c, it, i, &f->nodes[i])) return -1;
    }
    /* Outlines are checked within the frame's tolerance, which needs every
     * node's rectangle: a second pass. */
    c->tol = nn_frame_tolerance(f);
    i = 0;
    for (cJSON *it = list->child; c->version >= 2 && it; it = it->next, i++) {
        set_where(c, i, it);
        if (read_outline(c, it, &f->nodes[i]) || read_hull(c, it, &f->nodes[i])) return -1;
    }
    c->where[0] = '\0';
    return check_unique_names(c, f->nodes, f->nnodes);
}

/* ---- version 2: the frame's own keys ---- */

static int read_symmetry_at(ctx *c, nn_frame *f, const cJSON *root)
{
    const cJSON *j = get(root, "symmetry_at");
    if (!j) return 0;
    if (!cJSON_IsNumber(j) || !isfinite(j->valuedouble) || fabs(j->valuedouble) > COORD_LIMIT)
        return fail(c, "symmetry_at: must be a finite number of at most %g, got %s", COORD_LIMIT, kind(j));
    f->symmetry_at = j->valuedouble;
    return 0;
}

static int read_source(ctx *c, nn_frame *f, cJSON *root)
{
    const cJSON *j = get(root, "source");
    if (!j) return 0;
    if (!cJSON_IsObject(j)) return fail(c, "source: must be an object, got %s", kind(j));
    f->source = cJSON_DetachItemFromObjectCaseSensitive(root, "source");
    return 0;
}

/* A list of at most NN_FRAME_SURFACE_MAX triples, each item checked by `ok`. */
static int surface_list(ctx *c, const cJSON *s, const char *key, const cJSON **out)
{
    const cJSON *j = get(s, key);
    if (!j) return fail(c, "surface: missing key '%s'", key);
    if (!cJSON_IsArray(j)) return fail(c, "surface: %s: must be a list, got %s", key, kind(j));
    if (count_items(j) > NN_FRAME_SURFACE_MAX)
        return fail(c, "surface: %s: more than the limit of %d", key, NN_FRAME_SURFACE_MAX);
    *out = j;
    return 0;
}

static int triple(const cJSON *it, double x[3])
{
    const cJSON *a = cJSON_IsArray(it) ? it->child : NULL, *b = a ? a->next : NULL, *d = b ? b->next : NULL;
    if (!d || d->next || !cJSON_IsNumber(a) || !cJSON_IsNumber(b) || !cJSON_IsNumber(d)) return 0;
    x[0] = a->valuedouble;
    x[1] = b->valuedouble;
    x[2] = d->valuedouble;
    return isfinite(x[0]) && isfinite(x[1]) && isfinite(x[2]);
}

static int read_surface(ctx *c, nn_frame *f, const cJSON *root)
{
    static const char *const surface_keys[] = {"vertices", "triangles", NULL};
    static const keyset ks = {surface_keys, 2, "surface's keys are vertices, triangles",
                              "surface's keys are vertices, triangles"};
    const cJSON *s = get(root, "surface"), *vs, *ts;
    if (!s) return 0;
    if (!cJSON_IsObject(s)) return fail(c, "surface: must be an object with vertices and triangles, got %s", kind(s));
    snprintf(c->where, sizeof c->where, "surface: ");
    int bad = check_repeats(c, s, "") || check_unknown(c, s, &ks);
    c->where[0] = '\0';
    if (bad || surface_list(c, s, "vertices", &vs) || surface_list(c, s, "triangles", &ts)) return -1;
    size_t nv = (size_t)count_items(vs), nt = (size_t)count_items(ts), i = 0;
    if (!(f->surface_xyz = malloc((3 * nv + 1) * sizeof *f->surface_xyz)) ||
        !(f->surface_tri = malloc((3 * nt + 1) * sizeof *f->surface_tri)))
        return fail_oom(c);
    for (const cJSON *it = vs->child; it; it = it->next, i++) {
        double x[3];
        if (!triple(it, x) || fabs(x[0]) > COORD_LIMIT || fabs(x[1]) > COORD_LIMIT || fabs(x[2]) > COORD_LIMIT)
            return fail(c, "surface: vertices: item %zu must be [x, y, z], three finite numbers of at most %g", i,
                        COORD_LIMIT);
        memcpy(f->surface_xyz + 3 * i, x, sizeof x);
    }
    i = 0;
    for (const cJSON *it = ts->child; it; it = it->next, i++) {
        double x[3];
        if (!triple(it, x))
            return fail(c, "surface: triangles: item %zu must be [i, j, k], three vertex indices", i);
        for (int k = 0; k < 3; k++) {
            if (x[k] != floor(x[k]) || x[k] < 0 || x[k] >= (double)nv)
                return fail(c, "surface: triangles: item %zu: %g is not a vertex index (0 to %zu)", i, x[k],
                            nv ? nv - 1 : 0);
            f->surface_tri[3 * i + k] = (unsigned)x[k];
        }
        if (x[0] == x[1] || x[1] == x[2] || x[0] == x[2])
            return fail(c, "surface: triangles: item %zu repeats a vertex", i);
    }
    f->surface_nverts = nv;
    f->surface_ntris = nt;
    return 0;
}

static nn_frame *frame_from_json(ctx *c, cJSON *root)
{
    if (!cJSON_IsObject(root)) {
        fail(c, "the top level must be an object (a frame file is a JSON object with \"nurnie_frame\": %d), got %s",
             1, kind(root));
        return NULL;
    }
    if (check_repeats(c, root, "") || check_version(c, root) || check_unknown(c, root, &frame_keys)) return NULL;
    nn_frame *f = calloc(1, sizeof *f);
    if (!f || !(f->path = strdup(c->path))) {
        free(f);
        fail_oom(c);
        return NULL;
    }
    f->version = c->version;
    if (read_frame_name(c, f, root) || read_symmetry(c, f, root) || read_symmetry_at(c, f, root) ||
        read_source(c, f, root) || read_surface(c, f, root) || read_nodes(c, f, root)) {
        nn_frame_free(f);
        return NULL;
    }
    return f;
}

/* Bisection names the halves, so names are checked again before pairing. */
static int finish(ctx *c, nn_frame *f)
{
    double tol = nn_frame_tolerance(f);
    if (f->symmetry != NN_SYM_NONE &&
        (nn_frame_bisect(f, tol, c->path, c->err) || check_unique_names(c, f->nodes, f->nnodes) ||
         nn_frame_pair(f, tol, c->path, c->err)))
        return -1;
    return nn_frame_find_seams(f, tol, c->path, c->err);
}

/* ---- public ---- */

nn_frame *nn_frame_parse(const char *text, size_t len, const char *path, nn_error *err)
{
    ctx c = {.path = path ? path : "<memory>", .err = err};
    if (!text) len = 0;
    if (len >= 3 && !memcmp(text, "\xEF\xBB\xBF", 3)) {
        text += 3;
        len -= 3;
    }
    if (blank(text, len)) {
        fail(&c, "the file is empty (a frame file is a JSON object with \"nurnie_frame\": 1)");
        return NULL;
    }
    if (check_depth(&c, text, len, MAX_DEPTH_V2)) return NULL;
    char *copy = malloc(len + 1);
    if (!copy) {
        fail_oom(&c);
        return NULL;
    }
    memcpy(copy, text, len);
    copy[len] = '\0';
    cJSON *root = parse_json(&c, copy, len);
    /* Only version 2 has a sixth level (a hole's points). */
    const cJSON *v = cJSON_IsObject(root) ? get(root, "nurnie_frame") : NULL;
    if (root && !(cJSON_IsNumber(v) && v->valuedouble == 2) && check_depth(&c, copy, len, MAX_DEPTH)) {
        cJSON_Delete(root);
        root = NULL;
    }
    free(copy);
    if (!root) return NULL;
    nn_frame *f = frame_from_json(&c, root);
    cJSON_Delete(root);
    if (f && finish(&c, f)) {
        nn_frame_free(f);
        return NULL;
    }
    return f;
}

/* strerror is not thread-safe, and strerror_r differs between GNU and POSIX. */
static const char *errno_text(int e)
{
    switch (e) {
    case ENOENT: return "no such file or directory";
    case EACCES: return "permission denied";
    case EISDIR: return "is a directory";
    case ENOTDIR: return "a part of the path is not a directory";
    case ENAMETOOLONG: return "file name too long";
    case ELOOP: return "too many symbolic links";
    case EMFILE: case ENFILE: return "too many open files";
    case ENOMEM: return "out of memory";
    case EIO: return "input/output error";
    default: return "system error";
    }
}

static int too_big(const char *path, long long size, nn_error *err)
{
    if (size < 0)
        return nn_error_set(err, "%s: the file is larger than the limit of %ld bytes (16 MiB)", path, FILE_LIMIT);
    return nn_error_set(err, "%s: the file is %lld bytes (%.1f MiB), larger than the limit of %ld bytes (16 MiB)",
                        path, size, size / 1048576.0, FILE_LIMIT);
}

/* Reads at most FILE_LIMIT bytes plus one to tell "too big", NUL-terminated. */
static int read_all(FILE *fp, const char *path, size_t hint, char **out, size_t *len, nn_error *err)
{
    size_t cap = hint + 2 > 4096 ? hint + 2 : 4096, n = 0;
    char *buf = malloc(cap);
    for (;;) {
        if (!buf) return nn_error_set(err, "%s: out of memory", path);
        n += fread(buf + n, 1, cap - 1 - n, fp);
        if (n > (size_t)FILE_LIMIT) break;
        if (n < cap - 1) break;
        char *grown = realloc(buf, cap * 2);
        if (!grown) free(buf);
        buf = grown;
        cap *= 2;
    }
    if (ferror(fp) || n > (size_t)FILE_LIMIT) {
        int e = errno;
        free(buf);
        return n > (size_t)FILE_LIMIT ? too_big(path, -1, err)
                                      : nn_error_set(err, "%s: cannot read: %s", path, errno_text(e));
    }
    buf[n] = '\0';
    *out = buf;
    *len = n;
    return 0;
}

static int read_file(const char *path, char **out, size_t *len, nn_error *err)
{
    struct stat st;
    size_t hint = 0;
    FILE *fp = fopen(path, "rb");
    if (!fp) return nn_error_set(err, "%s: cannot open: %s", path, errno_text(errno));
    if (fstat(fileno(fp), &st) == 0) {
        int r = 0;
        if (S_ISDIR(st.st_mode)) r = nn_error_set(err, "%s: is a directory, not a frame file", path);
        else if (S_ISREG(st.st_mode) && st.st_size > FILE_LIMIT) r = too_big(path, (long long)st.st_size, err);
        if (r) {
            fclose(fp);
            return r;
        }
        if (S_ISREG(st.st_mode)) hint = (size_t)st.st_size;
    }
    int r = read_all(fp, path, hint, out, len, err);
    fclose(fp);
    return r;
}

nn_frame *nn_frame_load(const char *path, nn_error *err)
{
    char *text = NULL;
    size_t len = 0;
    if (!path) {
        nn_error_set(err, "nn_frame_load: no path given");
        return NULL;
    }
    if (read_file(path, &text, &len, err)) return NULL;
    nn_frame *f = nn_frame_parse(text, len, path, err);
    free(text);
    return f;
}

void nn_frame_free(nn_frame *f)
{
    if (!f) return;
    for (int i = 0; i < f->nnodes; i++) nn_frame_node_clear(&f->nodes[i]);
    free(f->nodes);
    free(f->seams);
    cJSON_Delete(f->source);
    free(f->surface_xyz);
    free(f->surface_tri);
    free(f->path);
    free(f->name);
    free(f);
}

int nn_frame_find(const nn_frame *f, const char *name)
{
    if (!f || !name) return -1;
    for (int i = 0; i < f->nnodes; i++)
        if (!strcmp(f->nodes[i].name, name)) return i;
    return -1;
}

nn_vec3 nn_node_point(const nn_node *n, double s, double t, double h)
{
    return nn_v3_add(n->origin, nn_v3_add(nn_v3_scale(n->u, s), nn_v3_add(nn_v3_scale(n->v, t), nn_v3_scale(n->n, h))));
}

int nn_frame_read(const char *path, char **text, size_t *len, nn_error *err)
{
    *text = NULL;
    *len = 0;
    if (!path) return nn_error_set(err, "nn_frame_read: no path given");
    return read_file(path, text, len, err);
}
