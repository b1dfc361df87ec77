/* nn_render: ambient-occlusion preview renderer (see nn_render.h).
 *
 * Per pixel, `samples` primary rays jittered inside the pixel (which also
 * anti-aliases the silhouettes), each followed by one cosine-weighted occlusion
 * ray. The sample positions are a Hammersley/Halton set shifted per pixel by a
 * hash of the pixel index: stratified, so 16 samples already look smooth, and
 * deterministic without any random state. */
#include "nn_render.h"

#include <embree3/rtcore.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <pthread.h>
#include <unistd.h>
#include <zlib.h>

#include "nn_file.h"
#include "nn_pool.h"
#include "nn_progress.h"
#include "nn_quads.h"

/* stb is not written for -Wextra; its functions stay private to this file so
 * that another user of stb_image_write in the program cannot clash. */
/* zlib deflates the PNG (stb's own deflate is slow; see png_setup). */
static unsigned char *png_deflate(unsigned char *data, int len, int *out_len, int quality)
{
    (void)quality;
    uLongf n = compressBound((uLong)len);
    unsigned char *out = malloc(n);
    if (!out || compress2(out, &n, data, (uLong)len, 1) != Z_OK) {
        free(out);
        return NULL;
    }
    *out_len = (int)n;
    return out;
}
#define STBIW_ZLIB_COMPRESS png_deflate
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#include <stb/stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#define DEFAULT_W 1200
#define DEFAULT_H 800
#define DEFAULT_SAMPLES 16
#define FOV_Y_DEG 35.0f
#define AO_REACH 0.02f    /* occlusion ray length, of the bbox diagonal */
#define BASE_GREY 0.80f   /* an untinted model's colour, in display values */
#define AMBIENT 0.82f     /* weight of the occlusion term */
#define KEY 0.25f         /* weight of the Lambert key light */
#define PROGRESS_WORK 250000.0 /* pixels x samples above which progress shows */

static const char *const VIEWS[] = {"iso", "top", "front", "side", "closeup"};
enum { VIEW_ISO, VIEW_TOP, VIEW_FRONT, VIEW_SIDE, VIEW_CLOSEUP, NVIEWS };

const char *nn_render_views(void) { return "iso, top, front, side, closeup"; }

static int view_index(const char *view)
{
    if (!view) return VIEW_ISO;
    for (int i = 0; i < NVIEWS; i++)
        if (strcmp(view, VIEWS[i]) == 0) return i;
    return -1;
}

int nn_render_view_ok(const char *view) { return view_index(view) >= 0; }

/* ---- small vector helpers ------------------------------------------------ */

typedef struct v3 {
    float x, y, z;
} v3;

