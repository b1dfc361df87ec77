#include "nn_glb_pack.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <meshoptimizer.h>

#define QMAX 65535.0

void nn_glb_quant_of(const float *pos, size_t n, nn_glb_quant *q)
{
    float lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (size_t i = 0; i < n; i++)
        for (int k = 0; k < 3; k++) {
            float x = pos[3 * i + k];
            if (i == 0 || x < lo[k]) lo[k] = x;
            if (i == 0 || x > hi[k]) hi[k] = x;
        }
    double side = 0;
    for (int k = 0; k < 3; k++) side = fmax(side, (double)hi[k] - lo[k]);
    memcpy(q->lo, lo, sizeof lo);
    /* A step a little over side / QMAX, so that the far corner rounds inside
     * the range however the float step rounds. */
    q->step = side > 0 && isfinite(side) ? (float)(side / QMAX * (1 + 1e-6)) : 1.0f;
}

static void put16(unsigned char *p, unsigned v) { p[0] = (unsigned char)(v & 0xff), p[1] = (unsigned char)(v >> 8); }

static unsigned quantize(float x, float lo, float step)
{
    double t = round(((double)x - lo) / step);
    return t <= 0 || !(t == t) ? 0u : t >= QMAX ? (unsigned)QMAX : (unsigned)t;
}

static int snorm8(float x)
{
    double t = round((double)x * 127);
    return t < -127 ? -127 : t > 127 ? 127 : (int)t;
}

/* The corners in the decoded layout of nn_glb_packed. */
static void quantize_corners(const float *c, size_t n, const nn_glb_quant *q, int stride, unsigned char *v)
{
    memset(v, 0, n * (size_t)stride);
    for (size_t i = 0; i < n; i++, c += 8, v += stride) {
        for (int k = 0; k < 3; k++) put16(v + 2 * k, quantize(c[k], q->lo[k], q->step));
        for (int k = 0; k < 3; k++) v[8 + k] = (unsigned char)(signed char)snorm8(c[3 + k]);
        if (stride == 20) {
            memcpy(v + 12, c + 6, 8); /* little-endian floats, as the host's */
        } else {
            for (int k = 0; k < 2; k++) put16(v + 12 + 2 * k, (unsigned)lround((double)c[6 + k] * QMAX));
        }
    }
}

static int uvs_unit(const float *c, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!(c[8 * i + 6] >= 0 && c[8 * i + 6] <= 1 && c[8 * i + 7] >= 0 && c[8 * i + 7] <= 1)) return 0;
    return 1;
}

int nn_glb_pack_prim(const float *corners, size_t ncorners, const uint32_t *tri, size_t nindex,
                     const nn_glb_quant *q, nn_glb_packed *out)
{
    memset(out, 0, sizeof *out);
    out->uv_float = !uvs_unit(corners, ncorners);
    out->stride = out->uv_float ? 20 : 16;
    size_t st = (size_t)out->stride;
    unsigned char *raw = malloc((ncorners ? ncorners : 1) * st);
    unsigned char *weld = malloc((ncorners ? ncorners : 1) * st);
    unsigned int *remap = malloc((ncorners ? ncorners : 1) * sizeof *remap);
    unsigned int *idx = malloc((nindex ? nindex : 1) * sizeof *idx);
    int rc = -1;
    if (!raw || !weld || !remap || !idx) goto done;
    quantize_corners(corners, ncorners, q, out->stride, raw);
    /* Corners the quantization made identical (position, normal and UV) are
     * one vertex; then triangles in vertex-cache order and vertices in the
     * order the triangles first use them, which is what the codecs want. */
    size_t nv = meshopt_generateVertexRemap(remap, tri, nindex, raw, ncorners, st);
    meshopt_remapIndexBuffer(idx, tri, nindex, remap);
    meshopt_remapVertexBuffer(weld, raw, ncorners, st, remap);
    meshopt_optimizeVertexCache(idx, idx, nindex, nv);
    nv = meshopt_optimizeVertexFetch(raw, idx, nindex, weld, nv, st);
    for (int k = 0; k < 3; k++) out->qlo[k] = 0xffff, out->qhi[k] = 0;
    for (size_t i = 0; i < nv; i++)
        for (int k = 0; k < 3; k++) {
            uint16_t x = (uint16_t)(raw[i * st + 2 * k] | raw[i * st + 2 * k + 1] << 8);
            if (x < out->qlo[k]) out->qlo[k] = x;
            if (x > out->qhi[k]) out->qhi[k] = x;
        }
    out->nverts = (uint32_t)nv;
    out->nindex = nindex;
    meshopt_encodeVertexVersion(0);
    meshopt_encodeIndexVersion(1);
    size_t vb = meshopt_encodeVertexBufferBound(nv, st), ib = meshopt_encodeIndexBufferBound(nindex, nv);
    if (!(out->vdata = malloc(vb)) || !(out->idata = malloc(ib))) goto done;
    out->vbytes = meshopt_encodeVertexBuffer(out->vdata, vb, raw, nv, st);
    out->ibytes = meshopt_encodeIndexBuffer(out->idata, ib, idx, nindex);
    rc = out->vbytes && out->ibytes ? 0 : -1;
done:
    free(raw);
    free(weld);
    free(remap);
    free(idx);
    if (rc) nn_glb_packed_free(out);
    return rc;
}

void nn_glb_packed_free(nn_glb_packed *p)
{
    free(p->vdata);
    free(p->idata);
    memset(p, 0, sizeof *p);
}

int nn_glb_pack_attrs(const void *data, size_t count, size_t stride, unsigned char **out, size_t *n)
{
    meshopt_encodeVertexVersion(0);
    size_t bound = meshopt_encodeVertexBufferBound(count, stride);
    if (!(*out = malloc(bound))) return -1;
    *n = meshopt_encodeVertexBuffer(*out, bound, data, count, stride);
    return *n ? 0 : (free(*out), *out = NULL, -1);
}

int nn_glb_unpack_attrs(void *dst, size_t count, size_t stride, const unsigned char *src, size_t n)
{
    return meshopt_decodeVertexBuffer(dst, count, stride, src, n) == 0 ? 0 : -1;
}

int nn_glb_unpack_tris(uint32_t *dst, size_t count, const unsigned char *src, size_t n)
{
    return count % 3 == 0 && meshopt_decodeIndexBuffer(dst, count, 4, src, n) == 0 ? 0 : -1;
}
