/* Check suite for nn_mesh: transforms, winding, primitives, materials. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_mesh.h"
#include "nn_uv.h"

#include "hand_node.h"

/* ---- fixtures ------------------------------------------------------------ */

static nn_node axis_node(void) { return make_node(nn_v3(0, 0, 0), nn_v3(1, 0, 0), nn_v3(0, 1, 0)); }

/* u and v along no axis, origin off the mirror planes. */
static nn_node rotated_node(void)
{
    nn_vec3 u = nn_v3_norm(nn_v3(1, 2, 3));
    nn_vec3 v = nn_v3_norm(nn_v3_cross(nn_v3(-2, 0.5, 1), u));
    return make_node(nn_v3(3.5, -2.25, 7), u, v);
}

enum kind { K_PLATE, K_CUBOID, K_WEDGE, K_CYLINDER, K_CONE, K_PYRAMID, K_COUNT };
static const char *kind_name[K_COUNT] = {"plate", "cuboid", "wedge", "cylinder", "cone", "pyramid"};

static const nn_rect R = {1.0, -2.0, 4.0, 0.5}; /* 3 x 2.5 */
#define BASE 0.75
#define HEIGHT 1.5
#define SEGS 12

/* Builds one primitive of `kind` over R in a fresh mesh with transform xf. */
static nn_mesh *build(enum kind kind, nn_xform xf, int variant)
{
    nn_mesh *m = nn_mesh_new("piece");
    ck_assert_ptr_nonnull(m);
    nn_mesh_set_xform(m, xf);
    int mat = nn_mesh_material(m, kind_name[kind]);
    ck_assert_int_eq(mat, 0);
    nn_error err = {{0}};
    int rc = -1;
    switch (kind) {
    case K_PLATE: rc = nn_mesh_plate(m, R, 0.3, 0.2, mat, &err); break;
    case K_CUBOID: rc = nn_mesh_cuboid(m, R, BASE, HEIGHT, mat, &err); break;
    case K_WEDGE: rc = nn_mesh_wedge(m, R, BASE, HEIGHT, (enum nn_side)variant, mat, &err); break;
    case K_CYLINDER: rc = nn_mesh_cylinder(m, R, BASE, HEIGHT, SEGS, mat, &err); break;
    case K_CONE: rc = nn_mesh_cone(m, R, BASE, HEIGHT, SEGS, mat, &err); break;
    case K_PYRAMID: rc = nn_mesh_pyramid(m, R, BASE, HEIGHT, mat, &err); break;
    default: break;
    }
    ck_assert_msg(rc == 0, "%s failed: %s", kind_name[kind], err.msg);
    return m;
}

static nn_vec3 vert(const nn_mesh *m, size_t i)
{
    const float *p = m->pos + 3 * i;
    return nn_v3(p[0], p[1], p[2]);
}

static nn_vec3 face_vert(const nn_mesh *m, const nn_face *f, int k)
{
    return vert(m, m->index[f->first + k]);
}

