/* nn_mesh: a mesh chunk (one per node of a job) and the paper's primitives.
 *
 * Owns: vertex and face storage, the node-local -> world transform applied as
 * vertices are added, winding that stays outward under a mirroring transform,
 * material names interned per chunk, and the primitives (plate, cuboid, wedge,
 * cylinder, cone, pyramid) built on a node-local footprint rectangle.
 *
 * Node-local coordinates: s along the node's u, t along v, h along n = u x v
 * (the detail side). Faces are triangles or quads wound counter-clockwise seen
 * from outside. Primitives are open at the bottom: they stand on the hull.
 *
 * Texture coordinates cost no storage but a byte per face: each face keeps a
 * projection (nn_uv_proj), chosen as it is added, and the writers compute the
 * UVs from the positions (nn_uv.h). Plates are projected onto the node's plane
 * (s, t); every other face by box projection, onto the local plane across the
 * dominant axis of its normal.
 *
 * Every solid (a primitive but the plate, or a kitbash part) is also noted as
 * placed — its shape, footprint, height range, material and run of faces — so
 * that a writer can keep it as an instance of one unit shape (nn_proto.h)
 * instead of as its faces. */
#ifndef NN_MESH_H
#define NN_MESH_H

#include <stddef.h>
#include <stdint.h>

#include "nn_error.h"
#include "nn_frame.h"
#include "nn_rect.h"
#include "nn_vec.h"

/* Local -> world: p = o + s u + t v + h n. `flip` is set when the basis is
 * left-handed (a mirror image), so faces are re-wound to stay outward. */
typedef struct nn_xform {
    nn_vec3 o, u, v, n;
    int flip;
} nn_xform;

/* The node's own transform; with `mirror_axis` >= 0 its mirror image across that
 * plane (for emitting a partner's geometry in the primary's coordinates). */
nn_xform nn_xform_node(const nn_node *node, int mirror_axis);

enum nn_side { NN_SIDE_U0 = 0, NN_SIDE_U1 = 1, NN_SIDE_V0 = 2, NN_SIDE_V1 = 3 };

/* How a face's texture coordinates are projected from node-local coordinates:
 * across the axis its outward normal is closest to, with that axis's sign, so
 * that seen from outside the texture is never mirrored (nn_uv.h has the maps).
 * NN_UV_AUTO, when adding a face, picks by the face's normal. */
enum nn_uv_proj {
    NN_UV_POS_S = 0, NN_UV_NEG_S = 1, NN_UV_POS_T = 2, NN_UV_NEG_T = 3,
    NN_UV_POS_H = 4, NN_UV_NEG_H = 5, NN_UV_PROJS = 6, NN_UV_AUTO = 255
};

typedef struct nn_face {
    uint32_t first;    /* into nn_mesh.index */
    uint8_t count;     /* 3 or 4 */
    uint8_t uv;        /* enum nn_uv_proj, never NN_UV_AUTO */
    uint16_t material; /* into nn_mesh.materials */
} nn_face;

enum nn_solid_kind {
    NN_SOLID_CUBOID = 0, NN_SOLID_WEDGE, NN_SOLID_CYLINDER, NN_SOLID_CONE, NN_SOLID_PYRAMID, NN_SOLID_PART
};

/* A solid as placed: its faces are first_face .. first_face + nfaces - 1, and
 * they are its shape's unit faces (the shape built on the footprint [0, 1]^2
 * from height 0 to 1) stretched onto r, from base to base + height. */
typedef struct nn_solid {
    const struct nn_part *part; /* NN_SOLID_PART's part, else NULL */
    nn_rect r;
    double base, height;
    uint32_t first_face, nfaces;
    uint16_t material;
    uint16_t param; /* a wedge's high side, a cylinder's or cone's segments, else 0 */
    uint8_t kind;   /* enum nn_solid_kind */
} nn_solid;

/* A socket: a named point where a game attaches a thruster, a light or a
 * turret, with the way it faces and its size; world space, as the vertices.
 * A style says where (mesh:socket); the glb writer makes it an empty node. */
#define NN_SOCKET_KIND 32
typedef struct nn_socket {
    char kind[NN_SOCKET_KIND]; /* a word: engine, window, hardpoint, ... */
    float pos[3], dir[3];      /* dir a unit vector */
    float size;
} nn_socket;

typedef struct nn_mesh {
    char *name;        /* the OBJ object name */
    nn_xform xf;
    float *pos;        /* xyz per vertex, world space */
    size_t nverts, cap_verts;
    uint32_t *index;
    size_t nindex, cap_index;
    nn_face *faces;
    size_t nfaces, cap_faces;
    char **materials;
    size_t *shapes;    /* per material: how many shapes were made of it */
    int nmaterials;
    float (*colors)[4]; /* per material: a colour of the style's own (rgb, and 1 when set), or NULL */
    int ncolors;        /* entries in colors (they trail nmaterials until a colour is set) */
    nn_solid *solids;   /* in the order they were placed */
    size_t nsolids, cap_solids;
    struct nn_lod *lod; /* the faces' levels of detail (nn_lod.h); NULL: every face at every level */
    nn_socket *sockets; /* in the order they were declared */
    size_t nsockets, cap_sockets;
} nn_mesh;

