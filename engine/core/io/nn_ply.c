#include "nn_ply.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_file.h"
#include "nn_format.h"
#include "nn_matlist.h"
#include "nn_spool.h"
#include "nn_uv.h"

#define PLY_MAX_VERTS 2147483647u /* indices are PLY ints */

struct nn_ply_writer {
    char *path;
    nn_file *out;            /* opened at once, so a bad path fails before any work */
    nn_spool *verts, *faces; /* the two elements, until the header can be written */
    uint64_t nverts, nfaces;
    nn_matlist mats;       /* first-seen order, with their colours */
};

static void writer_free(nn_ply_writer *w)
{
    nn_file_abort(w->out);
    nn_spool_free(w->verts);
    nn_spool_free(w->faces);
    nn_matlist_free(&w->mats);
    free(w->path);
    free(w);
}

nn_ply_writer *nn_ply_open(const char *path, nn_error *err)
{
    if (!path || !*path) return nn_error_set(err, "ply output: the path is empty"), NULL;
    nn_ply_writer *w = calloc(1, sizeof *w);
    if (!w || !(w->path = strdup(path))) {
        free(w);
        return nn_error_set(err, "%s: out of memory", path), NULL;
    }
    if (!(w->out = nn_file_open(path, err)) || !(w->verts = nn_spool_open(path, err)) ||
        !(w->faces = nn_spool_open(path, err))) {
        writer_free(w);
        return NULL;
    }
    return w;
}

/* The material_index of material `id` of chunk m, recorded with its colour on
 * first sight; -1 when out of memory. */
static int note_material(nn_ply_writer *w, const nn_mesh *m, int id)
{
    return nn_matlist_note(&w->mats, m, id);
}

static void put_vertices(nn_ply_writer *w, const nn_mesh *m, const nn_uv_table *t)
{
    for (size_t v = 0; v < m->nverts; v++) {
        if (!t->used[v]) continue;
        double sth[3];
        nn_uv_local(m, (uint32_t)v, sth);
        for (int proj = 0; proj < NN_UV_PROJS; proj++) {
            if (!(t->used[v] >> proj & 1)) continue;
            float rec[5];
            memcpy(rec, m->pos + 3 * v, 3 * sizeof *rec);
            nn_uv_map(sth, proj, rec + 3);
            nn_spool_f32s(w->verts, rec, 5);
        }
    }
}

static void pack_u32(unsigned char *p, uint32_t x)
{
    p[0] = (unsigned char)x, p[1] = (unsigned char)(x >> 8), p[2] = (unsigned char)(x >> 16),
    p[3] = (unsigned char)(x >> 24);
}

/* Each face as one record: count, indices, material_index. */
static void put_faces(nn_ply_writer *w, const nn_mesh *m, const nn_uv_table *t, const int *mat)
{
    for (size_t i = 0; i < m->nfaces; i++) {
        const nn_face *f = &m->faces[i];
        unsigned char rec[1 + 4 * 4 + 4];
        rec[0] = (unsigned char)f->count;
        for (int k = 0; k < f->count; k++) {
            uint32_t v = m->index[f->first + k];
            pack_u32(rec + 1 + 4 * k, (uint32_t)w->nverts + nn_uv_table_index(t, v, f->uv));
        }
        pack_u32(rec + 1 + 4 * f->count, (uint32_t)mat[f->material]);
        nn_spool_put(w->faces, rec, 1 + 4 * (size_t)f->count + 4);
    }
}

/* The writer's material_index per material of chunk m. */
static int *material_map(nn_ply_writer *w, const nn_mesh *m)
{
    int *map = malloc(((size_t)m->nmaterials + 1) * sizeof *map);
    if (!map) return NULL;
    for (int k = 0; k < m->nmaterials; k++) map[k] = -1;
    for (size_t i = 0; i < m->nfaces; i++) {
        int k = m->faces[i].material;
        if (map[k] < 0 && (map[k] = note_material(w, m, k)) < 0) {
            free(map);
            return NULL;
        }
    }
    return map;
}

