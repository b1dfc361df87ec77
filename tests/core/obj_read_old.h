/* obj_read_old.h: the OBJ read-back as it was before the parallel reader
 * (commit d15e732's nn_obj_read.c, its reading half, unchanged but for the
 * entry's name): one thread, strtof, the file read whole. check_obj_read
 * holds the new reader to its triangles, floats and messages. Header only:
 * include it in one suite. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_error.h"
#include "nn_file.h"
#include "nn_tris.h"

/* An unnamed material, and one its MTL leaves out: the renderer's grey. */
#define BASE_GREY 0.80f

/* ---- parsing -------------------------------------------------------------- */

/* Only what a preview needs: positions, faces and which material each face
 * uses. Material 0 is the unnamed default, for faces before any usemtl. */
typedef struct objdata {
    float *pos;
    size_t nverts, cap_pos;
    uint32_t *tri;
    size_t ntris, cap_tri;
    uint16_t *tmat;
    size_t cap_tmat;
    char **names;
    float (*rgb)[3];
    size_t nmat, cap_names, cap_rgb;
    int cur;
    char *mtllib; /* the first mtllib, as written */
} objdata;

#define MAX_MATERIALS 65535 /* triangle materials are 16 bits */

static void obj_free(objdata *d)
{
    free(d->pos);
    free(d->tri);
    free(d->tmat);
    for (size_t i = 0; i < d->nmat; i++) free(d->names[i]);
    free(d->names);
    free(d->rgb);
    free(d->mtllib);
}

/* Reads a whole file, NUL-terminated. NULL with err naming it. */
static char *old_slurp(const char *path, nn_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f) return nn_file_error(err, path, errno), NULL;
    char *buf = NULL;
    size_t n = 0, cap = 0;
    int e = 0;
    for (;;) {
        if (cap - n < 65536) {
            size_t nc = cap ? 2 * cap : (size_t)1 << 20;
            char *b = realloc(buf, nc + 1);
            if (!b) {
                e = ENOMEM;
                break;
            }
            buf = b, cap = nc;
        }
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0) {
            if (ferror(f)) e = errno ? errno : EIO;
            break;
        }
    }
    fclose(f);
    if (e) {
        free(buf);
        return nn_file_error(err, path, e), NULL;
    }
    buf[n] = 0;
    return buf;
}

/* Grows *p (of elem-sized items) to hold at least `need`; -1 out of memory. */
static int grow(void *p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap) return 0;
    size_t nc = *cap ? *cap : 1024;
    while (nc < need) nc *= 2;
    void *q = realloc(*(void **)p, nc * elem);
    if (!q) return -1;
    *(void **)p = q;
    *cap = nc;
    return 0;
}

static const char *skip_blank(const char *s)
{
    while (*s == ' ' || *s == '\t' || *s == '\r') s++;
    return s;
}

static int end_of_line(const char *s) { return *s == '\n' || *s == 0 || *s == '#'; }

/* The rest of the line, trimmed, as a new string ("" when empty). */
static char *line_word(const char *s)
{
    s = skip_blank(s);
    const char *e = s;
    while (*e && *e != '\n' && *e != '#') e++;
    while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r')) e--;
    char *w = malloc((size_t)(e - s) + 1);
    if (w) memcpy(w, s, (size_t)(e - s)), w[e - s] = 0;
    return w;
}

/* Up to n floats; strtof would skip a newline, so blanks are skipped first. */
static int parse_floats(const char *s, float *out, int n)
{
    for (int k = 0; k < n; k++) {
        s = skip_blank(s);
        if (end_of_line(s)) return -1;
        char *e;
        out[k] = strtof(s, &e);
        if (e == s || !isfinite(out[k])) return -1;
        s = e;
    }
    return 0;
}

/* 0, -1 malformed, -2 out of memory (the same below). */
static int parse_v(objdata *d, const char *s)
{
    float xyz[3];
    if (parse_floats(s, xyz, 3)) return -1;
    if (d->nverts >= UINT32_MAX || grow(&d->pos, &d->cap_pos, 3 * (d->nverts + 1), sizeof(float))) return -2;
    memcpy(d->pos + 3 * d->nverts++, xyz, sizeof xyz);
    return 0;
}

/* One face corner: "i", "i/t", "i//n" or "i/t/n"; a negative i counts back. */
static int parse_corner(const objdata *d, const char **sp, uint32_t *out)
{
    char *e;
    long long i = strtoll(*sp, &e, 10);
    if (e == *sp || (*e != '/' && *e != ' ' && *e != '\t' && *e != '\r' && *e != '\n' && *e)) return -1;
    while (*e && *e != ' ' && *e != '\t' && *e != '\r' && *e != '\n') e++;
    *sp = e;
    long long n = (long long)d->nverts;
    if (i < 0) i += n + 1;
    if (i < 1 || i > n) return -1;
    *out = (uint32_t)(i - 1);
    return 0;
}

static int add_tri(objdata *d, uint32_t a, uint32_t b, uint32_t c)
{
    if (d->ntris >= UINT32_MAX || grow(&d->tri, &d->cap_tri, 3 * (d->ntris + 1), sizeof(uint32_t)) ||
        grow(&d->tmat, &d->cap_tmat, d->ntris + 1, sizeof(uint16_t)))
        return -2;
    uint32_t *t = d->tri + 3 * d->ntris;
    t[0] = a, t[1] = b, t[2] = c;
    d->tmat[d->ntris++] = (uint16_t)d->cur;
    return 0;
}

