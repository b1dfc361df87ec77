#include "nn_mesh.h"

#include "nn_lod.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NN_MAT_NAME_MAX 63
#define NN_SEGMENTS_MIN 3
#define NN_SEGMENTS_MAX 256
#define NN_PI 3.14159265358979323846

/* ---- transforms ---------------------------------------------------------- */

static nn_xform xform_identity(void)
{
    nn_xform xf = {nn_v3(0, 0, 0), nn_v3(1, 0, 0), nn_v3(0, 1, 0), nn_v3(0, 0, 1), 0};
    return xf;
}

nn_xform nn_xform_node(const nn_node *node, int mirror_axis)
{
    nn_xform xf = {node->origin, node->u, node->v, node->n, 0};
    if (mirror_axis >= 0 && mirror_axis <= 2) {
        /* A reflection reverses handedness: R u x R v = -R n, so the reflected
         * basis is left-handed and faces must be re-wound. */
        xf.o = nn_v3_reflect(xf.o, mirror_axis);
        xf.u = nn_v3_reflect(xf.u, mirror_axis);
        xf.v = nn_v3_reflect(xf.v, mirror_axis);
        xf.n = nn_v3_reflect(xf.n, mirror_axis);
        xf.flip = 1;
    }
    return xf;
}

/* ---- storage ------------------------------------------------------------- */

/* The capacity to hold `need` elements of `elem` bytes, growing by half again
 * so that appends stay amortised O(1); 0 when the size would overflow. */
static size_t grown_cap(size_t cap, size_t need, size_t elem)
{
    size_t max = SIZE_MAX / elem;
    if (need > max) return 0;
    if (need <= cap) return cap;
    size_t c = cap < 64 ? 64 : cap;
    while (c < need) c = c > max - c / 2 ? max : c + c / 2;
    return c;
}

static int reserve_verts(nn_mesh *m, size_t need)
{
    if (need <= m->cap_verts) return 0;
    size_t c = grown_cap(m->cap_verts, need, 3 * sizeof(float));
    float *p = c ? realloc(m->pos, c * 3 * sizeof(float)) : NULL;
    if (!p) return -1;
    m->pos = p;
    m->cap_verts = c;
    return 0;
}

static int reserve_index(nn_mesh *m, size_t need)
{
    if (need <= m->cap_index) return 0;
    size_t c = grown_cap(m->cap_index, need, sizeof(uint32_t));
    uint32_t *p = c ? realloc(m->index, c * sizeof(uint32_t)) : NULL;
    if (!p) return -1;
    m->index = p;
    m->cap_index = c;
    return 0;
}

static int reserve_faces(nn_mesh *m, size_t need)
{
    if (need <= m->cap_faces) return 0;
    size_t c = grown_cap(m->cap_faces, need, sizeof(nn_face));
    nn_face *p = c ? realloc(m->faces, c * sizeof(nn_face)) : NULL;
    if (!p) return -1;
    m->faces = p;
    m->cap_faces = c;
    return 0;
}

/* Room for a whole primitive up front, so that out of memory is found before
 * anything is added. */
static int reserve_all(nn_mesh *m, size_t verts, size_t index, size_t faces)
{
    if (reserve_verts(m, m->nverts + verts)) return -1;
    if (reserve_index(m, m->nindex + index)) return -1;
    return reserve_faces(m, m->nfaces + faces);
}

/* The same for a solid, which is also noted. */
static int reserve_solid(nn_mesh *m, size_t verts, size_t index, size_t faces)
{
    return reserve_all(m, verts, index, faces) || nn_mesh_reserve_solid(m) ? -1 : 0;
}

nn_mesh *nn_mesh_new(const char *name)
{
    nn_mesh *m = calloc(1, sizeof *m);
    if (!m) return NULL;
    m->name = strdup(name ? name : "");
    if (!m->name) {
        free(m);
        return NULL;
    }
    m->xf = xform_identity();
    return m;
}