static v3 mk(float x, float y, float z) { return (v3){x, y, z}; }
static v3 add(v3 a, v3 b) { return mk(a.x + b.x, a.y + b.y, a.z + b.z); }
static v3 sub(v3 a, v3 b) { return mk(a.x - b.x, a.y - b.y, a.z - b.z); }
static v3 scale(v3 a, float s) { return mk(a.x * s, a.y * s, a.z * s); }
static float dot(v3 a, v3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static v3 cross(v3 a, v3 b) { return mk(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }

static v3 norm(v3 a)
{
    float l = sqrtf(dot(a, a));
    return l > 0 ? scale(a, 1.0f / l) : mk(0, 1, 0);
}

/* ---- folds over big arrays, on every core ---------------------------------- */

/* Items [0, n) in jobs of `per`: each job folds its items into its own copy
 * of `start`, and the copies are merged into `total` in job order. The folds
 * here are minima and maxima (and a first index), so the result is the same
 * whatever the threads; a 912 MB OBJ's checks and camera took 0.3 s on one. */
typedef void (*range_fn)(const void *ctx, size_t lo, size_t hi, void *acc);
typedef void (*merge_fn)(void *total, const void *part);

typedef struct ranges {
    size_t n, per;
    range_fn fold;
    merge_fn merge;
    const void *ctx;
    const void *start;
    size_t size; /* of an accumulator, at most RANGE_ACC */
    void *total;
} ranges;

#define RANGE_ACC 128

static int range_work(void *ctx, int job, void *acc)
{
    const ranges *r = ctx;
    size_t lo = (size_t)job * r->per, hi = lo + r->per < r->n ? lo + r->per : r->n;
    memcpy(acc, r->start, r->size);
    r->fold(r->ctx, lo, hi, acc);
    return 0;
}

static int range_deliver(void *ctx, int job, void *acc)
{
    const ranges *r = ctx;
    (void)job;
    r->merge(r->total, acc);
    return 0;
}

static void run_ranges(ranges *r, int threads)
{
    _Alignas(16) unsigned char start[RANGE_ACC];
    memcpy(start, r->total, r->size); /* the workers read it while total grows */
    r->start = start;
    size_t jobs = (r->n + r->per - 1) / r->per;
    nn_pool_spec spec = {.njobs = (int)jobs, .threads = threads, .result_size = RANGE_ACC, .work = range_work,
                         .deliver = range_deliver, .ctx = r};
    if (jobs == 0 || (jobs < INT32_MAX && nn_pool_run(&spec) == 0)) return;
    memcpy(r->total, start, r->size); /* no threads to be had: the same, on this one */
    _Alignas(16) unsigned char acc[RANGE_ACC];
    for (size_t j = 0; j < jobs; j++) range_work(r, (int)j, acc), range_deliver(r, (int)j, acc);
}

/* ---- options and input checks -------------------------------------------- */

typedef struct params {
    int w, h, samples, view, threads, quiet, every_pixel;
} params;

static int get_params(const nn_render_opts *o, const char *png, params *p, nn_error *err)
{
    nn_render_opts d = {0};
    if (!o) o = &d;
    p->w = o->width ? o->width : DEFAULT_W;
    p->h = o->height ? o->height : DEFAULT_H;
    p->samples = o->samples ? o->samples : DEFAULT_SAMPLES;
    p->view = view_index(o->view);
    p->threads = o->threads;
    p->quiet = o->quiet;
    p->every_pixel = o->every_pixel;
    if (p->w < 1 || p->h < 1 || p->w > NN_RENDER_MAX_SIZE || p->h > NN_RENDER_MAX_SIZE)
        return nn_error_set(err, "%s: image size %dx%d out of range (1 to %d)", png, p->w, p->h, NN_RENDER_MAX_SIZE);
    if (p->samples < 1 || p->samples > NN_RENDER_MAX_SAMPLES)
        return nn_error_set(err, "%s: samples %d out of range (1 to %d)", png, p->samples, NN_RENDER_MAX_SAMPLES);
    if (p->view < 0) return nn_error_set(err, "%s: unknown view '%s' (valid: %s)", png, o->view, nn_render_views());
    return 0;
}

/* The first non-finite float of ctx's in [lo, hi), or of vertex indices of
 * ctx's out of range, kept as the least index. */
typedef struct mesh_view {
    const float *pos;
    const uint32_t *tri;
    size_t nverts;
} mesh_view;

static void first_not_finite(const void *ctx, size_t lo, size_t hi, void *acc)
{
    const mesh_view *m = ctx;
    for (size_t i = lo; i < hi; i++)
        if (!isfinite(m->pos[i])) {
            *(size_t *)acc = i;
            return;
        }
}

static void first_out_of_range(const void *ctx, size_t lo, size_t hi, void *acc)
{
    const mesh_view *m = ctx;
    for (size_t i = lo; i < hi; i++)
        if (m->tri[i] >= m->nverts) {
            *(size_t *)acc = i;
            return;
        }
}

static void least_index(void *total, const void *part)
{
    size_t *t = total;
    const size_t *q = part;
    if (*q < *t) *t = *q;
}

static int check_mesh(const float *pos, size_t nverts, const uint32_t *tri, size_t ntris, const char *what,
                      int threads, const char *png, nn_error *err)
{
    if (nverts > UINT32_MAX || ntris > UINT32_MAX) return nn_error_set(err, "%s: %s too large", png, what);
    if (ntris && (!pos || !tri)) return nn_error_set(err, "%s: %s without its arrays", png, what);
    mesh_view m = {pos, tri, nverts};
    size_t bad = SIZE_MAX;
    ranges r = {.n = 3 * nverts, .per = 1 << 20, .fold = first_not_finite, .merge = least_index, .ctx = &m,
                .size = sizeof bad, .total = &bad};
    run_ranges(&r, threads);
    if (bad != SIZE_MAX) return nn_error_set(err, "%s: %s: vertex %zu is not finite", png, what, bad / 3);
    r.n = 3 * ntris, r.fold = first_out_of_range;
    run_ranges(&r, threads);
    if (bad != SIZE_MAX)
        return nn_error_set(err, "%s: %s: triangle %zu: vertex index out of range", png, what, bad / 3);
    return 0;
}

static v3 column(const float *xf, int c) { return mk(xf[3 * c], xf[3 * c + 1], xf[3 * c + 2]); }

static int check_tris(const nn_tris *t, int threads, const char *png, nn_error *err)
{
    if (t->ntris == 0 && t->nplaces == 0) return nn_error_set(err, "%s: nothing to render (no triangles)", png);
    if (check_mesh(t->pos, t->nverts, t->tri, t->ntris, "mesh", threads, png, err)) return -1;
    if ((t->mat || t->nplaces) && (!t->rgb || t->nmaterials <= 0))
        return nn_error_set(err, "%s: materials without colours", png);
    for (size_t i = 0; t->mat && i < t->ntris; i++)
        if (t->mat[i] >= t->nmaterials) return nn_error_set(err, "%s: triangle %zu: material out of range", png, i);
    if (t->nshapes < 0 || (t->nshapes && !t->shapes) || (t->nplaces && !t->places) || t->nplaces >= UINT32_MAX)
        return nn_error_set(err, "%s: shapes or placements without their arrays", png);
    for (int i = 0; i < t->nshapes; i++) {
        const nn_tris_shape *sh = &t->shapes[i];
        if (sh->ntris == 0) return nn_error_set(err, "%s: shape %d has no triangles", png, i);
        if (check_mesh(sh->pos, sh->nverts, sh->tri, sh->ntris, "shape", 1, png, err)) return -1;
    }
    for (size_t i = 0; i < t->nplaces; i++) {
        const nn_tris_place *p = &t->places[i];
        if (p->shape >= (uint32_t)t->nshapes || p->mat >= t->nmaterials)
            return nn_error_set(err, "%s: placement %zu: shape or material out of range", png, i);
        for (int k = 0; k < 12; k++)
            if (!isfinite(p->xf[k])) return nn_error_set(err, "%s: placement %zu is not finite", png, i);
        /* Rays are taken into the shape's space: the map must have an inverse. */
        v3 c0 = column(p->xf, 0), c1 = column(p->xf, 1), c2 = column(p->xf, 2);
        double det = dot(c0, cross(c1, c2)), size = sqrt(dot(c0, c0) * dot(c1, c1) * dot(c2, c2));
        if (!(fabs(det) > 1e-6 * size) || !(size > 0))
            return nn_error_set(err, "%s: placement %zu flattens its shape", png, i);
    }
    return 0;
}

/* ---- camera -------------------------------------------------------------- */

typedef struct camera {
    v3 eye, fwd, right, up; /* right and up scaled to the image plane at distance 1 */
    v3 shift;               /* the image's centre on that plane, off the axis */
    v3 key;                 /* unit direction towards the key light */
    float reach, eps;       /* occlusion ray length; offset off the surface */
    float to_sx, to_sy;     /* 2 / width, 2 / height: pixels to the image plane's -1..1 */
    int cull;               /* 1: corner[] holds the bounding box's corners in pixels */
    float corner[8][2];
} camera;

/* The share of the image's width or height left free on each side, so that
 * the silhouette does not touch the border. */
#define FIT_MARGIN 0.03f

/* The eye stands on the view's direction at the distance that fits the
 * bounding sphere into the narrower field of view: far enough that the whole
 * mesh is in front of it, with the perspective of a 35 degree lens. The image
 * is then a window on the plane at distance 1 around the mesh's own projected
 * points (a shifted lens, so that the picture is not recentred by moving the
 * eye), so the ship fills the width or the height whatever its shape; fitting
 * the sphere instead left most of an iso view empty. The closeup stays the old
 * dolly: a third of the distance, the centred 35 degree lens. The key light
 * sits above and to the left of the camera so that every view shows the faces
 * of a box in three different tones. */
/* Every point the image shows: the mesh's vertices and each placement's
 * copy of its shape's, as the expanded mesh would have them. */
typedef void (*point_fn)(void *ctx, v3 q);

static v3 place_point(const float *xf, const float *q)
{
    return mk(xf[0] * q[0] + xf[3] * q[1] + xf[6] * q[2] + xf[9], xf[1] * q[0] + xf[4] * q[1] + xf[7] * q[2] + xf[10],
              xf[2] * q[0] + xf[5] * q[1] + xf[8] * q[2] + xf[11]);
}

/* fn over the mesh's vertices, then over the placements' copies of their
 * shapes' vertices, folded into acc (size bytes) with merge, on every core. */
typedef struct points {
    const nn_tris *t;
    point_fn fn;
} points;

static void fold_verts(const void *ctx, size_t lo, size_t hi, void *acc)
{
    const points *q = ctx;
    const float *pos = q->t->pos;
    for (size_t i = lo; i < hi; i++) q->fn(acc, mk(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]));
}

static void fold_places(const void *ctx, size_t lo, size_t hi, void *acc)
{
    const points *q = ctx;
    for (size_t i = lo; i < hi; i++) {
        const nn_tris_place *pl = &q->t->places[i];
        const nn_tris_shape *sh = &q->t->shapes[pl->shape];
        for (uint32_t k = 0; k < sh->nverts; k++) q->fn(acc, place_point(pl->xf, sh->pos + 3 * (size_t)k));
    }
}

static void each_point(const nn_tris *t, int threads, point_fn fn, merge_fn merge, void *acc, size_t size)
{
    points q = {t, fn};
    ranges r = {.n = t->nverts, .per = 1 << 18, .fold = fold_verts, .merge = merge, .ctx = &q, .size = size,
                .total = acc};
    run_ranges(&r, threads);
    r.n = t->nplaces, r.per = 1 << 12, r.fold = fold_places;
    run_ranges(&r, threads);
}

typedef struct box {
    v3 lo, hi;
} box;

static void grow_box(void *ctx, v3 q)
{
    box *b = ctx;
    b->lo = mk(fminf(b->lo.x, q.x), fminf(b->lo.y, q.y), fminf(b->lo.z, q.z));
    b->hi = mk(fmaxf(b->hi.x, q.x), fmaxf(b->hi.y, q.y), fmaxf(b->hi.z, q.z));
}

static void merge_box(void *total, const void *part)
{
    const box *p = part;
    grow_box(total, p->lo), grow_box(total, p->hi);
}

typedef struct fit_ctx {
    v3 eye, fwd, r, u;
    float x0, x1, y0, y1;
} fit_ctx;

static void grow_fit(void *ctx, v3 q)
{
    fit_ctx *f = ctx;
    v3 d = sub(q, f->eye);
    float z = dot(d, f->fwd); /* > 0: the eye is outside the bounding sphere */
    float x = dot(d, f->r) / z, y = dot(d, f->u) / z;
    f->x0 = fminf(f->x0, x), f->x1 = fmaxf(f->x1, x), f->y0 = fminf(f->y0, y), f->y1 = fmaxf(f->y1, y);
}

static void merge_fit(void *total, const void *part)
{
    fit_ctx *f = total;
    const fit_ctx *p = part;
    f->x0 = fminf(f->x0, p->x0), f->x1 = fmaxf(f->x1, p->x1), f->y0 = fminf(f->y0, p->y0), f->y1 = fmaxf(f->y1, p->y1);
}

_Static_assert(sizeof(fit_ctx) <= RANGE_ACC && sizeof(box) <= RANGE_ACC, "run_ranges' accumulators hold these");

static camera make_camera(const nn_tris *t, const params *p)
{
    box b = {mk(INFINITY, INFINITY, INFINITY), mk(-INFINITY, -INFINITY, -INFINITY)};
    int threads = p->threads > 0 ? p->threads : nn_pool_cores();
    each_point(t, threads, grow_box, merge_box, &b, sizeof b);
    v3 lo = b.lo, hi = b.hi;
    v3 centre = scale(add(lo, hi), 0.5f);
    float diag = sqrtf(dot(sub(hi, lo), sub(hi, lo)));
    if (!(diag > 0)) diag = 1; /* a single point: any scale will do */
    static const v3 dirs[NVIEWS] = {{1, 0.8f, 1}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}, {1, 0.8f, 1}};
    v3 back = norm(dirs[p->view]);
    v3 world_up = p->view == VIEW_TOP ? mk(0, 0, -1) : mk(0, 1, 0);
    float ty = tanf(FOV_Y_DEG * 0.5f * (float)M_PI / 180.0f), aspect = (float)p->w / (float)p->h;
    float half = atanf(ty * fminf(aspect, 1.0f)); /* half of the narrower field of view */
    float dist = 0.5f * diag / sinf(half);
    if (p->view == VIEW_CLOSEUP) dist /= 3;
    camera c;
    c.eye = add(centre, scale(back, dist));
    c.fwd = scale(back, -1);
    v3 r = norm(cross(c.fwd, world_up)), u = cross(r, c.fwd);
    float cx = 0, cy = 0, hy = ty;
    if (p->view != VIEW_CLOSEUP) {
        fit_ctx f = {c.eye, c.fwd, r, u, INFINITY, -INFINITY, INFINITY, -INFINITY};
        each_point(t, threads, grow_fit, merge_fit, &f, sizeof f);
        float x0 = f.x0, x1 = f.x1, y0 = f.y0, y1 = f.y1;
        float fit = fmaxf(0.5f * (y1 - y0), 0.5f * (x1 - x0) / aspect) / (1.0f - 2.0f * FIT_MARGIN);
        if (fit > 1e-6f * ty) { /* else a point or a segment seen end on: the plain lens */
            cx = 0.5f * (x0 + x1), cy = 0.5f * (y0 + y1), hy = fit;
        }
    }
    c.shift = add(scale(r, cx), scale(u, cy));
    c.right = scale(r, hy * aspect);
    c.up = scale(u, hy);
    c.key = norm(add(add(scale(r, -0.45f), scale(u, 0.8f)), scale(back, 0.55f)));
    c.to_sx = 2.0f / (float)p->w, c.to_sy = 2.0f / (float)p->h;
    c.reach = AO_REACH * diag;
    c.eps = 1e-5f * (diag + dist);
    /* The box's corners on the image, in pixels, when all are in front of
     * the eye (not in a closeup): no ray outside their hull can hit. */
    c.cull = !p->every_pixel;
    for (int k = 0; k < 8; k++) {
        v3 q = mk((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z), d = sub(q, c.eye);
        float z = dot(d, c.fwd), rr = dot(c.right, c.right), uu = dot(c.up, c.up);
        if (!(z > 1e-6f * dist)) c.cull = 0;
        float sx = dot(d, c.right) / (z * rr) - dot(c.shift, c.right) / rr;
        float sy = dot(d, c.up) / (z * uu) - dot(c.shift, c.up) / uu;
        c.corner[k][0] = (sx + 1.0f) / c.to_sx, c.corner[k][1] = (1.0f - sy) / c.to_sy;
    }
    return c;
}

/* ---- deterministic samples ----------------------------------------------- */

/* A small integer hash (lowbias32) with good avalanche. */
static uint32_t hash32(uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

static float unit(uint32_t x) { return (float)(x >> 8) * (1.0f / 16777216.0f); }

static float radical_inverse(uint32_t i, uint32_t base)
{
    float inv = 1.0f / (float)base, f = inv, r = 0;
    for (; i; i /= base, f *= inv) r += f * (float)(i % base);
    return r;
}

/* x mod 1 for x in [0, 2): a base sample plus a shift, both in [0, 1) (floorf
 * is a call without SSE4.1, and was a tenth of the shading's time). */
static float wrap(float x) { return x - (float)(x >= 1.0f); } /* no branch: x is random */

/* Sample i of n in 4 dimensions (pixel jitter x, y; hemisphere u1, u2), the
 * same for every pixel; each pixel shifts them by its own offsets
 * (Cranley-Patterson rotation). */
static void base_sample(int i, int n, float s[4])
{
    s[0] = radical_inverse((uint32_t)i, 3);
    s[1] = radical_inverse((uint32_t)i, 5);
    s[2] = ((float)i + 0.5f) / (float)n;
    s[3] = radical_inverse((uint32_t)i, 2);
}

static void pixel_shift(uint32_t pixel, float shift[4])
{
    uint32_t seed = hash32(pixel * 0x9e3779b9u + 0x632be5abu);
    for (int d = 0; d < 4; d++) shift[d] = unit(hash32(seed + 1 + (uint32_t)d));
}

/* Cosine-weighted direction around unit normal n (Malley's method). */
static v3 cosine_dir(v3 n, float u1, float u2)
{
    v3 a = fabsf(n.x) > 0.5f ? mk(0, 1, 0) : mk(1, 0, 0);
    v3 t = norm(cross(a, n)), b = cross(n, t);
    float r = sqrtf(u1), phi = 2.0f * (float)M_PI * u2;
    v3 d = add(scale(t, r * cosf(phi)), scale(b, r * sinf(phi)));
    return add(d, scale(n, sqrtf(fmaxf(0.0f, 1.0f - u1))));
}

/* ---- rays ---------------------------------------------------------------- */

/* A mesh's geometries in a scene: its single triangles and its quads (see
 * nn_quads.h), with their materials when the mesh has them. */
enum { GEOM_TRIS = 0, GEOM_PLACES = 1, GEOM_QUADS = 2, GEOM_FIRST_INSTANCE = 3 };

typedef struct mesh_mats {
    uint16_t *tri, *quad; /* per primitive of GEOM_TRIS and GEOM_QUADS */
} mesh_mats;

typedef struct scene {
    RTCScene rtc;
    RTCScene *shapes;  /* per shape of t, its own scene (the placements' BVH refers to them) */
    float (*bounds)[6]; /* per shape: lower and upper corner of its box */
    const nn_tris *t;
    mesh_mats mats; /* the mesh's primitives' materials, when it has them */
    v3 *albedo; /* per material, linear; NULL for an untinted model */
    v3 grey;    /* BASE_GREY, linear */
    camera cam;
    float (*base)[4]; /* base_sample of each sample index */
    int instances;    /* 1: placement i is Embree instance GEOM_FIRST_INSTANCE + i, else primitive i of GEOM_PLACES */
} scene;

static struct RTCRay make_ray(v3 org, v3 dir, float tnear, float tfar)
{
    struct RTCRay r;
    memset(&r, 0, sizeof r);
    r.org_x = org.x, r.org_y = org.y, r.org_z = org.z;
    r.dir_x = dir.x, r.dir_y = dir.y, r.dir_z = dir.z;
    r.tnear = tnear;
    r.tfar = tfar;
    r.mask = 0xffffffffu;
    return r;
}

/* ---- colour -------------------------------------------------------------- */

/* Material colours (an MTL's Kd, a style's `materials`) are display values,
 * sRGB; light adds up in linear values, so shading happens there and only the
 * pixel is encoded. Mixing display values (and a material as a fifth of a
 * grey, as the paper's figures do) showed an orange plate pale peach. */
static float srgb_to_linear(float c)
{
    c = fminf(fmaxf(c, 0.0f), 1.0f);
    return c <= 0.04045f ? c / 12.92f : powf((c + 0.055f) / 1.055f, 2.4f);
}

static float linear_to_srgb(float c)
{
    c = fminf(fmaxf(c, 0.0f), 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * powf(c, 1.0f / 2.4f) - 0.055f;
}

/* An instance's hit is in its shape's space: the normal goes to the world by
 * the inverse transpose of the map, whose columns are, up to the determinant
 * (the sign does not matter, the normal turns to the viewer), these crosses. */
static v3 world_normal(const nn_tris_place *pl, v3 ng)
{
    v3 c0 = column(pl->xf, 0), c1 = column(pl->xf, 1), c2 = column(pl->xf, 2);
    return add(add(scale(cross(c1, c2), ng.x), scale(cross(c2, c0), ng.y)), scale(cross(c0, c1), ng.z));
}

/* A pixel's samples go to Embree 16 at a time, as packets: the primary rays
 * of one pixel are as coherent as rays get, and their occlusion rays start
 * close together. Single rays spent 2.1 CPU s on the primary rays of a
 * 912 MB OBJ. The packet's lanes are the samples in order, so the image is
 * the same whatever the threads. */
#define PACKET 16

/* The surface a lane's primary ray hit: its albedo and its normal turned to
 * the viewer (faces are two-sided), and the occlusion ray's origin. */
typedef struct surface {
    v3 albedo, n, p;
    int hit;
} surface;

static surface hit_surface(const scene *s, const struct RTCRayHit16 *rh, int k, v3 dir)
{
    const camera *c = &s->cam;
    surface f = {.hit = rh->hit.geomID[k] != RTC_INVALID_GEOMETRY_ID};
    if (!f.hit) return f;
    v3 n = mk(rh->hit.Ng_x[k], rh->hit.Ng_y[k], rh->hit.Ng_z[k]), a = s->grey;
    unsigned inst = rh->hit.instID[0][k];
    if (inst != RTC_INVALID_GEOMETRY_ID) { /* the placement's number (add_places) */
        if (s->instances) inst -= GEOM_FIRST_INSTANCE;
        const nn_tris_place *pl = &s->t->places[inst];
        n = world_normal(pl, n);
        if (s->albedo) a = s->albedo[pl->mat];
    } else if (s->albedo && s->t->mat)
        a = s->albedo[(rh->hit.geomID[k] == GEOM_QUADS ? s->mats.quad : s->mats.tri)[rh->hit.primID[k]]];
    n = norm(n);
    if (dot(n, dir) > 0) n = scale(n, -1);
    f.albedo = a, f.n = n;
    f.p = add(add(c->eye, scale(dir, rh->ray.tfar[k])), scale(n, c->eps));
    return f;
}

static void set_lane(float *org_x, float *dir_x, size_t stride, int k, v3 org, v3 dir)
{
    org_x[k] = org.x, org_x[k + stride] = org.y, org_x[k + 2 * stride] = org.z;
    dir_x[k] = dir.x, dir_x[k + stride] = dir.y, dir_x[k + 2 * stride] = dir.z;
}

/* Samples [i0, i0 + n) of the pixel, added to *sum (linear, the background
 * on a miss: silhouettes blend into it); the count of hits. */
static int shade_packet(const scene *s, int x, int y, const float shift[4], int i0, int n, v3 bg, v3 *sum)
{
    const camera *c = &s->cam;
    int valid[PACKET];
    float u[PACKET][4];
    v3 dir[PACKET];
    RTC_ALIGN(64) struct RTCRayHit16 rh;
    for (int k = 0; k < PACKET; k++) {
        valid[k] = k < n ? -1 : 0;
        set_lane(rh.ray.org_x, rh.ray.dir_x, 16, k, mk(0, 0, 0), mk(0, 0, 1));
        rh.ray.tnear[k] = rh.ray.time[k] = 0;
        rh.ray.id[k] = rh.ray.flags[k] = 0;
        rh.ray.mask[k] = 0xffffffffu;
        rh.ray.tfar[k] = INFINITY;
        rh.hit.geomID[k] = rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        if (k >= n) continue;
        for (int d = 0; d < 4; d++) u[k][d] = wrap(s->base[i0 + k][d] + shift[d]);
        float sx = ((float)x + u[k][0]) * c->to_sx - 1.0f;
        float sy = 1.0f - ((float)y + u[k][1]) * c->to_sy;
        /* Unnormalised: Embree's t is then in units of it, and nothing else
         * needs its length. */
        dir[k] = add(add(c->fwd, c->shift), add(scale(c->right, sx), scale(c->up, sy)));
        set_lane(rh.ray.org_x, rh.ray.dir_x, 16, k, c->eye, dir[k]);
    }
    struct RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect16(valid, s->rtc, &ctx, &rh);

    surface f[PACKET];
    int shadow_valid[PACKET], hits = 0;
    RTC_ALIGN(64) struct RTCRay16 sh;
    for (int k = 0; k < PACKET; k++) {
        f[k] = k < n ? hit_surface(s, &rh, k, dir[k]) : (surface){0};
        shadow_valid[k] = f[k].hit ? -1 : 0;
        set_lane(sh.org_x, sh.dir_x, 16, k, mk(0, 0, 0), mk(0, 0, 1));
        sh.tnear[k] = sh.time[k] = 0;
        sh.id[k] = sh.flags[k] = 0;
        sh.mask[k] = 0xffffffffu;
        sh.tfar[k] = c->reach;
        if (f[k].hit) set_lane(sh.org_x, sh.dir_x, 16, k, f[k].p, cosine_dir(f[k].n, u[k][2], u[k][3])), hits++;
    }
    if (hits) {
        rtcInitIntersectContext(&ctx);
        rtcOccluded16(shadow_valid, s->rtc, &ctx, &sh);
    }
    for (int k = 0; k < n; k++) {
        v3 col = bg;
        if (f[k].hit) {
            float ao = sh.tfar[k] < 0 ? 0.0f : 1.0f; /* Embree marks a blocked ray with tfar = -inf */
            col = scale(f[k].albedo, AMBIENT * ao + KEY * fmaxf(0.0f, dot(f[k].n, c->key)));
        }
        *sum = add(*sum, col);
    }
    return hits;
}

static unsigned char to_byte(float linear) { return (unsigned char)(linear_to_srgb(linear) * 255.0f + 0.5f); }

/* A pixel that all samples missed is exactly the background, free of rounding. */
static void shade_pixel(const scene *s, const params *p, int x, int y, unsigned char *out)
{
    float bg_linear = srgb_to_linear(NN_RENDER_BG / 255.0f);
    const v3 bg = mk(bg_linear, bg_linear, bg_linear);
    v3 sum = mk(0, 0, 0);
    float shift[4];
    pixel_shift((uint32_t)y * (uint32_t)p->w + (uint32_t)x, shift);
    int hits = 0;
    for (int i0 = 0; i0 < p->samples; i0 += PACKET)
        hits += shade_packet(s, x, y, shift, i0, p->samples - i0 < PACKET ? p->samples - i0 : PACKET, bg, &sum);
    if (!hits) {
        memset(out, NN_RENDER_BG, 3);
        return;
    }
    sum = scale(sum, 1.0f / (float)p->samples);
    out[0] = to_byte(sum.x), out[1] = to_byte(sum.y), out[2] = to_byte(sum.z);
}

/* ---- rows, on every core ------------------------------------------------ */

/* Each band of rows is one pool job writing its own pixels; the pool hands
 * bands back in order only for the progress bar, the image does not depend on
 * which thread shaded what. */
#define BAND_ROWS 8

typedef struct rows_job {
    const scene *s;
    const params *p;
    unsigned char *img;
    nn_progress progress;
    int bands;
} rows_job;

/* The columns [*x0, *x1] of the pixels of row y that the bounding box's
 * image can reach, widened by a pixel each way; all of them without culling.
 * The hull of the corners meets the row's band in the span of its edges'
 * pieces within it, and its edges are among the segments between corners:
 * the extremes over all 28 segments clipped to the band are the hull's. Most
 * of a ship's preview is background (71% of the destroyer's), whose 16
 * primary rays miss. */
static void row_span(const camera *c, int y, int w, int *x0, int *x1)
{
    *x0 = 0, *x1 = w - 1;
    if (!c->cull) return;
    float lo = INFINITY, hi = -INFINITY, b0 = (float)y - 1.0f, b1 = (float)y + 2.0f;
    for (int a = 0; a < 8; a++)
        for (int b = a; b < 8; b++) {
            const float *p = c->corner[a], *q = c->corner[b];
            float ya = fminf(p[1], q[1]), yb = fmaxf(p[1], q[1]);
            if (yb < b0 || ya > b1) continue;
            if (yb - ya < 1e-6f) { /* level: both ends */
                lo = fminf(lo, fminf(p[0], q[0])), hi = fmaxf(hi, fmaxf(p[0], q[0]));
                continue;
            }
            float t0 = fmaxf(0.0f, fminf(1.0f, (b0 - p[1]) / (q[1] - p[1])));
            float t1 = fmaxf(0.0f, fminf(1.0f, (b1 - p[1]) / (q[1] - p[1])));
            float xa = p[0] + t0 * (q[0] - p[0]), xb = p[0] + t1 * (q[0] - p[0]);
            lo = fminf(lo, fminf(xa, xb)), hi = fmaxf(hi, fmaxf(xa, xb));
        }
    if (!(lo <= hi)) {
        *x0 = w, *x1 = -1; /* the band misses the box */
        return;
    }
    *x0 = lo - 2.0f > 0 ? (int)(lo - 2.0f) : 0;
    *x1 = hi + 2.0f < (float)(w - 1) ? (int)(hi + 2.0f) : w - 1;
}

static int shade_band(void *ctx, int band, void *unused)
{
    rows_job *j = ctx;
    (void)unused;
    int y1 = (band + 1) * BAND_ROWS < j->p->h ? (band + 1) * BAND_ROWS : j->p->h;
    for (int y = band * BAND_ROWS; y < y1; y++) {
        int x0, x1;
        row_span(&j->s->cam, y, j->p->w, &x0, &x1);
        unsigned char *row = j->img + 3 * (size_t)y * (size_t)j->p->w;
        for (int x = 0; x < j->p->w; x++)
            if (x < x0 || x > x1) memset(row + 3 * x, NN_RENDER_BG, 3); /* what its rays would give: all missed */
            else shade_pixel(j->s, j->p, x, y, row + 3 * (size_t)x);
    }
    return 0;
}

static int band_done(void *ctx, int band, void *unused)
{
    rows_job *j = ctx;
    (void)unused;
    nn_progress_update(&j->progress, (double)(band + 1) / j->bands, NULL);
    return 0;
}

static int render_rows(const scene *s, const params *p, unsigned char *img, int quiet)
{
    rows_job j = {s, p, img, {0}, (p->h + BAND_ROWS - 1) / BAND_ROWS};
    nn_progress_start(&j.progress, "render", quiet || (double)p->w * p->h * p->samples < PROGRESS_WORK);
    int threads = p->threads > 0 ? p->threads : nn_pool_cores();
    nn_pool_spec spec = {.njobs = j.bands, .threads = threads, .window = 4 * threads, .result_size = 1,
                         .work = shade_band, .deliver = band_done, .ctx = &j};
    int rc = nn_pool_run(&spec);
    nn_progress_end(&j.progress);
    return rc;
}

/* ---- Embree scene -------------------------------------------------------- */

static int rtc_failed(RTCDevice dev, const char *png, const char *what, nn_error *err)
{
    enum RTCError e = dev ? rtcGetDeviceError(dev) : RTC_ERROR_UNKNOWN;
    if (e == RTC_ERROR_NONE) return 0;
    return nn_error_set(err, "%s: embree: %s failed (error %d)", png, what, (int)e);
}

/* A geometry of `type` over the vertex buffer vb of nverts vertices. */
static RTCGeometry new_geometry(RTCDevice dev, enum RTCGeometryType type, RTCBuffer vb, size_t nverts)
{
    RTCGeometry g = rtcNewGeometry(dev, type);
    if (g) rtcSetGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vb, 0, 3 * sizeof(float), nverts);
    return g;
}

/* Copies the mesh into Embree's own buffers (the caller's vertices would need
 * 16 bytes of padding past the last one): its pairs as quads, the rest as
 * triangles, geometries GEOM_QUADS and GEOM_TRIS of sc over one vertex
 * buffer. With mat, the materials of both go to *mm. Half the primitives on
 * a mesh of boxes: the BVH of a 912 MB OBJ took 4.2 CPU s to build with every
 * face two triangles, 2.6 as quads. */
static int add_mesh(RTCDevice dev, RTCScene sc, const float *pos, size_t nverts, const uint32_t *tri,
                    const uint16_t *mat, size_t ntris, mesh_mats *mm)
{
    nn_quads n = nn_quads_count(tri, mat, ntris);
    RTCBuffer vb = rtcNewBuffer(dev, 3 * sizeof(float) * nverts + 16); /* Embree reads the last one 16 bytes wide */
    float *v = vb ? rtcGetBufferData(vb) : NULL;
    if (!v) {
        if (vb) rtcReleaseBuffer(vb);
        return -1;
    }
    memcpy(v, pos, 3 * nverts * sizeof(float));
    RTCGeometry gq = NULL, gt = NULL;
    uint32_t *qx = NULL, *tx = NULL;
    int ok = 1;
    if (n.nquads && (ok = (gq = new_geometry(dev, RTC_GEOMETRY_TYPE_QUAD, vb, nverts)) != NULL))
        ok = (qx = rtcSetNewGeometryBuffer(gq, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, 4 * sizeof(uint32_t),
                                           n.nquads)) != NULL;
    if (ok && n.ntris && (ok = (gt = new_geometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE, vb, nverts)) != NULL))
        ok = (tx = rtcSetNewGeometryBuffer(gt, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t),
                                           n.ntris)) != NULL;
    if (ok && mat) {
        mm->quad = malloc(sizeof *mm->quad * (n.nquads + 1));
        mm->tri = malloc(sizeof *mm->tri * (n.ntris + 1));
        ok = mm->quad && mm->tri;
    }
    if (ok) {
        nn_quads_fill(tri, mat, ntris, qx, mat ? mm->quad : NULL, tx, mat ? mm->tri : NULL);
        if (gq) rtcCommitGeometry(gq), rtcAttachGeometryByID(sc, gq, GEOM_QUADS);
        if (gt) rtcCommitGeometry(gt), rtcAttachGeometryByID(sc, gt, GEOM_TRIS);
    }
    if (gq) rtcReleaseGeometry(gq);
    if (gt) rtcReleaseGeometry(gt);
    rtcReleaseBuffer(vb);
    return ok ? 0 : -1;
}