/* NULL when out of memory. The transform starts as the identity. */
nn_mesh *nn_mesh_new(const char *name);
void nn_mesh_free(nn_mesh *m);
void nn_mesh_set_xform(nn_mesh *m, nn_xform xf);

/* The id of a material name in this chunk, interning it; -1 when out of memory
 * or when the name is empty, too long (> 63 bytes) or has characters other
 * than [A-Za-z0-9_.-]. */
int nn_mesh_material(nn_mesh *m, const char *name);

/* Counts one more shape (a primitive, a part) made of `material`, for the
 * statistics of a run. */
void nn_mesh_count_shape(nn_mesh *m, int material);

/* Room for one more solid, so that noting it cannot fail; -1 when out of
 * memory. Then nn_mesh_note_solid records it (its faces already added). */
int nn_mesh_reserve_solid(nn_mesh *m);
void nn_mesh_note_solid(nn_mesh *m, const nn_solid *s);

/* A vertex at a node-local point; returns its index or -1 (non-finite, or out
 * of memory). */
long nn_mesh_vertex(nn_mesh *m, double s, double t, double h);

/* A socket of `kind` (1 to 31 of A-Z a-z 0-9 _) at the node-local point
 * (s, t, h), facing (ds, dt, dh) (not zero), of `size` (> 0): 0, -1 for bad
 * arguments (or a point past float range), -2 out of memory. */
int nn_mesh_socket(nn_mesh *m, const char *kind, const double at[3], const double dir[3], double size);

/* A face of 3 or 4 existing vertex indices, wound counter-clockwise seen from
 * the outside in local coordinates; re-wound when the transform mirrors.
 * 0 or -1 (bad count, index out of range, out of memory). */
int nn_mesh_face(nn_mesh *m, int material, int count, const long *idx);

/* The same with the face's UV projection given (an nn_uv_proj, or NN_UV_AUTO:
 * box projection by the normal, what nn_mesh_face does); -1 for another value. */
int nn_mesh_face_uv(nn_mesh *m, int material, int count, const long *idx, int uv);

/* The primitives. Each returns 0, or -1 with err set (a footprint that is empty
 * or non-finite, a negative height, out of memory); on -1 nothing was added. */

/* A hull plate over footprint r: a flat top at height `depth` inset by `inset`
 * from every side, bevelled down to the footprint's edge at height 0, so that a
 * groove (a panel line) shows between neighbouring plates. Its UVs, bevels
 * included, are the node's planar coordinates (NN_UV_POS_H). */
int nn_mesh_plate(nn_mesh *m, nn_rect r, double inset, double depth, int material, nn_error *err);

/* A box over r from height `base` to base + height. */
int nn_mesh_cuboid(nn_mesh *m, nn_rect r, double base, double height, int material, nn_error *err);

/* A wedge over r: `height` above `base` along the side `high`, dropping to `base`
 * at the opposite side (a triangular prism lying on its rectangular face). */
int nn_mesh_wedge(nn_mesh *m, nn_rect r, double base, double height, enum nn_side high,
                  int material, nn_error *err);

/* The elliptic cylinder inscribed in r, `segments` >= 3 around, capped on top. */
int nn_mesh_cylinder(nn_mesh *m, nn_rect r, double base, double height, int segments,
                     int material, nn_error *err);

/* The elliptic cone inscribed in r, apex above the centre. */
int nn_mesh_cone(nn_mesh *m, nn_rect r, double base, double height, int segments,
                 int material, nn_error *err);

/* The four-sided pyramid on r, apex above the centre. */
int nn_mesh_pyramid(nn_mesh *m, nn_rect r, double base, double height, int material,
                    nn_error *err);

/* Colour of a material in the MTL: a fixed palette for the engine's kinds
 * (plate, cuboid, wedge, cylinder, cone, pyramid, kitbash, pattern, pipe,
 * connector), a stable tint derived from the name otherwise. */
void nn_material_color(const char *name, float rgb[3]);

/* A colour of the style's own for a material of this chunk (interning the
 * name), written as the MTL's Kd in place of nn_material_color. 0, or -1 for a
 * bad name, a component outside [0, 1] (or not finite), or out of memory. */
int nn_mesh_set_color(nn_mesh *m, const char *material, const float rgb[3]);

/* The colour of material `material` of this chunk: the one set for it, else
 * nn_material_color of its name. */
void nn_mesh_color(const nn_mesh *m, int material, float rgb[3]);

#endif
