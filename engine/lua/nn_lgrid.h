/* nn_lgrid: the grid and split bindings (nurnie.grid, nurnie.shared_sides,
 * nurnie.split, nurnie.split_pair), registered on the `nurnie` module table. */
#ifndef NN_LGRID_H
#define NN_LGRID_H

#include <lua.h>

#define NN_GRID_MT "nurnie.Grid"

/* Registry key of the most cells one grid may have (an integer; --max-cells). */
#define NN_CELL_BUDGET_KEY "nurnie.cell_budget"

/* Registers the nurnie.Grid metatable. */
void nn_open_grid(lua_State *L);

/* Set nurnie.grid and nurnie.shared_sides, and nurnie.split / nurnie.split_pair,
 * on the module table at stack index module_index. nn_lsplit_register also
 * registers the metatable of the box that owns the C panel arrays while their
 * Lua copies are built. */
void nn_lgrid_register(lua_State *L, int module_index);
void nn_lsplit_register(lua_State *L, int module_index);

#endif
