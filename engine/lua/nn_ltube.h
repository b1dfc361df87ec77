/* nn_ltube: the pipe primitives of nn_tube seen from Lua, as methods of
 * nurnie.Mesh:
 *
 *   mesh:tube(points, radius [, {height=, segments=, material=}])
 *       points: a list of {s, t} pairs; height defaults to radius (resting on
 *       the hull), segments to 10 (3..64), material to "pipe".
 *   mesh:collar(s, t, dir_s, dir_t, radius, length [, {height=, segments=, material=}])
 *       the same defaults.
 *
 * Both count a shape of their material and against the face budget. */
#ifndef NN_LTUBE_H
#define NN_LTUBE_H

#include <lua.h>

/* Adds `tube` and `collar` to the methods of nurnie.Mesh, which must be
 * registered already (nn_open_mesh); raises otherwise. */
void nn_ltube_register(lua_State *L);

#endif
