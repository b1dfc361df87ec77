/* nn_part: kitbash parts and the run's library of them (see nn_part.h).
 *
 * A part is read through the tinyobjloader adapter (nn_part_obj), reduced to
 * the vertices its faces use, and normalised to the unit cube. The library is
 * built once per run, before any worker starts, and is never written again, so
 * any number of threads may read it without locks. */
#include "nn_part.h"

#include <cjson/cJSON.h>
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "nn_part_obj.h"
#include "nn_text.h"

#define MAX_VERTS 2000000
#define MANIFEST_NAME "manifest.json"
#define MANIFEST_LIMIT (16L * 1024 * 1024)
#define MANIFEST_VERSION 1
#define NAME_MAX_LEN 63
#define NAME_RULE "1 to 63 of the characters A-Z a-z 0-9 _ . -"
/* A top's height may exceed the part's by this fraction of it: manifests
 * round both to a few decimals. */
#define TOP_SLACK 1e-3

struct nn_kitbash {
    nn_part **parts; /* sorted by name, names unique */
    int n, cap;
};

/* ---- small helpers ------------------------------------------------------- */

static int name_char(char c)
{
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '.' || c == '-';
}

static int valid_name(const char *s)
{
    size_t i;
    for (i = 0; s[i]; i++)
        if (i >= NAME_MAX_LEN || !name_char(s[i])) return 0;
    return i > 0;
}

/* "dir/file" into out (PATH_MAX bytes); -1 when it does not fit. */
static int join(char *out, const char *dir, const char *file)
{
    int n = snprintf(out, PATH_MAX, "%s/%s", dir, file);
    return n < 0 || n >= PATH_MAX ? -1 : 0;
}

/* The file's base name without its extension, as a part's default name. */
static char *name_from_path(const char *path)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    const char *dot = strrchr(base, '.');
    size_t n = dot && dot > base ? (size_t)(dot - base) : strlen(base);
    char *s = malloc(n + 1);
    if (!s) return NULL;
    memcpy(s, base, n);
    s[n] = '\0';
    return s;
}

/* ---- one part ------------------------------------------------------------ */

void nn_part_free(nn_part *p)
{
    if (!p) return;
    for (int i = 0; i < p->ntags; i++) free(p->tags[i]);
    free(p->tags);
    free(p->tops);
    free(p->pos);
    free(p->index);
    free(p->counts);
    free(p->name);
    free(p);
}

static int check_obj(const char *path, const nn_part_obj *o, nn_error *err)
{
    if (o->nverts > MAX_VERTS) return nn_error_set(err, "%s: has more than %d vertices", path, MAX_VERTS);
    if (o->nfaces == 0) return nn_error_set(err, "%s: has no faces", path);
    for (size_t f = 0; f < o->nfaces; f++)
        if (o->counts[f] < 3 || o->counts[f] > 4)
            return nn_error_set(err, "%s: has a face of %u corners (parts take triangles and quads)", path,
                                (unsigned)o->counts[f]);
    for (size_t i = 0; i < 3 * o->nverts; i++)
        if (!isfinite(o->pos[i])) return nn_error_set(err, "%s: has a non-finite coordinate", path);
    return 0;
}

/* New indices for the vertices faces use, in file order; UINT32_MAX for the
 * rest. Stray vertices (of lines, points, or nothing) must not stretch the
 * bounding box the part is normalised by. */
static uint32_t *used_vertices(const nn_part_obj *o, size_t *nused)
{
    uint32_t *map = malloc((o->nverts ? o->nverts : 1) * sizeof *map);
    if (!map) return NULL;
    for (size_t i = 0; i < o->nverts; i++) map[i] = UINT32_MAX;
    for (size_t k = 0; k < o->nindex; k++) map[o->index[k]] = 0;
    size_t n = 0;
    for (size_t i = 0; i < o->nverts; i++)
        if (map[i] == 0) map[i] = (uint32_t)n++;
    *nused = n;
    return map;
}