/* Polygons become fans around their first corner. */
static int parse_f(objdata *d, const char *s)
{
    uint32_t first = 0, prev = 0, cur;
    int n = 0;
    for (;; n++) {
        s = skip_blank(s);
        if (end_of_line(s)) break;
        if (parse_corner(d, &s, &cur)) return -1;
        if (n == 0) first = cur;
        else if (n >= 2 && add_tri(d, first, prev, cur)) return -2;
        prev = cur;
    }
    return n >= 3 ? 0 : -1;
}

static int find_material(const objdata *d, const char *name)
{
    for (size_t i = 0; i < d->nmat; i++)
        if (strcmp(d->names[i], name) == 0) return (int)i;
    return -1;
}

/* Takes `name`; the new index, or -2 out of memory / too many. */
static int add_material(objdata *d, char *name)
{
    if (!name || d->nmat >= MAX_MATERIALS || grow(&d->names, &d->cap_names, d->nmat + 1, sizeof *d->names) ||
        grow(&d->rgb, &d->cap_rgb, d->nmat + 1, sizeof *d->rgb))
        return free(name), -2;
    d->names[d->nmat] = name;
    d->rgb[d->nmat][0] = d->rgb[d->nmat][1] = d->rgb[d->nmat][2] = BASE_GREY;
    return (int)d->nmat++;
}

static int parse_usemtl(objdata *d, const char *s)
{
    char *name = line_word(s);
    if (!name) return -2;
    int i = find_material(d, name);
    if (i >= 0) free(name);
    else if ((i = add_material(d, name)) < 0) return -2;
    d->cur = i;
    return 0;
}

/* `word` followed by a blank: the rest of the line, else NULL. */
static const char *keyword(const char *s, const char *word)
{
    size_t n = strlen(word);
    if (strncmp(s, word, n) != 0) return NULL;
    return s[n] == ' ' || s[n] == '\t' ? s + n : NULL;
}

static int parse_line(objdata *d, const char *s)
{
    const char *rest;
    if ((rest = keyword(s, "v"))) return parse_v(d, rest);
    if ((rest = keyword(s, "f"))) return parse_f(d, rest);
    if ((rest = keyword(s, "usemtl"))) return parse_usemtl(d, rest);
    if ((rest = keyword(s, "mtllib")) && !d->mtllib) return (d->mtllib = line_word(rest)) ? 0 : -2;
    return 0; /* vt, vn, o, g, s, l, comments: not needed for a preview */
}

static int parse_obj(objdata *d, const char *text, const char *path, nn_error *err)
{
    if (add_material(d, calloc(1, 1)) < 0) return nn_error_set(err, "%s: out of memory", path);
    size_t line = 1;
    for (const char *s = text; *s; line++) {
        int rc = parse_line(d, skip_blank(s));
        if (rc == -2) return nn_error_set(err, "%s: out of memory", path);
        if (rc == -1) return nn_error_set(err, "%s:%zu: malformed %s line", path, line, *skip_blank(s) == 'v' ? "v" : "f");
        const char *nl = strchr(s, '\n');
        if (!nl) break;
        s = nl + 1;
    }
    if (d->ntris == 0) return nn_error_set(err, "%s: no faces to render", path);
    return 0;
}

/* ---- MTL: Kd of the materials the OBJ uses --------------------------------- */

/* The mtllib path, relative to the OBJ's folder. */
static char *mtl_path(const char *obj_path, const char *lib)
{
    const char *slash = strrchr(obj_path, '/');
    size_t dir = lib[0] == '/' || !slash ? 0 : (size_t)(slash - obj_path) + 1;
    char *p = malloc(dir + strlen(lib) + 1);
    if (p) memcpy(p, obj_path, dir), strcpy(p + dir, lib);
    return p;
}

/* Best effort: a missing or odd MTL leaves the model grey, as promised. */
static void read_mtl(objdata *d, const char *obj_path)
{
    if (!d->mtllib || !*d->mtllib) return;
    char *path = mtl_path(obj_path, d->mtllib);
    char *text = path ? old_slurp(path, NULL) : NULL;
    int cur = -1;
    for (const char *s = text; s && *s;) {
        const char *l = skip_blank(s), *rest;
        float kd[3];
        if ((rest = keyword(l, "newmtl"))) {
            char *name = line_word(rest);
            cur = name ? find_material(d, name) : -1;
            free(name);
        } else if ((rest = keyword(l, "Kd")) && cur >= 0 && !parse_floats(rest, kd, 3)) {
            for (int k = 0; k < 3; k++) d->rgb[cur][k] = fminf(fmaxf(kd[k], 0.0f), 1.0f);
        }
        const char *nl = strchr(s, '\n');
        s = nl ? nl + 1 : NULL;
    }
    free(text);
    free(path);
}

static int old_obj_read(const char *path, nn_tris *t, nn_error *err)
{
    memset(t, 0, sizeof *t);
    if (!path || !*path) return nn_error_set(err, "render: no input file");
    char *text = old_slurp(path, err);
    if (!text) return -1;
    objdata d;
    memset(&d, 0, sizeof d);
    int rc = parse_obj(&d, text, path, err);
    free(text);
    if (rc == 0) {
        read_mtl(&d, path);
        *t = (nn_tris){.pos = d.pos, .nverts = d.nverts, .tri = d.tri, .mat = d.tmat, .ntris = d.ntris,
                       .rgb = d.rgb, .nmaterials = (int)d.nmat};
        d.pos = NULL, d.tri = NULL, d.tmat = NULL, d.rgb = NULL;
    }
    obj_free(&d);
    return rc;
}

