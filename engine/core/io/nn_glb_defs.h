/* nn_glb_defs: what the glb writer (nn_glb.c) and its reader (nn_glb_read.c)
 * share — the container's and glTF's constants, arrays grown by doubling, and
 * the sRGB transfer between an MTL's display colours and glTF's linear ones.
 * Internal to the two. */
#ifndef NN_GLB_DEFS_H
#define NN_GLB_DEFS_H

#include <math.h>
#include <stdlib.h>

#define GLB_MAGIC 0x46546C67u /* "glTF" */
#define GLB_JSON 0x4E4F534Au  /* "JSON" */
#define GLB_BIN 0x004E4942u   /* "BIN\0" */
#define GL_BYTE 5120
#define GL_UNSIGNED_BYTE 5121
#define GL_SHORT 5122
#define GL_UNSIGNED_SHORT 5123
#define GL_FLOAT 5126
#define GL_UNSIGNED_INT 5125
#define GL_ARRAY_BUFFER 34962
#define GL_ELEMENT_ARRAY_BUFFER 34963
#define GL_TRIANGLES 4
#define EXT_INSTANCING "EXT_mesh_gpu_instancing"
#define EXT_QUANTIZATION "KHR_mesh_quantization"
#define EXT_MESHOPT "EXT_meshopt_compression"

/* Room for need items of size elem in *p; -1 when out of memory. */
static inline int nn_glb_grow(void *p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap) return 0;
    size_t c = *cap ? *cap : 16;
    while (c < need) c *= 2;
    void *q = realloc(*(void **)p, c * elem);
    if (!q) return -1;
    *(void **)p = q;
    *cap = c;
    return 0;
}

/* An MTL's Kd is a display (sRGB) value; glTF's baseColorFactor is linear. */
static inline double nn_srgb_to_linear(double c)
{
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

static inline double nn_linear_to_srgb(double c)
{
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1 / 2.4) - 0.055;
}

#endif