/* ---- placements ---------------------------------------------------------- */

/* Embree 3 instances cost some 420 bytes each (a geometry object apiece): a
 * ship of 3 million solids would spend more on them than on its triangles.
 * So the placements are the primitives of one user geometry, a BVH over 56
 * bytes of nn_tris_place each, and a ray that reaches one is taken into the
 * shape's space and traced through the shape's own scene, which marks the hit
 * with the placement's number as its instance id: Embree's instancing, by
 * hand, one BVH per shape. */

/* The map's inverse, less the translation: A^-1 = adj(A) / det, adj(A)'s rows
 * the crosses of A's columns. */
typedef struct inverse {
    v3 r0, r1, r2;
    float inv_det;
} inverse;

static inverse invert(const float *xf)
{
    v3 c0 = column(xf, 0), c1 = column(xf, 1), c2 = column(xf, 2);
    inverse m = {cross(c1, c2), cross(c2, c0), cross(c0, c1), 0};
    m.inv_det = 1.0f / dot(c0, m.r0);
    return m;
}

static v3 unmap(const inverse *m, v3 q) { return scale(mk(dot(m->r0, q), dot(m->r1, q), dot(m->r2, q)), m->inv_det); }

static void push_inst(struct RTCIntersectContext *c, unsigned id)
{
#if RTC_MAX_INSTANCE_LEVEL_COUNT > 1
    c->instID[c->instStackSize++] = id;
#else
    c->instID[0] = id;
#endif
}

