/* nurnie.Grid: a node's grid of cells and its pattern cells, seen from Lua.
 * Indices are 1-based here and 0-based in the core; rects are {u0, v0, u1, v1}. */
#include <limits.h>

#include <lauxlib.h>

#include "nn_grid.h"
#include "nn_lgrid.h"
#include "nn_sandbox.h"

#define MAX_SHAPE 64

typedef struct lgrid {
    nn_grid *g;
} lgrid;

static nn_grid *check_grid(lua_State *L, int i)
{
    lgrid *p = luaL_checkudata(L, i, NN_GRID_MT);
    if (!p->g) luaL_error(L, "attempt to use a freed grid");
    return p->g;
}

/* A 1-based index in 1..n, as a 0-based one. */
static int check_index(lua_State *L, int arg, int n, const char *name)
{
    lua_Integer v = luaL_checkinteger(L, arg);
    if (v < 1 || v > n) luaL_argerror(L, arg, lua_pushfstring(L, "%s must be in 1..%d, got %I", name, n, v));
    return (int)(v - 1);
}

static void check_cell(lua_State *L, const nn_grid *g, int arg, int *i, int *j)
{
    *i = check_index(L, arg, g->nu, "i");
    *j = check_index(L, arg + 1, g->nv, "j");
}

static void push_rect(lua_State *L, nn_rect r)
{
    lua_createtable(L, 4, 0);
    lua_pushnumber(L, r.u0);
    lua_rawseti(L, -2, 1);
    lua_pushnumber(L, r.v0);
    lua_rawseti(L, -2, 2);
    lua_pushnumber(L, r.u1);
    lua_rawseti(L, -2, 3);
    lua_pushnumber(L, r.v1);
    lua_rawseti(L, -2, 4);
}

/* The cell budget stops a huge grid before anything is allocated for it, and
 * like every limit it cannot be caught: the next instruction raises again. */
static void check_cell_budget(lua_State *L, double w, double h, double cell)
{
    lua_Integer budget = 0;
    if (lua_getfield(L, LUA_REGISTRYINDEX, NN_CELL_BUDGET_KEY) == LUA_TNUMBER) budget = lua_tointeger(L, -1);
    lua_pop(L, 1);
    double n = nn_grid_count(w, h, cell);
    if (budget > 0 && n > (double)budget)
        nn_sandbox_limit_error(L, "cell %g makes %.15g cells on a %g x %g node, more than the limit of %lld "
                               "per node (raise cell, or the limit with --max-cells)",
                               cell, n, w, h, (long long)budget);
}

/* nurnie.grid(width, height, cell) -> Grid */
static int nurnie_grid(lua_State *L)
{
    double w = luaL_checknumber(L, 1), h = luaL_checknumber(L, 2), cell = luaL_checknumber(L, 3);
    check_cell_budget(L, w, h, cell);
    /* The userdata exists (empty) before the grid does, so no failure below
     * can leave the grid without an owner. */
    lgrid *p = lua_newuserdatauv(L, sizeof *p, 0);
    p->g = NULL;
    luaL_setmetatable(L, NN_GRID_MT);
    nn_error err;
    p->g = nn_grid_new(w, h, cell, &err);
    if (!p->g) return luaL_error(L, "%s", err.msg);
    return 1;
}

/* grid:size() -> nu, nv */
static int grid_size(lua_State *L)
{
    nn_grid *g = check_grid(L, 1);
    lua_pushinteger(L, g->nu);
    lua_pushinteger(L, g->nv);
    return 2;
}

/* grid:cell_size() -> du, dv */
static int grid_cell_size(lua_State *L)
{
    nn_grid *g = check_grid(L, 1);
    lua_pushnumber(L, g->du);
    lua_pushnumber(L, g->dv);
    return 2;
}

/* grid:cell(i, j) -> {u0, v0, u1, v1} */
static int grid_cell(lua_State *L)
{
    nn_grid *g = check_grid(L, 1);
    int i, j;
    check_cell(L, g, 2, &i, &j);
    push_rect(L, nn_grid_cell(g, i, j));
    return 1;
}

/* grid:is_edge(i, j) -> boolean */
static int grid_is_edge(lua_State *L)
{
    nn_grid *g = check_grid(L, 1);
    int i, j;
    check_cell(L, g, 2, &i, &j);
    lua_pushboolean(L, nn_grid_is_edge(g, i, j));
    return 1;
}

/* grid:is_pattern(i, j) -> boolean */
static int grid_is_pattern(lua_State *L)
{
    nn_grid *g = check_grid(L, 1);
    int i, j;
    check_cell(L, g, 2, &i, &j);
    lua_pushboolean(L, nn_grid_is_pattern(g, i, j));
    return 1;
}

static int shape_offset(lua_State *L, int arg, int k, int which)
{
    int ok;
    lua_rawgeti(L, -1, which);
    lua_Integer v = lua_tointegerx(L, -1, &ok);
    lua_pop(L, 1);
    if (!ok || v < INT_MIN || v > INT_MAX)
        luaL_argerror(L, arg, lua_pushfstring(L, "shape cell %d must be {di, dj}: two integers", k));
    return (int)v;
}

