/* nn_lplanar: the planar map binding (nurnie.planar_map and its pipe trees),
 * registered on the `nurnie` module table. */
#ifndef NN_LPLANAR_H
#define NN_LPLANAR_H

#include <lua.h>

#define NN_PLANAR_MT "nurnie.PlanarMap"

/* Registers the nurnie.PlanarMap metatable (and the box that owns C arrays
 * while Lua tables are built) and sets nurnie.planar_map on the module table
 * at stack index module_index. */
void nn_lplanar_register(lua_State *L, int module_index);

#endif
