/* nn_lua: the bindings of the core modules, as metatables and the `nurnie`
 * module table. Each binding file owns one userdata type. */
#ifndef NN_LUA_H
#define NN_LUA_H

#include <lua.h>

#include "nn_frame.h"
#include "nn_layout.h"
#include "nn_mesh.h"
#include "nn_rect.h"
#include "nn_rng.h"

#define NN_RNG_MT "nurnie.Rng"
#define NN_MESH_MT "nurnie.Mesh"
#define NN_NODE_MT "nurnie.Node"
#define NN_LAYOUT_MT "nurnie.Layout"
#define NN_FRAME_MT "nurnie.Frame"

/* Registry key of the largest face count a mesh may reach (an integer). */
#define NN_FACE_BUDGET_KEY "nurnie.face_budget"

/* Registers every metatable and pushes the `nurnie` module table. */
int nn_open_nurnie(lua_State *L);

void nn_open_rng(lua_State *L);
void nn_open_mesh(lua_State *L);
void nn_open_node(lua_State *L);
void nn_open_layout(lua_State *L);
/* Sets nurnie.frame, nurnie.mesh and nurnie.layout on the module table at module_index. */
void nn_lframe_register(lua_State *L, int module_index);

/* A new Rng userdata for the stream (seed, node, phase). */
nn_rng *nn_push_rng(lua_State *L, uint64_t seed, const char *node, const char *phase);
/* Replaces math.random / math.randomseed with draws from the Rng at `idx`. */
void nn_bind_math_random(lua_State *L, int idx);

/* Pushes a Mesh userdata owning a new mesh named `name` (freed by __gc /
 * __close) and returns the mesh; raises when out of memory, leaking nothing. */
nn_mesh *nn_push_new_mesh(lua_State *L, const char *name);
/* Takes the mesh back from a Mesh userdata so it outlives the state; NULL if
 * it was freed. */
nn_mesh *nn_take_mesh(lua_State *L, int idx);
/* The mesh of the Mesh userdata at idx, raising on a freed one; and the check
 * that raises once a mesh passes the face budget (after adding to it). */
nn_mesh *nn_check_mesh(lua_State *L, int idx);
void nn_check_face_budget(lua_State *L, const nn_mesh *m);

/* Pushes a Layout userdata owning a new layout of `node` and returns it (as
 * nn_push_new_mesh does); nn_take_layout takes it back (NULL if freed). */
nn_layout *nn_push_new_layout(lua_State *L, int node);
nn_layout *nn_take_layout(lua_State *L, int idx);

/* A Node userdata for node `idx` of f; f must outlive the state. */
void nn_push_node(lua_State *L, const nn_frame *f, int idx);
/* The node of the Node userdata at idx, raising when it is not one. */
const nn_node *nn_check_node(lua_State *L, int idx);

/* Options tables of the Mesh methods ({base=, material=, ...}): the table at
 * arg or none; a finite number field or its default; the material named by
 * the `material` field (or `kind`), interned in m. They raise on bad values. */
int nn_check_opts(lua_State *L, int arg);
lua_Number nn_opt_number(lua_State *L, int opts, const char *key, lua_Number def);
int nn_opt_material(lua_State *L, nn_mesh *m, int opts, const char *kind);

/* Reads {u0, v0, u1, v1} at stack index arg, raising an argument error. */
nn_rect nn_check_rect(lua_State *L, int arg);
/* Pushes r as the table {u0, v0, u1, v1} that nn_check_rect reads. */
void nn_push_rect(lua_State *L, nn_rect r);

/* Pushes a cJSON value as a Lua value (objects as tables, integral numbers as
 * integers). */
void nn_push_json(lua_State *L, const struct cJSON *j);

#endif