static void pop_inst(struct RTCIntersectContext *c)
{
#if RTC_MAX_INSTANCE_LEVEL_COUNT > 1
    c->instID[--c->instStackSize] = RTC_INVALID_GEOMETRY_ID;
#else
    c->instID[0] = RTC_INVALID_GEOMETRY_ID;
#endif
}

static void place_bounds(const struct RTCBoundsFunctionArguments *args)
{
    const scene *s = args->geometryUserPtr;
    const nn_tris_place *pl = &s->t->places[args->primID];
    const float *b = s->bounds[pl->shape];
    v3 lo = mk(INFINITY, INFINITY, INFINITY), hi = mk(-INFINITY, -INFINITY, -INFINITY);
    for (int k = 0; k < 8; k++) {
        float q[3] = {b[(k & 1) ? 3 : 0], b[(k & 2) ? 4 : 1], b[(k & 4) ? 5 : 2]};
        v3 w = place_point(pl->xf, q);
        lo = mk(fminf(lo.x, w.x), fminf(lo.y, w.y), fminf(lo.z, w.z));
        hi = mk(fmaxf(hi.x, w.x), fmaxf(hi.y, w.y), fmaxf(hi.z, w.z));
    }
    /* Room for the rounding of the ray's trip into the shape's space. */
    v3 d = sub(hi, lo);
    float pad = 1e-5f * (fmaxf(d.x, fmaxf(d.y, d.z)) + fmaxf(fabsf(lo.x), fmaxf(fabsf(lo.y), fabsf(lo.z))) +
                         fmaxf(fabsf(hi.x), fmaxf(fabsf(hi.y), fabsf(hi.z))));
    struct RTCBounds *o = args->bounds_o;
    o->lower_x = lo.x - pad, o->lower_y = lo.y - pad, o->lower_z = lo.z - pad;
    o->upper_x = hi.x + pad, o->upper_y = hi.y + pad, o->upper_z = hi.z + pad;
}

