/* nurnie.PlanarMap: the planar map of a node's sub-panels and its pipe trees,
 * seen from Lua. Edge and panel indices are 1-based here and 0-based in the
 * core; points are {x, y}.
 *
 * C arrays that exist while Lua reads input or builds result tables (which can
 * raise) live in a to-be-closed box, so an error frees them. */
#include <limits.h>
#include <stdlib.h>

#include <lauxlib.h>

#include "nn_lplanar.h"
#include "nn_lua.h"
#include "nn_planar.h"
#include "nn_sandbox.h"

#define PLANAR_BOX_MT "nurnie.PlanarBox"

typedef struct lplanar {
    nn_planar *m;
} lplanar;

typedef struct planar_box {
    void *p;
    void (*free)(void *);
} planar_box;

static void free_tree(void *p) { nn_pipe_tree_free(p); }

static int box_close(lua_State *L)
{
    planar_box *x = luaL_checkudata(L, 1, PLANAR_BOX_MT);
    if (x->p) x->free(x->p); /* idempotent: __close and then __gc both come here */
    x->p = NULL;
    return 0;
}

static planar_box *push_box(lua_State *L)
{
    planar_box *x = lua_newuserdatauv(L, sizeof *x, 0);
    x->p = NULL;
    x->free = free;
    luaL_setmetatable(L, PLANAR_BOX_MT);
    lua_toclose(L, -1);
    return x;
}

static nn_planar *check_map(lua_State *L, int i)
{
    lplanar *p = luaL_checkudata(L, i, NN_PLANAR_MT);
    if (!p->m) luaL_error(L, "attempt to use a freed planar map");
    return p->m;
}

/* A 1-based index in 1..n, as a 0-based one. */
static int check_index(lua_State *L, int arg, int n, const char *name)
{
    lua_Integer v = luaL_checkinteger(L, arg);
    if (v < 1 || v > n) luaL_argerror(L, arg, lua_pushfstring(L, "%s must be in 1..%d, got %I", name, n, v));
    return (int)(v - 1);
}

/* A list of rects into the box's array; the rect count. */
static int check_rects(lua_State *L, int arg, planar_box *box)
{
    luaL_checktype(L, arg, LUA_TTABLE);
    lua_Unsigned n = lua_rawlen(L, arg);
    luaL_argcheck(L, n >= 1 && n <= INT_MAX / 4, arg, "need a non-empty list of rects {u0, v0, u1, v1}");
    nn_rect *r = malloc(sizeof *r * (size_t)n);
    if (!r) luaL_error(L, "not enough memory");
    box->p = r;
    for (lua_Unsigned k = 1; k <= n; k++) {
        if (lua_rawgeti(L, arg, (lua_Integer)k) != LUA_TTABLE)
            luaL_argerror(L, arg, lua_pushfstring(L, "rect %I must be a table {u0, v0, u1, v1}", (lua_Integer)k));
        r[k - 1] = nn_check_rect(L, lua_gettop(L));
        lua_pop(L, 1);
    }
    return (int)n;
}

/* nurnie.planar_map(rects) -> PlanarMap */
static int nurnie_planar_map(lua_State *L)
{
    planar_box *box = push_box(L);
    int n = check_rects(L, 1, box);
    nn_sandbox_charge(L, 64 * (uint64_t)n); /* an O(n log n) build, so that a loop of them meets --max-steps */
    /* The userdata exists (empty) before the map does, so no failure below
     * can leave the map without an owner. */
    lplanar *p = lua_newuserdatauv(L, sizeof *p, 0);
    p->m = NULL;
    luaL_setmetatable(L, NN_PLANAR_MT);
    nn_error err = {{0}};
    p->m = nn_planar_build(box->p, n, &err);
    if (!p->m) return luaL_error(L, "%s", err.msg);
    return 1;
}

/* map:counts() -> vertices, edges, faces (the outer face included) */
static int map_counts(lua_State *L)
{
    nn_planar *m = check_map(L, 1);
    lua_pushinteger(L, m->nverts);
    lua_pushinteger(L, m->nedges);
    lua_pushinteger(L, m->nfaces);
    return 3;
}

/* map:edge(e) -> x0, y0, x1, y1 (the lower end first) */
static int map_edge(lua_State *L)
{
    nn_planar *m = check_map(L, 1);
    int e = check_index(L, 2, m->nedges, "edge");
    int u = m->half[2 * e].origin, v = m->half[2 * e + 1].origin;
    lua_pushnumber(L, m->vx[u]);
    lua_pushnumber(L, m->vy[u]);
    lua_pushnumber(L, m->vx[v]);
    lua_pushnumber(L, m->vy[v]);
    return 4;
}

/* map:edges_of(i) -> the edges around panel i, counter-clockwise from its
 * lower-left corner */
static int map_edges_of(lua_State *L)
{
    nn_planar *m = check_map(L, 1);
    int f = m->panel_face[check_index(L, 2, m->nfaces - 1, "panel")];
    int h0 = m->face_half[f], h = h0, k = 0;
    lua_newtable(L);
    do {
        lua_pushinteger(L, m->half[h].edge + 1);
        lua_rawseti(L, -2, ++k);
        h = m->half[h].next;
    } while (h != h0);
    return 1;
}

/* map:exclude_between(i, j): pipes never run along what panels i and j share */
static int map_exclude_between(lua_State *L)
{
    nn_planar *m = check_map(L, 1);
    int i = check_index(L, 2, m->nfaces - 1, "panel"), j = check_index(L, 3, m->nfaces - 1, "panel");
    nn_planar_exclude_between(m, NULL, i, j);
    return 0;
}