static void bounds(const nn_part_obj *o, const uint32_t *map, double lo[3], double hi[3])
{
    for (int k = 0; k < 3; k++) lo[k] = INFINITY, hi[k] = -INFINITY;
    for (size_t i = 0; i < o->nverts; i++) {
        if (map[i] == UINT32_MAX) continue;
        for (int k = 0; k < 3; k++) {
            double x = o->pos[3 * i + k];
            lo[k] = fmin(lo[k], x);
            hi[k] = fmax(hi[k], x);
        }
    }
}

static int check_extent(const char *path, const double lo[3], const double hi[3], nn_error *err)
{
    if (!(hi[1] > lo[1])) return nn_error_set(err, "%s: is flat: it has no height", path);
    if (!(hi[0] > lo[0])) return nn_error_set(err, "%s: has no footprint: it has no width (x)", path);
    if (!(hi[2] > lo[2])) return nn_error_set(err, "%s: has no footprint: it has no depth (z)", path);
    return 0;
}

static float unit(double x, double lo, double hi)
{
    return (float)fmin(1.0, fmax(0.0, (x - lo) / (hi - lo)));
}

/* Positions as (s, t, h) = (x, -z, y), each scaled into [0, 1]. The map from
 * (x, y, z) is a rotation with positive scales, so the file's winding stays
 * counter-clockwise seen from outside. */
static void fill_geometry(nn_part *p, const nn_part_obj *o, const uint32_t *map, const double lo[3],
                          const double hi[3])
{
    for (size_t i = 0; i < o->nverts; i++) {
        if (map[i] == UINT32_MAX) continue;
        const float *v = o->pos + 3 * i;
        float *q = p->pos + 3 * (size_t)map[i];
        q[0] = unit(v[0], lo[0], hi[0]);
        q[1] = unit(-(double)v[2], -hi[2], -lo[2]);
        q[2] = unit(v[1], lo[1], hi[1]);
    }
    for (size_t k = 0; k < o->nindex; k++) p->index[k] = map[o->index[k]];
    for (size_t f = 0; f < o->nfaces; f++) p->counts[f] = (uint8_t)o->counts[f];
}

static void set_size(nn_part *p, double w, double d, double h)
{
    p->footprint[0] = w;
    p->footprint[1] = d;
    p->height = h;
    p->aspect = h / fmax(w, d);
}

static nn_part *part_from_obj(const char *path, const char *name, const nn_part_obj *o, nn_error *err)
{
    if (check_obj(path, o, err)) return NULL;
    size_t nused;
    uint32_t *map = used_vertices(o, &nused);
    if (!map) return nn_error_set(err, "%s: out of memory", path), NULL;
    double lo[3], hi[3];
    bounds(o, map, lo, hi);
    nn_part *p = NULL;
    if (check_extent(path, lo, hi, err)) goto done;
    p = calloc(1, sizeof *p);
    if (p) {
        p->name = name ? strdup(name) : name_from_path(path);
        p->pos = malloc(3 * nused * sizeof *p->pos);
        p->index = malloc(o->nindex * sizeof *p->index);
        p->counts = malloc(o->nfaces * sizeof *p->counts);
    }
    if (!p || !p->name || !p->pos || !p->index || !p->counts) {
        nn_part_free(p);
        p = NULL;
        nn_error_set(err, "%s: out of memory", path);
        goto done;
    }
    fill_geometry(p, o, map, lo, hi);
    p->nverts = nused;
    p->nfaces = o->nfaces;
    set_size(p, hi[0] - lo[0], hi[2] - lo[2], hi[1] - lo[1]);
done:
    free(map);
    return p;
}

nn_part *nn_part_load(const char *path, const char *name, nn_error *err)
{
    char msg[NN_ERROR_MAX];
    nn_part_obj o;
    if (nn_part_obj_read(path, MAX_VERTS, &o, msg, sizeof msg) != 0) {
        nn_error_set(err, "%s", msg);
        return NULL;
    }
    nn_part *p = part_from_obj(path, name, &o, err);
    nn_part_obj_free(&o);
    return p;
}

