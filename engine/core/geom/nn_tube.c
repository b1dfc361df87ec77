#include "nn_tube.h"

#include <math.h>
#include <stdlib.h>

#define NN_PI 3.14159265358979323846
/* Points this close (relative to the radius) are one point: a stretch shorter
 * than that has no direction worth trusting. */
#define DUP_EPS 1e-9
/* A joint turning less than this (|sin| of the turn) is left out: its ring
 * would sit in the middle of a straight stretch. */
#define COLLINEAR_EPS 1e-9

typedef struct pt2 {
    double s, t;
} pt2;

/* ---- plane geometry ------------------------------------------------------ */

static pt2 p2(double s, double t) { pt2 p = {s, t}; return p; }
static pt2 p2_sub(pt2 a, pt2 b) { return p2(a.s - b.s, a.t - b.t); }
static double p2_len(pt2 a) { return hypot(a.s, a.t); }
static double p2_dot(pt2 a, pt2 b) { return a.s * b.s + a.t * b.t; }
static double p2_cross(pt2 a, pt2 b) { return a.s * b.t - a.t * b.s; }
static pt2 p2_unit(pt2 a) { double l = p2_len(a); return p2(a.s / l, a.t / l); }
/* The left of a direction: with it and +h the ring's plane, right-handed. */
static pt2 p2_left(pt2 d) { return p2(-d.t, d.s); }

static pt2 dir(const pt2 *p, int i) { return p2_unit(p2_sub(p[i + 1], p[i])); }

/* tan(turn / 2) of the joint at p[i], signed (positive turning left): how far
 * along the path the mitre moves a wall line per unit of lateral offset. */
static double half_turn_tan(const pt2 *p, int i)
{
    pt2 a = dir(p, i - 1), b = dir(p, i);
    return p2_cross(a, b) / (1 + p2_dot(a, b));
}

/* ---- building with rollback ---------------------------------------------- */

typedef struct tube_build {
    nn_mesh *m;
    size_t nverts, nindex, nfaces; /* what to roll back to */
    int material, failed;
    int n;                         /* vertices per ring */
    double h, r;
} tube_build;

static long tvert(tube_build *b, double s, double t, double h)
{
    long i = b->failed ? -1 : nn_mesh_vertex(b->m, s, t, h);
    if (i < 0) b->failed = 1;
    return i;
}

static void tface(tube_build *b, int count, long i0, long i1, long i2, long i3)
{
    long idx[4] = {i0, i1, i2, i3};
    if (!b->failed && nn_mesh_face(b->m, b->material, count, idx)) b->failed = 1;
}

/* A ring around c: vertex k at r (cos a * scale * across + sin a * up). For a
 * mitre `across` is the bisector and scale 1 / cos(turn / 2). */
static long tring(tube_build *b, pt2 c, pt2 across, double scale)
{
    long first = -1;
    for (int k = 0; k < b->n; k++) {
        double a = 2 * NN_PI * k / b->n;
        double x = b->r * cos(a) * scale;
        long i = tvert(b, c.s + x * across.s, c.t + x * across.t, b->h + b->r * sin(a));
        if (k == 0) first = i;
    }
    return first;
}

/* Quads from ring a to the next ring c along the path: (a_k, a_k+1) runs
 * counter-clockwise about the direction of travel, so the normal is outward. */
static void twalls(tube_build *b, long a, long c)
{
    for (long k = 0; k < b->n; k++) {
        long k1 = (k + 1) % b->n;
        tface(b, 4, a + k, a + k1, c + k1, c + k);
    }
}

/* A fan about the cap's centre; the start cap faces back along the path. */
static void tcap(tube_build *b, long centre, long ring, int at_end)
{
    for (long k = 0; k < b->n; k++) {
        long k1 = (k + 1) % b->n;
        if (at_end) tface(b, 3, centre, ring + k, ring + k1, -1);
        else tface(b, 3, centre, ring + k1, ring + k, -1);
    }
}

static int tfinish(tube_build *b, const char *what, nn_error *err)
{
    if (!b->failed) return 0;
    b->m->nverts = b->nverts;
    b->m->nindex = b->nindex;
    b->m->nfaces = b->nfaces;
    return nn_error_set(err, "%s: a vertex is beyond float range, the mesh is full or out of memory",
                        what);
}

/* The rings (ends perpendicular, joints mitred), walls and caps of a checked
 * path of n >= 2 points with no collinear joints. */
static int emit_tube(nn_mesh *m, const pt2 *p, int n, double h, double r, int segments,
                     int material, const char *what, nn_error *err)
{
    tube_build b = {m, m->nverts, m->nindex, m->nfaces, material, 0, segments, h, r};
    long prev = tring(&b, p[0], p2_left(dir(p, 0)), 1);
    long first = prev;
    for (int i = 1; i < n; i++) {
        long cur;
        if (i == n - 1) {
            cur = tring(&b, p[i], p2_left(dir(p, i - 1)), 1);
        } else {
            pt2 win = p2_left(dir(p, i - 1)), wout = p2_left(dir(p, i));
            pt2 across = p2_unit(p2(win.s + wout.s, win.t + wout.t));
            cur = tring(&b, p[i], across, 1 / p2_dot(across, win));
        }
        twalls(&b, prev, cur);
        prev = cur;
    }
    long c0 = tvert(&b, p[0].s, p[0].t, h), c1 = tvert(&b, p[n - 1].s, p[n - 1].t, h);
    tcap(&b, c0, first, 0);
    tcap(&b, c1, prev, 1);
    return tfinish(&b, what, err);
}

/* ---- validation ---------------------------------------------------------- */

