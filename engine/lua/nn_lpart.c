/* nurnie.Part: one part of the run's kitbash library, and mesh:part to place
 * it. The library is loaded once per run and outlives every Lua state, so a
 * Part userdata holds a pointer and nothing to free. */
#include <math.h>
#include <string.h>

#include <lauxlib.h>

#include "nn_lpart.h"
#include "nn_lua.h"

#define KITBASH_KEY "nurnie.kitbash"
/* Registry table: part pointer -> its userdata, one per part and state, so a
 * part is equal to itself (and can key a table) however often it is asked for. */
#define PART_CACHE_KEY "nurnie.part_cache"
#define SHOW_MAX 64

typedef struct lpart {
    const nn_part *p;
} lpart;

static const nn_kitbash *library(lua_State *L)
{
    lua_getfield(L, LUA_REGISTRYINDEX, KITBASH_KEY);
    const nn_kitbash *kb = lua_touserdata(L, -1);
    lua_pop(L, 1);
    return kb;
}

static const nn_part *check_part(lua_State *L, int i)
{
    return ((lpart *)luaL_checkudata(L, i, NN_PART_MT))->p;
}

static void push_part(lua_State *L, const nn_part *p)
{
    lua_getfield(L, LUA_REGISTRYINDEX, PART_CACHE_KEY);
    if (lua_rawgetp(L, -1, p) == LUA_TUSERDATA) {
        lua_remove(L, -2);
        return;
    }
    lua_pop(L, 1);
    lpart *u = lua_newuserdatauv(L, sizeof *u, 0);
    u->p = p;
    luaL_setmetatable(L, NN_PART_MT);
    lua_pushvalue(L, -1);
    lua_rawsetp(L, -3, p);
    lua_remove(L, -2);
}

/* A script's string inside a message: printable, short, one line. */
static const char *show(lua_State *L, const char *s, size_t n)
{
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    for (size_t i = 0; i < n && i < SHOW_MAX; i++)
        luaL_addchar(&b, s[i] >= 32 && s[i] < 127 && s[i] != '\'' ? s[i] : '?');
    if (n > SHOW_MAX) luaL_addstring(&b, "...");
    luaL_pushresult(&b);
    return lua_tostring(L, -1);
}

/* nurnie.part(name) -> Part, or nil, message (a missing part is expected: a
 * style may ask for parts a library lacks). */
static int nurnie_part(lua_State *L)
{
    size_t n;
    const char *name = luaL_checklstring(L, 1, &n);
    const nn_kitbash *kb = library(L);
    const nn_part *p = strlen(name) == n ? nn_kitbash_find(kb, name) : NULL;
    if (p) {
        push_part(L, p);
        return 1;
    }
    const nn_part *near = nn_kitbash_closest(kb, name);
    lua_pushnil(L);
    const char *shown = show(L, name, n);
    if (near) lua_pushfstring(L, "no kitbash part named '%s' (closest: '%s')", shown, near->name);
    else lua_pushfstring(L, "no kitbash part named '%s' (the kitbash library is empty)", shown);
    lua_remove(L, -2);
    return 2;
}

static int has_tag(const nn_part *p, const char *tag)
{
    for (int i = 0; i < p->ntags; i++)
        if (strcmp(p->tags[i], tag) == 0) return 1;
    return 0;
}

/* nurnie.parts([tag]) -> {name, ...} in name order */
static int nurnie_parts(lua_State *L)
{
    const char *tag = luaL_optstring(L, 1, NULL);
    const nn_kitbash *kb = library(L);
    int n = nn_kitbash_count(kb), k = 0;
    lua_createtable(L, tag ? 0 : n, 0);
    for (int i = 0; i < n; i++) {
        const nn_part *p = nn_kitbash_get(kb, i);
        if (tag && !has_tag(p, tag)) continue;
        lua_pushstring(L, p->name);
        lua_rawseti(L, -2, ++k);
    }
    return 1;
}

/* ---- Part fields --------------------------------------------------------- */

static void push_numbers(lua_State *L, const double *x, int n)
{
    lua_createtable(L, n, 0);
    for (int i = 0; i < n; i++) {
        lua_pushnumber(L, x[i]);
        lua_rawseti(L, -2, i + 1);
    }
}

static void push_tags(lua_State *L, const nn_part *p)
{
    lua_createtable(L, p->ntags, 0);
    for (int i = 0; i < p->ntags; i++) {
        lua_pushstring(L, p->tags[i]);
        lua_rawseti(L, -2, i + 1);
    }
}