void nn_mesh_free(nn_mesh *m)
{
    if (!m) return;
    for (int i = 0; i < m->nmaterials; i++) free(m->materials[i]);
    free(m->materials);
    free(m->shapes);
    free(m->solids);
    nn_lod_free(m->lod);
    free(m->sockets);
    free(m->colors);
    free(m->faces);
    free(m->index);
    free(m->pos);
    free(m->name);
    free(m);
}

void nn_mesh_set_xform(nn_mesh *m, nn_xform xf) { m->xf = xf; }

int nn_mesh_reserve_solid(nn_mesh *m)
{
    if (m->nsolids < m->cap_solids) return 0;
    size_t c = grown_cap(m->cap_solids, m->nsolids + 1, sizeof(nn_solid));
    nn_solid *p = c ? realloc(m->solids, c * sizeof(nn_solid)) : NULL;
    if (!p) return -1;
    m->solids = p;
    m->cap_solids = c;
    return 0;
}

void nn_mesh_note_solid(nn_mesh *m, const nn_solid *s)
{
    if (m->nsolids < m->cap_solids) m->solids[m->nsolids++] = *s;
}

void nn_mesh_count_shape(nn_mesh *m, int material)
{
    if (material >= 0 && material < m->nmaterials) m->shapes[material]++;
}

/* ---- materials ----------------------------------------------------------- */

static int valid_material_name(const char *name)
{
    size_t n = 0;
    for (; name[n]; n++) {
        char c = name[n];
        int ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                 c == '_' || c == '.' || c == '-';
        if (!ok || n >= NN_MAT_NAME_MAX) return 0;
    }
    return n > 0;
}

int nn_mesh_material(nn_mesh *m, const char *name)
{
    if (!name || !valid_material_name(name)) return -1;
    for (int i = 0; i < m->nmaterials; i++)
        if (strcmp(m->materials[i], name) == 0) return i;
    if (m->nmaterials >= UINT16_MAX) return -1; /* nn_face.material is 16 bits */
    char **p = realloc(m->materials, (size_t)(m->nmaterials + 1) * sizeof *p);
    if (!p) return -1;
    m->materials = p;
    size_t *shapes = realloc(m->shapes, (size_t)(m->nmaterials + 1) * sizeof *shapes);
    if (!shapes) return -1;
    m->shapes = shapes;
    shapes[m->nmaterials] = 0;
    p[m->nmaterials] = strdup(name);
    if (!p[m->nmaterials]) return -1;
    return m->nmaterials++;
}

/* FNV-1a: a stable hash whatever the platform, so tints never change. */
static uint32_t hash_name(const char *s)
{
    uint32_t h = 2166136261u;
    for (; *s; s++) h = (h ^ (unsigned char)*s) * 16777619u;
    return h;
}

typedef struct palette_entry {
    const char *name;
    float rgb[3];
} palette_entry;

/* Light, softly tinted, so the kinds read apart in a viewer without looking
 * like a toy; plates stay the neutral grey of a hull. */
static const palette_entry nn_palette[] = {
    {"plate", {0.770f, 0.770f, 0.770f}},     {"cuboid", {0.790f, 0.760f, 0.720f}},
    {"wedge", {0.720f, 0.760f, 0.810f}},     {"cylinder", {0.730f, 0.800f, 0.730f}},
    {"cone", {0.810f, 0.730f, 0.730f}},      {"pyramid", {0.800f, 0.790f, 0.690f}},
    {"kitbash", {0.760f, 0.730f, 0.810f}},   {"pattern", {0.700f, 0.790f, 0.800f}},
    {"pipe", {0.710f, 0.720f, 0.740f}},      {"connector", {0.820f, 0.760f, 0.680f}},
};

void nn_material_color(const char *name, float rgb[3])
{
    size_t n = sizeof nn_palette / sizeof nn_palette[0];
    for (size_t i = 0; i < n; i++) {
        if (strcmp(nn_palette[i].name, name) == 0) {
            memcpy(rgb, nn_palette[i].rgb, sizeof nn_palette[i].rgb);
            return;
        }
    }
    uint32_t h = hash_name(name);
    for (int k = 0; k < 3; k++) rgb[k] = 0.62f + 0.26f * (float)((h >> (8 * k)) & 0xff) / 255.0f;
}