/* Newell's method: robust for any planar polygon. */
static nn_vec3 newell(const nn_mesh *m, const nn_face *f)
{
    nn_vec3 n = nn_v3(0, 0, 0);
    for (int k = 0; k < f->count; k++) {
        nn_vec3 a = face_vert(m, f, k), b = face_vert(m, f, (k + 1) % f->count);
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return n;
}

static nn_vec3 face_centroid(const nn_mesh *m, const nn_face *f)
{
    nn_vec3 c = nn_v3(0, 0, 0);
    for (int k = 0; k < f->count; k++) c = nn_v3_add(c, face_vert(m, f, k));
    return nn_v3_scale(c, 1.0 / f->count);
}

static nn_vec3 mesh_centroid(const nn_mesh *m)
{
    nn_vec3 c = nn_v3(0, 0, 0);
    for (size_t i = 0; i < m->nverts; i++) c = nn_v3_add(c, vert(m, i));
    return nn_v3_scale(c, 1.0 / (double)m->nverts);
}

/* World -> node-local, valid for mirrored transforms too (the basis stays
 * orthonormal). */
static nn_vec3 to_local(nn_xform xf, nn_vec3 p)
{
    nn_vec3 d = nn_v3_sub(p, xf.o);
    return nn_v3(nn_v3_dot(d, xf.u), nn_v3_dot(d, xf.v), nn_v3_dot(d, xf.n));
}

static nn_vec3 local_normal(nn_xform xf, const nn_mesh *m, const nn_face *f)
{
    nn_vec3 n = newell(m, f);
    /* No sign change for a mirrored basis: the re-wound face's normal is the
     * reflection of the original one, and so is the basis it is read in. */
    return nn_v3(nn_v3_dot(n, xf.u), nn_v3_dot(n, xf.v), nn_v3_dot(n, xf.n));
}

static void check_outward(const nn_mesh *m, const char *what)
{
    nn_vec3 c = mesh_centroid(m);
    for (size_t i = 0; i < m->nfaces; i++) {
        const nn_face *f = &m->faces[i];
        nn_vec3 n = newell(m, f);
        double d = nn_v3_dot(n, nn_v3_sub(face_centroid(m, f), c));
        ck_assert_msg(d > 1e-6, "%s: face %zu faces inward (dot %g)", what, i, d);
    }
}

/* Every edge is used at most twice, and then in opposite directions: one
 * consistently wound surface. Vertices all connected through faces. */
static void check_manifold(const nn_mesh *m, const char *what)
{
    size_t nv = m->nverts;
    int *dir = calloc(nv * nv, sizeof *dir); /* directed edge use counts */
    int *comp = malloc(nv * sizeof *comp);
    ck_assert_ptr_nonnull(dir);
    ck_assert_ptr_nonnull(comp);
    for (size_t i = 0; i < nv; i++) comp[i] = (int)i;
    for (size_t i = 0; i < m->nfaces; i++) {
        const nn_face *f = &m->faces[i];
        for (int k = 0; k < f->count; k++) {
            uint32_t a = m->index[f->first + k], b = m->index[f->first + (k + 1) % f->count];
            ck_assert_msg(a != b, "%s: face %zu repeats a vertex", what, i);
            dir[a * nv + b]++;
            int ca = comp[a], cb = comp[b];
            for (size_t j = 0; j < nv; j++)
                if (comp[j] == cb) comp[j] = ca;
        }
    }
    for (size_t a = 0; a < nv; a++) {
        ck_assert_msg(comp[a] == comp[0], "%s: vertex %zu not connected", what, a);
        for (size_t b = 0; b < nv; b++)
            ck_assert_msg(dir[a * nv + b] <= 1, "%s: edge %zu-%zu wound the same way twice", what, a, b);
    }
    free(dir);
    free(comp);
}

static void check_inside(const nn_mesh *m, nn_xform xf, double lo, double hi, const char *what)
{
    const double eps = 1e-5;
    for (size_t i = 0; i < m->nverts; i++) {
        nn_vec3 l = to_local(xf, vert(m, i));
        ck_assert_msg(l.x >= R.u0 - eps && l.x <= R.u1 + eps && l.y >= R.v0 - eps && l.y <= R.v1 + eps,
                      "%s: vertex %zu (%g, %g) outside the footprint", what, i, l.x, l.y);
        ck_assert_msg(l.z >= lo - eps && l.z <= hi + eps, "%s: vertex %zu at h = %g outside [%g, %g]",
                      what, i, l.z, lo, hi);
    }
}

static nn_xform transform_variant(int t)
{
    nn_node a = axis_node(), r = rotated_node();
    if (t == 0) return nn_xform_node(&a, -1);
    if (t == 1) return nn_xform_node(&r, -1);
    return nn_xform_node(&r, t - 2); /* 2, 3, 4: mirrored across x, y, z */
}

/* ---- transforms ---------------------------------------------------------- */

START_TEST(xform_node_and_mirrors)
{
    nn_node r = rotated_node();
    nn_xform x = nn_xform_node(&r, -1);
    ck_assert_int_eq(x.flip, 0);
    ck_assert_double_eq(x.o.x, r.origin.x);
    ck_assert_double_eq(x.n.z, r.n.z);
    for (int axis = 0; axis < 3; axis++) {
        nn_xform y = nn_xform_node(&r, axis);
        ck_assert_int_eq(y.flip, 1);
        for (int c = 0; c < 3; c++) {
            double sign = c == axis ? -1 : 1;
            ck_assert_double_eq(nn_v3_get(y.o, c), sign * nn_v3_get(r.origin, c));
            ck_assert_double_eq(nn_v3_get(y.u, c), sign * nn_v3_get(r.u, c));
            ck_assert_double_eq(nn_v3_get(y.v, c), sign * nn_v3_get(r.v, c));
            ck_assert_double_eq(nn_v3_get(y.n, c), sign * nn_v3_get(r.n, c));
        }
        /* Left-handed: u x v points against n. */
        ck_assert(nn_v3_dot(nn_v3_cross(y.u, y.v), y.n) < 0);
    }
}
END_TEST

START_TEST(vertex_applies_transform)
{
    nn_node r = rotated_node();
    nn_mesh *m = nn_mesh_new("m");
    nn_mesh_set_xform(m, nn_xform_node(&r, 1));
    ck_assert_int_eq(nn_mesh_vertex(m, 2, 3, 4), 0);
    nn_vec3 want = nn_v3_add(r.origin, nn_v3_add(nn_v3_scale(r.u, 2), nn_v3_add(nn_v3_scale(r.v, 3),
                                                                                nn_v3_scale(r.n, 4))));
    want = nn_v3_reflect(want, 1);
    ck_assert_double_eq_tol(m->pos[0], want.x, 1e-5);
    ck_assert_double_eq_tol(m->pos[1], want.y, 1e-5);
    ck_assert_double_eq_tol(m->pos[2], want.z, 1e-5);
    nn_mesh_free(m);
}
END_TEST

START_TEST(new_mesh_is_identity)
{
    nn_mesh *m = nn_mesh_new("hull");
    ck_assert_str_eq(m->name, "hull");
    ck_assert_int_eq(nn_mesh_vertex(m, 1, 2, 3), 0);
    ck_assert_float_eq(m->pos[0], 1);
    ck_assert_float_eq(m->pos[1], 2);
    ck_assert_float_eq(m->pos[2], 3);
    ck_assert_int_eq(m->xf.flip, 0);
    nn_mesh_free(m);
}
END_TEST

START_TEST(face_rewinds_when_mirrored)
{
    nn_node a = axis_node();
    for (int flip = 0; flip < 2; flip++) {
        nn_mesh *m = nn_mesh_new("m");
        nn_mesh_set_xform(m, nn_xform_node(&a, flip ? 2 : -1));
        int mat = nn_mesh_material(m, "plate");
        long idx[4];
        idx[0] = nn_mesh_vertex(m, 0, 0, 0);
        idx[1] = nn_mesh_vertex(m, 1, 0, 0);
        idx[2] = nn_mesh_vertex(m, 1, 1, 0);
        idx[3] = nn_mesh_vertex(m, 0, 1, 0);
        ck_assert_int_eq(nn_mesh_face(m, mat, 4, idx), 0);
        ck_assert_uint_eq(m->index[0], flip ? 3 : 0);
        ck_assert_uint_eq(m->index[3], flip ? 0 : 3);
        /* Outward is +n locally; mirrored across z that is -z in the world. */
        nn_vec3 n = newell(m, &m->faces[0]);
        ck_assert(flip ? n.z < 0 : n.z > 0);
        nn_mesh_free(m);
    }
}
END_TEST

START_TEST(face_and_vertex_validation)
{
    nn_mesh *m = nn_mesh_new("m");
    int mat = nn_mesh_material(m, "cuboid");
    for (int i = 0; i < 4; i++) nn_mesh_vertex(m, i, i * i, 0);
    long good[5] = {0, 1, 2, 3, 0}, neg[4] = {0, 1, -1, 3}, big[4] = {0, 1, 2, 4};
    ck_assert_int_eq(nn_mesh_face(m, mat, 2, good), -1);
    ck_assert_int_eq(nn_mesh_face(m, mat, 5, good), -1);
    ck_assert_int_eq(nn_mesh_face(m, mat, 4, neg), -1);
    ck_assert_int_eq(nn_mesh_face(m, mat, 4, big), -1);
    ck_assert_int_eq(nn_mesh_face(m, mat + 1, 3, good), -1);
    ck_assert_int_eq(nn_mesh_face(m, -1, 3, good), -1);
    ck_assert_uint_eq(m->nfaces, 0);
    ck_assert_uint_eq(m->nindex, 0);
    ck_assert_int_eq(nn_mesh_face(m, mat, 3, good), 0);
    ck_assert_uint_eq(m->nindex, 3);
    ck_assert_int_eq(nn_mesh_vertex(m, NAN, 0, 0), -1);
    ck_assert_int_eq(nn_mesh_vertex(m, 0, INFINITY, 0), -1);
    ck_assert_int_eq(nn_mesh_vertex(m, 0, 0, 1e300), -1); /* finite, but not as a float */
    ck_assert_uint_eq(m->nverts, 4);
    nn_mesh_free(m);
}
END_TEST

START_TEST(many_vertices_grow)
{
    nn_mesh *m = nn_mesh_new("m");
    int mat = nn_mesh_material(m, "pipe");
    for (long i = 0; i < 100000; i++) ck_assert_int_eq(nn_mesh_vertex(m, (double)i, 0, 1), i);
    for (long i = 0; i + 2 < 100000; i += 3) {
        long idx[3] = {i, i + 1, i + 2};
        if (nn_mesh_face(m, mat, 3, idx)) ck_abort_msg("face %ld", i);
    }
    ck_assert_uint_eq(m->nfaces, 33333);
    ck_assert_float_eq(m->pos[3 * 99999], 99999.0f);
    nn_mesh_free(m);
}
END_TEST

/* ---- primitives: counts, winding, bounds --------------------------------- */

static const size_t want_verts[K_COUNT] = {8, 8, 6, 2 * SEGS + 1, SEGS + 1, 5};
static const size_t want_faces[K_COUNT] = {5, 5, 4, 2 * SEGS, SEGS, 4};

static void face_shape_counts(const nn_mesh *m, size_t *tris, size_t *quads)
{
    *tris = *quads = 0;
    for (size_t i = 0; i < m->nfaces; i++) {
        if (m->faces[i].count == 3) ++*tris;
        else if (m->faces[i].count == 4) ++*quads;
        ck_assert_uint_eq(m->faces[i].material, 0);
    }
}

START_TEST(primitive_counts)
{
    static const size_t want_quads[K_COUNT] = {5, 5, 2, SEGS, 0, 0};
    nn_node a = axis_node();
    for (int k = 0; k < K_COUNT; k++) {
        nn_mesh *m = build((enum kind)k, nn_xform_node(&a, -1), NN_SIDE_U0);
        size_t tris, quads;
        face_shape_counts(m, &tris, &quads);
        ck_assert_msg(m->nverts == want_verts[k], "%s: %zu vertices", kind_name[k], m->nverts);
        ck_assert_msg(m->nfaces == want_faces[k], "%s: %zu faces", kind_name[k], m->nfaces);
        ck_assert_msg(quads == want_quads[k], "%s: %zu quads", kind_name[k], quads);
        ck_assert_uint_eq(tris + quads, m->nfaces);
        nn_mesh_free(m);
    }
}
END_TEST

/* _i runs over the five transforms: plain, rotated, mirrored across x, y, z. */
START_TEST(primitives_face_outward)
{
    nn_xform xf = transform_variant(_i);
    char what[64];
    for (int k = 0; k < K_COUNT; k++) {
        int variants = k == K_WEDGE ? 4 : 1;
        for (int side = 0; side < variants; side++) {
            nn_mesh *m = build((enum kind)k, xf, side);
            snprintf(what, sizeof what, "%s/%d, transform %d", kind_name[k], side, _i);
            check_outward(m, what);
            check_manifold(m, what);
            double lo = k == K_PLATE ? 0 : BASE, hi = k == K_PLATE ? 0.2 : BASE + HEIGHT;
            check_inside(m, xf, lo, hi, what);
            nn_mesh_free(m);
        }
    }
}
END_TEST

START_TEST(segments_range)
{
    nn_node a = axis_node();
    for (int segs = 3; segs <= 256; segs += 253) {
        nn_mesh *m = nn_mesh_new("m");
        nn_mesh_set_xform(m, nn_xform_node(&a, -1));
        int mat = nn_mesh_material(m, "cylinder");
        ck_assert_int_eq(nn_mesh_cylinder(m, R, 0, 1, segs, mat, NULL), 0);
        ck_assert_uint_eq(m->nverts, 2 * (size_t)segs + 1);
        ck_assert_uint_eq(m->nfaces, 2 * (size_t)segs);
        check_outward(m, "cylinder");
        ck_assert_int_eq(nn_mesh_cone(m, R, 2, 1, segs, mat, NULL), 0);
        ck_assert_uint_eq(m->nverts, 3 * (size_t)segs + 2);
        nn_mesh_free(m);
    }
}
END_TEST

START_TEST(plate_inset_and_bevel)
{
    nn_node a = axis_node();
    nn_xform xf = nn_xform_node(&a, -1);
    nn_mesh *m = build(K_PLATE, xf, 0);
    int top = 0, foot = 0;
    for (size_t i = 0; i < m->nverts; i++) {
        nn_vec3 l = to_local(xf, vert(m, i));
        double ds = fmin(fabs(l.x - R.u0), fabs(l.x - R.u1)), dt = fmin(fabs(l.y - R.v0), fabs(l.y - R.v1));
        if (fabs(l.z - 0.2) < 1e-6) {
            top++;
            ck_assert_double_eq_tol(ds, 0.3, 1e-6); /* inset on every side */
            ck_assert_double_eq_tol(dt, 0.3, 1e-6);
        } else {
            foot++;
            ck_assert_double_eq_tol(l.z, 0, 1e-6);
            ck_assert_double_eq_tol(ds, 0, 1e-6); /* the bevel reaches the footprint */
            ck_assert_double_eq_tol(dt, 0, 1e-6);
        }
    }
    ck_assert_int_eq(top, 4);
    ck_assert_int_eq(foot, 4);
    /* One face points straight up (the top); four bevels lean outward. */
    int up = 0;
    for (size_t i = 0; i < m->nfaces; i++) {
        nn_vec3 n = nn_v3_norm(local_normal(xf, m, &m->faces[i]));
        if (n.z > 0.999) up++;
        else ck_assert(n.z > 0.1 && n.z < 0.9);
    }
    ck_assert_int_eq(up, 1);
    nn_mesh_free(m);
}
END_TEST

START_TEST(plate_inset_is_clamped)
{
    nn_node a = axis_node();
    nn_xform xf = nn_xform_node(&a, -1);
    nn_mesh *m = nn_mesh_new("m");
    nn_mesh_set_xform(m, xf);
    int mat = nn_mesh_material(m, "plate");
    ck_assert_int_eq(nn_mesh_plate(m, R, 100, 0.1, mat, NULL), 0);
    double lim = 0.45 * 2.5; /* 45% of the shorter side */
    for (size_t i = 4; i < 8; i++) {
        nn_vec3 l = to_local(xf, vert(m, i));
        ck_assert_double_eq_tol(fmin(fabs(l.y - R.v0), fabs(l.y - R.v1)), lim, 1e-6);
        ck_assert_double_eq_tol(fmin(fabs(l.x - R.u0), fabs(l.x - R.u1)), lim, 1e-6);
    }
    check_outward(m, "clamped plate");
    nn_mesh_free(m);
}
END_TEST

START_TEST(flat_plate_is_one_quad)
{
    nn_node r = rotated_node();
    for (int mirror = -1; mirror < 3; mirror++) {
        nn_xform xf = nn_xform_node(&r, mirror);
        nn_mesh *m = nn_mesh_new("m");
        nn_mesh_set_xform(m, xf);
        int mat = nn_mesh_material(m, "plate");
        ck_assert_int_eq(nn_mesh_plate(m, R, 0, 0, mat, NULL), 0);
        ck_assert_uint_eq(m->nverts, 4);
        ck_assert_uint_eq(m->nfaces, 1);
        ck_assert_uint_eq(m->faces[0].count, 4);
        nn_vec3 n = nn_v3_norm(local_normal(xf, m, &m->faces[0]));
        ck_assert_double_eq_tol(n.z, 1, 1e-6); /* faces the detail side */
        check_inside(m, xf, 0, 0, "flat plate");
        nn_mesh_free(m);
    }
}
END_TEST

/* For each high side: the two top vertices lie on that side, the slope leans
 * away from it, the vertical back faces out of it; under all five transforms. */
START_TEST(wedge_sides)
{
    static const double dir_s[4] = {-1, 1, 0, 0}, dir_t[4] = {0, 0, -1, 1};
    nn_xform xf = transform_variant(_i);
    for (int side = 0; side < 4; side++) {
        nn_mesh *m = build(K_WEDGE, xf, side);
        int tops = 0;
        for (size_t i = 0; i < m->nverts; i++) {
            nn_vec3 l = to_local(xf, vert(m, i));
            if (fabs(l.z - (BASE + HEIGHT)) > 1e-5) continue;
            tops++;
            double edge = side == NN_SIDE_U0 ? R.u0 : side == NN_SIDE_U1 ? R.u1 : side == NN_SIDE_V0 ? R.v0 : R.v1;
            ck_assert_double_eq_tol(side < 2 ? l.x : l.y, edge, 1e-5);
        }
        ck_assert_int_eq(tops, 2);
        int slopes = 0, backs = 0;
        for (size_t i = 0; i < m->nfaces; i++) {
            nn_vec3 n = nn_v3_norm(local_normal(xf, m, &m->faces[i]));
            double out = n.x * dir_s[side] + n.y * dir_t[side]; /* towards the high side */
            if (n.z > 1e-3) {
                slopes++;
                ck_assert_msg(out < -1e-6, "side %d: the slope leans the wrong way", side);
                ck_assert_uint_eq(m->faces[i].count, 4);
            } else if (out > 0.999) {
                backs++;
                ck_assert_uint_eq(m->faces[i].count, 4);
            }
        }
        ck_assert_int_eq(slopes, 1);
        ck_assert_int_eq(backs, 1);
        nn_mesh_free(m);
    }
}
END_TEST

START_TEST(primitives_stack_on_base)
{
    /* Several primitives in one chunk keep their own vertices: indices of a
     * later primitive never point into an earlier one. */
    nn_node a = axis_node();
    nn_mesh *m = nn_mesh_new("m");
    nn_mesh_set_xform(m, nn_xform_node(&a, -1));
    int mat = nn_mesh_material(m, "cuboid");
    ck_assert_int_eq(nn_mesh_cuboid(m, R, 0, 1, mat, NULL), 0);
    ck_assert_int_eq(nn_mesh_pyramid(m, R, 1, 1, mat, NULL), 0);
    ck_assert_uint_eq(m->nverts, 13);
    for (size_t i = 5; i < m->nfaces; i++)
        for (int k = 0; k < m->faces[i].count; k++) ck_assert_uint_ge(m->index[m->faces[i].first + k], 8);
    nn_mesh_free(m);
}
END_TEST

/* ---- bad input ----------------------------------------------------------- */

typedef struct bad_case {
    enum kind kind;
    nn_rect r;
    double base, height; /* for the plate: inset, depth */
    int segments;
    int material;
    const char *msg; /* a part of the expected message */
} bad_case;

#define GOOD_R {0, 0, 1, 1}

static const bad_case bad_cases[] = {
    {K_CUBOID, GOOD_R, 0, -1, 0, 0, "cuboid: height must be a positive finite number, got -1"},
    {K_CUBOID, GOOD_R, 0, 0, 0, 0, "cuboid: height"},
    {K_CUBOID, GOOD_R, 0, NAN, 0, 0, "cuboid: height"},
    {K_CUBOID, GOOD_R, NAN, 1, 0, 0, "cuboid: base"},
    {K_CUBOID, {1, 0, 0, 1}, 0, 1, 0, 0, "cuboid: footprint"},
    {K_CUBOID, {0, 0, 1, 0}, 0, 1, 0, 0, "cuboid: footprint"},
    {K_CUBOID, {0, NAN, 1, 1}, 0, 1, 0, 0, "cuboid: footprint"},
    {K_CUBOID, GOOD_R, 0, 1, 0, 1, "cuboid: material"},
    {K_WEDGE, GOOD_R, 0, -2, 0, 0, "wedge: height"},
    {K_WEDGE, {0, 0, INFINITY, 1}, 0, 1, 0, 0, "wedge: footprint"},
    {K_CYLINDER, GOOD_R, 0, 1, 2, 0, "cylinder: segments"},
    {K_CYLINDER, GOOD_R, 0, 1, 1000, 0, "cylinder: segments"},
    {K_CYLINDER, GOOD_R, 0, INFINITY, 8, 0, "cylinder: height"},
    {K_CONE, GOOD_R, 0, 1, 1, 0, "cone: segments"},
    {K_CONE, {2, 2, 1, 3}, 0, 1, 8, 0, "cone: footprint"},
    {K_PYRAMID, GOOD_R, 0, -0.5, 0, 0, "pyramid: height"},
    {K_PYRAMID, GOOD_R, 0, 1, 0, -1, "pyramid: material"},
    {K_PLATE, GOOD_R, -0.1, 0.1, 0, 0, "plate: inset"},
    {K_PLATE, GOOD_R, 0.1, -0.1, 0, 0, "plate: depth"},
    {K_PLATE, GOOD_R, 0.1, NAN, 0, 0, "plate: depth"},
    {K_PLATE, {0, 1, 1, 0}, 0.1, 0.1, 0, 0, "plate: footprint"},
    /* Finite locally, beyond float range in the world: rolled back. */
    {K_CUBOID, {0, 0, 1e300, 1}, 0, 1, 0, 0, "cuboid:"},
    {K_CYLINDER, GOOD_R, 0, 1e300, 8, 0, "cylinder:"},
};

static int run_bad(nn_mesh *m, const bad_case *c, nn_error *err)
{
    switch (c->kind) {
    case K_PLATE: return nn_mesh_plate(m, c->r, c->base, c->height, c->material, err);
    case K_CUBOID: return nn_mesh_cuboid(m, c->r, c->base, c->height, c->material, err);
    case K_WEDGE: return nn_mesh_wedge(m, c->r, c->base, c->height, NN_SIDE_V1, c->material, err);
    case K_CYLINDER: return nn_mesh_cylinder(m, c->r, c->base, c->height, c->segments, c->material, err);
    case K_CONE: return nn_mesh_cone(m, c->r, c->base, c->height, c->segments, c->material, err);
    default: return nn_mesh_pyramid(m, c->r, c->base, c->height, c->material, err);
    }
}

START_TEST(bad_input_leaves_mesh_unchanged)
{
    const bad_case *c = &bad_cases[_i];
    nn_mesh *m = nn_mesh_new("m");
    int mat = nn_mesh_material(m, "cuboid");
    ck_assert_int_eq(nn_mesh_cuboid(m, R, 0, 1, mat, NULL), 0); /* something to keep */
    size_t nv = m->nverts, ni = m->nindex, nf = m->nfaces;
    nn_error err = {{0}};
    ck_assert_int_eq(run_bad(m, c, &err), -1);
    ck_assert_msg(strstr(err.msg, c->msg) != NULL, "case %d: message '%s' lacks '%s'", _i, err.msg, c->msg);
    ck_assert_uint_eq(m->nverts, nv);
    ck_assert_uint_eq(m->nindex, ni);
    ck_assert_uint_eq(m->nfaces, nf);
    ck_assert_int_eq(run_bad(m, c, NULL), -1); /* a NULL err is allowed */
    nn_mesh_free(m);
}
END_TEST

START_TEST(bad_wedge_side)
{
    nn_mesh *m = nn_mesh_new("m");
    int mat = nn_mesh_material(m, "wedge");
    nn_error err = {{0}};
    ck_assert_int_eq(nn_mesh_wedge(m, R, 0, 1, (enum nn_side)7, mat, &err), -1);
    ck_assert_ptr_nonnull(strstr(err.msg, "wedge"));
    ck_assert_uint_eq(m->nverts, 0);
    nn_mesh_free(m);
}
END_TEST

/* ---- materials ----------------------------------------------------------- */

START_TEST(material_interning)
{
    nn_mesh *m = nn_mesh_new("m");
    ck_assert_int_eq(nn_mesh_material(m, "cuboid"), 0);
    ck_assert_int_eq(nn_mesh_material(m, "wedge"), 1);
    ck_assert_int_eq(nn_mesh_material(m, "cuboid"), 0);
    ck_assert_int_eq(nn_mesh_material(m, "A-z_0.9"), 2);
    ck_assert_int_eq(m->nmaterials, 3);
    ck_assert_str_eq(m->materials[1], "wedge");
    char name[80];
    memset(name, 'x', sizeof name);
    name[63] = '\0';
    ck_assert_int_eq(nn_mesh_material(m, name), 3); /* 63 is the longest */
    name[63] = 'x';
    name[64] = '\0';
    ck_assert_int_eq(nn_mesh_material(m, name), -1);
    const char *bad[] = {"", "a b", "x/y", "tab\t", "naïve", "semi;colon", "new\nline"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        ck_assert_msg(nn_mesh_material(m, bad[i]) == -1, "'%s' accepted", bad[i]);
    ck_assert_int_eq(nn_mesh_material(m, NULL), -1);
    ck_assert_int_eq(m->nmaterials, 4);
    nn_mesh_free(m);
}
END_TEST

START_TEST(palette_is_distinct_and_light)
{
    static const char *kinds[] = {"plate", "cuboid", "wedge", "cylinder", "cone",
                                  "pyramid", "kitbash", "pattern", "pipe", "connector"};
    enum { N = sizeof kinds / sizeof kinds[0] };
    float c[N][3];
    for (int i = 0; i < N; i++) {
        nn_material_color(kinds[i], c[i]);
        for (int k = 0; k < 3; k++)
            ck_assert_msg(c[i][k] >= 0.55f && c[i][k] <= 1.0f, "%s is not light", kinds[i]);
    }
    for (int i = 0; i < N; i++)
        for (int j = i + 1; j < N; j++) {
            float d = fabsf(c[i][0] - c[j][0]) + fabsf(c[i][1] - c[j][1]) + fabsf(c[i][2] - c[j][2]);
            ck_assert_msg(d > 0.04f, "%s and %s look alike", kinds[i], kinds[j]);
        }
    /* Plates are the neutral hull grey. */
    ck_assert_float_eq(c[0][0], c[0][1]);
    ck_assert_float_eq(c[0][1], c[0][2]);
    /* Other names: stable, light, and not all alike. */
    float a[3], b[3], d[3];
    nn_material_color("greeble.7", a);
    nn_material_color("greeble.7", b);
    nn_material_color("antenna", d);
    ck_assert_mem_eq(a, b, sizeof a);
    ck_assert(memcmp(a, d, sizeof a) != 0);
    for (int k = 0; k < 3; k++) ck_assert(a[k] >= 0.55f && a[k] <= 1.0f && d[k] >= 0.55f && d[k] <= 1.0f);
}
END_TEST

/* ---- texture coordinates ------------------------------------------------- */

/* Twice the signed area of a face in UV space (the shoelace formula). */
static double uv_area2(const nn_mesh *m, const nn_face *f)
{
    double a = 0;
    for (int k = 0; k < f->count; k++) {
        float p[2], q[2];
        nn_uv_of(m, m->index[f->first + k], f->uv, p);
        nn_uv_of(m, m->index[f->first + (k + 1) % f->count], f->uv, q);
        a += (double)p[0] * q[1] - (double)q[0] * p[1];
    }
    return a;
}

/* The projection's axis and sign against the face's local normal: the axis
 * the normal leans on most, with its sign; for every face, UVs finite and at
 * one scale, a face's UV area its world area times the cosine to that axis
 * over NN_UV_UNIT^2 (so between 1/sqrt(3) and 1 of it for box projection),
 * and never mirrored seen from outside unless the chunk mirrors. */
static void check_uvs(const nn_mesh *m, int plate, const char *what)
{
    for (size_t i = 0; i < m->nfaces; i++) {
        const nn_face *f = &m->faces[i];
        ck_assert_msg(f->uv < NN_UV_PROJS, "%s: face %zu has projection %d", what, i, f->uv);
        nn_vec3 ln = local_normal(m->xf, m, f);
        double c[3] = {ln.x, ln.y, ln.z}, len = nn_v3_len(ln);
        int axis = f->uv / 2;
        double sign = f->uv % 2 ? -1 : 1;
        if (plate) ck_assert_msg(f->uv == NN_UV_POS_H, "%s: plate face %zu not planar", what, i);
        else
            for (int k = 0; k < 3; k++)
                ck_assert_msg(fabs(c[axis]) >= fabs(c[k]) - 1e-9 * len && sign * c[axis] > 0,
                              "%s: face %zu projects across axis %d, normal (%g, %g, %g)", what, i, axis,
                              c[0], c[1], c[2]);
        for (int k = 0; k < f->count; k++) {
            float uv[2];
            nn_uv_of(m, m->index[f->first + k], f->uv, uv);
            ck_assert_msg(isfinite(uv[0]) && isfinite(uv[1]), "%s: face %zu corner %d UV not finite", what, i, k);
        }
        double ratio = uv_area2(m, f) * NN_UV_UNIT * NN_UV_UNIT / len; /* |newell| = 2 area */
        double cosine = sign * c[axis] / len;
        ck_assert_msg(fabs(fabs(ratio) - cosine) < 1e-4, "%s: face %zu UV area ratio %g, cosine %g", what, i,
                      ratio, cosine);
        if (!plate) ck_assert_msg(cosine > 1 / sqrt(3) - 1e-9, "%s: face %zu cosine %g", what, i, cosine);
        ck_assert_msg(m->xf.flip ? ratio < 0 : ratio > 0, "%s: face %zu UVs mirrored (%g)", what, i, ratio);
    }
}

START_TEST(uv_projections_follow_normals)
{
    nn_xform xf = transform_variant(_i);
    char what[64];
    for (int k = 0; k < K_COUNT; k++)
        for (int variant = 0; variant < (k == K_WEDGE ? 4 : 1); variant++) {
            nn_mesh *m = build((enum kind)k, xf, variant);
            snprintf(what, sizeof what, "%s/%d in transform %d", kind_name[k], variant, _i);
            check_uvs(m, k == K_PLATE, what);
            nn_mesh_free(m);
        }
}
END_TEST

/* A plate's UVs are its node-local (s, t) over NN_UV_UNIT, bevels too: one
 * texel density over the whole hull. */
START_TEST(plate_uvs_are_planar_coordinates)
{
    nn_xform xf = transform_variant(_i);
    nn_mesh *m = build(K_PLATE, xf, 0);
    for (size_t v = 0; v < m->nverts; v++) {
        nn_vec3 l = to_local(xf, vert(m, v));
        float uv[2];
        nn_uv_of(m, (uint32_t)v, NN_UV_POS_H, uv);
        ck_assert_double_eq_tol(uv[0], l.x / NN_UV_UNIT, 1e-5);
        ck_assert_double_eq_tol(uv[1], l.y / NN_UV_UNIT, 1e-5);
    }
    nn_mesh_free(m);
}
END_TEST

/* A mirrored chunk's faces come in the same order with their corners reversed;
 * each corner keeps the projection and the UV of the one it mirrors. */
START_TEST(mirrored_uvs_match)
{
    nn_node r = rotated_node();
    nn_xform plain = nn_xform_node(&r, -1), mirrored = nn_xform_node(&r, _i);
    for (int k = 0; k < K_COUNT; k++) {
        nn_mesh *a = build((enum kind)k, plain, 1), *b = build((enum kind)k, mirrored, 1);
        ck_assert_uint_eq(a->nfaces, b->nfaces);
        for (size_t i = 0; i < a->nfaces; i++) {
            const nn_face *fa = &a->faces[i], *fb = &b->faces[i];
            ck_assert_int_eq(fa->uv, fb->uv);
            for (int c = 0; c < fa->count; c++) {
                float ua[2], ub[2];
                nn_uv_of(a, a->index[fa->first + c], fa->uv, ua);
                nn_uv_of(b, b->index[fb->first + fb->count - 1 - c], fb->uv, ub);
                ck_assert_msg(fabsf(ua[0] - ub[0]) < 1e-5f && fabsf(ua[1] - ub[1]) < 1e-5f,
                              "%s face %zu corner %d: (%g, %g) mirrored to (%g, %g)", kind_name[k], i, c, ua[0],
                              ua[1], ub[0], ub[1]);
            }
        }
        nn_mesh_free(a);
        nn_mesh_free(b);
    }
}
END_TEST

START_TEST(face_uv_validation)
{
    nn_mesh *m = nn_mesh_new("m");
    int mat = nn_mesh_material(m, "cuboid");
    for (int i = 0; i < 4; i++) nn_mesh_vertex(m, i, i * i, 0);
    long idx[4] = {0, 1, 2, 3};
    const int bad[] = {-1, NN_UV_PROJS, 7, 100, 254, 256};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        ck_assert_int_eq(nn_mesh_face_uv(m, mat, 3, idx, bad[i]), -1);
    ck_assert_uint_eq(m->nfaces, 0);
    ck_assert_uint_eq(m->nindex, 0);
    for (int p = 0; p < NN_UV_PROJS; p++) {
        ck_assert_int_eq(nn_mesh_face_uv(m, mat, 3, idx, p), 0);
        ck_assert_int_eq(m->faces[p].uv, p); /* kept as given, whatever the normal */
    }
    nn_mesh_free(m);
}
END_TEST

/* Random faces in random transforms: every projection the normal's, every UV
 * finite, over many seeds. */
START_TEST(random_faces_get_box_uvs)
{
    uint64_t st = 0x9e3779b97f4a7c15ull * (uint64_t)(_i + 1);
    for (int round = 0; round < 40; round++) {
        nn_node nd = make_node(nn_v3(0, 0, 0), nn_v3(1, 0, 0), nn_v3(0, 1, 0));
        double r[9];
        for (int k = 0; k < 9; k++) {
            st = st * 6364136223846793005ull + 1442695040888963407ull;
            r[k] = (double)(st >> 11) / 9007199254740992.0 * 20 - 10;
        }
        nd = make_node(nn_v3(r[0], r[1], r[2]), nn_v3(r[3], r[4], r[5] + 0.1), nn_v3(r[6], r[7], r[8]));
        nn_mesh *m = nn_mesh_new("random");
        nn_mesh_set_xform(m, nn_xform_node(&nd, round % 4 - 1));
        int mat = nn_mesh_material(m, "greeble");
        for (int f = 0; f < 50; f++) {
            long idx[3];
            for (int c = 0; c < 3; c++) {
                double p[3];
                for (int k = 0; k < 3; k++) {
                    st = st * 6364136223846793005ull + 1442695040888963407ull;
                    p[k] = (double)(st >> 11) / 9007199254740992.0 * 8 - 4;
                }
                idx[c] = nn_mesh_vertex(m, p[0], p[1], p[2]);
            }
            ck_assert_int_eq(nn_mesh_face(m, mat, 3, idx), 0);
        }
        /* Not wound like primitives, so only the projections and finiteness
         * hold (check_uvs' mirroring test is about outward winding). */
        for (size_t i = 0; i < m->nfaces; i++) {
            const nn_face *f = &m->faces[i];
            nn_vec3 ln = local_normal(m->xf, m, f);
            double c[3] = {ln.x, ln.y, ln.z};
            int axis = f->uv / 2;
            ck_assert(f->uv < NN_UV_PROJS);
            for (int k = 0; k < 3; k++) ck_assert(fabs(c[axis]) >= fabs(c[k]) - 1e-6 * nn_v3_len(ln));
            ck_assert((f->uv % 2 ? -1 : 1) * c[axis] >= 0);
            for (int k = 0; k < 3; k++) {
                float uv[2];
                nn_uv_of(m, m->index[f->first + k], f->uv, uv);
                ck_assert(isfinite(uv[0]) && isfinite(uv[1]));
            }
        }
        nn_mesh_free(m);
    }
}
END_TEST

/* The (vertex, projection) table: one entry per pair a face uses, numbered by
 * vertex then projection. */
START_TEST(uv_table_pairs)
{
    nn_xform xf = transform_variant(1);
    static const size_t want[K_COUNT] = {8, 20, 14, 4 * SEGS + 1 + 0, 0, 0}; /* checked where known */
    for (int k = 0; k < K_COUNT; k++) {
        nn_mesh *m = build((enum kind)k, xf, 0);
        nn_uv_table t;
        ck_assert_int_eq(nn_uv_table_build(&t, m), 0);
        size_t corners = 0;
        char *seen = calloc(t.count, 1);
        for (size_t v = 0; v < m->nverts; v++)
            for (int p = 0; p < NN_UV_PROJS; p++)
                if (t.used[v] >> p & 1) {
                    uint32_t i = nn_uv_table_index(&t, (uint32_t)v, p);
                    ck_assert_uint_lt(i, t.count);
                    ck_assert_msg(!seen[i], "%s: pair index %u twice", kind_name[k], i);
                    seen[i] = 1;
                }
        for (size_t i = 0; i < t.count; i++) ck_assert(seen[i]);
        for (size_t i = 0; i < m->nfaces; i++) {
            const nn_face *f = &m->faces[i];
            for (int c = 0; c < f->count; c++) ck_assert(t.used[m->index[f->first + c]] >> f->uv & 1);
            corners += f->count;
        }
        ck_assert_uint_le(t.count, corners);
        if (k == K_PLATE || k == K_CUBOID) ck_assert_uint_eq(t.count, want[k]);
        free(seen);
        nn_uv_table_free(&t);
        nn_mesh_free(m);
    }
}
END_TEST

static Suite *mesh_suite(void)
{
    Suite *s = suite_create("mesh");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, xform_node_and_mirrors);
    tcase_add_test(tc, vertex_applies_transform);
    tcase_add_test(tc, new_mesh_is_identity);
    tcase_add_test(tc, face_rewinds_when_mirrored);
    tcase_add_test(tc, face_and_vertex_validation);
    tcase_add_test(tc, many_vertices_grow);
    suite_add_tcase(s, tc);
    tc = tcase_create("primitives");
    tcase_add_test(tc, primitive_counts);
    tcase_add_loop_test(tc, primitives_face_outward, 0, 5);
    tcase_add_test(tc, segments_range);
    tcase_add_test(tc, plate_inset_and_bevel);
    tcase_add_test(tc, plate_inset_is_clamped);
    tcase_add_test(tc, flat_plate_is_one_quad);
    tcase_add_loop_test(tc, wedge_sides, 0, 5);
    tcase_add_test(tc, primitives_stack_on_base);
    tcase_add_loop_test(tc, bad_input_leaves_mesh_unchanged, 0,
                        (int)(sizeof bad_cases / sizeof bad_cases[0]));
    tcase_add_test(tc, bad_wedge_side);
    suite_add_tcase(s, tc);
    tc = tcase_create("materials");
    tcase_add_test(tc, material_interning);
    tcase_add_test(tc, palette_is_distinct_and_light);
    suite_add_tcase(s, tc);
    tc = tcase_create("uvs");
    tcase_add_loop_test(tc, uv_projections_follow_normals, 0, 5);
    tcase_add_loop_test(tc, plate_uvs_are_planar_coordinates, 0, 5);
    tcase_add_loop_test(tc, mirrored_uvs_match, 0, 3);
    tcase_add_test(tc, face_uv_validation);
    tcase_add_loop_test(tc, random_faces_get_box_uvs, 0, 20);
    tcase_add_test(tc, uv_table_pairs);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(mesh_suite());
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
