// nn_clip: the booleans and offsets of nn_clip.h, over Clipper 6.
//
// Clipper works on 64-bit integers and throws on coordinates out of its range
// and on allocation failure; every entry point catches, so no exception ever
// crosses into C.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>

#include <polyclipping/clipper.hpp>

extern "C" {
#include "nn_clip.h"
}

using ClipperLib::cInt;
using ClipperLib::IntPoint;
using ClipperLib::Path;
using ClipperLib::Paths;
using ClipperLib::PolyNode;
using ClipperLib::PolyTree;

namespace {

// Clipper's own limit is 2^62 - 1 (hiRange); beyond it, it throws.
const double LIMIT = 4.0e18;

double quantum_of(double q) { return q > 0 ? q : NN_CLIP_QUANTUM; }

bool to_paths(const nn_poly *p, double q, Paths &out)
{
    out.clear();
    if (!p) return true;
    out.resize((size_t)p->nrings);
    for (int r = 0; r < p->nrings; r++) {
        size_t a = nn_poly_ring_start(p, r), n = nn_poly_ring_count(p, r);
        Path &path = out[(size_t)r];
        path.reserve(n);
        for (size_t i = a; i < a + n; i++) {
            double s = p->xy[2 * i] / q, t = p->xy[2 * i + 1] / q;
            if (!(std::fabs(s) < LIMIT && std::fabs(t) < LIMIT)) return false;
            path.push_back(IntPoint((cInt)std::llround(s), (cInt)std::llround(t)));
        }
    }
    return true;
}

int add_path(nn_poly *out, const Path &path, double q, bool reverse)
{
    size_t n = path.size();
    double *xy = (double *)std::malloc(2 * n * sizeof *xy);
    if (!xy) return -1;
    for (size_t i = 0; i < n; i++) {
        const IntPoint &pt = path[reverse ? n - 1 - i : i];
        xy[2 * i] = (double)pt.X * q;
        xy[2 * i + 1] = (double)pt.Y * q;
    }
    int rc = nn_poly_add_ring(out, xy, n);
    std::free(xy);
    return rc;
}

// An outer ring, then its holes; then the islands inside those holes, in turn.
int add_tree(nn_poly *out, const PolyNode &outer, double q)
{
    if (outer.Contour.size() >= 3) {
        bool ccw = ClipperLib::Orientation(outer.Contour);
        if (add_path(out, outer.Contour, q, !ccw) != 0) return -1;
        for (const PolyNode *hole : outer.Childs) {
            if (hole->Contour.size() < 3) continue;
            bool hccw = ClipperLib::Orientation(hole->Contour);
            if (add_path(out, hole->Contour, q, hccw) != 0) return -1;
        }
    }
    for (const PolyNode *hole : outer.Childs)
        for (const PolyNode *island : hole->Childs)
            if (add_tree(out, *island, q) != 0) return -1;
    return 0;
}

int from_tree(const PolyTree &tree, double q, nn_poly *out)
{
    nn_poly_clear(out);
    for (const PolyNode *outer : tree.Childs)
        if (add_tree(out, *outer, q) != 0) return -1;
    return 0;
}

} // namespace