/* ---- vertices and faces -------------------------------------------------- */

long nn_mesh_vertex(nn_mesh *m, double s, double t, double h)
{
    if (m->nverts >= UINT32_MAX) return -1; /* indices are 32 bits */
    const nn_xform *x = &m->xf;
    nn_vec3 p = nn_v3_add(x->o, nn_v3_add(nn_v3_add(nn_v3_scale(x->u, s), nn_v3_scale(x->v, t)),
                                          nn_v3_scale(x->n, h)));
    float f[3] = {(float)p.x, (float)p.y, (float)p.z};
    /* Checked after the narrowing: a finite double can still overflow a float. */
    if (!isfinite(f[0]) || !isfinite(f[1]) || !isfinite(f[2])) return -1;
    if (reserve_verts(m, m->nverts + 1)) return -1;
    memcpy(m->pos + 3 * m->nverts, f, sizeof f);
    return (long)m->nverts++;
}

int nn_mesh_socket(nn_mesh *m, const char *kind, const double at[3], const double dir[3], double size)
{
    size_t n = kind ? strlen(kind) : 0;
    if (n == 0 || n >= NN_SOCKET_KIND || strspn(kind, "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_") != n)
        return -1;
    if (!(size > 0) || !isfinite(size) || size > 1e30) return -1;
    const nn_xform *x = &m->xf;
    nn_vec3 p = nn_v3_add(x->o, nn_v3_add(nn_v3_add(nn_v3_scale(x->u, at[0]), nn_v3_scale(x->v, at[1])),
                                          nn_v3_scale(x->n, at[2])));
    nn_vec3 d = nn_v3_add(nn_v3_add(nn_v3_scale(x->u, dir[0]), nn_v3_scale(x->v, dir[1])), nn_v3_scale(x->n, dir[2]));
    double len = sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    nn_socket k = {.size = (float)size};
    memcpy(k.kind, kind, n + 1);
    const double pv[3] = {p.x, p.y, p.z}, dv[3] = {d.x, d.y, d.z};
    for (int i = 0; i < 3; i++) {
        k.pos[i] = (float)pv[i];
        k.dir[i] = len > 0 ? (float)(dv[i] / len) : 0;
        if (!isfinite(k.pos[i]) || !(len > 1e-300) || !isfinite(len)) return -1;
    }
    if (m->nsockets == m->cap_sockets) {
        size_t c = m->cap_sockets ? 2 * m->cap_sockets : 8;
        nn_socket *q = realloc(m->sockets, c * sizeof *q);
        if (!q) return -2;
        m->sockets = q, m->cap_sockets = c;
    }
    m->sockets[m->nsockets++] = k;
    return 0;
}

/* Box projection: the local axis the outward normal (Newell's, from the
 * stored corners) leans on most, ties going to h, then s. The normal is taken
 * in world space and read in the transform's axes, so a mirrored chunk gets
 * the projections (and UVs) of the chunk it mirrors. */
static uint8_t box_projection(const nn_mesh *m, const uint32_t *corner, int count)
{
    double w[3] = {0, 0, 0};
    for (int k = 0; k < count; k++) {
        const float *a = m->pos + 3 * corner[k], *b = m->pos + 3 * corner[(k + 1) % count];
        w[0] += ((double)a[1] - b[1]) * ((double)a[2] + b[2]);
        w[1] += ((double)a[2] - b[2]) * ((double)a[0] + b[0]);
        w[2] += ((double)a[0] - b[0]) * ((double)a[1] + b[1]);
    }
    nn_vec3 n = nn_v3(w[0], w[1], w[2]);
    double c[3] = {nn_v3_dot(n, m->xf.u), nn_v3_dot(n, m->xf.v), nn_v3_dot(n, m->xf.n)};
    int axis = 2;
    if (fabs(c[0]) > fabs(c[2]) && fabs(c[0]) >= fabs(c[1])) axis = 0;
    else if (fabs(c[1]) > fabs(c[2]) && fabs(c[1]) > fabs(c[0])) axis = 1;
    return (uint8_t)(2 * axis + (c[axis] < 0));
}