/* The ray in the placement's shape space; the old origin and direction. */
static void into_shape(const nn_tris_place *pl, struct RTCRay *r, float keep[6])
{
    keep[0] = r->org_x, keep[1] = r->org_y, keep[2] = r->org_z;
    keep[3] = r->dir_x, keep[4] = r->dir_y, keep[5] = r->dir_z;
    inverse m = invert(pl->xf);
    v3 o = unmap(&m, sub(mk(r->org_x, r->org_y, r->org_z), column(pl->xf, 3)));
    v3 d = unmap(&m, mk(r->dir_x, r->dir_y, r->dir_z)); /* unnormalised: t is the same in both spaces */
    r->org_x = o.x, r->org_y = o.y, r->org_z = o.z;
    r->dir_x = d.x, r->dir_y = d.y, r->dir_z = d.z;
}

static void out_of_shape(struct RTCRay *r, const float keep[6])
{
    r->org_x = keep[0], r->org_y = keep[1], r->org_z = keep[2];
    r->dir_x = keep[3], r->dir_y = keep[4], r->dir_z = keep[5];
}

/* Lane i of a packet of N rays (Embree's RTCRayN layout: each field an
 * array of N), as one ray, and back. The hit's fields follow the ray's. */
static float *lane_f(void *packet, unsigned N, int field, unsigned i) { return (float *)packet + (size_t)field * N + i; }
static unsigned *lane_u(void *packet, unsigned N, int field, unsigned i)
{
    return (unsigned *)packet + (size_t)field * N + i;
}