extern "C" {

void nn_poly_free(nn_poly *p)
{
    if (!p) return;
    std::free(p->xy);
    std::free(p->ring_end);
    std::memset(p, 0, sizeof *p);
}

void nn_poly_clear(nn_poly *p)
{
    p->npts = 0;
    p->nrings = 0;
}

int nn_poly_add_ring(nn_poly *p, const double *xy, size_t n)
{
    if (p->npts + n > p->cap_pts) {
        size_t cap = p->cap_pts ? 2 * p->cap_pts : 16;
        while (cap < p->npts + n) cap *= 2;
        double *grown = (double *)std::realloc(p->xy, 2 * cap * sizeof *grown);
        if (!grown) return -1;
        p->xy = grown;
        p->cap_pts = cap;
    }
    if (p->nrings == p->cap_rings) {
        int cap = p->cap_rings ? 2 * p->cap_rings : 4;
        size_t *grown = (size_t *)std::realloc(p->ring_end, (size_t)cap * sizeof *grown);
        if (!grown) return -1;
        p->ring_end = grown;
        p->cap_rings = cap;
    }
    if (n) std::memcpy(p->xy + 2 * p->npts, xy, 2 * n * sizeof *xy);
    p->npts += n;
    p->ring_end[p->nrings++] = p->npts;
    return 0;
}

int nn_poly_add_rect(nn_poly *p, double s0, double t0, double s1, double t1)
{
    const double xy[8] = {s0, t0, s1, t0, s1, t1, s0, t1};
    return nn_poly_add_ring(p, xy, 4);
}

int nn_poly_copy(nn_poly *dst, const nn_poly *src)
{
    nn_poly_clear(dst);
    for (int r = 0; r < src->nrings; r++)
        if (nn_poly_add_ring(dst, src->xy + 2 * nn_poly_ring_start(src, r), nn_poly_ring_count(src, r)) != 0)
            return -1;
    return 0;
}

size_t nn_poly_ring_start(const nn_poly *p, int ring) { return ring > 0 ? p->ring_end[ring - 1] : 0; }

size_t nn_poly_ring_count(const nn_poly *p, int ring) { return p->ring_end[ring] - nn_poly_ring_start(p, ring); }

double nn_poly_ring_area(const nn_poly *p, int ring)
{
    size_t a = nn_poly_ring_start(p, ring), n = nn_poly_ring_count(p, ring);
    if (n < 3) return 0;
    // About the first point, so that far-off coordinates lose no precision.
    double s0 = p->xy[2 * a], t0 = p->xy[2 * a + 1], sum = 0;
    for (size_t i = 1; i + 1 < n; i++) {
        const double *b = p->xy + 2 * (a + i), *c = b + 2;
        sum += (b[0] - s0) * (c[1] - t0) - (c[0] - s0) * (b[1] - t0);
    }
    return 0.5 * sum;
}

double nn_poly_area(const nn_poly *p)
{
    double sum = 0;
    for (int r = 0; r < p->nrings; r++) sum += nn_poly_ring_area(p, r);
    return sum;
}

int nn_poly_group_end(const nn_poly *p, int first)
{
    int r = first + 1;
    while (r < p->nrings && nn_poly_ring_area(p, r) < 0) r++;
    return r;
}

void nn_poly_reverse_ring(nn_poly *p, int ring)
{
    size_t a = nn_poly_ring_start(p, ring), n = nn_poly_ring_count(p, ring);
    for (size_t i = 0, j = n ? n - 1 : 0; i < j; i++, j--) {
        double *x = p->xy + 2 * (a + i), *y = p->xy + 2 * (a + j);
        double s = x[0], t = x[1];
        x[0] = y[0], x[1] = y[1];
        y[0] = s, y[1] = t;
    }
}

int nn_clip(const nn_poly *a, const nn_poly *b, enum nn_clip_op op, double quantum, nn_poly *out)
{
    static const ClipperLib::ClipType types[] = {ClipperLib::ctIntersection, ClipperLib::ctUnion,
                                                 ClipperLib::ctDifference, ClipperLib::ctXor};
    double q = quantum_of(quantum);
    try {
        Paths pa, pb;
        if (!to_paths(a, q, pa) || !to_paths(b, q, pb)) return -1;
        ClipperLib::Clipper c;
        c.AddPaths(pa, ClipperLib::ptSubject, true);
        c.AddPaths(pb, ClipperLib::ptClip, true);
        PolyTree tree;
        if (!c.Execute(types[op], tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero)) return -1;
        return from_tree(tree, q, out);
    } catch (...) {
        return -1;
    }
}

int nn_clip_offset(const nn_poly *a, double delta, double quantum, nn_poly *out)
{
    double q = quantum_of(quantum);
    try {
        Paths pa;
        if (!to_paths(a, q, pa)) return -1;
        ClipperLib::ClipperOffset co(2.0);
        co.AddPaths(pa, ClipperLib::jtMiter, ClipperLib::etClosedPolygon);
        PolyTree tree;
        co.Execute(tree, delta / q);
        return from_tree(tree, q, out);
    } catch (...) {
        return -1;
    }
}

} // extern "C"