int nn_mesh_face_uv(nn_mesh *m, int material, int count, const long *idx, int uv)
{
    if (count != 3 && count != 4) return -1;
    if (material < 0 || material >= m->nmaterials) return -1;
    if (uv != NN_UV_AUTO && (uv < 0 || uv >= NN_UV_PROJS)) return -1;
    for (int i = 0; i < count; i++)
        if (idx[i] < 0 || (unsigned long)idx[i] >= m->nverts) return -1;
    if (m->nindex > UINT32_MAX - (size_t)count) return -1; /* nn_face.first is 32 bits */
    if (reserve_index(m, m->nindex + (size_t)count) || reserve_faces(m, m->nfaces + 1)) return -1;
    nn_face *f = &m->faces[m->nfaces++];
    f->first = (uint32_t)m->nindex;
    f->count = (uint8_t)count;
    f->material = (uint16_t)material;
    for (int i = 0; i < count; i++) {
        /* A mirrored basis turns counter-clockwise into clockwise: read backwards. */
        long k = m->xf.flip ? idx[count - 1 - i] : idx[i];
        m->index[m->nindex++] = (uint32_t)k;
    }
    f->uv = uv == NN_UV_AUTO ? box_projection(m, m->index + f->first, count) : (uint8_t)uv;
    return 0;
}

int nn_mesh_face(nn_mesh *m, int material, int count, const long *idx)
{
    return nn_mesh_face_uv(m, material, count, idx, NN_UV_AUTO);
}

/* ---- primitives ---------------------------------------------------------- */

/* A primitive under construction: the counts to roll back to and the message
 * prefix. Every add goes through it so that a failure can undo all of them. */
typedef struct build {
    nn_mesh *m;
    const char *what;
    size_t nverts, nindex, nfaces;
    int material;
    int uv; /* the projection of its faces: NN_UV_AUTO but for plates */
    int failed;
    nn_solid solid; /* what it notes, when it is a solid */
    int is_solid;
} build;

static build build_start(nn_mesh *m, const char *what, int material)
{
    build b = {m, what, m->nverts, m->nindex, m->nfaces, material, NN_UV_AUTO, 0, {0}, 0};
    return b;
}

/* The same for a solid of `kind` on r from base to base + height. */
static build solid_start(nn_mesh *m, const char *what, int material, int kind, int param, nn_rect r,
                         double base, double height)
{
    build b = build_start(m, what, material);
    nn_solid s = {NULL, r, base, height, (uint32_t)m->nfaces, 0, (uint16_t)material, (uint16_t)param,
                  (uint8_t)kind};
    b.solid = s;
    b.is_solid = 1;
    return b;
}

static long bvert(build *b, double s, double t, double h)
{
    long i = b->failed ? -1 : nn_mesh_vertex(b->m, s, t, h);
    if (i < 0) b->failed = 1;
    return i;
}

static void bface(build *b, long i0, long i1, long i2, long i3)
{
    long idx[4] = {i0, i1, i2, i3};
    if (!b->failed && nn_mesh_face_uv(b->m, b->material, i3 < 0 ? 3 : 4, idx, b->uv)) b->failed = 1;
}

static void btri(build *b, long i0, long i1, long i2) { bface(b, i0, i1, i2, -1); }

static int build_finish(build *b, nn_error *err)
{
    if (!b->failed) {
        if (b->is_solid) {
            b->solid.nfaces = (uint32_t)(b->m->nfaces - b->nfaces);
            nn_mesh_note_solid(b->m, &b->solid);
        }
        return 0;
    }
    b->m->nverts = b->nverts;
    b->m->nindex = b->nindex;
    b->m->nfaces = b->nfaces;
    /* Room was reserved up front, so what is left is a limit: a world position
     * beyond float range, or more than 2^32 - 1 vertices or indices. */
    return nn_error_set(err, "%s: a vertex is beyond float range or the mesh is full", b->what);
}