/* map:is_excluded(e) -> boolean */
static int map_is_excluded(lua_State *L)
{
    nn_planar *m = check_map(L, 1);
    lua_pushboolean(L, m->excluded[check_index(L, 2, m->nedges, "edge")]);
    return 1;
}

/* map:exclude_face(k): no pipe runs along any edge of panel k (1-based), or
 * with k = 0 along the border of the whole map — for the cells round an
 * outlined node's layout, which only fill its bounding rectangle. */
static int map_exclude_face(lua_State *L)
{
    nn_planar *m = check_map(L, 1);
    lua_Integer k = luaL_checkinteger(L, 2);
    luaL_argcheck(L, k >= 0 && k < m->nfaces, 2, "no such panel");
    int face = k == 0 ? 0 : m->panel_face[k - 1], h = m->face_half[face], start = h;
    if (h < 0) return 0;
    do {
        m->excluded[m->half[h].edge] = 1;
        h = m->half[h].next;
    } while (h != start && h >= 0);
    return 0;
}

/* The destination list into the box's array (0-based); its length. */
static int check_dests(lua_State *L, int arg, const nn_planar *m, planar_box *box)
{
    luaL_checktype(L, arg, LUA_TTABLE);
    lua_Unsigned n = lua_rawlen(L, arg);
    luaL_argcheck(L, n <= INT_MAX / sizeof(int), arg, "too many destinations");
    int *d = malloc(sizeof *d * (n ? (size_t)n : 1));
    if (!d) luaL_error(L, "not enough memory");
    box->p = d;
    for (lua_Unsigned k = 1; k <= n; k++) {
        int ok;
        lua_rawgeti(L, arg, (lua_Integer)k);
        lua_Integer e = lua_tointegerx(L, -1, &ok);
        lua_pop(L, 1);
        if (!ok || e < 1 || e > m->nedges)
            luaL_argerror(L, arg, lua_pushfstring(L, "destination %I must be an edge in 1..%d", (lua_Integer)k, m->nedges));
        d[k - 1] = (int)(e - 1);
    }
    return (int)n;
}

static void push_path(lua_State *L, const nn_planar *m, const nn_pipe_path *p)
{
    lua_createtable(L, p->n, 0);
    for (int k = 0; k < p->n; k++) {
        lua_createtable(L, 2, 0);
        lua_pushnumber(L, m->vx[p->verts[k]]);
        lua_rawseti(L, -2, 1);
        lua_pushnumber(L, m->vy[p->verts[k]]);
        lua_rawseti(L, -2, 2);
        lua_rawseti(L, -2, k + 1);
    }
}

/* map:pipe_tree(source_edge, {dest_edges}, bend_penalty) -> one path per
 * destination, each a list of points {x, y} from the source; an unreachable
 * destination gives an empty list */
static int map_pipe_tree(lua_State *L)
{
    nn_planar *m = check_map(L, 1);
    int source = check_index(L, 2, m->nedges, "source edge");
    lua_Number penalty = luaL_optnumber(L, 4, 0);
    planar_box *dests = push_box(L);
    int nd = check_dests(L, 3, m, dests);
    nn_sandbox_charge(L, 64 * (uint64_t)m->nedges * (1 + (uint64_t)nd / 8)); /* Dijkstra over every edge */
    planar_box *tree = push_box(L);
    tree->free = free_tree;
    nn_error err = {{0}};
    nn_pipe_tree *t = nn_planar_pipe_tree(m, source, dests->p, nd, penalty, &err);
    if (!t) return luaL_error(L, "%s", err.msg);
    tree->p = t;
    lua_createtable(L, t->npaths, 0);
    for (int i = 0; i < t->npaths; i++) {
        push_path(L, m, &t->paths[i]);
        lua_rawseti(L, -2, i + 1);
    }
    return 1;
}

static int map_gc(lua_State *L)
{
    lplanar *p = luaL_checkudata(L, 1, NN_PLANAR_MT);
    nn_planar_free(p->m);
    p->m = NULL;
    return 0;
}

static int map_tostring(lua_State *L)
{
    lplanar *p = luaL_checkudata(L, 1, NN_PLANAR_MT);
    if (!p->m) lua_pushliteral(L, "nurnie.PlanarMap (freed)");
    else lua_pushfstring(L, "nurnie.PlanarMap (%d panels, %d edges)", p->m->nfaces - 1, p->m->nedges);
    return 1;
}

static const luaL_Reg map_methods[] = {
    {"counts", map_counts},       {"edge", map_edge},           {"edges_of", map_edges_of},
    {"exclude_between", map_exclude_between}, {"is_excluded", map_is_excluded}, {"pipe_tree", map_pipe_tree},
    {"exclude_face", map_exclude_face},
    {NULL, NULL},
};

static const luaL_Reg map_meta[] = {
    {"__gc", map_gc}, {"__close", map_gc}, {"__tostring", map_tostring}, {NULL, NULL},
};

void nn_lplanar_register(lua_State *L, int module_index)
{
    module_index = lua_absindex(L, module_index);
    luaL_newmetatable(L, NN_PLANAR_MT);
    luaL_setfuncs(L, map_meta, 0);
    luaL_newlib(L, map_methods);
    lua_setfield(L, -2, "__index");
    lua_pop(L, 1);
    luaL_newmetatable(L, PLANAR_BOX_MT);
    lua_pushcfunction(L, box_close);
    lua_setfield(L, -2, "__close");
    lua_pushcfunction(L, box_close);
    lua_setfield(L, -2, "__gc");
    lua_pop(L, 1);
    lua_pushcfunction(L, nurnie_planar_map);
    lua_setfield(L, module_index, "planar_map");
}
