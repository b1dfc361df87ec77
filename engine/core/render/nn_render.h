/* nn_render: an ambient-occlusion preview of a mesh, written as a PNG.
 *
 * The look of the figures in the paper: a light grey model on a very light
 * background, soft occlusion in the creases, a faint key light so that faces
 * read; a material is shown in its own colour (its Kd, a display value, taken
 * as the albedo; shading is done in linear light and encoded to sRGB). Every
 * view but the closeup fits the mesh to the image: it spans the width or the
 * height, less a small margin. Rendering is deterministic (each pixel's
 * samples are seeded from its index) and keeps no global state; it uses
 * Embree 3 for the rays, one device per call. Placed shapes (nn_tris.h) are
 * traced as instances, each shape's BVH built once: a ship of millions of
 * solids costs BVH memory for its placements, not for their triangles.
 *
 * Errors read "<file>: <what>", naming the OBJ for reading problems and the
 * PNG for everything else. */
#ifndef NN_RENDER_H
#define NN_RENDER_H

#include <stddef.h>
#include <stdint.h>

#include "nn_error.h"
#include "nn_tris.h"

/* Zero fields (and a NULL opts) mean the defaults: 1200x800, 16 samples, "iso". */
typedef struct nn_render_opts {
    int width, height, samples;
    const char *view; /* "iso" (default), "top", "front", "side", "closeup" */
    int threads;      /* 0: every core; the image is the same for any count */
    int quiet;        /* 1: no progress bar */
    int level;        /* nn_preview_file: the level of detail of a glb written with --lod (0: the finest) */
    int every_pixel;  /* 1: trace the pixels the mesh's bounding box cannot reach too (the same image; for tests) */
} nn_render_opts;

#define NN_RENDER_MAX_SIZE 16384
#define NN_RENDER_MAX_SAMPLES 4096
/* The background, exactly, in every pixel that no ray of it hits. */
#define NN_RENDER_BG 250

/* The valid view names, for messages: "iso, top, front, side, closeup". */
const char *nn_render_views(void);
/* 1 when `view` is NULL or one of the valid names. */
int nn_render_view_ok(const char *view);

/* Checks the options alone (size, samples, view), before a big mesh is read.
 * 0, or -1 with err set, naming png_path. */
int nn_render_check(const nn_render_opts *o, const char *png_path, nn_error *err);

/* Renders triangles `tri` (3 indices into `pos`, xyz per vertex). tri_material
 * (one per triangle, < nmaterials) and material_rgb (Kd, sRGB 0..1) may be NULL for
 * an untinted model. The PNG is written atomically. 0, or -1 with err set. */
int nn_render_mesh(const float *pos, size_t nverts, const uint32_t *tri, const uint16_t *tri_material, size_t ntris,
                   const float (*material_rgb)[3], int nmaterials, const char *png_path, const nn_render_opts *o,
                   nn_error *err);

/* The same, into the caller's buffer `rgb` of width x height x 3 bytes (the
 * options' size, or the defaults), for callers composing images. */
int nn_render_rgb(const float *pos, size_t nverts, const uint32_t *tri, const uint16_t *tri_material, size_t ntris,
                  const float (*material_rgb)[3], int nmaterials, unsigned char *rgb, const nn_render_opts *o,
                  nn_error *err);

/* The same for triangles and placed shapes (nn_tris.h): each placement is an
 * instance of its shape, never expanded, and the image is the one of the
 * expanded mesh. */
int nn_render_tris(const nn_tris *t, const char *png_path, const nn_render_opts *o, nn_error *err);
int nn_render_tris_rgb(const nn_tris *t, unsigned char *rgb, const nn_render_opts *o, nn_error *err);

/* Writes an RGB image as a PNG, atomically. 0, or -1 with err set. */
int nn_png_write(const char *path, const unsigned char *rgb, int w, int h, nn_error *err);

#endif
