/* nn_frame: the ship's frame as loaded from a frame file (format in DESIGN.md).
 *
 * Owns: parsing (cJSON), validation with one-line messages, bisection of nodes cut
 * by the symmetry plane, mirror pairing by geometry, and seams (shared edges with
 * their dihedral angle). The frame is immutable once loaded and may be read from
 * any number of threads. */
#ifndef NN_FRAME_H
#define NN_FRAME_H

#include <stddef.h>

#include "nn_error.h"
#include "nn_vec.h"

struct cJSON;
struct nn_poly;

#define NN_FRAME_VERSION 2 /* the newest version read; 1 is read too */

/* The most vertices, and triangles, a frame's "surface" may hold. */
#define NN_FRAME_SURFACE_MAX 4194304

enum nn_symmetry { NN_SYM_NONE = -1, NN_SYM_X = 0, NN_SYM_Y = 1, NN_SYM_Z = 2 };

typedef struct nn_node {
    char *name;           /* unique in the frame; halves get "<name>+x" / "<name>-x" */
    int src_index;        /* index of the node in the file's "nodes" array */
    int half;             /* 0 whole; +1 / -1 the half on the positive / negative side */
    nn_vec3 origin;       /* a corner, world space */
    nn_vec3 u, v;         /* unit edge directions, perpendicular */
    nn_vec3 n;            /* u x v: the side detail grows on */
    double size[2];       /* extent along u, along v; both > 0 */
    int partner;          /* index in nn_frame.nodes of the mirror image, or -1 */
    int primary;          /* 1 unless this node is the second of a pair (partner < own index) */
    /* For a paired node: the map from this node's local (s, t) to the partner's
     * local (s', t') that takes a point to its mirror image:
     *   s' = m[0] s + m[1] t + m[2],  t' = m[3] s + m[4] t + m[5]. */
    double mirror_map[6];
    char **tags;          /* strings, ntags of them */
    int ntags;
    struct cJSON *params; /* a JSON object (owned), or NULL when the node has none */
    /* Version 2: the node's outline in its (s, t), an nn_poly (nn_clip.h) of
     * outer rings counter-clockwise each followed by its holes clockwise; NULL
     * for a plain rectangle. One outer ring as read; a half or a tile may hold
     * several. Owned. */
    struct nn_poly *outline;
    int hull_only;        /* "hull": true — plates over the outline, nothing grown */
} nn_node;

typedef struct nn_seam {
    int a, b;             /* node indices, a < b */
    nn_vec3 p0, p1;       /* world end points of the shared segment */
    double a_seg[4];      /* the segment in a's local coords: s0, t0, s1, t1 */
    double b_seg[4];      /* the same segment in b's local coords */
    /* Dihedral angle in degrees measured through the detail side: 180 flat,
     * below 180 a valley (detail on both sides would collide), above 180 a ridge. */
    double angle;
} nn_seam;

typedef struct nn_frame {
    char *path;           /* as given to the loader, for messages */
    char *name;           /* the frame's "name", or the file's base name without it */
    int symmetry;         /* enum nn_symmetry */
    nn_node *nodes;
    int nnodes;
    nn_seam *seams;
    int nseams;
    int version;          /* the file's nurnie_frame: 1 or 2 */
    double symmetry_at;   /* the mirror plane is axis = symmetry_at (0 in version 1) */
    struct cJSON *source; /* the file's "source" object (owned), or NULL */
    double *surface_xyz;  /* "surface": 3 per vertex */
    unsigned *surface_tri; /* 3 per triangle, 0-based, counter-clockwise from outside */
    size_t surface_nverts, surface_ntris;
} nn_frame;

/* Loads and validates a frame file. On failure returns NULL and sets err to one
 * line: "<path>:<line>:<col>: <what>" for JSON syntax, and
 * "<path>: node 3 'wing': <field>: <what>" for content. */
nn_frame *nn_frame_load(const char *path, nn_error *err);

/* A frame file's text, read with the loader's checks (size cap, not a
 * folder), NUL-terminated and malloc'd. 0, or -1 with err set. */
int nn_frame_read(const char *path, char **text, size_t *len, nn_error *err);

/* The same from memory; `path` is used in messages only. */
nn_frame *nn_frame_parse(const char *text, size_t len, const char *path, nn_error *err);

void nn_frame_free(nn_frame *f);

/* Index of the node with that name, or -1. */
int nn_frame_find(const nn_frame *f, const char *name);

/* World position of a node-local point (s along u, t along v, h along n). */
nn_vec3 nn_node_point(const nn_node *n, double s, double t, double h);

#endif