static int check_rect(const char *what, nn_rect r, nn_error *err)
{
    int finite = isfinite(r.u0) && isfinite(r.v0) && isfinite(r.u1) && isfinite(r.v1);
    if (finite && r.u0 < r.u1 && r.v0 < r.v1) return 0;
    return nn_error_set(err, "%s: footprint must be a non-empty finite rectangle, got [%g, %g] x [%g, %g]",
                        what, r.u0, r.u1, r.v0, r.v1);
}

static int check_material(const nn_mesh *m, const char *what, int material, nn_error *err)
{
    if (material >= 0 && material < m->nmaterials) return 0;
    return nn_error_set(err, "%s: material %d is not one of this mesh's %d materials", what,
                        material, m->nmaterials);
}

/* The checks every solid shares: footprint, base, height, material. */
static int check_solid(const nn_mesh *m, const char *what, nn_rect r, double base, double height,
                       int material, nn_error *err)
{
    if (check_rect(what, r, err)) return -1;
    if (!isfinite(base)) return nn_error_set(err, "%s: base must be a finite number, got %g", what, base);
    if (!isfinite(height) || height <= 0)
        return nn_error_set(err, "%s: height must be a positive finite number, got %g", what, height);
    return check_material(m, what, material, err);
}

static int check_segments(const char *what, int segments, nn_error *err)
{
    if (segments >= NN_SEGMENTS_MIN && segments <= NN_SEGMENTS_MAX) return 0;
    return nn_error_set(err, "%s: segments must be %d..%d, got %d", what, NN_SEGMENTS_MIN,
                        NN_SEGMENTS_MAX, segments);
}

/* The footprint's corners counter-clockwise seen from above (+h). */
static void rect_corners(nn_rect r, double s[4], double t[4])
{
    s[0] = r.u0, t[0] = r.v0;
    s[1] = r.u1, t[1] = r.v0;
    s[2] = r.u1, t[2] = r.v1;
    s[3] = r.u0, t[3] = r.v1;
}

/* Four walls between two rings of four corners, ring b below ring t, both
 * counter-clockwise seen from above: each wall faces away from the centre. */
static void walls4(build *b, const long bot[4], const long top[4])
{
    for (int k = 0; k < 4; k++) bface(b, bot[k], bot[(k + 1) % 4], top[(k + 1) % 4], top[k]);
}

int nn_mesh_plate(nn_mesh *m, nn_rect r, double inset, double depth, int material, nn_error *err)
{
    const char *what = "plate";
    if (check_rect(what, r, err)) return -1;
    if (!isfinite(inset) || inset < 0)
        return nn_error_set(err, "%s: inset must be a non-negative finite number, got %g", what, inset);
    if (!isfinite(depth) || depth < 0)
        return nn_error_set(err, "%s: depth must be a non-negative finite number, got %g", what, depth);
    if (check_material(m, what, material, err)) return -1;
    double lim = 0.45 * fmin(nn_rect_w(r), nn_rect_h(r));
    inset = fmin(inset, lim);
    double s[4], t[4];
    rect_corners(r, s, t);
    build b = build_start(m, what, material);
    b.uv = NN_UV_POS_H; /* one planar map over the whole plate, bevels too */
    if (reserve_all(m, 8, 20, 5)) return nn_error_set(err, "%s: out of memory", what);
    long foot[4], top[4];
    if (depth == 0) {
        /* Without depth the bevels would lie flat in the footprint: one quad
         * shows the same surface. */
        for (int k = 0; k < 4; k++) foot[k] = bvert(&b, s[k], t[k], 0);
        bface(&b, foot[0], foot[1], foot[2], foot[3]);
        return build_finish(&b, err);
    }
    const double ds[4] = {inset, -inset, -inset, inset}, dt[4] = {inset, inset, -inset, -inset};
    for (int k = 0; k < 4; k++) foot[k] = bvert(&b, s[k], t[k], 0);
    for (int k = 0; k < 4; k++) top[k] = bvert(&b, s[k] + ds[k], t[k] + dt[k], depth);
    walls4(&b, foot, top);
    bface(&b, top[0], top[1], top[2], top[3]);
    return build_finish(&b, err);
}