/* A shape: a list of 1..64 {di, dj} offsets, read into a caller's array (so
 * an argument error leaves nothing to free). Returns the cell count. */
static int check_shape(lua_State *L, int arg, int offsets[2 * MAX_SHAPE])
{
    luaL_checktype(L, arg, LUA_TTABLE);
    lua_Unsigned n = lua_rawlen(L, arg);
    luaL_argcheck(L, n >= 1 && n <= MAX_SHAPE, arg, "a shape is a list of 1 to 64 {di, dj} offsets");
    for (int k = 1; k <= (int)n; k++) {
        if (lua_rawgeti(L, arg, k) != LUA_TTABLE)
            luaL_argerror(L, arg, lua_pushfstring(L, "shape cell %d must be {di, dj}: two integers", k));
        offsets[2 * (k - 1)] = shape_offset(L, arg, k, 1);
        offsets[2 * (k - 1) + 1] = shape_offset(L, arg, k, 2);
        lua_pop(L, 1);
    }
    return (int)n;
}

static int stamp_args(lua_State *L, nn_grid **g, int offsets[2 * MAX_SHAPE], int *i, int *j)
{
    *g = check_grid(L, 1);
    int n = check_shape(L, 2, offsets);
    check_cell(L, *g, 3, i, j);
    return n;
}

/* grid:can_stamp(shape, i, j) -> boolean */
static int grid_can_stamp(lua_State *L)
{
    nn_grid *g;
    int offsets[2 * MAX_SHAPE], i, j;
    int n = stamp_args(L, &g, offsets, &i, &j);
    lua_pushboolean(L, nn_grid_can_stamp(g, offsets, n, i, j));
    return 1;
}

/* grid:stamp(shape, i, j) -> true, or false when the shape does not fit there */
static int grid_stamp(lua_State *L)
{
    nn_grid *g;
    int offsets[2 * MAX_SHAPE], i, j;
    int n = stamp_args(L, &g, offsets, &i, &j);
    lua_pushboolean(L, nn_grid_stamp(g, offsets, n, i, j) == 0);
    return 1;
}

/* grid:mask(i, j) -> integer: bit d set when the neighbour in direction d
 * (0 +u, 1 +v, 2 -u, 3 -v) is a pattern cell */
static int grid_mask(lua_State *L)
{
    nn_grid *g = check_grid(L, 1);
    int i, j;
    check_cell(L, g, 2, &i, &j);
    lua_pushinteger(L, nn_grid_mask(g, i, j));
    return 1;
}

/* grid:class(i, j) -> type name, rotation (0..3 quarter turns) for a pattern
 * cell; nil for any other cell */
static int grid_class(lua_State *L)
{
    nn_grid *g = check_grid(L, 1);
    int i, j, rotation;
    check_cell(L, g, 2, &i, &j);
    if (!nn_grid_is_pattern(g, i, j)) {
        lua_pushnil(L);
        return 1;
    }
    lua_pushstring(L, nn_tile_name(nn_tile_classify(nn_grid_mask(g, i, j), &rotation)));
    lua_pushinteger(L, rotation);
    return 2;
}

static int grid_gc(lua_State *L)
{
    lgrid *p = luaL_checkudata(L, 1, NN_GRID_MT);
    nn_grid_free(p->g);
    p->g = NULL;
    return 0;
}

static int grid_tostring(lua_State *L)
{
    lgrid *p = luaL_checkudata(L, 1, NN_GRID_MT);
    if (!p->g) lua_pushliteral(L, "nurnie.Grid (freed)");
    else lua_pushfstring(L, "nurnie.Grid (%d x %d cells)", p->g->nu, p->g->nv);
    return 1;
}

static const luaL_Reg grid_methods[] = {
    {"size", grid_size},           {"cell_size", grid_cell_size}, {"cell", grid_cell},
    {"is_edge", grid_is_edge},     {"is_pattern", grid_is_pattern}, {"can_stamp", grid_can_stamp},
    {"stamp", grid_stamp},         {"mask", grid_mask},           {"class", grid_class},
    {NULL, NULL},
};

static const luaL_Reg grid_meta[] = {
    {"__gc", grid_gc}, {"__close", grid_gc}, {"__tostring", grid_tostring}, {NULL, NULL},
};

void nn_open_grid(lua_State *L)
{
    luaL_newmetatable(L, NN_GRID_MT);
    luaL_setfuncs(L, grid_meta, 0);
    luaL_newlib(L, grid_methods);
    lua_setfield(L, -2, "__index");
    lua_pop(L, 1);
}

void nn_lgrid_register(lua_State *L, int module_index)
{
    module_index = lua_absindex(L, module_index);
    lua_pushcfunction(L, nurnie_grid);
    lua_setfield(L, module_index, "grid");
}
