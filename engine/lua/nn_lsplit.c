/* nurnie.split and nurnie.split_pair: the paper's sub-panel split, seen from
 * Lua. Parameters come in a table under their public names; panels come back
 * as lists of {u0, v0, u1, v1}.
 *
 * The core fills C arrays that Lua must copy; the arrays live in a box
 * userdata marked to-be-closed, so an allocation failure while building the
 * Lua lists (which raises) still frees them. */
#include <limits.h>
#include <string.h>

#include <lauxlib.h>

#include "nn_lgrid.h"
#include "nn_lua.h"
#include "nn_sandbox.h"
#include "nn_split.h"

#define PANELS_BOX_MT "nurnie.PanelsBox"

typedef struct panels_box {
    nn_panels a, b;
} panels_box;

static int box_close(lua_State *L)
{
    panels_box *x = luaL_checkudata(L, 1, PANELS_BOX_MT);
    nn_panels_free(&x->a); /* idempotent: __close and then __gc both come here */
    nn_panels_free(&x->b);
    return 0;
}

static panels_box *push_box(lua_State *L)
{
    panels_box *x = lua_newuserdatauv(L, sizeof *x, 0);
    nn_panels empty = {0};
    x->a = x->b = empty;
    luaL_setmetatable(L, PANELS_BOX_MT);
    lua_toclose(L, -1);
    return x;
}

/* Field `key` of the params table at arg, as a number; a missing field is an
 * argument error unless `def` is given. The table may have an __index (merged
 * parameters), so this is lua_getfield, not a raw get. */
static lua_Number param_number(lua_State *L, int arg, const char *key, const lua_Number *def)
{
    if (lua_getfield(L, arg, key) == LUA_TNIL && def) {
        lua_pop(L, 1);
        return *def;
    }
    if (lua_isnil(L, -1)) luaL_argerror(L, arg, lua_pushfstring(L, "missing field '%s'", key));
    int ok;
    lua_Number x = lua_tonumberx(L, -1, &ok);
    if (!ok) luaL_argerror(L, arg, lua_pushfstring(L, "field '%s' must be a number", key));
    lua_pop(L, 1);
    return x;
}

static int param_splits(lua_State *L, int arg)
{
    if (lua_getfield(L, arg, "splits") == LUA_TNIL) luaL_argerror(L, arg, "missing field 'splits'");
    int ok;
    lua_Integer n = lua_tointegerx(L, -1, &ok);
    if (!ok) luaL_argerror(L, arg, "field 'splits' must be an integer");
    lua_pop(L, 1);
    /* Outside int, the core's range check cannot see the value; say it here. */
    if (n < INT_MIN || n > INT_MAX) luaL_error(L, "splits must be in [0, 10000], got %I", n);
    return (int)n;
}

/* split_pick: a string, "percentile" when missing (the paper's reading, so a
 * table written before the field existed keeps working). */
static nn_split_pick param_pick(lua_State *L, int arg)
{
    nn_split_pick pick = NN_SPLIT_PERCENTILE;
    int t = lua_getfield(L, arg, "split_pick");
    if (t != LUA_TNIL) {
        if (t != LUA_TSTRING)
            luaL_error(L, "split_pick must be \"percentile\" or \"top\", got %s", luaL_typename(L, -1));
        nn_error err = {{0}};
        if (nn_split_pick_parse(lua_tostring(L, -1), &pick, &err)) luaL_error(L, "%s", err.msg);
    }
    lua_pop(L, 1);
    return pick;
}

static nn_split_params check_params(lua_State *L, int arg, int pair)
{
    static const lua_Number zero = 0;
    luaL_checktype(L, arg, LUA_TTABLE);
    nn_split_params p;
    p.scale = param_number(L, arg, "split_scale", NULL);
    p.aspect = param_number(L, arg, "split_aspect", NULL);
    p.k = param_number(L, arg, "split_k", NULL);
    p.splits = param_splits(L, arg);
    p.min_panel = param_number(L, arg, "min_panel", NULL);
    p.symmetric = pair ? param_number(L, arg, "symmetric_split", NULL) : 0;
    p.symmetric_bias = pair ? param_number(L, arg, "symmetric_bias", &zero) : 0;
    p.pick = param_pick(L, arg);
    nn_error err = {{0}};
    if (nn_split_check(&p, &err)) luaL_error(L, "%s", err.msg);
    return p;
}