/* ---- the library: storage ------------------------------------------------ */

/* Where `name` is or would go in the sorted list; *found when it is there. */
static int lower_bound(const nn_kitbash *kb, const char *name, int *found)
{
    int lo = 0, hi = kb->n;
    while (lo < hi) {
        int mid = lo + (hi - lo) / 2;
        if (strcmp(kb->parts[mid]->name, name) < 0) lo = mid + 1;
        else hi = mid;
    }
    *found = lo < kb->n && strcmp(kb->parts[lo]->name, name) == 0;
    return lo;
}

/* Takes p: a part of the same name is replaced (a later folder wins). -1 when
 * out of memory, p freed. */
static int kb_put(nn_kitbash *kb, nn_part *p)
{
    int found, i = lower_bound(kb, p->name, &found);
    if (found) {
        nn_part_free(kb->parts[i]);
        kb->parts[i] = p;
        return 0;
    }
    if (kb->n == kb->cap) {
        int cap = kb->cap ? 2 * kb->cap : 32;
        nn_part **grown = cap > kb->cap ? realloc(kb->parts, (size_t)cap * sizeof *grown) : NULL;
        if (!grown) return nn_part_free(p), -1;
        kb->parts = grown;
        kb->cap = cap;
    }
    memmove(kb->parts + i + 1, kb->parts + i, (size_t)(kb->n - i) * sizeof *kb->parts);
    kb->parts[i] = p;
    kb->n++;
    return 0;
}

void nn_kitbash_free(nn_kitbash *kb)
{
    if (!kb) return;
    for (int i = 0; i < kb->n; i++) nn_part_free(kb->parts[i]);
    free(kb->parts);
    free(kb);
}

int nn_kitbash_count(const nn_kitbash *kb) { return kb ? kb->n : 0; }

const nn_part *nn_kitbash_get(const nn_kitbash *kb, int i)
{
    return kb && i >= 0 && i < kb->n ? kb->parts[i] : NULL;
}

const nn_part *nn_kitbash_find(const nn_kitbash *kb, const char *name)
{
    if (!kb || !name) return NULL;
    int found, i = lower_bound(kb, name, &found);
    return found ? kb->parts[i] : NULL;
}


const nn_part *nn_kitbash_closest(const nn_kitbash *kb, const char *name)
{
    const nn_part *best = NULL;
    int best_d = INT_MAX;
    for (int i = 0; kb && name && i < kb->n; i++) {
        int d = nn_text_distance(name, kb->parts[i]->name);
        if (d < best_d) best_d = d, best = kb->parts[i];
    }
    return best;
}

/* ---- the library: a folder without a manifest ---------------------------- */

static int is_obj_name(const char *s)
{
    size_t n = strlen(s);
    return s[0] != '.' && n > 4 && strcmp(s + n - 4, ".obj") == 0;
}

static int compare_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static void free_strs(char **s, int n)
{
    for (int i = 0; i < n; i++) free(s[i]);
    free(s);
}

/* The *.obj regular files of dir, sorted (readdir's order is the file
 * system's, and the library's must not depend on it). */
static char **list_objs(const char *dir, int *count, nn_error *err)
{
    DIR *d = opendir(dir);
    if (!d) return nn_error_set(err, "%s: cannot open (%s)", dir, strerror(errno)), NULL;
    char **names = NULL, path[PATH_MAX];
    int n = 0, cap = 0, failed = 0;
    struct stat st;
    for (struct dirent *e; !failed && (e = readdir(d));) {
        if (!is_obj_name(e->d_name) || join(path, dir, e->d_name) || stat(path, &st) || !S_ISREG(st.st_mode))
            continue;
        if (n == cap) {
            char **grown = realloc(names, (size_t)(cap = cap ? 2 * cap : 32) * sizeof *names);
            if (!grown) failed = 1;
            else names = grown;
        }
        if (!failed && !(names[n] = strdup(e->d_name))) failed = 1;
        if (!failed) n++;
    }
    closedir(d);
    if (failed) return free_strs(names, n), nn_error_set(err, "%s: out of memory", dir), NULL;
    if (n) qsort(names, (size_t)n, sizeof *names, compare_str);
    *count = n;
    return names ? names : calloc(1, sizeof *names);
}

