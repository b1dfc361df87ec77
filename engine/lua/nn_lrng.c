/* nurnie.Rng: a deterministic random stream, and math.random bound to one. */
#include <math.h>

#include <lauxlib.h>

#include "nn_lua.h"

static nn_rng *check_rng(lua_State *L, int i)
{
    return luaL_checkudata(L, i, NN_RNG_MT);
}

nn_rng *nn_push_rng(lua_State *L, uint64_t seed, const char *node, const char *phase)
{
    nn_rng *r = lua_newuserdatauv(L, sizeof *r, 0);
    nn_rng_init(r, seed, node, phase);
    luaL_setmetatable(L, NN_RNG_MT);
    return r;
}

static lua_Number check_finite(lua_State *L, int arg)
{
    lua_Number x = luaL_checknumber(L, arg);
    luaL_argcheck(L, isfinite(x), arg, "must be finite");
    return x;
}

/* rng:int(lo, hi) -> integer in [lo, hi] */
static int rng_int(lua_State *L)
{
    nn_rng *r = check_rng(L, 1);
    lua_Integer lo = luaL_checkinteger(L, 2), hi = luaL_checkinteger(L, 3);
    luaL_argcheck(L, lo <= hi, 3, "interval is empty");
    lua_pushinteger(L, (lua_Integer)nn_rng_int(r, lo, hi));
    return 1;
}

/* rng:float() -> [0, 1) */
static int rng_float(lua_State *L)
{
    lua_pushnumber(L, nn_rng_float(check_rng(L, 1)));
    return 1;
}

/* rng:range(lo, hi) or rng:range({lo, hi}) -> uniform in [lo, hi) */
static int rng_range(lua_State *L)
{
    nn_rng *r = check_rng(L, 1);
    lua_Number lo, hi;
    if (lua_istable(L, 2)) {
        luaL_argcheck(L, lua_rawlen(L, 2) == 2, 2, "a range is a list of two numbers");
        lua_rawgeti(L, 2, 1);
        lua_rawgeti(L, 2, 2);
        lo = check_finite(L, -2);
        hi = check_finite(L, -1);
    } else {
        lo = check_finite(L, 2);
        hi = check_finite(L, 3);
    }
    luaL_argcheck(L, lo <= hi, 2, "range is reversed (lo > hi)");
    lua_pushnumber(L, lo + (hi - lo) * nn_rng_float(r));
    return 1;
}

/* rng:chance(p) -> true with probability p */
static int rng_chance(lua_State *L)
{
    nn_rng *r = check_rng(L, 1);
    lua_Number p = check_finite(L, 2);
    lua_pushboolean(L, nn_rng_float(r) < p);
    return 1;
}

/* rng:pick(list) -> one element, uniformly */
static int rng_pick(lua_State *L)
{
    nn_rng *r = check_rng(L, 1);
    luaL_checktype(L, 2, LUA_TTABLE);
    lua_Integer n = (lua_Integer)lua_rawlen(L, 2);
    luaL_argcheck(L, n > 0, 2, "cannot pick from an empty list");
    lua_rawgeti(L, 2, nn_rng_int(r, 1, n));
    return 1;
}

/* rng:shuffle(list) -> the same list, shuffled in place (Fisher-Yates) */
static int rng_shuffle(lua_State *L)
{
    nn_rng *r = check_rng(L, 1);
    luaL_checktype(L, 2, LUA_TTABLE);
    for (lua_Integer i = (lua_Integer)lua_rawlen(L, 2); i > 1; i--) {
        lua_Integer j = nn_rng_int(r, 1, i);
        lua_rawgeti(L, 2, i);
        lua_rawgeti(L, 2, j);
        lua_rawseti(L, 2, i);
        lua_rawseti(L, 2, j);
    }
    lua_settop(L, 2);
    return 1;
}

static int rng_tostring(lua_State *L)
{
    lua_pushfstring(L, "nurnie.Rng (%p)", (void *)check_rng(L, 1));
    return 1;
}

/* math.random with the standard library's contract, drawing from upvalue 1. */
static int math_random(lua_State *L)
{
    nn_rng *r = lua_touserdata(L, lua_upvalueindex(1));
    lua_Integer lo, hi;
    switch (lua_gettop(L)) {
    case 0: lua_pushnumber(L, nn_rng_float(r)); return 1;
    case 1: lo = 1; hi = luaL_checkinteger(L, 1); break;
    case 2: lo = luaL_checkinteger(L, 1); hi = luaL_checkinteger(L, 2); break;
    default: return luaL_error(L, "wrong number of arguments");
    }
    luaL_argcheck(L, lo <= hi, lua_gettop(L), "interval is empty");
    lua_pushinteger(L, (lua_Integer)nn_rng_int(r, lo, hi));
    return 1;
}

static int math_randomseed(lua_State *L)
{
    return luaL_error(L, "math.randomseed is disabled: nurnie seeds every job itself (use --seed)");
}

void nn_bind_math_random(lua_State *L, int idx)
{
    idx = lua_absindex(L, idx);
    lua_getglobal(L, "math");
    lua_pushvalue(L, idx);
    lua_pushcclosure(L, math_random, 1);
    lua_setfield(L, -2, "random");
    lua_pushcfunction(L, math_randomseed);
    lua_setfield(L, -2, "randomseed");
    lua_pop(L, 1);
}

static const luaL_Reg rng_methods[] = {
    {"int", rng_int},       {"float", rng_float},   {"range", rng_range},
    {"chance", rng_chance}, {"pick", rng_pick},     {"shuffle", rng_shuffle},
    {NULL, NULL},
};

void nn_open_rng(lua_State *L)
{
    luaL_newmetatable(L, NN_RNG_MT);
    luaL_newlib(L, rng_methods);
    lua_setfield(L, -2, "__index");
    lua_pushcfunction(L, rng_tostring);
    lua_setfield(L, -2, "__tostring");
    lua_pop(L, 1);
}
