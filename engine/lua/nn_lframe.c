/* nurnie.Frame: a frame parsed from JSON text inside a script — for tests and
 * tools that lay out a frame of their own. Its nodes keep it alive. */
#include <string.h>

#include <lauxlib.h>

#include "nn_lua.h"

typedef struct lframe {
    nn_frame *f;
} lframe;

static nn_frame *check_frame(lua_State *L, int i)
{
    lframe *p = luaL_checkudata(L, i, NN_FRAME_MT);
    if (!p->f) luaL_error(L, "attempt to use a freed frame");
    return p->f;
}

/* nurnie.frame(json [, name]) -> Frame, or nil and the loader's message */
static int nurnie_frame(lua_State *L)
{
    size_t len;
    const char *text = luaL_checklstring(L, 1, &len);
    const char *name = luaL_optstring(L, 2, "frame.json");
    lframe *p = lua_newuserdatauv(L, sizeof *p, 0);
    p->f = NULL;
    luaL_setmetatable(L, NN_FRAME_MT);
    nn_error err = {{0}};
    if (!(p->f = nn_frame_parse(text, len, name, &err))) {
        luaL_pushfail(L);
        lua_pushstring(L, err.msg);
        return 2;
    }
    return 1;
}

/* frame:nodes() -> the list of its nodes, halves included, in order */
static int frame_nodes(lua_State *L)
{
    nn_frame *f = check_frame(L, 1);
    lua_createtable(L, f->nnodes, 0);
    for (int i = 0; i < f->nnodes; i++) {
        nn_push_node(L, f, i);
        lua_pushvalue(L, 1);
        lua_setiuservalue(L, -2, 1);
        lua_rawseti(L, -2, i + 1);
    }
    return 1;
}

/* frame:symmetry() -> "x", "y", "z" or "none" */
static int frame_symmetry(lua_State *L)
{
    static const char *const names[] = {"x", "y", "z"};
    int s = check_frame(L, 1)->symmetry;
    lua_pushstring(L, s >= 0 && s < 3 ? names[s] : "none");
    return 1;
}

static int frame_gc(lua_State *L)
{
    lframe *p = luaL_checkudata(L, 1, NN_FRAME_MT);
    nn_frame_free(p->f);
    p->f = NULL;
    return 0;
}

/* nurnie.mesh(name) -> a Mesh of its own (identity transform) */
static int nurnie_mesh(lua_State *L)
{
    const char *name = luaL_checkstring(L, 1);
    nn_push_new_mesh(L, name);
    return 1;
}

/* nurnie.layout() -> a Layout record of its own */
static int nurnie_layout(lua_State *L)
{
    nn_push_new_layout(L, 0);
    return 1;
}

static const luaL_Reg frame_methods[] = {
    {"nodes", frame_nodes}, {"symmetry", frame_symmetry}, {NULL, NULL},
};

static const luaL_Reg frame_meta[] = {
    {"__gc", frame_gc}, {"__close", frame_gc}, {NULL, NULL},
};

static const luaL_Reg constructors[] = {
    {"frame", nurnie_frame}, {"mesh", nurnie_mesh}, {"layout", nurnie_layout}, {NULL, NULL},
};

void nn_lframe_register(lua_State *L, int module_index)
{
    module_index = lua_absindex(L, module_index);
    luaL_newmetatable(L, NN_FRAME_MT);
    luaL_setfuncs(L, frame_meta, 0);
    luaL_newlib(L, frame_methods);
    lua_setfield(L, -2, "__index");
    lua_pop(L, 1);
    lua_pushvalue(L, module_index);
    luaL_setfuncs(L, constructors, 0);
    lua_pop(L, 1);
}