static int load_bare_part(nn_kitbash *kb, const char *dir, const char *file, nn_error *err)
{
    char path[PATH_MAX];
    if (join(path, dir, file)) return nn_error_set(err, "%s: a path in it is too long", dir);
    char *name = name_from_path(path);
    if (!name) return nn_error_set(err, "%s: out of memory", path);
    if (!valid_name(name)) {
        free(name);
        return nn_error_set(err, "%s: a part's name (its file's, less .obj) must be " NAME_RULE, path);
    }
    nn_part *p = nn_part_load(path, name, err);
    free(name);
    if (!p) return -1;
    return kb_put(kb, p) ? nn_error_set(err, "%s: out of memory", path) : 0;
}

static int load_bare(nn_kitbash *kb, const char *dir, nn_error *err)
{
    int n = 0, rc = 0;
    char **files = list_objs(dir, &n, err);
    if (!files) return -1;
    for (int i = 0; i < n && rc == 0; i++) rc = load_bare_part(kb, dir, files[i], err);
    free_strs(files, n);
    return rc;
}

/* ---- the library: manifests ---------------------------------------------- */

typedef struct ctx {
    const char *path; /* the manifest, for messages */
    const char *dir;
    nn_error *err;
    char where[128];  /* "part 3 'vent_a': " while a part is read */
} ctx;

/* One manifest entry, checked, pointing into the parsed JSON. */
typedef struct entry {
    const cJSON *j;
    const char *name, *file;
    int index;
} entry;

#define fail(c, ...) nn_error_at((c)->err, (c)->path, (c)->where, __VA_ARGS__)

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

/* User text in a message: printable, short, one line. `out` holds 72 bytes. */
static const char *show(char out[72], const char *s)
{
    size_t i = 0;
    for (; s[i] && i < 64; i++) out[i] = (s[i] >= 32 && s[i] < 127 && s[i] != '\'') ? s[i] : '?';
    strcpy(out + i, s[i] ? "..." : "");
    return out;
}

/* Every key must be one of `keys` (a NULL-terminated list, `list` names them
 * for the message) and appear once. The unknown-key check comes first, so a
 * repeat is found among the first few keys and the scan stays short. */
static int check_keys(ctx *c, const cJSON *obj, const char *const *keys, const char *list)
{
    char b[72];
    for (const cJSON *it = obj->child; it; it = it->next) {
        const char *key = it->string ? it->string : "";
        const char *const *k = keys;
        while (*k && strcmp(*k, key) != 0) k++;
        if (!*k) return fail(c, "unknown key '%s' (%s)", show(b, key), list);
        for (const cJSON *prev = obj->child; prev != it; prev = prev->next)
            if (strcmp(prev->string ? prev->string : "", key) == 0)
                return fail(c, "duplicate key '%s'", show(b, key));
    }
    return 0;
}

static void line_col(const char *text, size_t pos, int *line, int *col)
{
    size_t start = 0;
    *line = 1;
    for (size_t i = 0; i < pos; i++)
        if (text[i] == '\n') ++*line, start = i + 1;
    *col = (int)(pos - start) + 1;
}