static int check_common(const nn_mesh *m, const char *what, double height, double radius,
                        int segments, int material, nn_error *err)
{
    if (!isfinite(height)) return nn_error_set(err, "%s: height must be finite, got %g", what, height);
    if (!isfinite(radius) || radius <= 0)
        return nn_error_set(err, "%s: radius must be a positive finite number, got %g", what, radius);
    if (segments < NN_TUBE_SEGMENTS_MIN || segments > NN_TUBE_SEGMENTS_MAX)
        return nn_error_set(err, "%s: segments must be %d..%d, got %d", what, NN_TUBE_SEGMENTS_MIN,
                            NN_TUBE_SEGMENTS_MAX, segments);
    if (material < 0 || material >= m->nmaterials)
        return nn_error_set(err, "%s: material %d is not one of this mesh's %d materials", what,
                            material, m->nmaterials);
    return 0;
}

/* Copies the points, dropping repeats and then joints that do not turn;
 * returns how many are left. The array may be shorter than npts afterwards. */
static int clean_path(const double *pts, int npts, double radius, pt2 *out)
{
    int n = 0;
    for (int i = 0; i < npts; i++) {
        pt2 q = p2(pts[2 * i], pts[2 * i + 1]);
        if (n > 0 && p2_len(p2_sub(q, out[n - 1])) <= DUP_EPS * radius) continue;
        out[n++] = q;
    }
    if (n < 3) return n;
    int k = 1; /* out[0..k-1] are kept; out[i] is next, out[i + 1] not yet moved */
    for (int i = 1; i < n - 1; i++) {
        pt2 a = p2_unit(p2_sub(out[i], out[k - 1])), c = p2_unit(p2_sub(out[i + 1], out[i]));
        if (fabs(p2_cross(a, c)) < COLLINEAR_EPS && p2_dot(a, c) > 0) continue;
        out[k++] = out[i];
    }
    out[k++] = out[n - 1];
    return k;
}

/* Turns no sharper than the limit, and each stretch long enough that the two
 * mitres at its ends do not cross inside it (the walls would fold over). */
static int check_path(const pt2 *p, int n, double radius, nn_error *err)
{
    double cos_max = cos(NN_TUBE_MAX_TURN_DEG * NN_PI / 180);
    for (int i = 1; i < n - 1; i++) {
        double c = p2_dot(dir(p, i - 1), dir(p, i));
        if (c <= cos_max)
            return nn_error_set(err, "tube: the turn at (%g, %g) is %.1f degrees; at most %g allowed",
                                p[i].s, p[i].t, acos(fmax(-1, c)) * 180 / NN_PI,
                                NN_TUBE_MAX_TURN_DEG);
    }
    for (int i = 0; i < n - 1; i++) {
        double t0 = i > 0 ? half_turn_tan(p, i) : 0, t1 = i + 1 < n - 1 ? half_turn_tan(p, i + 1) : 0;
        double len = p2_len(p2_sub(p[i + 1], p[i])), need = radius * fabs(t0 + t1);
        if (len <= need)
            return nn_error_set(err, "tube: the stretch from (%g, %g) to (%g, %g) is %g long; its "
                                "mitres at radius %g need more than %g", p[i].s, p[i].t,
                                p[i + 1].s, p[i + 1].t, len, radius, need);
    }
    return 0;
}

static int check_points(const double *pts, int npts, nn_error *err)
{
    if (npts < 2 || !pts) return nn_error_set(err, "tube: a path needs at least 2 points, got %d", npts);
    for (int i = 0; i < 2 * npts; i++)
        if (!isfinite(pts[i]))
            return nn_error_set(err, "tube: point %d has a non-finite coordinate", i / 2 + 1);
    return 0;
}

/* ---- the primitives ------------------------------------------------------ */

int nn_mesh_tube(nn_mesh *m, const double *pts, int npts, double height, double radius,
                 int segments, int material, nn_error *err)
{
    if (check_common(m, "tube", height, radius, segments, material, err)) return -1;
    if (check_points(pts, npts, err)) return -1;
    pt2 *p = malloc((size_t)npts * sizeof *p);
    if (!p) return nn_error_set(err, "tube: out of memory");
    int n = clean_path(pts, npts, radius, p);
    int rc;
    if (n < 2) rc = nn_error_set(err, "tube: a path needs at least 2 distinct points, got %d", n);
    else if (check_path(p, n, radius, err)) rc = -1;
    else rc = emit_tube(m, p, n, height, radius, segments, material, "tube", err);
    free(p);
    return rc;
}

int nn_mesh_collar(nn_mesh *m, double s, double t, double dir_s, double dir_t, double height,
                   double radius, double length, int segments, int material, nn_error *err)
{
    const char *what = "collar";
    if (check_common(m, what, height, radius, segments, material, err)) return -1;
    if (!isfinite(s) || !isfinite(t))
        return nn_error_set(err, "%s: centre must be finite, got (%g, %g)", what, s, t);
    double dl = hypot(dir_s, dir_t);
    if (!isfinite(dl) || dl == 0)
        return nn_error_set(err, "%s: direction must be finite and not zero, got (%g, %g)", what,
                            dir_s, dir_t);
    if (!isfinite(length) || length <= 0)
        return nn_error_set(err, "%s: length must be a positive finite number, got %g", what, length);
    double hs = 0.5 * length * dir_s / dl, ht = 0.5 * length * dir_t / dl;
    pt2 p[2] = {p2(s - hs, t - ht), p2(s + hs, t + ht)};
    /* A length lost to rounding against a far-off centre would leave no direction. */
    if (p2_len(p2_sub(p[1], p[0])) <= DUP_EPS * radius)
        return nn_error_set(err, "%s: length %g vanishes at (%g, %g)", what, length, s, t);
    return emit_tube(m, p, 2, height, radius, segments, material, what, err);
}
