/* hull_meshes.h: small hull meshes built in C for the mesh_in suites: boxes
 * (subdivided, shuffled, with faces turned over or split apart), cylinders
 * and spheres, added to an nn_hull_mesh or written as OBJ, ascii or binary
 * ply and glb files. Header only (static functions). */
#ifndef NN_TEST_HULL_MESHES_H
#define NN_TEST_HULL_MESHES_H

#include <check.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_hull_mesh.h"

static uint64_t hm_rng = 1;
static inline uint32_t hm_rand(void)
{
    hm_rng = hm_rng * 6364136223846793005ull + 1442695040888963407ull;
    return (uint32_t)(hm_rng >> 33);
}
static inline double hm_unit(void) { return hm_rand() / 2147483648.0; }

static inline int hm_vert(nn_hull_mesh *m, double x, double y, double z)
{
    nn_error err = {{0}};
    ck_assert_int_eq(nn_hull_mesh_vert(m, x, y, z, &err), 0);
    return m->nverts - 1;
}

static inline void hm_tri(nn_hull_mesh *m, int a, int b, int c)
{
    nn_error err = {{0}};
    int t[3] = {a, b, c};
    ck_assert_int_eq(nn_hull_mesh_face(m, t, 3, &err), 0);
}

/* A box from lo to hi, each face an n x n grid of quads (two triangles
 * each), outward; every face has vertices of its own (as exporters write
 * faces with their own normals), for the weld to join. */
static inline void hm_box(nn_hull_mesh *m, const double *lo, const double *hi, int n)
{
    for (int f = 0; f < 6; f++) {
        int ax = f / 2, side = f % 2, a1 = (ax + 1) % 3, a2 = (ax + 2) % 3;
        int fb = m->nverts;
        for (int i = 0; i <= n; i++)
            for (int j = 0; j <= n; j++) {
                double p[3];
                p[ax] = side ? hi[ax] : lo[ax];
                p[a1] = lo[a1] + (hi[a1] - lo[a1]) * i / n;
                p[a2] = lo[a2] + (hi[a2] - lo[a2]) * j / n;
                hm_vert(m, p[0], p[1], p[2]);
            }
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++) {
                int v00 = fb + i * (n + 1) + j, v10 = v00 + n + 1, v01 = v00 + 1, v11 = v10 + 1;
                /* (a1, a2, ax) is right-handed: counter-clockwise in (a1, a2) faces +ax. */
                if (side) hm_tri(m, v00, v10, v11), hm_tri(m, v00, v11, v01);
                else hm_tri(m, v00, v11, v10), hm_tri(m, v00, v01, v11);
            }
    }
}

/* A closed cylinder along z: `sides` strips, caps as fans. */
static inline void hm_cylinder(nn_hull_mesh *m, double r, double h, int sides)
{
    int c0 = hm_vert(m, 0, 0, 0), c1 = hm_vert(m, 0, 0, h), b = m->nverts;
    for (int i = 0; i < sides; i++) {
        double a = 2 * M_PI * i / sides;
        hm_vert(m, r * cos(a), r * sin(a), 0);
        hm_vert(m, r * cos(a), r * sin(a), h);
    }
    for (int i = 0; i < sides; i++) {
        int j = (i + 1) % sides, p0 = b + 2 * i, p1 = p0 + 1, q0 = b + 2 * j, q1 = q0 + 1;
        hm_tri(m, p0, q0, q1);
        hm_tri(m, p0, q1, p1);
        hm_tri(m, c0, q0, p0);
        hm_tri(m, c1, p1, q1);
    }
}

/* A UV sphere: nu around, nv from pole to pole. */
static inline void hm_sphere(nn_hull_mesh *m, double r, int nu, int nv)
{
    int b = m->nverts;
    for (int j = 0; j <= nv; j++)
        for (int i = 0; i < nu; i++) {
            double th = M_PI * j / nv, ph = 2 * M_PI * i / nu;
            hm_vert(m, r * sin(th) * cos(ph), r * sin(th) * sin(ph), r * cos(th));
        }
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) {
            int a = b + j * nu + i, c = b + j * nu + (i + 1) % nu, d = a + nu, e = c + nu;
            if (j > 0) hm_tri(m, a, d, c);
            if (j < nv - 1) hm_tri(m, c, d, e);
        }
}

/* Shuffles the vertices and the triangles, and turns a random share of the
 * triangles over (the clean-up must undo all of it). */
