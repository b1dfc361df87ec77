/* nurnie.Poly: a polygon with holes owned by its userdata (nn_lpoly.h). */
#include "nn_lpoly.h"

#include <lauxlib.h>

#include "nn_cover.h"
#include "nn_lua.h"

typedef struct lpoly {
    nn_poly p;
} lpoly;

void nn_push_poly(lua_State *L, const nn_poly *p)
{
    lpoly *u = lua_newuserdatauv(L, sizeof *u, 0);
    u->p = (nn_poly){0};
    luaL_setmetatable(L, NN_POLY_MT);
    if (p && nn_poly_copy(&u->p, p)) luaL_error(L, "not enough memory");
}

const nn_poly *nn_check_poly(lua_State *L, int idx) { return &((lpoly *)luaL_checkudata(L, idx, NN_POLY_MT))->p; }

/* poly:area() -> the area covered */
static int poly_area(lua_State *L)
{
    lua_pushnumber(L, nn_poly_area(nn_check_poly(L, 1)));
    return 1;
}

/* poly:rings() -> { {s1, t1, s2, t2, ...}, ... }: outer rings counter-clockwise, each followed by its holes */
void nn_push_poly_rings(lua_State *L, const nn_poly *p)
{
    lua_createtable(L, p->nrings, 0);
    for (int r = 0; r < p->nrings; r++) {
        size_t a = nn_poly_ring_start(p, r), c = nn_poly_ring_count(p, r);
        lua_createtable(L, (int)(2 * c), 0);
        for (size_t i = 0; i < 2 * c; i++) {
            lua_pushnumber(L, p->xy[2 * a + i]);
            lua_rawseti(L, -2, (lua_Integer)i + 1);
        }
        lua_rawseti(L, -2, r + 1);
    }
}

static int poly_rings(lua_State *L)
{
    nn_push_poly_rings(L, nn_check_poly(L, 1));
    return 1;
}

static int poly_gc(lua_State *L)
{
    lpoly *u = luaL_checkudata(L, 1, NN_POLY_MT);
    nn_poly_free(&u->p);
    return 0;
}

static int poly_tostring(lua_State *L)
{
    const nn_poly *p = nn_check_poly(L, 1);
    lua_pushfstring(L, "nurnie.Poly (%d rings, area %f)", p->nrings, nn_poly_area(p));
    return 1;
}

/* nurnie.clip_rect(node, rect) -> Poly: the part of the node's outline in rect
 * (the rect itself for a node without one); empty when nothing is there. */
static int nurnie_clip_rect(lua_State *L)
{
    const nn_node *n = nn_check_node(L, 1);
    nn_rect r = nn_check_rect(L, 2);
    nn_poly out = {0};
    int rc = n->outline ? nn_cover_clip_rect(n->outline, r, &out) : nn_poly_add_rect(&out, r.u0, r.v0, r.u1, r.v1);
    if (rc) {
        nn_poly_free(&out);
        return luaL_error(L, "clip_rect: out of memory, or coordinates too large");
    }
    lpoly *u = lua_newuserdatauv(L, sizeof *u, 0);
    u->p = out;
    luaL_setmetatable(L, NN_POLY_MT);
    return 1;
}

static const luaL_Reg poly_methods[] = {{"area", poly_area}, {"rings", poly_rings}, {NULL, NULL}};
static const luaL_Reg poly_meta[] = {{"__gc", poly_gc}, {"__tostring", poly_tostring}, {NULL, NULL}};

void nn_lpoly_register(lua_State *L, int module_index)
{
    module_index = lua_absindex(L, module_index);
    luaL_newmetatable(L, NN_POLY_MT);
    luaL_setfuncs(L, poly_meta, 0);
    luaL_newlib(L, poly_methods);
    lua_setfield(L, -2, "__index");
    lua_pop(L, 1);
    lua_pushcfunction(L, nurnie_clip_rect);
    lua_setfield(L, module_index, "clip_rect");
}