static char *read_manifest(ctx *c, size_t *len)
{
    FILE *f = fopen(c->path, "rb");
    if (!f) return nn_error_set(c->err, "%s: cannot read (%s)", c->path, strerror(errno)), NULL;
    char *text = malloc(MANIFEST_LIMIT + 1);
    size_t n = text ? fread(text, 1, MANIFEST_LIMIT + 1, f) : 0;
    int bad = ferror(f), e = errno;
    fclose(f);
    if (!text) return nn_error_set(c->err, "%s: out of memory", c->path), NULL;
    if (bad || n > MANIFEST_LIMIT) {
        free(text);
        if (bad) nn_error_set(c->err, "%s: cannot read (%s)", c->path, strerror(e ? e : EIO));
        else nn_error_set(c->err, "%s: larger than %ld bytes", c->path, MANIFEST_LIMIT);
        return NULL;
    }
    text[n] = '\0';
    *len = n;
    return text;
}

static cJSON *parse_manifest(ctx *c, const char *text, size_t len)
{
    const char *end = NULL;
    cJSON *root = cJSON_ParseWithLengthOpts(text, len, &end, 0);
    size_t pos = end ? (size_t)(end - text) : 0;
    if (root) {
        while (pos < len && (text[pos] == ' ' || text[pos] == '\t' || text[pos] == '\n' || text[pos] == '\r'))
            pos++;
        if (pos == len) return root;
        cJSON_Delete(root);
    }
    int line, col;
    char near[72], snippet[13];
    if (pos > len) pos = len;
    /* a file cut short fails where only blanks are left: say so */
    size_t rest = pos;
    while (rest < len && (text[rest] == ' ' || text[rest] == '\t' || text[rest] == '\n' || text[rest] == '\r'))
        rest++;
    if (rest == len) pos = len;
    line_col(text, pos, &line, &col);
    snprintf(snippet, sizeof snippet, "%s", text + pos);
    if (pos == len)
        nn_error_set(c->err, "%s:%d:%d: JSON syntax error at the end of the file", c->path, line, col);
    else
        nn_error_set(c->err, "%s:%d:%d: JSON syntax error near '%s'", c->path, line, col,
                     show(near, snippet));
    return NULL;
}

static const char *const top_keys[] = {"nurnie_kitbash", "parts", NULL};
static const char *const part_keys[] = {"name", "file", "tags", "footprint", "height", "tops", NULL};
static const char *const flat_keys[] = {"rect", "height", NULL};

static const cJSON *check_top(ctx *c, const cJSON *root)
{
    if (!cJSON_IsObject(root))
        return fail(c, "must be an object {\"nurnie_kitbash\": 1, \"parts\": [...]}, got %s", kind(root)),
               NULL;
    if (check_keys(c, root, top_keys, "a manifest's keys are nurnie_kitbash, parts")) return NULL;
    const cJSON *v = get(root, "nurnie_kitbash");
    if (!v)
        return fail(c, "missing key 'nurnie_kitbash' (a manifest starts {\"nurnie_kitbash\": 1, ...})"), NULL;
    if (!cJSON_IsNumber(v))
        return fail(c, "nurnie_kitbash: must be %d, got %s", MANIFEST_VERSION, kind(v)), NULL;
    if (v->valuedouble != MANIFEST_VERSION)
        return fail(c, "nurnie_kitbash: version %g is not known (this nurnie reads %d)", v->valuedouble,
                    MANIFEST_VERSION), NULL;
    const cJSON *parts = get(root, "parts");
    if (!parts) return fail(c, "missing key 'parts'"), NULL;
    if (!cJSON_IsArray(parts)) return fail(c, "parts: must be a list of parts, got %s", kind(parts)), NULL;
    return parts;
}

static int check_string(ctx *c, const cJSON *j, const char *key, const char **out)
{
    const cJSON *s = get(j, key);
    if (!s) return fail(c, "missing key '%s'", key);
    if (!cJSON_IsString(s) || !s->valuestring[0])
        return fail(c, "%s: must be a non-empty string, got %s", key, kind(s));
    *out = s->valuestring;
    return 0;
}