int nn_mesh_cuboid(nn_mesh *m, nn_rect r, double base, double height, int material, nn_error *err)
{
    const char *what = "cuboid";
    if (check_solid(m, what, r, base, height, material, err)) return -1;
    if (reserve_solid(m, 8, 20, 5)) return nn_error_set(err, "%s: out of memory", what);
    double s[4], t[4];
    rect_corners(r, s, t);
    build b = solid_start(m, what, material, NN_SOLID_CUBOID, 0, r, base, height);
    long bot[4], top[4];
    for (int k = 0; k < 4; k++) bot[k] = bvert(&b, s[k], t[k], base);
    for (int k = 0; k < 4; k++) top[k] = bvert(&b, s[k], t[k], base + height);
    walls4(&b, bot, top);
    bface(&b, top[0], top[1], top[2], top[3]);
    return build_finish(&b, err);
}

/* The corner that starts each side when walking the footprint counter-clockwise:
 * the high side runs from corner k to k + 1. */
static int side_first_corner(enum nn_side side)
{
    switch (side) {
    case NN_SIDE_U0: return 3;
    case NN_SIDE_U1: return 1;
    case NN_SIDE_V0: return 0;
    default: return 2;
    }
}

int nn_mesh_wedge(nn_mesh *m, nn_rect r, double base, double height, enum nn_side high,
                  int material, nn_error *err)
{
    const char *what = "wedge";
    if (check_solid(m, what, r, base, height, material, err)) return -1;
    if ((int)high < NN_SIDE_U0 || (int)high > NN_SIDE_V1)
        return nn_error_set(err, "%s: high side must be 0..3, got %d", what, (int)high);
    if (reserve_solid(m, 6, 14, 4)) return nn_error_set(err, "%s: out of memory", what);
    double s[4], t[4];
    rect_corners(r, s, t);
    int k = side_first_corner(high);
    int a = k, c1 = (k + 1) % 4, c2 = (k + 2) % 4, d = (k + 3) % 4;
    build b = solid_start(m, what, material, NN_SOLID_WEDGE, (int)high, r, base, height);
    /* A -> B is the high edge, C -> D the low edge opposite it. */
    long ab = bvert(&b, s[a], t[a], base), bb = bvert(&b, s[c1], t[c1], base);
    long at = bvert(&b, s[a], t[a], base + height), bt = bvert(&b, s[c1], t[c1], base + height);
    long cb = bvert(&b, s[c2], t[c2], base), db = bvert(&b, s[d], t[d], base);
    bface(&b, ab, bb, bt, at); /* the vertical back on the high side */
    bface(&b, at, bt, cb, db); /* the slope */
    btri(&b, bb, cb, bt);      /* the end on side B -> C */
    btri(&b, db, ab, at);      /* the end on side D -> A */
    return build_finish(&b, err);
}

/* A ring of `n` points on the ellipse inscribed in r, counter-clockwise seen
 * from above, clamped so that rounding never pokes outside the footprint. */
static void ellipse_point(nn_rect r, int k, int n, double *s, double *t)
{
    double a = 2 * NN_PI * k / n;
    double cs = 0.5 * (1 + cos(a)), sn = 0.5 * (1 + sin(a));
    *s = fmin(r.u1, fmax(r.u0, r.u0 + nn_rect_w(r) * cs));
    *t = fmin(r.v1, fmax(r.v0, r.v0 + nn_rect_h(r) * sn));
}

/* A ring of n vertices at height h on consecutive indices; returns the first. */
static long ring(build *b, nn_rect r, int n, double h)
{
    long first = -1;
    for (int k = 0; k < n; k++) {
        double s, t;
        ellipse_point(r, k, n, &s, &t);
        long i = bvert(b, s, t, h);
        if (k == 0) first = i;
    }
    return first;
}