static inline void hm_scramble(nn_hull_mesh *m, double flip_share)
{
    int n = m->nverts;
    int *perm = malloc((size_t)n * sizeof(int));
    double *pos = malloc(3 * (size_t)n * sizeof(double));
    ck_assert(perm && pos);
    for (int i = 0; i < n; i++) perm[i] = i;
    for (int i = n - 1; i > 0; i--) {
        int j = (int)(hm_rand() % (uint32_t)(i + 1)), s = perm[i];
        perm[i] = perm[j];
        perm[j] = s;
    }
    for (int i = 0; i < n; i++) memcpy(pos + 3 * (size_t)perm[i], m->pos + 3 * (size_t)i, 3 * sizeof(double));
    memcpy(m->pos, pos, 3 * (size_t)n * sizeof(double));
    for (int i = 0; i < 3 * m->ntris; i++) m->tri[i] = perm[m->tri[i]];
    for (int i = m->ntris - 1; i > 0; i--) {
        int j = (int)(hm_rand() % (uint32_t)(i + 1)), t[3];
        memcpy(t, m->tri + 3 * i, sizeof t);
        memcpy(m->tri + 3 * i, m->tri + 3 * j, sizeof t);
        memcpy(m->tri + 3 * j, t, sizeof t);
    }
    for (int i = 0; i < m->ntris; i++)
        if (hm_unit() < flip_share) {
            int s = m->tri[3 * i + 1];
            m->tri[3 * i + 1] = m->tri[3 * i + 2];
            m->tri[3 * i + 2] = s;
        }
    free(perm);
    free(pos);
}

static inline double hm_area(const nn_hull_mesh *m)
{
    double a = 0;
    for (int i = 0; i < m->ntris; i++) {
        const double *p = m->pos + 3 * m->tri[3 * i], *q = m->pos + 3 * m->tri[3 * i + 1], *r = m->pos + 3 * m->tri[3 * i + 2];
        double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]}, v[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
        double c[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        a += 0.5 * sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    }
    return a;
}

/* Signed volume (positive when the faces point out). */
static inline double hm_volume(const nn_hull_mesh *m)
{
    double v = 0;
    for (int i = 0; i < m->ntris; i++) {
        const double *a = m->pos + 3 * m->tri[3 * i], *b = m->pos + 3 * m->tri[3 * i + 1], *c = m->pos + 3 * m->tri[3 * i + 2];
        v += a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
    return v / 6;
}

/* ---- files ---- */

static inline void hm_write_obj(const nn_hull_mesh *m, const char *path)
{
    FILE *f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fprintf(f, "# hull\no hull\n");
    for (int i = 0; i < m->nverts; i++) fprintf(f, "v %.17g %.17g %.17g\n", m->pos[3 * i], m->pos[3 * i + 1], m->pos[3 * i + 2]);
    fprintf(f, "vn 0 0 1\nusemtl grey\n");
    for (int i = 0; i < m->ntris; i++) fprintf(f, "f %d//1 %d//1 %d//1\n", m->tri[3 * i] + 1, m->tri[3 * i + 1] + 1, m->tri[3 * i + 2] + 1);
    fclose(f);
}

static inline void hm_put_be(FILE *f, const void *p, size_t n, int big)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++) fputc(b[big ? n - 1 - i : i], f);
}

/* fmt: 0 ascii, 1 binary little endian, 2 big endian; with extra
 * properties (normals as float, a colour as uchar) round x, y, z. */
static inline void hm_write_ply(const nn_hull_mesh *m, const char *path, int fmt)
{
    FILE *f = fopen(path, "wb");
    ck_assert_ptr_nonnull(f);
    static const char *F[] = {"ascii", "binary_little_endian", "binary_big_endian"};
    fprintf(f, "ply\nformat %s 1.0\ncomment made by hull_meshes.h\nelement vertex %d\nproperty uchar red\nproperty double x\n"
               "property float nx\nproperty double y\nproperty double z\nelement face %d\nproperty list uchar int vertex_indices\n"
               "property int flags\nend_header\n",
            F[fmt], m->nverts, m->ntris);
    for (int i = 0; i < m->nverts; i++) {
        const double *p = m->pos + 3 * i;
        if (!fmt) {
            fprintf(f, "7 %.17g 0.5 %.17g %.17g\n", p[0], p[1], p[2]);
            continue;
        }
        unsigned char red = 7;
        float nx = 0.5f;
        fputc(red, f);
        hm_put_be(f, &p[0], 8, fmt == 2);
        hm_put_be(f, &nx, 4, fmt == 2);
        hm_put_be(f, &p[1], 8, fmt == 2);
        hm_put_be(f, &p[2], 8, fmt == 2);
    }
    for (int i = 0; i < m->ntris; i++) {
        const int *t = m->tri + 3 * i;
        if (!fmt) {
            fprintf(f, "3 %d %d %d 0\n", t[0], t[1], t[2]);
            continue;
        }
        fputc(3, f);
        for (int k = 0; k < 3; k++) hm_put_be(f, &t[k], 4, fmt == 2);
        int flags = 0;
        hm_put_be(f, &flags, 4, fmt == 2);
    }
    fclose(f);
}

