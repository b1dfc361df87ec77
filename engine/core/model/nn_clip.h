/* nn_clip: polygons in a node's (s, t) plane and the booleans and offsets
 * on them, over Clipper (Debian's libpolyclipping, the engine's second C++
 * file).
 *
 * Owns: nn_poly, a set of rings (outer rings counter-clockwise, holes
 * clockwise, filled by the non-zero rule), and the conversion to and from
 * Clipper's integer coordinates: a point (s, t) is held as the integers
 * round(s / quantum), round(t / quantum). A result of nn_clip lists each outer
 * ring followed by its holes, so that nn_poly_group splits it into polygons
 * with holes (what a triangulation takes). */
#ifndef NN_CLIP_H
#define NN_CLIP_H

#include <stddef.h>

/* The quantum when a caller passes 0: a millionth of a frame unit. */
#define NN_CLIP_QUANTUM 1e-6

typedef struct nn_poly {
    double *xy;        /* s, t per point; every ring's points one after another */
    size_t npts, cap_pts;
    size_t *ring_end;  /* per ring: the index (in points) one past its last point */
    int nrings, cap_rings;
} nn_poly;

enum nn_clip_op {
    NN_CLIP_AND = 0,   /* intersection */
    NN_CLIP_OR = 1,    /* union */
    NN_CLIP_MINUS = 2, /* a less b */
    NN_CLIP_XOR = 3,
};

/* An nn_poly is zero-initialised to be empty ({0}); free it with nn_poly_free. */
void nn_poly_free(nn_poly *p);
void nn_poly_clear(nn_poly *p); /* empty, keeping its memory */
/* Appends a ring of n points (2n doubles), as given. 0, or -1 out of memory. */
int nn_poly_add_ring(nn_poly *p, const double *xy, size_t n);
/* Appends the rectangle [s0, s1] x [t0, t1] as a counter-clockwise ring. */
int nn_poly_add_rect(nn_poly *p, double s0, double t0, double s1, double t1);
int nn_poly_copy(nn_poly *dst, const nn_poly *src); /* dst replaced */

size_t nn_poly_ring_start(const nn_poly *p, int ring);
size_t nn_poly_ring_count(const nn_poly *p, int ring);
/* The signed area of one ring (positive counter-clockwise), and the
 * sum over all rings (the area covered, for a well-formed set). */
double nn_poly_ring_area(const nn_poly *p, int ring);
double nn_poly_area(const nn_poly *p);
/* The ring one past the last hole of the outer ring `first` (a result of
 * nn_clip: an outer ring is followed by its holes). */
int nn_poly_group_end(const nn_poly *p, int first);
/* Reverses ring `ring` in place (to turn a clockwise outline round). */
void nn_poly_reverse_ring(nn_poly *p, int ring);

/* out = a op b, by the non-zero rule; rings made counter-clockwise outside and
 * clockwise for holes, each outer ring followed by its holes. `out` may not be
 * a or b. quantum 0 is NN_CLIP_QUANTUM. 0, or -1 when out of memory or a
 * coordinate is too large for the quantum (|s / quantum| >= 2^62). */
int nn_clip(const nn_poly *a, const nn_poly *b, enum nn_clip_op op, double quantum, nn_poly *out);

/* out = a grown by delta (shrunk when negative), with mitred corners (limit
 * 2), grouped as nn_clip groups its results. 0, or -1 as for nn_clip. */
int nn_clip_offset(const nn_poly *a, double delta, double quantum, nn_poly *out);

#endif