static struct RTCRay lane_ray(void *r, unsigned N, unsigned i)
{
    struct RTCRay o = make_ray(mk(*lane_f(r, N, 0, i), *lane_f(r, N, 1, i), *lane_f(r, N, 2, i)),
                               mk(*lane_f(r, N, 4, i), *lane_f(r, N, 5, i), *lane_f(r, N, 6, i)), *lane_f(r, N, 3, i),
                               *lane_f(r, N, 8, i));
    o.time = *lane_f(r, N, 7, i), o.mask = *lane_u(r, N, 9, i), o.id = *lane_u(r, N, 10, i);
    o.flags = *lane_u(r, N, 11, i);
    return o;
}

/* Ray r (of the placement primID) traced through its shape's scene. */
static void trace_placed(const struct RTCIntersectFunctionNArguments *args, struct RTCRayHit *rh)
{
    const scene *s = args->geometryUserPtr;
    const nn_tris_place *pl = &s->t->places[args->primID];
    float keep[6];
    into_shape(pl, &rh->ray, keep);
    push_inst(args->context, args->primID);
    rtcIntersect1(s->shapes[pl->shape], args->context, rh);
    pop_inst(args->context);
    out_of_shape(&rh->ray, keep);
}

static void place_intersect(const struct RTCIntersectFunctionNArguments *args)
{
    if (args->N == 1) {
        if (args->valid[0]) trace_placed(args, (struct RTCRayHit *)args->rayhit);
        return;
    }
    unsigned N = args->N;
    void *ray = args->rayhit, *hit = (float *)args->rayhit + 12 * (size_t)N;
    for (unsigned i = 0; i < N; i++) {
        if (!args->valid[i]) continue;
        struct RTCRayHit rh = {.ray = lane_ray(ray, N, i)};
        rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        trace_placed(args, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue; /* nothing nearer than the lane's hit so far */
        *lane_f(ray, N, 8, i) = rh.ray.tfar;
        *lane_f(hit, N, 0, i) = rh.hit.Ng_x, *lane_f(hit, N, 1, i) = rh.hit.Ng_y, *lane_f(hit, N, 2, i) = rh.hit.Ng_z;
        *lane_f(hit, N, 3, i) = rh.hit.u, *lane_f(hit, N, 4, i) = rh.hit.v;
        *lane_u(hit, N, 5, i) = rh.hit.primID, *lane_u(hit, N, 6, i) = rh.hit.geomID;
        *lane_u(hit, N, 7, i) = rh.hit.instID[0];
    }
}

static int occluded_placed(const struct RTCOccludedFunctionNArguments *args, struct RTCRay *r)
{
    const scene *s = args->geometryUserPtr;
    const nn_tris_place *pl = &s->t->places[args->primID];
    float keep[6];
    into_shape(pl, r, keep);
    push_inst(args->context, args->primID);
    rtcOccluded1(s->shapes[pl->shape], args->context, r); /* sets tfar to -inf when blocked */
    pop_inst(args->context);
    out_of_shape(r, keep);
    return r->tfar < 0;
}

static void place_occluded(const struct RTCOccludedFunctionNArguments *args)
{
    if (args->N == 1) {
        if (args->valid[0]) occluded_placed(args, (struct RTCRay *)args->ray);
        return;
    }
    for (unsigned i = 0; i < args->N; i++) {
        if (!args->valid[i]) continue;
        struct RTCRay r = lane_ray(args->ray, args->N, i);
        if (occluded_placed(args, &r)) *lane_f(args->ray, args->N, 8, i) = -INFINITY;
    }
}

static void free_shapes(scene *s)
{
    for (int i = 0; s->shapes && i < s->t->nshapes; i++)
        if (s->shapes[i]) rtcReleaseScene(s->shapes[i]);
    free(s->shapes);
    free(s->bounds);
    s->shapes = NULL, s->bounds = NULL;
}

/* ---- shapes --------------------------------------------------------------- */

/* A file may hold one shape many times over (an instanced glb keeps each
 * chunk's own copy of a box): a shape equal to an earlier one, vertex for
 * vertex and index for index, shares its scene. The instanced destroyer's
 * 2,768 shapes are 65, and their scenes took 0.5 s to build. */
static uint64_t shape_hash(const nn_tris_shape *sh)
{
    uint64_t h = 1469598103934665603ull; /* FNV-1a over the shape's bytes */
    const unsigned char *p[2] = {(const void *)sh->pos, (const void *)sh->tri};
    size_t n[2] = {12 * (size_t)sh->nverts, 12 * (size_t)sh->ntris};
    for (int a = 0; a < 2; a++)
        for (size_t i = 0; i < n[a]; i++) h = (h ^ p[a][i]) * 1099511628211ull;
    return h ^ sh->nverts ^ (uint64_t)sh->ntris << 32;
}

static int same_shape(const nn_tris_shape *a, const nn_tris_shape *b)
{
    return a->nverts == b->nverts && a->ntris == b->ntris && !memcmp(a->pos, b->pos, 12 * (size_t)a->nverts) &&
           !memcmp(a->tri, b->tri, 12 * (size_t)a->ntris);
}

/* first[i]: the first shape equal to shape i (i itself if none is). */
static int *first_equal_shapes(const nn_tris *t)
{
    size_t cap = 2;
    while (cap < 2 * (size_t)t->nshapes) cap *= 2;
    int *first = malloc(sizeof *first * (size_t)t->nshapes), *slot = malloc(sizeof *slot * cap);
    if (!first || !slot) {
        free(first), free(slot);
        return NULL;
    }
    for (size_t k = 0; k < cap; k++) slot[k] = -1;
    for (int i = 0; i < t->nshapes; i++) {
        size_t k = (size_t)shape_hash(&t->shapes[i]) & (cap - 1);
        while (slot[k] >= 0 && !same_shape(&t->shapes[slot[k]], &t->shapes[i])) k = (k + 1) & (cap - 1);
        if (slot[k] < 0) slot[k] = i;
        first[i] = slot[k];
    }
    free(slot);
    return first;
}

/* Embree's own instances trace a ship's placements some 20% faster than the
 * user geometry (the destroyer's 27k: 1.6 CPU s of rays against 2.0), but
 * cost some 420 bytes each: up to this many placements, they are instances. */
#define MAX_INSTANCES 262144

static int add_instances(RTCDevice dev, RTCScene sc, scene *s)
{
    for (size_t i = 0; i < s->t->nplaces; i++) {
        const nn_tris_place *pl = &s->t->places[i];
        RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_INSTANCE);
        if (!g) return -1;
        rtcSetGeometryInstancedScene(g, s->shapes[pl->shape]);
        rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, pl->xf); /* nn_tris_place's layout */
        rtcCommitGeometry(g);
        rtcAttachGeometryByID(sc, g, GEOM_FIRST_INSTANCE + (unsigned)i);
        rtcReleaseGeometry(g);
    }
    s->instances = 1;
    return 0;
}