/* A glb of two nodes (the mesh split in halves by triangle, each its own
 * mesh), the second the child of the first; the first has a translation and
 * the child a 90-degree turn about z, undone in the positions written, so the
 * result is the mesh itself moved by `shift` along x. Positions are float
 * (m's coordinates should be exact in float). Indices as u16 when they fit,
 * else u32; the positions interleaved with a dummy float (byteStride 16). */
static inline void hm_write_glb(const nn_hull_mesh *m, const char *path, double shift)
{
    int half = m->ntris / 2;
    size_t nv = (size_t)m->nverts;
    int big = m->nverts > 65535;
    size_t isz = big ? 4 : 2, pos_bytes = nv * 16, i0 = 3 * (size_t)half * isz, i1 = 3 * (size_t)(m->ntris - half) * isz;
    size_t pad = (4 - (i0 % 4)) % 4;
    size_t bin_len = pos_bytes * 2 + i0 + pad + i1, bin_pad = (4 - bin_len % 4) % 4;
    unsigned char *bin = calloc(bin_len + bin_pad + 4, 1);
    ck_assert_ptr_nonnull(bin);
    /* Copy 0 (node 0's mesh, translated by shift): the positions as they
     * are. Copy 1 (node 1, turned +90 degrees about z under node 0): the
     * positions turned -90 degrees, which the node turns back. */
    for (int c = 0; c < 2; c++)
        for (size_t i = 0; i < nv; i++) {
            double x = m->pos[3 * i], y = m->pos[3 * i + 1], z = m->pos[3 * i + 2];
            float p[4];
            if (c == 0) p[0] = (float)x, p[1] = (float)y;
            else p[0] = (float)y, p[1] = (float)-x;
            p[2] = (float)z;
            p[3] = 123.0f;
            memcpy(bin + c * pos_bytes + i * 16, p, 16);
        }
    unsigned char *ip = bin + 2 * pos_bytes;
    for (int t = 0; t < m->ntris; t++) {
        unsigned char *dst = t < half ? ip + 3 * (size_t)t * isz : ip + i0 + pad + 3 * (size_t)(t - half) * isz;
        for (int k = 0; k < 3; k++) {
            uint32_t v = (uint32_t)m->tri[3 * t + k];
            if (big) memcpy(dst + k * 4, &v, 4);
            else {
                uint16_t s = (uint16_t)v;
                memcpy(dst + k * 2, &s, 2);
            }
        }
    }
    char json[4096];
    int ct = big ? 5125 : 5123;
    snprintf(json, sizeof json,
             "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
             "\"nodes\":[{\"mesh\":0,\"translation\":[%.17g,0,0],\"children\":[1]},"
             "{\"mesh\":1,\"rotation\":[0,0,0.70710678118654752,0.70710678118654752]}],"
             "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":2}]},"
             "{\"primitives\":[{\"attributes\":{\"POSITION\":1},\"indices\":3,\"mode\":4}]}],"
             "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":%zu,\"type\":\"VEC3\"},"
             "{\"bufferView\":0,\"byteOffset\":%zu,\"componentType\":5126,\"count\":%zu,\"type\":\"VEC3\"},"
             "{\"bufferView\":1,\"componentType\":%d,\"count\":%d,\"type\":\"SCALAR\"},"
             "{\"bufferView\":2,\"componentType\":%d,\"count\":%d,\"type\":\"SCALAR\"}],"
             "\"bufferViews\":[{\"buffer\":0,\"byteLength\":%zu,\"byteStride\":16},"
             "{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu},{\"buffer\":0,\"byteOffset\":%zu,\"byteLength\":%zu}],"
             "\"buffers\":[{\"byteLength\":%zu}]}",
             shift, nv, pos_bytes, nv, ct, 3 * half, ct, 3 * (m->ntris - half), 2 * pos_bytes, 2 * pos_bytes, i0,
             2 * pos_bytes + i0 + pad, i1, bin_len + bin_pad);
    size_t jl = strlen(json), jpad = (4 - jl % 4) % 4;
    FILE *f = fopen(path, "wb");
    ck_assert_ptr_nonnull(f);
    uint32_t total = (uint32_t)(12 + 8 + jl + jpad + 8 + bin_len + bin_pad), w;
    fwrite("glTF", 1, 4, f);
    w = 2, fwrite(&w, 4, 1, f);
    fwrite(&total, 4, 1, f);
    w = (uint32_t)(jl + jpad), fwrite(&w, 4, 1, f);
    fwrite("JSON", 1, 4, f);
    fwrite(json, 1, jl, f);
    for (size_t i = 0; i < jpad; i++) fputc(' ', f);
    w = (uint32_t)(bin_len + bin_pad), fwrite(&w, 4, 1, f);
    fwrite("BIN", 1, 4, f);
    fwrite(bin, 1, bin_len + bin_pad, f);
    fclose(f);
    free(bin);
}

#endif