/* A file inside the manifest's folder: relative, with no ".." in it. */
static int check_file(ctx *c, const char *file)
{
    char b[72];
    if (file[0] == '/')
        return fail(c, "file: must be relative to the manifest's folder, got '%s'", show(b, file));
    for (const char *s = file; *s; s = strchr(s, '/') ? strchr(s, '/') + 1 : s + strlen(s))
        if (s[0] == '.' && s[1] == '.' && (s[2] == '/' || s[2] == '\0'))
            return fail(c, "file: must stay inside the manifest's folder (no '..'), got '%s'", show(b, file));
    return 0;
}

static int check_tags(ctx *c, const cJSON *j)
{
    const cJSON *t = get(j, "tags");
    if (!t) return 0;
    if (!cJSON_IsArray(t)) return fail(c, "tags: must be a list of strings, got %s", kind(t));
    int i = 0;
    for (const cJSON *it = t->child; it; it = it->next, i++)
        if (!cJSON_IsString(it) || !valid_name(it->valuestring))
            return fail(c, "tags: item %d must be a string of " NAME_RULE ", got %s", i, kind(it));
    return 0;
}

/* A list of n numbers, each finite and in [lo, hi]. */
static int read_numbers(ctx *c, const cJSON *l, const char *what, int n, double lo, double hi, double *out)
{
    if (!cJSON_IsArray(l) || count_items(l) != n)
        return fail(c, "%s: must be a list of %d numbers, got %s", what, n, kind(l));
    int i = 0;
    for (const cJSON *it = l->child; it; it = it->next, i++) {
        if (!cJSON_IsNumber(it)) return fail(c, "%s: item %d must be a number, got %s", what, i, kind(it));
        double x = it->valuedouble;
        if (!isfinite(x) || x < lo || x > hi)
            return fail(c, "%s: item %d must be a number in [%g, %g], got %g", what, i, lo, hi, x);
        out[i] = x;
    }
    return 0;
}

static int read_positive(ctx *c, const cJSON *j, const char *what, double *out)
{
    if (!cJSON_IsNumber(j)) return fail(c, "%s: must be a positive number, got %s", what, kind(j));
    if (!isfinite(j->valuedouble) || j->valuedouble <= 0)
        return fail(c, "%s: must be a positive number, got %g", what, j->valuedouble);
    *out = j->valuedouble;
    return 0;
}

/* "footprint" and "height" go together: one without the other would mix the
 * manifest's units with the file's. *given says whether they are there. */
static int read_size(ctx *c, const cJSON *j, double size[3], int *given)
{
    const cJSON *fp = get(j, "footprint"), *h = get(j, "height");
    *given = fp || h;
    if (!*given) return 0;
    if (!fp || !h)
        return fail(c, "%s: needs '%s' too (they give the part's size together)", fp ? "footprint" : "height",
                    fp ? "height" : "footprint");
    if (read_numbers(c, fp, "footprint", 2, 0, HUGE_VAL, size)) return -1;
    if (!(size[0] > 0 && size[1] > 0))
        return fail(c, "footprint: must be two positive numbers, got [%g, %g]", size[0], size[1]);
    return read_positive(c, h, "height", &size[2]);
}

/* A top: rect in the unit footprint, height in the part's units, measured
 * from its bottom. Its height is checked against the part's once that is known. */
static int read_flat(ctx *c, const cJSON *j, int i, nn_part_top *out, double *h)
{
    char what[48];
    snprintf(what, sizeof what, "tops[%d]", i);
    if (!cJSON_IsObject(j)) return fail(c, "%s: must be an object {rect=, height=}, got %s", what, kind(j));
    if (check_keys(c, j, flat_keys, "a top's keys are rect, height")) return -1;
    const cJSON *r = get(j, "rect"), *hj = get(j, "height");
    if (!r || !hj) return fail(c, "%s: missing key '%s'", what, r ? "height" : "rect");
    double v[4];
    snprintf(what, sizeof what, "tops[%d].rect", i);
    if (read_numbers(c, r, what, 4, 0, 1, v)) return -1;
    if (!(v[0] < v[2] && v[1] < v[3]))
        return fail(c, "%s: is empty or inverted (need u0 < u1, v0 < v1), got [%g, %g, %g, %g]", what,
                    v[0], v[1], v[2], v[3]);
    out->r = (nn_rect){v[0], v[1], v[2], v[3]};
    snprintf(what, sizeof what, "tops[%d].height", i);
    if (!cJSON_IsNumber(hj)) return fail(c, "%s: must be a number >= 0, got %s", what, kind(hj));
    if (!isfinite(hj->valuedouble) || hj->valuedouble < 0)
        return fail(c, "%s: must be a number >= 0, got %g", what, hj->valuedouble);
    *h = hj->valuedouble;
    return 0;
}