int nn_ply_write_mesh(nn_ply_writer *w, const nn_mesh *m, nn_error *err)
{
    if (nn_spool_check(w->verts, err) || nn_spool_check(w->faces, err)) return -1;
    if (m->nfaces == 0) return 0;
    nn_uv_table t;
    if (nn_uv_table_build(&t, m)) return nn_error_set(err, "%s: out of memory", w->path);
    int rc = 0;
    int *map = NULL;
    if (w->nverts + t.count > PLY_MAX_VERTS)
        rc = nn_error_set(err, "%s: PLY indices are 32-bit ints: more than %u vertices; write .obj instead", w->path,
                          PLY_MAX_VERTS);
    else if (!(map = material_map(w, m))) rc = nn_error_set(err, "%s: out of memory", w->path);
    if (rc == 0) {
        put_vertices(w, m, &t);
        put_faces(w, m, &t, map);
        w->nverts += t.count;
        w->nfaces += m->nfaces;
    }
    free(map);
    nn_uv_table_free(&t);
    if (rc == 0 && (nn_spool_check(w->verts, err) || nn_spool_check(w->faces, err))) rc = -1;
    return rc;
}

static void put_header(nn_ply_writer *w)
{
    char line[256];
    nn_file_puts(w->out, "ply\nformat binary_little_endian 1.0\ncomment nurnie\n");
    for (int i = 0; i < w->mats.n; i++) {
        snprintf(line, sizeof line, "comment material %d %s %.4g %.4g %.4g\n", i, w->mats.names[i], w->mats.rgb[i][0],
                 w->mats.rgb[i][1], w->mats.rgb[i][2]);
        nn_file_puts(w->out, line);
    }
    snprintf(line, sizeof line, "element vertex %llu\n", (unsigned long long)w->nverts);
    nn_file_puts(w->out, line);
    nn_file_puts(w->out, "property float x\nproperty float y\nproperty float z\n"
                         "property float u\nproperty float v\n");
    snprintf(line, sizeof line, "element face %llu\n", (unsigned long long)w->nfaces);
    nn_file_puts(w->out, line);
    nn_file_puts(w->out, "property list uchar int vertex_indices\nproperty int material_index\nend_header\n");
}

int nn_ply_commit(nn_ply_writer *w, nn_error *err)
{
    if (!w) return nn_error_set(err, "ply output: no writer to commit");
    put_header(w);
    int rc = nn_spool_copy(w->verts, w->out, err);
    if (rc == 0) rc = nn_spool_copy(w->faces, w->out, err);
    if (rc == 0) {
        rc = nn_file_commit(w->out, err); /* frees it whatever happens */
        w->out = NULL;
    }
    writer_free(w); /* removes the temporary unless it was renamed */
    return rc;
}

void nn_ply_abort(nn_ply_writer *w)
{
    if (w) writer_free(w);
}

/* ---- reading back ---------------------------------------------------------- */

typedef struct ply_layout {
    size_t nverts, nfaces;
    int nprops, x, y, z;  /* float vertex properties; where x, y, z are */
    int has_list, has_material;
    int nmaterials;       /* from the comments: one past the highest N */
    float rgb[256][3];    /* their colours, for the first 256 */
} ply_layout;

static int bad(const char *path, const char *what, nn_error *err)
{
    return nn_error_set(err, "%s: %s", path, what);
}

/* "comment material N NAME R G B": the colour of material N. */
static void header_comment(ply_layout *l, const char *line)
{
    int n;
    char name[128];
    float c[3];
    if (sscanf(line, "comment material %d %127s %f %f %f", &n, name, &c[0], &c[1], &c[2]) != 5) return;
    if (n < 0 || n >= 256) return;
    for (int k = 0; k < 3; k++) l->rgb[n][k] = isfinite(c[k]) ? fminf(1, fmaxf(0, c[k])) : 0.77f;
    if (n + 1 > l->nmaterials) l->nmaterials = n + 1;
}