static void push_panels(lua_State *L, const nn_panels *ps)
{
    lua_createtable(L, ps->n <= INT_MAX ? (int)ps->n : 0, 0);
    for (size_t i = 0; i < ps->n; i++) {
        nn_push_rect(L, ps->r[i]);
        lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
}

/* A split's work grows with the square of its splits (each picks among the
 * panels so far); charged up front, so a loop of splits meets --max-steps. */
static void charge_split(lua_State *L, const nn_split_params *p)
{
    uint64_t n = (uint64_t)p->splits + 1;
    nn_sandbox_charge(L, 16 * n + n * n);
}

/* nurnie.split(rect, params, rng) -> { rect, ... }
 * params: split_scale, split_aspect, split_k, splits, min_panel, and (optional,
 * default "percentile") split_pick */
static int nurnie_split(lua_State *L)
{
    nn_rect cell = nn_check_rect(L, 1);
    nn_split_params p = check_params(L, 2, 0);
    nn_rng *rng = luaL_checkudata(L, 3, NN_RNG_MT);
    charge_split(L, &p);
    panels_box *box = push_box(L);
    nn_error err = {{0}};
    if (nn_split_cell(cell, &p, rng, &box->a, &err)) return luaL_error(L, "%s", err.msg);
    push_panels(L, &box->a);
    nn_panels_free(&box->a);
    return 1;
}

/* For each panel of b, the place (1-based) in a of the same rectangle, or 0:
 * the twins the mirrored splits made, for the phases that mirror their
 * decisions (nurnies.twins). A cell has a few dozen panels at most, and
 * finding them here saves the phases a search of every panel. */
static void push_twins(lua_State *L, const nn_panels *a, const nn_panels *b)
{
    lua_createtable(L, b->n <= INT_MAX ? (int)b->n : 0, 0);
    for (size_t j = 0; j < b->n; j++) {
        size_t at = 0;
        for (size_t i = 0; i < a->n && !at; i++)
            if (memcmp(&a->r[i], &b->r[j], sizeof a->r[i]) == 0) at = i + 1;
        lua_pushinteger(L, (lua_Integer)at);
        lua_rawseti(L, -2, (lua_Integer)j + 1);
    }
}

/* nurnie.split_pair(rect, params, rng) -> list_a, list_b, twins: a cell and
 * its mirror partner's, both in the primary's coordinates, and for each panel
 * of list_b the index in list_a of the same rectangle (0 for none). params as
 * nurnie.split, plus symmetric_split and (optional, default 0) symmetric_bias. */
static int nurnie_split_pair(lua_State *L)
{
    nn_rect cell = nn_check_rect(L, 1);
    nn_split_params p = check_params(L, 2, 1);
    nn_rng *rng = luaL_checkudata(L, 3, NN_RNG_MT);
    charge_split(L, &p);
    panels_box *box = push_box(L);
    nn_error err = {{0}};
    if (nn_split_pair(cell, &p, rng, &box->a, &box->b, &err)) return luaL_error(L, "%s", err.msg);
    push_panels(L, &box->a);
    push_panels(L, &box->b);
    push_twins(L, &box->a, &box->b);
    nn_panels_free(&box->a);
    nn_panels_free(&box->b);
    return 3;
}

void nn_lsplit_register(lua_State *L, int module_index)
{
    module_index = lua_absindex(L, module_index);
    luaL_newmetatable(L, PANELS_BOX_MT);
    lua_pushcfunction(L, box_close);
    lua_setfield(L, -2, "__close");
    lua_pushcfunction(L, box_close);
    lua_setfield(L, -2, "__gc");
    lua_pop(L, 1);
    lua_pushcfunction(L, nurnie_split);
    lua_setfield(L, module_index, "split");
    lua_pushcfunction(L, nurnie_split_pair);
    lua_setfield(L, module_index, "split_pair");
}