int nn_mesh_cylinder(nn_mesh *m, nn_rect r, double base, double height, int segments,
                     int material, nn_error *err)
{
    const char *what = "cylinder";
    if (check_solid(m, what, r, base, height, material, err)) return -1;
    if (check_segments(what, segments, err)) return -1;
    size_t n = (size_t)segments;
    if (reserve_solid(m, 2 * n + 1, 7 * n, 2 * n)) return nn_error_set(err, "%s: out of memory", what);
    build b = solid_start(m, what, material, NN_SOLID_CYLINDER, segments, r, base, height);
    long bot = ring(&b, r, segments, base);
    long top = ring(&b, r, segments, base + height);
    long centre = bvert(&b, 0.5 * (r.u0 + r.u1), 0.5 * (r.v0 + r.v1), base + height);
    for (long k = 0; k < segments; k++) {
        long k1 = (k + 1) % segments;
        bface(&b, bot + k, bot + k1, top + k1, top + k);
    }
    for (long k = 0; k < segments; k++) btri(&b, centre, top + k, top + (k + 1) % segments);
    return build_finish(&b, err);
}

int nn_mesh_cone(nn_mesh *m, nn_rect r, double base, double height, int segments, int material,
                 nn_error *err)
{
    const char *what = "cone";
    if (check_solid(m, what, r, base, height, material, err)) return -1;
    if (check_segments(what, segments, err)) return -1;
    size_t n = (size_t)segments;
    if (reserve_solid(m, n + 1, 3 * n, n)) return nn_error_set(err, "%s: out of memory", what);
    build b = solid_start(m, what, material, NN_SOLID_CONE, segments, r, base, height);
    long bot = ring(&b, r, segments, base);
    long apex = bvert(&b, 0.5 * (r.u0 + r.u1), 0.5 * (r.v0 + r.v1), base + height);
    for (long k = 0; k < segments; k++) btri(&b, bot + k, bot + (k + 1) % segments, apex);
    return build_finish(&b, err);
}

int nn_mesh_pyramid(nn_mesh *m, nn_rect r, double base, double height, int material,
                    nn_error *err)
{
    const char *what = "pyramid";
    if (check_solid(m, what, r, base, height, material, err)) return -1;
    if (reserve_solid(m, 5, 12, 4)) return nn_error_set(err, "%s: out of memory", what);
    double s[4], t[4];
    rect_corners(r, s, t);
    build b = solid_start(m, what, material, NN_SOLID_PYRAMID, 0, r, base, height);
    long c[4];
    for (int k = 0; k < 4; k++) c[k] = bvert(&b, s[k], t[k], base);
    long apex = bvert(&b, 0.5 * (r.u0 + r.u1), 0.5 * (r.v0 + r.v1), base + height);
    for (int k = 0; k < 4; k++) btri(&b, c[k], c[(k + 1) % 4], apex);
    return build_finish(&b, err);
}

/* ---- colours of the style's own ------------------------------------------ */

int nn_mesh_set_color(nn_mesh *m, const char *material, const float rgb[3])
{
    for (int k = 0; k < 3; k++)
        if (!(rgb[k] >= 0.0f && rgb[k] <= 1.0f)) return -1; /* NaN fails too */
    int id = nn_mesh_material(m, material);
    if (id < 0) return -1;
    if (id >= m->ncolors) {
        float(*c)[4] = realloc(m->colors, (size_t)(id + 1) * sizeof *c);
        if (!c) return -1;
        memset(c + m->ncolors, 0, (size_t)(id + 1 - m->ncolors) * sizeof *c);
        m->colors = c;
        m->ncolors = id + 1;
    }
    memcpy(m->colors[id], rgb, 3 * sizeof(float));
    m->colors[id][3] = 1.0f;
    return 0;
}

void nn_mesh_color(const nn_mesh *m, int material, float rgb[3])
{
    if (material >= 0 && material < m->ncolors && m->colors[material][3] != 0.0f) {
        memcpy(rgb, m->colors[material], 3 * sizeof(float));
        return;
    }
    nn_material_color(material >= 0 && material < m->nmaterials ? m->materials[material] : "", rgb);
}