static void push_tops(lua_State *L, const nn_part *p)
{
    lua_createtable(L, p->ntops, 0);
    for (int i = 0; i < p->ntops; i++) {
        const nn_part_top *t = &p->tops[i];
        double r[4] = {t->r.u0, t->r.v0, t->r.u1, t->r.v1};
        lua_createtable(L, 0, 2);
        push_numbers(L, r, 4);
        lua_setfield(L, -2, "rect");
        lua_pushnumber(L, t->h);
        lua_setfield(L, -2, "height");
        lua_rawseti(L, -2, i + 1);
    }
}

/* Lists come fresh each time: a script that edits one cannot change the
 * library for the next. */
static int part_index(lua_State *L)
{
    const nn_part *p = check_part(L, 1);
    const char *key = luaL_checkstring(L, 2);
    if (!strcmp(key, "name")) lua_pushstring(L, p->name);
    else if (!strcmp(key, "tags")) push_tags(L, p);
    else if (!strcmp(key, "aspect")) lua_pushnumber(L, p->aspect);
    else if (!strcmp(key, "footprint")) push_numbers(L, p->footprint, 2);
    else if (!strcmp(key, "height")) lua_pushnumber(L, p->height);
    else if (!strcmp(key, "tops")) push_tops(L, p);
    else if (!strcmp(key, "vertices")) lua_pushinteger(L, (lua_Integer)p->nverts);
    else if (!strcmp(key, "faces")) lua_pushinteger(L, (lua_Integer)p->nfaces);
    else lua_pushnil(L);
    return 1;
}

static int part_newindex(lua_State *L)
{
    return luaL_error(L, "a part is read-only (tried to set '%s')", luaL_checkstring(L, 2));
}

static int part_tostring(lua_State *L)
{
    const nn_part *p = check_part(L, 1);
    lua_pushfstring(L, "nurnie.Part '%s' (%d vertices, %d faces)", p->name, (int)p->nverts, (int)p->nfaces);
    return 1;
}

/* ---- mesh:part ----------------------------------------------------------- */

/* mesh:part(part, rect, height [, {base=, material=}]): the part stretched
 * onto rect, from base to base + height; counts against the face budget. */
static int mesh_part(lua_State *L)
{
    nn_mesh *m = nn_check_mesh(L, 1);
    const nn_part *p = check_part(L, 2);
    nn_rect r = nn_check_rect(L, 3);
    double h = luaL_checknumber(L, 4);
    int o = nn_check_opts(L, 5);
    double base = nn_opt_number(L, o, "base", 0);
    int mat = nn_opt_material(L, m, o, "kitbash");
    nn_error err = {{0}};
    if (nn_mesh_part(m, p, r, base, h, mat, &err) != 0) return luaL_error(L, "%s", err.msg);
    nn_mesh_count_shape(m, mat);
    nn_check_face_budget(L, m);
    return 0;
}

/* ---- binding ------------------------------------------------------------- */

static const luaL_Reg part_meta[] = {
    {"__index", part_index}, {"__newindex", part_newindex}, {"__tostring", part_tostring}, {NULL, NULL},
};

static const luaL_Reg part_functions[] = {
    {"part", nurnie_part},
    {"parts", nurnie_parts},
    {NULL, NULL},
};

static void add_mesh_method(lua_State *L)
{
    if (luaL_getmetatable(L, NN_MESH_MT) != LUA_TTABLE || lua_getfield(L, -1, "__index") != LUA_TTABLE)
        luaL_error(L, "nn_lpart_bind: %s must be registered first", NN_MESH_MT);
    lua_pushcfunction(L, mesh_part);
    lua_setfield(L, -2, "part");
    lua_pop(L, 2);
}

void nn_lpart_bind(lua_State *L, int module_index, const nn_kitbash *kb)
{
    module_index = lua_absindex(L, module_index);
    /* The registry holds no const pointers; nothing writes through this one. */
    lua_pushlightuserdata(L, (void *)kb);
    lua_setfield(L, LUA_REGISTRYINDEX, KITBASH_KEY);
    lua_newtable(L);
    lua_setfield(L, LUA_REGISTRYINDEX, PART_CACHE_KEY);
    luaL_newmetatable(L, NN_PART_MT);
    luaL_setfuncs(L, part_meta, 0);
    lua_pop(L, 1);
    lua_pushvalue(L, module_index);
    luaL_setfuncs(L, part_functions, 0);
    lua_pop(L, 1);
    add_mesh_method(L);
}