/* The shapes' scenes (shared by equal shapes) and boxes, and the placements
 * as instances or as geometry GEOM_PLACES of sc. */
static int add_places(RTCDevice dev, RTCScene sc, scene *s)
{
    const nn_tris *t = s->t;
    s->shapes = calloc((size_t)t->nshapes, sizeof *s->shapes);
    s->bounds = malloc(sizeof *s->bounds * (size_t)t->nshapes);
    int *first = first_equal_shapes(t);
    int ok = s->shapes && s->bounds && first;
    for (int i = 0; ok && i < t->nshapes; i++) {
        const nn_tris_shape *sh = &t->shapes[i];
        float *b = s->bounds[i];
        if (first[i] != i) {
            memcpy(b, s->bounds[first[i]], sizeof s->bounds[i]);
            rtcRetainScene(s->shapes[i] = s->shapes[first[i]]);
            continue;
        }
        b[0] = b[1] = b[2] = INFINITY, b[3] = b[4] = b[5] = -INFINITY;
        for (uint32_t k = 0; k < sh->nverts; k++)
            for (int c = 0; c < 3; c++)
                b[c] = fminf(b[c], sh->pos[3 * k + c]), b[3 + c] = fmaxf(b[3 + c], sh->pos[3 * k + c]);
        ok = (s->shapes[i] = rtcNewScene(dev)) &&
             !add_mesh(dev, s->shapes[i], sh->pos, sh->nverts, sh->tri, NULL, sh->ntris, NULL);
        if (ok) rtcCommitScene(s->shapes[i]);
    }
    free(first);
    if (!ok) return -1;
    if (t->nplaces <= MAX_INSTANCES) return add_instances(dev, sc, s);
    RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_USER);
    if (!g) return -1;
    rtcSetGeometryUserPrimitiveCount(g, (unsigned)t->nplaces);
    rtcSetGeometryUserData(g, s);
    rtcSetGeometryBoundsFunction(g, place_bounds, NULL);
    rtcSetGeometryIntersectFunction(g, place_intersect);
    rtcSetGeometryOccludedFunction(g, place_occluded);
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(sc, g, GEOM_PLACES);
    rtcReleaseGeometry(g);
    return 0;
}