static int header_line(ply_layout *l, const char *line, int *element, const char *path, nn_error *err)
{
    char a[64], b[64];
    unsigned long long n;
    if (!strncmp(line, "comment", 7) || !strncmp(line, "obj_info", 8)) header_comment(l, line);
    else if (sscanf(line, "element %63s %llu", a, &n) == 2 && !strcmp(a, "vertex") && *element == 0)
        l->nverts = (size_t)n, *element = 1;
    else if (sscanf(line, "element %63s %llu", a, &n) == 2 && !strcmp(a, "face") && *element == 1)
        l->nfaces = (size_t)n, *element = 2;
    else if (*element == 1 && sscanf(line, "property %63s %63s", a, b) == 2 && !strcmp(a, "float")) {
        if (!strcmp(b, "x")) l->x = l->nprops;
        if (!strcmp(b, "y")) l->y = l->nprops;
        if (!strcmp(b, "z")) l->z = l->nprops;
        l->nprops++;
    } else if (*element == 2 && !l->has_list && sscanf(line, "property list uchar int %63s", a) == 1) {
        l->has_list = 1;
    } else if (*element == 2 && l->has_list && !strcmp(line, "property int material_index")) {
        l->has_material = 1;
    } else {
        return bad(path, "a PLY layout nurnie does not write (it reads back its own files)", err);
    }
    return 0;
}

/* The header up to end_header; *data is where the elements start. */
static int read_header(const char *path, const unsigned char *p, size_t len, ply_layout *l, size_t *data,
                       nn_error *err)
{
    memset(l, 0, sizeof *l);
    l->x = l->y = l->z = -1;
    const char *s = (const char *)p;
    if (len < 4 || memcmp(s, "ply\n", 4)) return bad(path, "not a PLY file", err);
    size_t at = 4;
    int element = 0, format = 0;
    for (;;) {
        const char *nl = memchr(s + at, '\n', len - at);
        if (!nl || nl - (s + at) > 200) return bad(path, "a PLY header without end_header", err);
        char line[256];
        size_t n = (size_t)(nl - (s + at));
        memcpy(line, s + at, n);
        line[n] = 0;
        at += n + 1;
        if (!strcmp(line, "end_header")) break;
        if (!strncmp(line, "format ", 7)) {
            if (strcmp(line, "format binary_little_endian 1.0")) return bad(path, "not a binary little-endian PLY", err);
            format = 1;
        } else if (header_line(l, line, &element, path, err)) return -1;
    }
    if (!format || element != 2 || !l->has_list || l->x < 0 || l->y < 0 || l->z < 0)
        return bad(path, "a PLY without float x y z vertices and faces", err);
    *data = at;
    return 0;
}

static uint32_t get_u32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static float get_f32(const unsigned char *p)
{
    uint32_t u = get_u32(p);
    float f;
    memcpy(&f, &u, 4);
    return f;
}

static int read_vertices(const char *path, const unsigned char *p, size_t len, const ply_layout *l, size_t *at,
                         nn_tris *t, nn_error *err)
{
    size_t stride = 4 * (size_t)l->nprops;
    if (l->nverts > (len - *at) / stride) return bad(path, "the PLY is truncated", err);
    const int axis[3] = {l->x, l->y, l->z};
    for (size_t i = 0; i < l->nverts; i++)
        for (int k = 0; k < 3; k++) {
            float x = get_f32(p + *at + i * stride + 4 * (size_t)axis[k]);
            if (!isfinite(x)) return bad(path, "a vertex is not finite", err);
            t->pos[3 * i + (size_t)k] = x;
        }
    *at += l->nverts * stride;
    return 0;
}

