/* sample_meshes.h: mesh chunks for the suites of the writers (glb, ply, out):
 * two fixed chunks, one mirrored, and random ones by seed. Header only. */
#ifndef NN_TEST_SAMPLE_MESHES_H
#define NN_TEST_SAMPLE_MESHES_H

#include <check.h>
#include <stdint.h>
#include <string.h>

#include "nn_mesh.h"

static inline nn_node sample_node(nn_vec3 o)
{
    nn_node nd;
    memset(&nd, 0, sizeof nd);
    nd.origin = o;
    nd.u = nn_v3_norm(nn_v3(1, 1, 0));
    nd.v = nn_v3(0, 0, 1);
    nd.n = nn_v3_cross(nd.u, nd.v);
    return nd;
}

/* A plate, a cuboid, a cylinder, then another plate ("plate" comes back). */
static inline nn_mesh *sample_a(void)
{
    nn_node nd = sample_node(nn_v3(2, 1, -3));
    nn_mesh *m = nn_mesh_new("hull A");
    nn_mesh_set_xform(m, nn_xform_node(&nd, -1));
    nn_rect r = {0, 0, 2, 1.5}, r2 = {2, 0, 3, 1};
    int plate = nn_mesh_material(m, "plate"), cub = nn_mesh_material(m, "cuboid");
    int cyl = nn_mesh_material(m, "cylinder");
    ck_assert_int_eq(nn_mesh_plate(m, r, 0.1, 0.05, plate, NULL), 0);
    ck_assert_int_eq(nn_mesh_cuboid(m, r, 0.05, 0.4, cub, NULL), 0);
    ck_assert_int_eq(nn_mesh_cylinder(m, r, 0.45, 0.3, 8, cyl, NULL), 0);
    ck_assert_int_eq(nn_mesh_plate(m, r2, 0.1, 0.05, plate, NULL), 0);
    return m;
}

/* Mirrored across x, with a material A does not use. */
static inline nn_mesh *sample_b(void)
{
    nn_node nd = sample_node(nn_v3(2, 1, -3));
    nn_mesh *m = nn_mesh_new("hull-B+x");
    nn_mesh_set_xform(m, nn_xform_node(&nd, 0));
    nn_rect r = {0.5, 0.25, 1.75, 1.5};
    int w = nn_mesh_material(m, "wedge"), cub = nn_mesh_material(m, "cuboid");
    ck_assert_int_eq(nn_mesh_wedge(m, r, 0, 0.5, NN_SIDE_V0, w, NULL), 0);
    ck_assert_int_eq(nn_mesh_cuboid(m, r, 0.5, 0.2, cub, NULL), 0);
    return m;
}

static inline double sample_rand(uint64_t *st)
{
    *st = *st * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(*st >> 11) / 9007199254740992.0;
}

/* Random primitives of random materials on a random node, mirrored for odd
 * `which`: what a run's chunks look like, small. */
static inline nn_mesh *sample_random(uint64_t seed, int which)
{
    static const char *mats[] = {"plate", "cuboid", "wedge", "cylinder", "cone", "pyramid", "greeble.7"};
    uint64_t st = seed * 0x9e3779b97f4a7c15ull + (uint64_t)which;
    nn_vec3 u = nn_v3(sample_rand(&st) - 0.5, sample_rand(&st) - 0.5, sample_rand(&st) - 0.5 + 0.01);
    nn_vec3 w = nn_v3(sample_rand(&st) - 0.5, sample_rand(&st) - 0.5, sample_rand(&st) - 0.5);
    u = nn_v3_norm(u);
    nn_vec3 v = nn_v3_norm(nn_v3_cross(w, u));
    nn_node nd;
    memset(&nd, 0, sizeof nd);
    nd.origin = nn_v3(100 * sample_rand(&st) - 50, 100 * sample_rand(&st) - 50, 100 * sample_rand(&st) - 50);
    nd.u = u, nd.v = v, nd.n = nn_v3_cross(u, v);
    char name[32];
    snprintf(name, sizeof name, "node%d", which);
    nn_mesh *m = nn_mesh_new(name);
    nn_mesh_set_xform(m, nn_xform_node(&nd, which % 2 ? (int)(seed % 3) : -1));
    int n = 1 + (int)(30 * sample_rand(&st));
    for (int i = 0; i < n; i++) {
        double s = 20 * sample_rand(&st), t = 20 * sample_rand(&st);
        nn_rect r = {s, t, s + 0.2 + 3 * sample_rand(&st), t + 0.2 + 3 * sample_rand(&st)};
        int kind = (int)(6 * sample_rand(&st));
        int mat = nn_mesh_material(m, mats[(int)(7 * sample_rand(&st))]);
        double h = 0.1 + 2 * sample_rand(&st);
        int rc = -1;
        switch (kind) {
        case 0: rc = nn_mesh_plate(m, r, 0.05, 0.1 * sample_rand(&st), mat, NULL); break;
        case 1: rc = nn_mesh_cuboid(m, r, 0, h, mat, NULL); break;
        case 2: rc = nn_mesh_wedge(m, r, 0, h, (enum nn_side)(i % 4), mat, NULL); break;
        case 3: rc = nn_mesh_cylinder(m, r, 0, h, 3 + i % 20, mat, NULL); break;
        case 4: rc = nn_mesh_cone(m, r, 0, h, 3 + i % 20, mat, NULL); break;
        default: rc = nn_mesh_pyramid(m, r, 0, h, mat, NULL); break;
        }
        ck_assert_int_eq(rc, 0);
    }
    return m;
}

/* Triangles and corners of a chunk, as a glb holds them. */
static inline void sample_counts(const nn_mesh *m, size_t *tris, size_t *corners)
{
    for (size_t i = 0; i < m->nfaces; i++) {
        *tris += m->faces[i].count - 2u;
        *corners += m->faces[i].count;
    }
}

#endif