/* The mesh's triangles and quads, and the placements, as the scene's geometries. */
static RTCScene build_scene(RTCDevice dev, scene *s)
{
    const nn_tris *t = s->t;
    RTCScene sc = rtcNewScene(dev);
    if (!sc) return NULL;
    rtcSetSceneFlags(sc, RTC_SCENE_FLAG_COMPACT); /* 40% less BVH, no slower here */
    int ok = !t->ntris || add_mesh(dev, sc, t->pos, t->nverts, t->tri, t->mat, t->ntris, &s->mats) == 0;
    if (ok && t->nplaces) ok = add_places(dev, sc, s) == 0;
    if (ok) rtcCommitScene(sc);
    else {
        rtcReleaseScene(sc);
        free_shapes(s);
        return NULL;
    }
    return sc;
}

/* ---- PNG ----------------------------------------------------------------- */

static void put_png(void *ctx, void *data, int size) { nn_file_put(ctx, data, (size_t)size); }

/* One filter for every row (Sub), where stb tries all five on each: with
 * zlib at level 1, 19 ms for a 1200x800 preview instead of 75 ms with stb's
 * own choice and deflate, and a smaller file (597 KB against 748 KB). */
static pthread_once_t png_once = PTHREAD_ONCE_INIT;
static void png_setup(void) { stbi_write_force_png_filter = 1; }

int nn_png_write(const char *path, const unsigned char *rgb, int w, int h, nn_error *err)
{
    nn_file *f = nn_file_open(path, err);
    if (!f) return -1;
    pthread_once(&png_once, png_setup);
    if (!stbi_write_png_to_func(put_png, f, w, h, 3, rgb, 3 * w)) {
        nn_file_abort(f);
        return nn_error_set(err, "%s: out of memory encoding the PNG", path);
    }
    return nn_file_commit(f, err);
}

/* ---- entry points -------------------------------------------------------- */

/* What prepare allocated. */
static void release_inputs(scene *s)
{
    free(s->albedo), free(s->base);
    s->albedo = NULL, s->base = NULL;
}

/* Shades the image into img (w x h x 3). */
static int render_into(scene *s, const params *p, unsigned char *img, const char *png, nn_error *err)
{
    RTCDevice dev = rtcNewDevice(NULL);
    if (!dev) {
        release_inputs(s);
        return nn_error_set(err, "%s: embree: no device", png);
    }
    int rc = -1;
    s->rtc = build_scene(dev, s);
    if (!s->rtc) nn_error_set(err, "%s: embree: out of memory building the scene", png);
    else if (!rtc_failed(dev, png, "building the scene", err)) {
        rc = render_rows(s, p, img, p->quiet);
        if (rc) nn_error_set(err, "%s: cannot start the render threads", png);
    }
    if (s->rtc) rtcReleaseScene(s->rtc);
    free_shapes(s);
    free(s->mats.tri), free(s->mats.quad);
    s->mats = (mesh_mats){0};
    rtcReleaseDevice(dev);
    release_inputs(s);
    return rc;
}

/* Checks the input and sets up the camera, the samples and the linear
 * albedos (freed by render_into, or on failure here). */
static int prepare(const nn_tris *t, const char *name, const nn_render_opts *o, params *p, scene *s, nn_error *err)
{
    if (get_params(o, name, p, err)) return -1;
    if (check_tris(t, p->threads > 0 ? p->threads : nn_pool_cores(), name, err)) return -1;
    float grey = srgb_to_linear(BASE_GREY);
    *s = (scene){.t = t, .grey = mk(grey, grey, grey), .cam = make_camera(t, p)};
    if (!(s->base = malloc(sizeof *s->base * (size_t)p->samples))) return nn_error_set(err, "%s: out of memory", name);
    for (int i = 0; i < p->samples; i++) base_sample(i, p->samples, s->base[i]);
    if (t->mat || t->nplaces) {
        if (!(s->albedo = malloc(sizeof *s->albedo * (size_t)t->nmaterials))) {
            release_inputs(s);
            return nn_error_set(err, "%s: out of memory", name);
        }
        for (int i = 0; i < t->nmaterials; i++) {
            const float *kd = t->rgb[i];
            s->albedo[i] = mk(srgb_to_linear(kd[0]), srgb_to_linear(kd[1]), srgb_to_linear(kd[2]));
        }
    }
    return 0;
}

int nn_render_tris_rgb(const nn_tris *t, unsigned char *rgb, const nn_render_opts *o, nn_error *err)
{
    params p;
    scene s;
    if (prepare(t, "render", o, &p, &s, err)) return -1;
    return render_into(&s, &p, rgb, "render", err);
}

int nn_render_tris(const nn_tris *t, const char *png_path, const nn_render_opts *o, nn_error *err)
{
    if (!png_path || !*png_path) return nn_error_set(err, "render: no output file");
    params p;
    scene s;
    if (prepare(t, png_path, o, &p, &s, err)) return -1;
    unsigned char *img = malloc((size_t)p.w * (size_t)p.h * 3);
    if (!img) {
        release_inputs(&s);
        return nn_error_set(err, "%s: out of memory", png_path);
    }
    int rc = render_into(&s, &p, img, png_path, err);
    if (!rc) rc = nn_png_write(png_path, img, p.w, p.h, err);
    free(img);
    return rc;
}

/* A plain mesh as an nn_tris of no shapes (the arrays are only read). */
static nn_tris plain(const float *pos, size_t nverts, const uint32_t *tri, const uint16_t *mat, size_t ntris,
                     const float (*rgb)[3], int nmaterials)
{
    return (nn_tris){.pos = (float *)pos, .nverts = nverts, .tri = (uint32_t *)tri, .mat = (uint16_t *)mat,
                     .ntris = ntris, .rgb = (float(*)[3])rgb, .nmaterials = nmaterials};
}

int nn_render_rgb(const float *pos, size_t nverts, const uint32_t *tri, const uint16_t *tri_material, size_t ntris,
                  const float (*material_rgb)[3], int nmaterials, unsigned char *rgb, const nn_render_opts *o,
                  nn_error *err)
{
    nn_tris t = plain(pos, nverts, tri, tri_material, ntris, material_rgb, nmaterials);
    return nn_render_tris_rgb(&t, rgb, o, err);
}

int nn_render_mesh(const float *pos, size_t nverts, const uint32_t *tri, const uint16_t *tri_material, size_t ntris,
                   const float (*material_rgb)[3], int nmaterials, const char *png_path, const nn_render_opts *o,
                   nn_error *err)
{
    nn_tris t = plain(pos, nverts, tri, tri_material, ntris, material_rgb, nmaterials);
    return nn_render_tris(&t, png_path, o, err);
}

int nn_render_check(const nn_render_opts *o, const char *png_path, nn_error *err)
{
    params p;
    return get_params(o, png_path ? png_path : "render", &p, err);
}
