/* nurnie.Layout: where a job records its cells and sub-panels for the layout
 * drawing and dump. The userdata owns its nn_layout until the job runner takes
 * it back (nn_take_layout). */
#include <lauxlib.h>

#include "nn_lpoly.h"
#include "nn_lua.h"

typedef struct llayout {
    nn_layout *l;
} llayout;

static nn_layout *check_layout(lua_State *L, int i)
{
    llayout *p = luaL_checkudata(L, i, NN_LAYOUT_MT);
    if (!p->l) luaL_error(L, "attempt to use a freed layout");
    return p->l;
}

/* The userdata first, then the layout it owns, as nn_push_new_mesh does. */
nn_layout *nn_push_new_layout(lua_State *L, int node)
{
    llayout *p = lua_newuserdatauv(L, sizeof *p, 0);
    p->l = NULL;
    luaL_setmetatable(L, NN_LAYOUT_MT);
    if (!(p->l = nn_layout_new(node))) luaL_error(L, "not enough memory");
    return p->l;
}

nn_layout *nn_take_layout(lua_State *L, int idx)
{
    llayout *p = luaL_testudata(L, idx, NN_LAYOUT_MT);
    if (!p) return NULL;
    nn_layout *l = p->l;
    p->l = NULL;
    return l;
}

/* layout:cell(rect, pattern, edge [, mask]) */
static int layout_cell(lua_State *L)
{
    nn_layout *l = check_layout(L, 1);
    nn_rect r = nn_check_rect(L, 2);
    int pattern = lua_toboolean(L, 3), edge = lua_toboolean(L, 4);
    lua_Integer mask = luaL_optinteger(L, 5, 0);
    luaL_argcheck(L, mask >= 0 && mask <= 15, 5, "a mask is 0 to 15");
    if (nn_layout_add_cell(l, r, pattern, edge, (int)mask) != 0) return luaL_error(L, "not enough memory");
    return 0;
}

/* layout:hull_cell(rect, poly): a cell an outline crosses, with its piece */
static int layout_hull_cell(lua_State *L)
{
    nn_layout *l = check_layout(L, 1);
    nn_rect r = nn_check_rect(L, 2);
    const nn_poly *piece = nn_check_poly(L, 3);
    if (nn_layout_add_hull_cell(l, r, piece) != 0) return luaL_error(L, "not enough memory");
    return 0;
}

/* layout:panel(rect, blocked): a sub-panel of the cell recorded last */
static int layout_panel(lua_State *L)
{
    nn_layout *l = check_layout(L, 1);
    nn_rect r = nn_check_rect(L, 2);
    if (l->ncells == 0) return luaL_error(L, "layout:panel before any layout:cell");
    if (nn_layout_add_panel(l, r, lua_toboolean(L, 3)) != 0) return luaL_error(L, "not enough memory");
    return 0;
}

/* layout:pipe(points): a routed pipe, a list of {s, t} */
static int layout_pipe(lua_State *L)
{
    nn_layout *l = check_layout(L, 1);
    luaL_checktype(L, 2, LUA_TTABLE);
    lua_Integer n = (lua_Integer)lua_rawlen(L, 2);
    luaL_argcheck(L, n >= 2 && n <= 1000000, 2, "a pipe has 2 or more points");
    double *pts = lua_newuserdatauv(L, sizeof *pts * 2 * (size_t)n, 0); /* scratch the GC owns */
    for (lua_Integer i = 1; i <= n; i++) {
        lua_rawgeti(L, 2, i);
        luaL_argcheck(L, lua_istable(L, -1), 2, "a point is {s, t}");
        lua_rawgeti(L, -1, 1);
        lua_rawgeti(L, -2, 2);
        pts[2 * (i - 1)] = luaL_checknumber(L, -2);
        pts[2 * (i - 1) + 1] = luaL_checknumber(L, -1);
        lua_pop(L, 3);
    }
    if (nn_layout_add_pipe(l, pts, (size_t)n) != 0) return luaL_error(L, "not enough memory");
    return 0;
}

/* layout:counts() -> cells, panels */
static int layout_counts(lua_State *L)
{
    nn_layout *l = check_layout(L, 1);
    lua_pushinteger(L, (lua_Integer)l->ncells);
    lua_pushinteger(L, (lua_Integer)l->npanels);
    return 2;
}

static int layout_gc(lua_State *L)
{
    llayout *p = luaL_checkudata(L, 1, NN_LAYOUT_MT);
    nn_layout_free(p->l);
    p->l = NULL;
    return 0;
}

static const luaL_Reg layout_methods[] = {
    {"cell", layout_cell}, {"hull_cell", layout_hull_cell}, {"panel", layout_panel}, {"pipe", layout_pipe}, {"counts", layout_counts},
    {NULL, NULL},
};

static const luaL_Reg layout_meta[] = {
    {"__gc", layout_gc}, {"__close", layout_gc}, {NULL, NULL},
};

void nn_open_layout(lua_State *L)
{
    luaL_newmetatable(L, NN_LAYOUT_MT);
    luaL_setfuncs(L, layout_meta, 0);
    luaL_newlib(L, layout_methods);
    lua_setfield(L, -2, "__index");
    lua_pop(L, 1);
}