static int check_tops(ctx *c, const cJSON *j)
{
    const cJSON *t = get(j, "tops");
    if (!t) return 0;
    if (!cJSON_IsArray(t)) return fail(c, "tops: must be a list of {rect=, height=}, got %s", kind(t));
    int i = 0;
    for (const cJSON *it = t->child; it; it = it->next, i++) {
        nn_part_top top;
        double h;
        if (read_flat(c, it, i, &top, &h)) return -1;
    }
    return 0;
}

static void set_where(ctx *c, int index, const char *name)
{
    if (name && valid_name(name)) snprintf(c->where, sizeof c->where, "part %d '%s': ", index, name);
    else snprintf(c->where, sizeof c->where, "part %d: ", index);
}

/* Everything about an entry that needs no file, so that a bad manifest fails
 * before any part is read. */
static int check_entry(ctx *c, const cJSON *j, int index, entry *out)
{
    const cJSON *name = cJSON_IsObject(j) ? get(j, "name") : NULL;
    set_where(c, index, cJSON_IsString(name) ? name->valuestring : NULL);
    if (!cJSON_IsObject(j)) return fail(c, "must be an object, got %s", kind(j));
    if (check_keys(c, j, part_keys, "a part's keys are name, file, tags, footprint, height, tops")) return -1;
    out->j = j;
    out->index = index;
    if (check_string(c, j, "name", &out->name)) return -1;
    if (!valid_name(out->name)) return fail(c, "name: must be " NAME_RULE);
    if (check_string(c, j, "file", &out->file) || check_file(c, out->file) || check_tags(c, j)) return -1;
    double size[3];
    int given;
    return read_size(c, j, size, &given) || check_tops(c, j) ? -1 : 0;
}

static int compare_entry(const void *pa, const void *pb)
{
    const entry *a = pa, *b = pb;
    int d = strcmp(a->name, b->name);
    return d ? d : a->index - b->index;
}

/* Two entries of one manifest with one name are a mistake, not an override. */
static int check_unique(ctx *c, const entry *es, int n)
{
    entry *sorted = malloc((size_t)(n ? n : 1) * sizeof *sorted);
    if (!sorted) return nn_error_set(c->err, "%s: out of memory", c->path);
    memcpy(sorted, es, (size_t)n * sizeof *sorted);
    qsort(sorted, (size_t)n, sizeof *sorted, compare_entry);
    int rc = 0;
    for (int i = 1; i < n && rc == 0; i++)
        if (strcmp(sorted[i].name, sorted[i - 1].name) == 0) {
            set_where(c, sorted[i].index, sorted[i].name);
            rc = fail(c, "name: duplicate of part %d", sorted[i - 1].index);
        }
    free(sorted);
    return rc;
}

static int copy_tags(nn_part *p, const cJSON *t)
{
    int n = t ? count_items(t) : 0;
    if (n == 0) return 0;
    if (!(p->tags = calloc((size_t)n, sizeof *p->tags))) return -1;
    for (const cJSON *it = t->child; it; it = it->next, p->ntags++)
        if (!(p->tags[p->ntags] = strdup(it->valuestring))) return -1;
    return 0;
}

