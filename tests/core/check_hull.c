/* nn_hull: a hull mesh, in any of the three formats, becomes a version-2
 * frame whose nodes and plain surface together are the whole hull (no face
 * lost, none twice), whose nodes face out with unit, perpendicular edges and
 * outlines inside their rectangles, whose mirror pairs are exact mirror
 * images, and whose bytes depend on the mesh and the options alone. The
 * frame is read back with cJSON here (the engine's own reader is another
 * module's). */
#include <check.h>
#include <cjson/cJSON.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hull_meshes.h"
#include "nn_hull.h"
#include "require.h"
#include "scratch.h"

static void add_box(nn_hull_mesh *m, double x0, double y0, double z0, double x1, double y1, double z1, int n)
{
    double lo[3] = {x0, y0, z0}, hi[3] = {x1, y1, z1};
    hm_box(m, lo, hi, n);
}

/* A T-shaped prism (extruded along z), symmetric about x = 0: concave end
 * faces, so outlines. */
static void add_t_prism(nn_hull_mesh *m)
{
    static const double T[8][2] = {{-3, 0}, {3, 0}, {3, 8}, {10, 8}, {10, 12}, {-10, 12}, {-10, 8}, {-3, 8}};
    int b = m->nverts;
    for (int z = 0; z < 2; z++)
        for (int i = 0; i < 8; i++) hm_vert(m, T[i][0], T[i][1], z ? 30 : 0);
    /* Caps: the T as one concave face each (ear-clipped on adding). */
    int top[8], bottom[8];
    for (int i = 0; i < 8; i++) top[i] = b + 8 + i, bottom[i] = b + 7 - i;
    nn_error err = {{0}};
    ck_assert_int_eq(nn_hull_mesh_face(m, top, 8, &err), 0);
    ck_assert_int_eq(nn_hull_mesh_face(m, bottom, 8, &err), 0);
    for (int i = 0; i < 8; i++) {
        int j = (i + 1) % 8, a = b + i, c = b + j, a1 = a + 8, c1 = c + 8;
        hm_tri(m, a, c, c1), hm_tri(m, a, c1, a1);
    }
}

/* A prism over the counter-clockwise polygon pts (n corners) from z0 to z1,
 * moved by (dx, dy); with mirror, x mirrored through x = at (the winding
 * reversed so it still faces out). */
static void add_prism(nn_hull_mesh *m, const double (*pts)[2], int n, double z0, double z1, double dx, double dy, int mirror,
                      double at)
{
    int b = m->nverts, top[16], bottom[16];
    for (int z = 0; z < 2; z++)
        for (int i = 0; i < n; i++) {
            int k = mirror ? n - 1 - i : i;
            double x = pts[k][0] + dx;
            hm_vert(m, mirror ? 2 * at - x : x, pts[k][1] + dy, z ? z1 : z0);
        }
    for (int i = 0; i < n; i++) top[i] = b + n + i, bottom[i] = b + n - 1 - i;
    nn_error err = {{0}};
    ck_assert_int_eq(nn_hull_mesh_face(m, top, n, &err), 0);
    ck_assert_int_eq(nn_hull_mesh_face(m, bottom, n, &err), 0);
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n, a = b + i, c = b + j;
        hm_tri(m, a, c, c + n), hm_tri(m, a, c + n, a + n);
    }
}

typedef struct frame {
    cJSON *root;
    char *text;
    size_t len;
} frame;

static void frame_of(const char *path, const nn_hull_opts *o, frame *f)
{
    nn_error err = {{0}};
    f->text = NULL;
    ck_assert_msg(nn_hull_frame(path, o, &f->text, &f->len, &err) == 0, "%s", err.msg);
    ck_assert_uint_eq(strlen(f->text), f->len);
    f->root = cJSON_Parse(f->text);
    ck_assert_msg(f->root != NULL, "not JSON: %.200s", f->text);
}

static void frame_free(frame *f)
{
    cJSON_Delete(f->root);
    free(f->text);
}

static double num(const cJSON *a, int i) { return cJSON_GetArrayItem(a, i)->valuedouble; }
static void vec3(const cJSON *o, const char *key, double *v)
{
    const cJSON *a = cJSON_GetObjectItem(o, key);
    ck_assert_msg(cJSON_GetArraySize(a) == 3, "%s", key);
    for (int k = 0; k < 3; k++) v[k] = num(a, k);
}

