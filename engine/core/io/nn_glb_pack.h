/* nn_glb_pack: how the glb writer encodes a primitive's vertices and indices,
 * and an instanced node's placements, under --compress.
 *
 * Owns: the quantization of KHR_mesh_quantization — positions as unsigned
 * 16-bit integers with a uniform step and an offset (the dequantisation a
 * node's translation and scale then carry; uniform, so that flat normals stay
 * unit after the node's scale), normals as normalized bytes, UVs as
 * normalized unsigned shorts when they lie in [0, 1] and as floats otherwise;
 * the welding of identical vertices, the vertex-cache and vertex-fetch orders
 * (meshoptimizer), and the EXT_meshopt_compression streams (attributes codec
 * version 0, triangles codec version 1, as the extension specifies).
 *
 * Deterministic: the same corners give the same bytes, on any thread. */
#ifndef NN_GLB_PACK_H
#define NN_GLB_PACK_H

#include <stddef.h>
#include <stdint.h>

/* Positions as lo + step * q, q in 0..65535 on each axis. */
typedef struct nn_glb_quant {
    float lo[3];
    float step;
} nn_glb_quant;

/* One primitive, packed. The decoded vertex layout is, at `stride` bytes a
 * vertex: uint16 x, y, z and a zero pad (0..7); int8 normal and a zero pad
 * (8..11); TEXCOORD_0 at 12, uint16 u, v normalized (stride 16) or float
 * u, v (stride 20, uv_float). Indices decode to uint32. */
typedef struct nn_glb_packed {
    unsigned char *vdata, *idata; /* the two encoded streams, malloc'd */
    size_t vbytes, ibytes;
    uint32_t nverts;
    uint64_t nindex;
    int stride, uv_float;
    uint16_t qlo[3], qhi[3]; /* POSITION's min and max, quantized */
} nn_glb_packed;

/* The quantization of n points (3 floats each): their box's low corner and a
 * step of its longest side over 65535 (1 for a box of no size). */
void nn_glb_quant_of(const float *pos, size_t n, nn_glb_quant *q);

/* Packs ncorners corners of 8 floats (position, unit normal, uv) and the
 * nindex triangle indices into them (a multiple of 3), quantized by q.
 * 0, or -1 out of memory (out is then empty). */
int nn_glb_pack_prim(const float *corners, size_t ncorners, const uint32_t *tri, size_t nindex,
                     const nn_glb_quant *q, nn_glb_packed *out);

void nn_glb_packed_free(nn_glb_packed *p);

/* count elements of `stride` bytes (a multiple of 4, at most 256) through the
 * attributes codec into a new buffer *out of *n bytes. 0, or -1 out of memory. */
int nn_glb_pack_attrs(const void *data, size_t count, size_t stride, unsigned char **out, size_t *n);

/* Decoding, for the readers: 0 on success, -1 when the stream is malformed. */
int nn_glb_unpack_attrs(void *dst, size_t count, size_t stride, const unsigned char *src, size_t n);
int nn_glb_unpack_tris(uint32_t *dst, size_t count, const unsigned char *src, size_t n);

#endif