/* Tops, their heights now taken into the unit cube by the part's height. */
static int copy_tops(ctx *c, nn_part *p, const cJSON *t)
{
    int n = t ? count_items(t) : 0, i = 0;
    if (n == 0) return 0;
    if (!(p->tops = calloc((size_t)n, sizeof *p->tops)))
        return nn_error_set(c->err, "%s: out of memory", c->path);
    for (const cJSON *it = t->child; it; it = it->next, i++) {
        double h;
        if (read_flat(c, it, i, &p->tops[i], &h)) return -1;
        if (h > p->height * (1 + TOP_SLACK))
            return fail(c, "tops[%d].height: %g is above the part's height %g", i, h, p->height);
        p->tops[i].h = fmin(1.0, h / p->height);
        p->ntops++;
    }
    return 0;
}

/* What the manifest says beyond the geometry: tags, size, tops. */
static int apply_entry(ctx *c, const entry *e, nn_part *p)
{
    double size[3];
    int given;
    if (read_size(c, e->j, size, &given)) return -1;
    if (given) set_size(p, size[0], size[1], size[2]);
    if (copy_tags(p, get(e->j, "tags"))) return nn_error_set(c->err, "%s: out of memory", c->path);
    return copy_tops(c, p, get(e->j, "tops"));
}

static int load_entry(ctx *c, nn_kitbash *kb, const entry *e)
{
    char path[PATH_MAX];
    nn_error perr;
    set_where(c, e->index, e->name);
    if (join(path, c->dir, e->file)) return fail(c, "file: the path is too long");
    nn_part *p = nn_part_load(path, e->name, &perr);
    if (!p) return fail(c, "file: %s", perr.msg);
    if (apply_entry(c, e, p)) return nn_part_free(p), -1;
    return kb_put(kb, p) ? nn_error_set(c->err, "%s: out of memory", c->path) : 0;
}

static int load_entries(ctx *c, nn_kitbash *kb, const cJSON *parts)
{
    int n = count_items(parts), i = 0, rc = 0;
    entry *es = calloc((size_t)(n ? n : 1), sizeof *es);
    if (!es) return nn_error_set(c->err, "%s: out of memory", c->path);
    for (const cJSON *it = parts->child; it && rc == 0; it = it->next, i++)
        rc = check_entry(c, it, i, &es[i]);
    if (rc == 0) rc = check_unique(c, es, n);
    for (i = 0; i < n && rc == 0; i++) rc = load_entry(c, kb, &es[i]);
    free(es);
    return rc;
}

static int load_manifest(nn_kitbash *kb, const char *dir, const char *path, nn_error *err)
{
    ctx c = {path, dir, err, ""};
    size_t len;
    char *text = read_manifest(&c, &len);
    if (!text) return -1;
    cJSON *root = parse_manifest(&c, text, len);
    free(text);
    if (!root) return -1;
    const cJSON *parts = check_top(&c, root);
    int rc = parts ? load_entries(&c, kb, parts) : -1;
    cJSON_Delete(root);
    return rc;
}

static int load_dir(nn_kitbash *kb, const char *dir, nn_error *err)
{
    char path[PATH_MAX];
    struct stat st;
    if (stat(dir, &st) != 0) return nn_error_set(err, "%s: cannot open (%s)", dir, strerror(errno));
    if (!S_ISDIR(st.st_mode)) return nn_error_set(err, "%s: is not a folder", dir);
    if (join(path, dir, MANIFEST_NAME)) return nn_error_set(err, "%s: the path is too long", dir);
    if (stat(path, &st) == 0) return load_manifest(kb, dir, path, err);
    if (errno != ENOENT) return nn_error_set(err, "%s: cannot read (%s)", path, strerror(errno));
    return load_bare(kb, dir, err);
}

nn_kitbash *nn_kitbash_load(const char *const *dirs, int ndirs, nn_error *err)
{
    nn_kitbash *kb = calloc(1, sizeof *kb);
    if (!kb) return nn_error_set(err, "kitbash: out of memory"), NULL;
    for (int i = 0; i < ndirs; i++)
        if (load_dir(kb, dirs[i], err)) return nn_kitbash_free(kb), NULL;
    return kb;
}