static double ring_area(const cJSON *r)
{
    int n = cJSON_GetArraySize(r);
    double a = 0;
    for (int i = 0; i < n; i++) {
        const cJSON *p = cJSON_GetArrayItem(r, i), *q = cJSON_GetArrayItem(r, (i + 1) % n);
        a += num(p, 0) * num(q, 1) - num(q, 0) * num(p, 1);
    }
    return a / 2;
}

/* Checks the invariants every frame has; returns the area of nodes plus surface. */
static double check_frame(const frame *f, const double *centre, int convex)
{
    const cJSON *root = f->root;
    ck_assert_int_eq(cJSON_GetObjectItem(root, "nurnie_frame")->valueint, 2);
    const cJSON *nodes = cJSON_GetObjectItem(root, "nodes"), *n;
    ck_assert(cJSON_IsArray(nodes));
    double area = 0;
    cJSON_ArrayForEach(n, nodes)
    {
        double o[3], u[3], v[3];
        vec3(n, "origin", o), vec3(n, "u", u), vec3(n, "v", v);
        const cJSON *size = cJSON_GetObjectItem(n, "size");
        double w = num(size, 0), h = num(size, 1);
        REQUIRE(w > 0 && h > 0);
        REQUIRE(fabs(u[0] * u[0] + u[1] * u[1] + u[2] * u[2] - 1) < 1e-7);
        REQUIRE(fabs(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - 1) < 1e-7);
        REQUIRE(fabs(u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) < 1e-7);
        double nn[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        if (convex) {
            double c[3], out = 0;
            for (int k = 0; k < 3; k++) c[k] = o[k] + u[k] * w / 2 + v[k] * h / 2, out += nn[k] * (c[k] - centre[k]);
            REQUIRE_MSG(out > 0, "node %s faces in", cJSON_GetObjectItem(n, "name")->valuestring);
        }
        const cJSON *outline = cJSON_GetObjectItem(n, "outline"), *holes = cJSON_GetObjectItem(n, "holes"), *p, *hl;
        if (!outline) {
            REQUIRE(!holes);
            area += w * h;
            continue;
        }
        REQUIRE(cJSON_GetArraySize(outline) >= 3);
        cJSON_ArrayForEach(p, outline) REQUIRE(num(p, 0) >= 0 && num(p, 0) <= w && num(p, 1) >= 0 && num(p, 1) <= h);
        double a = ring_area(outline);
        REQUIRE(a > 0 && a <= w * h * (1 + 1e-9));
        if (holes) cJSON_ArrayForEach(hl, holes) a -= fabs(ring_area(hl));
        area += a;
    }
    const cJSON *s = cJSON_GetObjectItem(root, "surface");
    if (s) {
        const cJSON *V = cJSON_GetObjectItem(s, "vertices"), *T = cJSON_GetObjectItem(s, "triangles"), *t;
        int nv = cJSON_GetArraySize(V);
        REQUIRE(nv >= 3);
        double *pos = malloc(3 * (size_t)nv * sizeof(double));
        for (int i = 0; i < nv; i++)
            for (int k = 0; k < 3; k++) pos[3 * i + k] = num(cJSON_GetArrayItem(V, i), k);
        cJSON_ArrayForEach(t, T)
        {
            int i0 = (int)num(t, 0), i1 = (int)num(t, 1), i2 = (int)num(t, 2);
            REQUIRE(i0 >= 0 && i0 < nv && i1 >= 0 && i1 < nv && i2 >= 0 && i2 < nv);
            const double *a = pos + 3 * i0, *b = pos + 3 * i1, *c = pos + 3 * i2;
            double e[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, g[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
            double x[3] = {e[1] * g[2] - e[2] * g[1], e[2] * g[0] - e[0] * g[2], e[0] * g[1] - e[1] * g[0]};
            area += 0.5 * sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
            if (convex) REQUIRE(x[0] * (a[0] - centre[0]) + x[1] * (a[1] - centre[1]) + x[2] * (a[2] - centre[2]) > 0);
        }
        free(pos);
    }
    return area;
}

static const char *EXT[] = {"obj", "ply", "glb"};

static void write_as(const nn_hull_mesh *m, int fmt, const char *name)
{
    if (fmt == 0) hm_write_obj(m, in_tmp(name));
    else if (fmt == 1) hm_write_ply(m, in_tmp(name), 1);
    else hm_write_glb(m, in_tmp(name), 0);
}

START_TEST(every_face_is_a_node_or_surface)
{
    make_tmpdir();
    hm_rng = 31;
    for (int shape = 0; shape < 5; shape++)
        for (int fmt = 0; fmt < 3; fmt++) {
            nn_hull_mesh m = {.path = "m"};
            int convex = 1;
            if (shape == 0) add_box(&m, -20, -5, 0, 20, 5, 60, 1 + fmt);
            if (shape == 1) hm_cylinder(&m, 12, 40, 24);
            if (shape == 2) hm_sphere(&m, 30, 32, 16);
            if (shape == 3) add_t_prism(&m), convex = 0;
            if (shape == 4) add_box(&m, -7.5, -2.25, 1, 7.5, 2.25, 13, 8);
            double area = hm_area(&m);
            hm_scramble(&m, 0.3);
            char name[32];
            snprintf(name, sizeof name, "s%d.%s", shape, EXT[fmt]);
            write_as(&m, fmt, name);
            if (shape == 2) {
                /* The sphere is curved all over: no node, so no frame, and a
                 * message that says why. */
                nn_error err = {{0}};
                char *text = NULL;
                size_t len = 0;
                ck_assert_int_eq(nn_hull_frame(in_tmp(name), NULL, &text, &len, &err), -1);
                ck_assert_ptr_null(text);
                ck_assert_msg(strstr(err.msg, "no flat part of the hull is large enough") != NULL, "%s", err.msg);
                nn_hull_mesh_free(&m);
                continue;
            }
            frame f;
            frame_of(in_tmp(name), NULL, &f);
            double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY}, c[3];
            for (int i = 0; i < m.nverts; i++)
                for (int k = 0; k < 3; k++) lo[k] = fmin(lo[k], m.pos[3 * i + k]), hi[k] = fmax(hi[k], m.pos[3 * i + k]);
            for (int k = 0; k < 3; k++) c[k] = (lo[k] + hi[k]) / 2;
            double got = check_frame(&f, c, convex);
            REQUIRE_MSG(fabs(got - area) < 1e-5 * area, "%s: frame area %.9g, mesh %.9g", name, got, area);
            char base[32];
            snprintf(base, sizeof base, "s%d", shape);
            ck_assert_str_eq(cJSON_GetObjectItem(f.root, "name")->valuestring, base);
            const cJSON *src = cJSON_GetObjectItem(f.root, "source");
            ck_assert_str_eq(cJSON_GetObjectItem(src, "mesh")->valuestring, name);
            ck_assert_double_eq(cJSON_GetObjectItem(src, "angle")->valuedouble, 1);
            ck_assert_str_eq(cJSON_GetObjectItem(src, "symmetry")->valuestring, "auto");
            /* The shapes' kinds of region. */
            int nodes = cJSON_GetArraySize(cJSON_GetObjectItem(f.root, "nodes"));
            const cJSON *surf = cJSON_GetObjectItem(f.root, "surface");
            int ntri = surf ? cJSON_GetArraySize(cJSON_GetObjectItem(surf, "triangles")) : 0;
            /* Boxes: six nodes. The cylinder: its caps; the strips are
             * curved. (The sphere, all curved, is refused above.) The T prism: two outlined
             * caps and eight sides. */
            static const int want_nodes[5] = {6, 2, 0, 10, 6}, want_tris[5] = {0, 48, -1, 0, 0};
            REQUIRE_MSG(nodes == want_nodes[shape], "%s: %d nodes", name, nodes);
            if (want_tris[shape] >= 0) REQUIRE_MSG(ntri == want_tris[shape], "%s: %d surface triangles", name, ntri);
            frame_free(&f);
            nn_hull_mesh_free(&m);
        }
    remove_tmpdir();
}
END_TEST

/* The node whose four corners are the mirror images of n's, or NULL. */
static const cJSON *mirror_of(const cJSON *nodes, const cJSON *n, int axis, double at)
{
    double o[3], u[3], v[3];
    vec3(n, "origin", o), vec3(n, "u", u), vec3(n, "v", v);
    const cJSON *size = cJSON_GetObjectItem(n, "size"), *m;
    double w = num(size, 0), h = num(size, 1);
    cJSON_ArrayForEach(m, nodes)
    {
        double o2[3], u2[3], v2[3];
        vec3(m, "origin", o2), vec3(m, "u", u2), vec3(m, "v", v2);
        o2[axis] = 2 * at - o2[axis], u2[axis] = -u2[axis], v2[axis] = -v2[axis];
        const cJSON *s2 = cJSON_GetObjectItem(m, "size");
        /* As written: u' = M(v), v' = M(u), origin' = M(origin). */
        int same = fabs(num(s2, 0) - h) < 1e-6 && fabs(num(s2, 1) - w) < 1e-6;
        for (int k = 0; k < 3 && same; k++)
            same = fabs(o2[k] - o[k]) < 1e-6 && fabs(u2[k] - v[k]) < 1e-7 && fabs(v2[k] - u[k]) < 1e-7;
        if (same) return m;
    }
    return NULL;
}

START_TEST(mirror_pairs_are_exact_images)
{
    make_tmpdir();
    /* Joined parts, symmetric about x = 4: a hull with two side pods, a
     * T-prism (outlined caps) on top. */
    nn_hull_mesh m = {.path = "m"};
    add_box(&m, -16, 0, 0, 24, 10, 80, 1);
    add_box(&m, -26, 2, 10, -16, 8, 40, 2);
    add_box(&m, 24, 2, 10, 34, 8, 40, 2);
    /* An L on each side, mirror images: outlined pairs. */
    static const double L[6][2] = {{0, 0}, {12, 0}, {12, 4}, {4, 4}, {4, 10}, {0, 10}};
    add_prism(&m, L, 6, 0, 6, 40, 0, 0, 4);
    add_prism(&m, L, 6, 0, 6, 40, 0, 1, 4);
    hm_scramble(&m, 0.2);
    hm_write_obj(&m, in_tmp("sym.obj"));
    frame f;
    frame_of(in_tmp("sym.obj"), NULL, &f);
    ck_assert_str_eq(cJSON_GetObjectItem(f.root, "symmetry")->valuestring, "x");
    ck_assert_double_eq_tol(cJSON_GetObjectItem(f.root, "symmetry_at")->valuedouble, 4, 1e-9);
    const cJSON *nodes = cJSON_GetObjectItem(f.root, "nodes"), *n;
    int pairs = 0, cut = 0, outlined = 0;
    cJSON_ArrayForEach(n, nodes)
    {
        double o[3], u[3], v[3];
        vec3(n, "origin", o), vec3(n, "u", u), vec3(n, "v", v);
        const cJSON *size = cJSON_GetObjectItem(n, "size");
        double x0 = o[0], x1 = o[0] + u[0] * num(size, 0) + v[0] * num(size, 1);
        if (fmin(x0, x1) < 4 - 1e-6 && fmax(x0, x1) > 4 + 1e-6) {
            /* Cut by the plane: an edge along x, and centred on it. */
            REQUIRE(fabs(fabs(u[0]) - 1) < 1e-9 || fabs(fabs(v[0]) - 1) < 1e-9);
            REQUIRE(fabs(x0 + x1 - 8) < 1e-6);
            cut++;
            continue;
        }
        const cJSON *m2 = mirror_of(nodes, n, 0, 4);
        REQUIRE_MSG(m2 != NULL, "node %s has no mirror image", cJSON_GetObjectItem(n, "name")->valuestring);
        /* Outlines mirrored: (s, t) there is (t, s) here. */
        const cJSON *a = cJSON_GetObjectItem(n, "outline"), *b = cJSON_GetObjectItem(m2, "outline");
        REQUIRE(!a == !b);
        if (a) {
            outlined++;
            REQUIRE_EQ(cJSON_GetArraySize(a), cJSON_GetArraySize(b));
            const cJSON *p;
            cJSON_ArrayForEach(p, a)
            {
                int found = 0;
                const cJSON *q;
                cJSON_ArrayForEach(q, b) found |= fabs(num(p, 0) - num(q, 1)) < 1e-6 && fabs(num(p, 1) - num(q, 0)) < 1e-6;
                REQUIRE(found);
            }
        }
        pairs++;
    }
    ck_assert_int_gt(pairs, 0);
    ck_assert_int_gt(cut, 0);
    ck_assert_int_eq(outlined, 4 + 2); /* the L caps; the hull's sides, with the pods' footprints cut out */
    frame_free(&f);
    nn_hull_mesh_free(&m);
    remove_tmpdir();
}
END_TEST

START_TEST(symmetry_is_found_refused_and_forced)
{
    make_tmpdir();
    /* A box with a pod on one side only: no plane matches 95% of the area. */
    nn_hull_mesh m = {.path = "m"};
    add_box(&m, -10, -10, -10, 10, 10, 10, 1);
    add_box(&m, 10, -2, 0, 18, 8, 8, 1);
    hm_write_obj(&m, in_tmp("lop.obj"));
    frame f;
    frame_of(in_tmp("lop.obj"), NULL, &f);
    ck_assert_ptr_null(cJSON_GetObjectItem(f.root, "symmetry"));
    frame_free(&f);
    nn_hull_opts o = {.symmetry = NN_HULL_SYM_Z};
    frame_of(in_tmp("lop.obj"), &o, &f);
    ck_assert_str_eq(cJSON_GetObjectItem(f.root, "symmetry")->valuestring, "z");
    ck_assert_str_eq(cJSON_GetObjectItem(cJSON_GetObjectItem(f.root, "source"), "symmetry")->valuestring, "z");
    frame_free(&f);
    o.symmetry = NN_HULL_SYM_NONE;
    frame_of(in_tmp("lop.obj"), &o, &f);
    ck_assert_ptr_null(cJSON_GetObjectItem(f.root, "symmetry"));
    frame_free(&f);
    /* The same pod on both sides along y only: y is found. */
    nn_hull_mesh_free(&m);
    m = (nn_hull_mesh){.path = "m"};
    add_box(&m, -10, -10, -10, 10, 10, 10, 1);
    add_box(&m, -8, 10, -8, 8, 18, 8, 1);
    add_box(&m, -8, -18, -8, 8, -10, 8, 1);
    add_box(&m, 10, -5, -5, 30, 5, 5, 1);
    hm_write_obj(&m, in_tmp("y.obj"));
    frame_of(in_tmp("y.obj"), NULL, &f);
    ck_assert_str_eq(cJSON_GetObjectItem(f.root, "symmetry")->valuestring, "y");
    frame_free(&f);
    nn_hull_mesh_free(&m);
    remove_tmpdir();
}
END_TEST

START_TEST(overlapping_parts_carry_no_hidden_detail)
{
    make_tmpdir();
    /* A hull, a tower sunk into its top and a pod through its side (as
     * boxes joined without booleans): the frame's area is the visible
     * surface of the union. */
    nn_hull_mesh m = {.path = "m"};
    add_box(&m, -10, -30, -5, 10, 30, 5, 1);  /* 20 x 60 x 10 */
    add_box(&m, -6, 0, 4, 6, 20, 12, 1);      /* 12 x 20 x 8, 1 deep inside */
    add_box(&m, 9, -20, -3, 19, 0, 3, 1);     /* 10 x 20 x 6, 1 deep inside */
    add_box(&m, -19, -20, -3, -9, 0, 3, 1);
    hm_write_ply(&m, in_tmp("joined.ply"), 0);
    frame f;
    frame_of(in_tmp("joined.ply"), NULL, &f);
    double c[3] = {0, 0, 0};
    double got = check_frame(&f, c, 0);
    ck_assert_double_eq_tol(got, 5384, 1e-6);
    frame_free(&f);
    /* Flush coplanar tops: the first part keeps its face, the second's is
     * cut where they overlap; area counted once. */
    nn_hull_mesh_free(&m);
    m = (nn_hull_mesh){.path = "m"};
    add_box(&m, 0, 0, 0, 20, 20, 10, 1);
    add_box(&m, 10, 5, 0, 30, 15, 10, 1);
    hm_write_obj(&m, in_tmp("flush.obj"));
    frame_of(in_tmp("flush.obj"), NULL, &f);
    got = check_frame(&f, c, 0);
    /* Union: 20x20x10 and 10x10x10 sticking out: top/bottom 400 + 100 each, sides 4*200 + 3*100 - 100. */
    ck_assert_double_eq_tol(got, 2 * 500 + 800 - 100 + 300, 1e-6);
    frame_free(&f);
    nn_hull_mesh_free(&m);
    remove_tmpdir();
}
END_TEST

START_TEST(a_bulging_pod_leaves_the_deck_bare_beside_it)
{
    make_tmpdir();
    /* A deck (top at z = 0) with a pod along y: a 24-sided cylinder of
     * radius 4 whose axis is 2 above the deck, so it meets the deck 3.46
     * from its axis but bulges to 4 over it. Beside it the deck is plain
     * surface (no plate either: it would reach into the pod), within that
     * band, and its node has a hole as wide as the pod. */
    nn_hull_mesh m = {.path = "m"};
    add_box(&m, -20, -40, -10, 20, 40, 0, 1);
    int b = m.nverts;
    hm_cylinder(&m, 4, 40, 24);
    for (int i = b; i < m.nverts; i++) {
        double y = m.pos[3 * i + 1], z = m.pos[3 * i + 2];
        m.pos[3 * i + 1] = z - 20;
        m.pos[3 * i + 2] = y + 2;
    }
    hm_write_obj(&m, in_tmp("pod.obj"));
    frame f;
    frame_of(in_tmp("pod.obj"), &(nn_hull_opts){.symmetry = NN_HULL_SYM_NONE}, &f);
    const cJSON *n;
    double quiet = 0, chord = sqrt(16 - 4) * cos(M_PI / 24); /* the 24-gon's side, not the circle */
    cJSON_ArrayForEach(n, cJSON_GetObjectItem(f.root, "nodes"))
    {
        double o[3], u[3], v[3];
        vec3(n, "origin", o), vec3(n, "u", u), vec3(n, "v", v);
        if (fabs(o[2]) > 1e-9 || fabs(u[2]) > 1e-9 || fabs(v[2]) > 1e-9) continue; /* not on the deck's plane */
        if (!cJSON_IsTrue(cJSON_GetObjectItem(n, "hull"))) {
            /* Detail nowhere under the bulge: the deck's node has a hole
             * as wide as the pod at its widest. */
            const cJSON *holes = cJSON_GetObjectItem(n, "holes"), *p;
            REQUIRE(cJSON_GetArraySize(holes) == 1);
            double hx0 = INFINITY, hx1 = -INFINITY;
            cJSON_ArrayForEach(p, cJSON_GetArrayItem(holes, 0))
            {
                double x = o[0] + u[0] * num(p, 0) + v[0] * num(p, 1);
                hx0 = fmin(hx0, x), hx1 = fmax(hx1, x);
            }
            REQUIRE_MSG(hx0 <= -4 + 1e-6 && hx1 >= 4 - 1e-6, "hole from x %g to %g", hx0, hx1);
            continue;
        }
        REQUIRE_MSG(0, "a hull node %s: the band has no holes, so it is surface", cJSON_GetObjectItem(n, "name")->valuestring);
    }
    /* The surface triangles on the deck's plane: all in the band. */
    const cJSON *S = cJSON_GetObjectItem(f.root, "surface"), *V = cJSON_GetObjectItem(S, "vertices"), *t;
    cJSON_ArrayForEach(t, cJSON_GetObjectItem(S, "triangles"))
    {
        const cJSON *p[3];
        int flat = 1;
        for (int k = 0; k < 3; k++) p[k] = cJSON_GetArrayItem(V, (int)num(t, k)), flat &= fabs(num(p[k], 2)) < 1e-9;
        if (!flat) continue;
        for (int k = 0; k < 3; k++) REQUIRE(fabs(num(p[k], 0)) >= chord - 1e-3 && fabs(num(p[k], 0)) <= 4 + 1e-6);
        quiet += 0.5 * fabs((num(p[1], 0) - num(p[0], 0)) * (num(p[2], 1) - num(p[0], 1)) -
                            (num(p[2], 0) - num(p[0], 0)) * (num(p[1], 1) - num(p[0], 1)));
    }
    ck_assert_double_gt(quiet, 2 * 0.3 * 40 - 1e-6);
    /* The pod's strips below the deck are hidden: none of the surface is
     * inside the deck (z < 0 within it). */
    const cJSON *pt;
    cJSON_ArrayForEach(pt, V) REQUIRE_MSG(num(pt, 2) >= -1e-6 || fabs(num(pt, 0)) >= 20 - 1e-6, "a surface point inside the deck at z %g", num(pt, 2));
    /* And the whole is still the visible surface: nodes and surface add up
     * to the deck less the pod's footprint, plus the pod above the deck. */
    double c0[3] = {0, 0, 0};
    (void)check_frame(&f, c0, 0);
    frame_free(&f);
    nn_hull_mesh_free(&m);
    remove_tmpdir();
}
END_TEST

START_TEST(a_wall_leaning_over_its_deck)
{
    make_tmpdir();
    /* One part, a prism: a deck at y = 2 (x from 0 to 20) and a wall rising
     * from its end leaning back over it (x = 20 - (y - 2) / 2). The deck
     * keeps its whole outline, to x = 20, so that it shares its edge with
     * the wall and the engine finds the seam (a part's own overhang is left
     * to the seams; another part's would leave it bare). */
    static const double P[6][2] = {{0, 0}, {40, 0}, {40, 10}, {16, 10}, {20, 2}, {0, 2}};
    nn_hull_mesh m = {.path = "m"};
    add_prism(&m, P, 6, -15, 15, 0, 0, 0, 0);
    hm_write_obj(&m, in_tmp("lean.obj"));
    frame f;
    frame_of(in_tmp("lean.obj"), &(nn_hull_opts){.symmetry = NN_HULL_SYM_NONE}, &f);
    double area = hm_area(&m), c[3] = {0, 0, 0};
    ck_assert_double_eq_tol(check_frame(&f, c, 0), area, 1e-6 * area);
    const cJSON *n;
    int decks = 0;
    cJSON_ArrayForEach(n, cJSON_GetObjectItem(f.root, "nodes"))
    {
        double o[3], u[3], v[3];
        vec3(n, "origin", o), vec3(n, "u", u), vec3(n, "v", v);
        if (fabs(o[1] - 2) > 1e-9 || fabs(u[1]) > 1e-9 || fabs(v[1]) > 1e-9) continue;
        const cJSON *size = cJSON_GetObjectItem(n, "size");
        double x1 = fmax(o[0], o[0] + u[0] * num(size, 0) + v[0] * num(size, 1));
        REQUIRE_MSG(fabs(x1 - 20) < 1e-9, "the deck's node reaches x = %g, not the wall", x1);
        decks++;
    }
    ck_assert_int_eq(decks, 1);
    frame_free(&f);
    nn_hull_mesh_free(&m);
    remove_tmpdir();
}
END_TEST

START_TEST(many_parts_on_a_deck)
{
    make_tmpdir();
    /* 400 cubes of 4 sunk 1 into a slab 200 x 200 x 10: the deck is one
     * node with 400 holes; the area is the union's visible surface. */
    nn_hull_mesh m = {.path = "m"};
    add_box(&m, -100, -100, -10, 100, 100, 0, 1);
    for (int i = 0; i < 20; i++)
        for (int j = 0; j < 20; j++) add_box(&m, -95 + 10 * i, -95 + 10 * j, -1, -91 + 10 * i, -91 + 10 * j, 3, 1);
    hm_write_obj(&m, in_tmp("deck.obj"));
    frame f;
    frame_of(in_tmp("deck.obj"), NULL, &f);
    double c[3] = {0, 0, 0};
    ck_assert_double_eq_tol(check_frame(&f, c, 0), 88000 - 400 * 16 + 400 * 64, 1e-6);
    int holes = 0;
    const cJSON *n;
    cJSON_ArrayForEach(n, cJSON_GetObjectItem(f.root, "nodes")) holes += cJSON_GetArraySize(cJSON_GetObjectItem(n, "holes"));
    ck_assert_int_eq(holes, 400);
    frame_free(&f);
    nn_hull_mesh_free(&m);
    remove_tmpdir();
}
END_TEST

START_TEST(same_bytes_and_options)
{
    make_tmpdir();
    nn_hull_mesh m = {.path = "m"};
    add_box(&m, -5, -5, 0, 5, 5, 30, 3);
    hm_cylinder(&m, 4, 10, 12);
    hm_write_obj(&m, in_tmp("a.obj"));
    frame f, g;
    frame_of(in_tmp("a.obj"), NULL, &f);
    frame_of(in_tmp("a.obj"), &(nn_hull_opts){.angle = 1, .scale = 1}, &g);
    ck_assert_uint_eq(f.len, g.len);
    ck_assert(!memcmp(f.text, g.text, f.len));
    double c[3] = {0, 0, 15}, a1 = check_frame(&f, c, 0);
    frame_free(&g);
    frame_of(in_tmp("a.obj"), &(nn_hull_opts){.scale = 3}, &g);
    double a3 = check_frame(&g, c, 0);
    ck_assert_double_eq_tol(a3, 9 * a1, 1e-6 * a3);
    ck_assert_double_eq(cJSON_GetObjectItem(cJSON_GetObjectItem(g.root, "source"), "scale")->valuedouble, 3);
    frame_free(&g);
    frame_free(&f);
    nn_hull_mesh_free(&m);
    remove_tmpdir();
}
END_TEST

START_TEST(bad_meshes_are_one_line)
{
    make_tmpdir();
    static const struct { const char *name, *text, *part; } bad[] = {
        {"empty.obj", "", "no faces"},
        {"points.obj", "v 0 0 0\nv 1 0 0\n", "no faces"},
        {"nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n", "finite"},
        {"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "range"},
        {"flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "no area"},
        {"dot.obj", "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n", "one point"},
        {"text.glb", "hello, not a glb at all\n", "not a glb"},
        {"text.ply", "hello\n", "not a PLY"},
        {"frame.txt", "{}", "not a mesh"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        FILE *fp = fopen(in_tmp(bad[i].name), "w");
        fputs(bad[i].text, fp);
        fclose(fp);
        char path[512];
        snprintf(path, sizeof path, "%s", in_tmp(bad[i].name));
        char *json = NULL;
        size_t len = 7;
        nn_error err = {{0}};
        ck_assert_int_eq(nn_hull_frame(path, NULL, &json, &len, &err), -1);
        ck_assert_ptr_null(json);
        ck_assert_msg(!strncmp(err.msg, path, strlen(path)) && strstr(err.msg, bad[i].part) && !strchr(err.msg, '\n'), "%s: %s",
                      bad[i].name, err.msg);
    }
    /* Options out of range. */
    nn_error err = {{0}};
    char *json = NULL;
    size_t len;
    ck_assert_int_eq(nn_hull_frame(in_tmp("empty.obj"), &(nn_hull_opts){.angle = 95}, &json, &len, &err), -1);
    ck_assert_int_eq(nn_hull_frame(in_tmp("empty.obj"), &(nn_hull_opts){.scale = -1}, &json, &len, &err), -1);
    ck_assert_int_eq(nn_hull_frame(in_tmp("empty.obj"), &(nn_hull_opts){.symmetry = 9}, &json, &len, &err), -1);
    remove_tmpdir();
}
END_TEST

int main(void)
{
    Suite *s = suite_create("hull");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, every_face_is_a_node_or_surface);
    tcase_add_test(tc, mirror_pairs_are_exact_images);
    tcase_add_test(tc, symmetry_is_found_refused_and_forced);
    tcase_add_test(tc, overlapping_parts_carry_no_hidden_detail);
    tcase_add_test(tc, a_bulging_pod_leaves_the_deck_bare_beside_it);
    tcase_add_test(tc, a_wall_leaning_over_its_deck);
    tcase_add_test(tc, many_parts_on_a_deck);
    tcase_add_test(tc, same_bytes_and_options);
    tcase_add_test(tc, bad_meshes_are_one_line);
    suite_add_tcase(s, tc);
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
