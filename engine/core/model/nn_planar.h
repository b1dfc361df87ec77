/* nn_planar: the planar map (a doubly-connected edge list) that a node's
 * sub-panels induce, and the pipe network routed over its edges (paper §3.5).
 *
 * The panels are non-overlapping axis-aligned rectangles tiling a rectangle;
 * T junctions split edges properly, so every vertex where segments meet is a
 * vertex of the map. Edges separating connected geometry (a cuboid and its
 * wedge) can be excluded: they stay in the map but pipes never run along them.
 *
 * The network: from one source edge to several destination edges, a modified
 * Dijkstra in which an edge costs its length plus `bend_penalty` where the path
 * turns, so pipes run straight; destinations are traced back to the source, so
 * paths to nearby destinations share a trunk and branch as late as possible. */
#ifndef NN_PLANAR_H
#define NN_PLANAR_H

#include <stddef.h>

#include "nn_error.h"
#include "nn_rect.h"

typedef struct nn_half {
    int origin;    /* vertex the half-edge leaves */
    int twin;      /* the opposite half-edge */
    int next;      /* the next half-edge around the same face (counter-clockwise faces) */
    int prev;
    int face;      /* face index; 0 is the unbounded outer face */
    int edge;      /* the undirected edge it belongs to */
} nn_half;

typedef struct nn_planar {
    double *vx, *vy;   /* vertex positions */
    int nverts;
    nn_half *half;     /* half-edges 2e and 2e+1 are twins of edge e */
    int nedges;
    int nfaces;        /* including the outer face 0; inner faces are the panels */
    int *panel_face;   /* face of each input panel (nfaces - 1 of them): panel i is face i + 1 */
    int *face_half;    /* per face, one half-edge of its cycle (to walk a face's boundary) */
    unsigned char *excluded; /* per edge */
} nn_planar;

/* Builds the map of n panels. O(n log n). Coordinates closer than 1e-9 of the
 * layout's size are one coordinate. NULL with err set for bad input (n < 1,
 * non-finite, empty or inverted rectangles, panels that overlap or leave a gap
 * in their bounding rectangle) or out of memory. */
nn_planar *nn_planar_build(const nn_rect *panels, int n, nn_error *err);
void nn_planar_free(nn_planar *m);

/* Excludes every map edge lying along the segment shared by panels a and b
 * (0-based; nothing when they do not touch). The map knows its panels' faces,
 * so panels may be NULL; it is kept for the callers that hold them. */
void nn_planar_exclude_between(nn_planar *m, const nn_rect *panels, int a, int b);

typedef struct nn_pipe_path {
    int *verts;        /* vertex indices from the source to a destination */
    int n;
} nn_pipe_path;

typedef struct nn_pipe_tree {
    nn_pipe_path *paths;  /* one per destination, in the order given; n = 0 if unreachable */
    int npaths;           /* = ndest */
    int *parent;          /* per vertex: the vertex before it on its cheapest route, or -1 */
    double *cost;         /* per vertex: the cost of its cheapest route (INFINITY if not reached) */
} nn_pipe_tree;

/* The spanning tree from the source edge (both its end vertices are roots) and
 * the paths to each destination edge (to the cheaper of its end vertices).
 * The search runs over (vertex, arriving direction) states, so costs are exact
 * with the bend penalty; the pipe leaves the source edge along its own line.
 * Each path is traced back through those states until it meets a vertex an
 * earlier path already uses, and follows that path from there: the paths form
 * a tree (a forest rooted at the two source vertices) and branch as late as
 * possible. With bend_penalty 0 every path is a shortest path; with a penalty a
 * later path may pay extra bends for joining the trunk. NULL with err set on
 * bad input (edge index out of range, negative or non-finite penalty). */
nn_pipe_tree *nn_planar_pipe_tree(const nn_planar *m, int source_edge, const int *dest_edges, int ndest,
                                  double bend_penalty, nn_error *err);
void nn_pipe_tree_free(nn_pipe_tree *t);

#endif
