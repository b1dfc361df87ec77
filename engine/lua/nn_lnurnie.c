/* The `nurnie` module: every binding's metatable, and the module table that
 * `require "nurnie"` returns. */
#include <lauxlib.h>

#include "nn_lgrid.h"
#include "nn_lplanar.h"
#include "nn_lpoly.h"
#include "nn_ltube.h"
#include "nn_lua.h"
#include "nn_sandbox.h"

#ifndef NN_VERSION
#define NN_VERSION "0"
#endif

/* nurnie.rng(seed [, node [, phase]]) -> the Rng stream for that key */
static int nurnie_rng(lua_State *L)
{
    lua_Integer seed = luaL_checkinteger(L, 1);
    nn_push_rng(L, (uint64_t)seed, luaL_optstring(L, 2, NULL), luaL_optstring(L, 3, NULL));
    return 1;
}

/* nurnie.traceback(message [, level]) -> message with the call stack below it,
 * for handlers that add context to an error without losing where it came from. */
static int nurnie_traceback(lua_State *L)
{
    luaL_traceback(L, L, luaL_checkstring(L, 1), (int)luaL_optinteger(L, 2, 1));
    return 1;
}

static const luaL_Reg nurnie_functions[] = {
    {"rng", nurnie_rng},
    {"traceback", nurnie_traceback},
    {NULL, NULL},
};

int nn_open_nurnie(lua_State *L)
{
    nn_open_rng(L);
    nn_open_mesh(L);
    nn_ltube_register(L);
    nn_open_node(L);
    nn_open_grid(L);
    nn_open_layout(L);
    luaL_newlib(L, nurnie_functions);
    nn_lgrid_register(L, -1);
    nn_lsplit_register(L, -1);
    nn_lframe_register(L, -1);
    nn_lplanar_register(L, -1);
    nn_lpoly_register(L, -1);
    lua_pushliteral(L, NN_VERSION);
    lua_setfield(L, -2, "version");
    lua_pushvalue(L, -1);
    nn_sandbox_preload(L, "nurnie");
    return 1;
}