/* Faces as fans; their triangle count is only known as they are read. */
static int read_faces(const char *path, const unsigned char *p, size_t len, const ply_layout *l, size_t at,
                      nn_tris *t, size_t *cap, nn_error *err)
{
    for (size_t i = 0; i < l->nfaces; i++) {
        if (at >= len) return bad(path, "the PLY is truncated", err);
        unsigned n = p[at++];
        if (n < 3 || (len - at) / 4 < n + (unsigned)l->has_material) return bad(path, "a malformed PLY face", err);
        uint32_t c[255];
        for (unsigned k = 0; k < n; k++, at += 4)
            if ((c[k] = get_u32(p + at)) >= l->nverts) return bad(path, "a PLY face index is out of range", err);
        uint32_t mat = 0;
        if (l->has_material) mat = get_u32(p + at), at += 4;
        if (mat >= (uint32_t)t->nmaterials) return bad(path, "a PLY material_index is out of range", err);
        if (t->ntris + n > *cap) {
            size_t nc = 2 * *cap + n;
            uint32_t *tri = realloc(t->tri, 12 * nc);
            if (tri) t->tri = tri;
            uint16_t *m = tri ? realloc(t->mat, 2 * nc) : NULL;
            if (!m) return bad(path, "out of memory", err);
            t->mat = m;
            *cap = nc;
        }
        for (unsigned k = 1; k + 1 < n; k++) {
            uint32_t *tr = t->tri + 3 * t->ntris;
            tr[0] = c[0], tr[1] = c[k], tr[2] = c[k + 1];
            t->mat[t->ntris++] = (uint16_t)mat;
        }
    }
    return t->ntris ? 0 : bad(path, "no faces to render", err);
}

int nn_ply_read(const char *path, nn_tris *t, nn_error *err)
{
    memset(t, 0, sizeof *t);
    size_t len, at;
    const unsigned char *p = nn_tris_map(path, &len, err);
    if (!p) return -1;
    ply_layout *l = malloc(sizeof *l);
    int rc = l ? read_header(path, p, len, l, &at, err) : bad(path, "out of memory", err);
    if (rc == 0 && l->nverts > (len - at) / 12) rc = bad(path, "the PLY is truncated", err);
    int nmat = rc == 0 && l->nmaterials > 0 ? l->nmaterials : 1;
    size_t cap = rc == 0 ? l->nfaces : 0;
    if (rc == 0 && (l->nfaces > len || nn_tris_alloc(t, l->nverts, cap, nmat)))
        rc = bad(path, l->nfaces > len ? "the PLY is truncated" : "out of memory", err);
    if (rc == 0) {
        for (int i = 0; i < nmat; i++)
            for (int k = 0; k < 3; k++) t->rgb[i][k] = i < 256 && l->nmaterials ? l->rgb[i][k] : 0.77f;
        t->ntris = 0;
        rc = read_vertices(path, p, len, l, &at, t, err);
    }
    if (rc == 0) rc = read_faces(path, p, len, l, at, t, &cap, err);
    free(l);
    nn_tris_unmap(p, len);
    if (rc) nn_tris_free(t);
    return rc;
}

/* ---- the format's row (nn_format.h) ----------------------------------------- */

static void *row_open(const char *path, const nn_format_opts *o, nn_error *err)
{
    (void)o;
    return nn_ply_open(path, err);
}
static int row_write(void *w, const nn_mesh *m, nn_error *err) { return nn_ply_write_mesh(w, m, err); }
static int row_commit(void *w, nn_error *err) { return nn_ply_commit(w, err); }
static void row_abort(void *w) { nn_ply_abort(w); }

const nn_format nn_format_ply = {
    .name = "ply",
    .ext = ".ply",
    .help = "binary little-endian PLY, a material index per face",
    .open = row_open,
    .write_mesh = row_write,
    .commit = row_commit,
    .abort = row_abort,
    .read = nn_ply_read,
};
