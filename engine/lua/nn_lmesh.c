/* nurnie.Mesh: a mesh chunk and the paper's primitives, seen from Lua.
 *
 * The userdata owns its nn_mesh; the job runner takes it back (nn_take_mesh)
 * once the script is done, after which the Lua side sees a freed mesh. */
#include <math.h>
#include <string.h>

#include <lauxlib.h>

#include "nn_lod.h"
#include "nn_lpoly.h"
#include "nn_lua.h"
#include "nn_poly_plate.h"
#include "nn_sandbox.h"

typedef struct lmesh {
    nn_mesh *m;
} lmesh;

#define DEFAULT_SEGMENTS 16

static nn_mesh *check_mesh(lua_State *L, int i)
{
    lmesh *p = luaL_checkudata(L, i, NN_MESH_MT);
    if (!p->m) luaL_error(L, "attempt to use a freed mesh");
    return p->m;
}

/* The userdata first, then the mesh it owns (as liolib makes a file): when
 * either allocation fails, nothing is left that only this C frame could free. */
nn_mesh *nn_push_new_mesh(lua_State *L, const char *name)
{
    lmesh *p = lua_newuserdatauv(L, sizeof *p, 0);
    p->m = NULL;
    luaL_setmetatable(L, NN_MESH_MT);
    if (!(p->m = nn_mesh_new(name))) luaL_error(L, "not enough memory");
    return p->m;
}

nn_mesh *nn_take_mesh(lua_State *L, int idx)
{
    lmesh *p = luaL_testudata(L, idx, NN_MESH_MT);
    if (!p) return NULL;
    nn_mesh *m = p->m;
    p->m = NULL;
    return m;
}

static lua_Number rect_field(lua_State *L, int arg, int i)
{
    lua_rawgeti(L, arg, i);
    int ok;
    lua_Number x = lua_tonumberx(L, -1, &ok);
    lua_pop(L, 1);
    if (!ok || !isfinite(x)) luaL_argerror(L, arg, "a rect is {u0, v0, u1, v1}: four finite numbers");
    return x;
}

void nn_push_rect(lua_State *L, nn_rect r)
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

nn_rect nn_check_rect(lua_State *L, int arg)
{
    luaL_checktype(L, arg, LUA_TTABLE);
    nn_rect r = {rect_field(L, arg, 1), rect_field(L, arg, 2), rect_field(L, arg, 3), rect_field(L, arg, 4)};
    luaL_argcheck(L, r.u0 < r.u1 && r.v0 < r.v1, arg, "rect is empty or inverted (need u0 < u1, v0 < v1)");
    return r;
}

/* ---- options tables ------------------------------------------------------ */

lua_Number nn_opt_number(lua_State *L, int opts, const char *key, lua_Number def)
{
    if (lua_isnoneornil(L, opts)) return def;
    lua_getfield(L, opts, key);
    if (lua_isnil(L, -1)) {
        lua_pop(L, 1);
        return def;
    }
    int ok;
    lua_Number x = lua_tonumberx(L, -1, &ok);
    lua_pop(L, 1);
    if (!ok || !isfinite(x)) luaL_error(L, "option '%s' must be a finite number", key);
    return x;
}

int nn_opt_material(lua_State *L, nn_mesh *m, int opts, const char *kind)
{
    const char *name = kind;
    if (!lua_isnoneornil(L, opts)) {
        lua_getfield(L, opts, "material");
        if (!lua_isnil(L, -1)) {
            name = lua_tostring(L, -1);
            if (!name || lua_type(L, -1) != LUA_TSTRING) luaL_error(L, "option 'material' must be a string");
        }
        lua_pop(L, 1);
    }
    int id = nn_mesh_material(m, name);
    if (id < 0) luaL_error(L, "material '%s': names are 1 to 63 of A-Z a-z 0-9 _ . -", name);
    return id;
}

int nn_check_opts(lua_State *L, int arg)
{
    if (!lua_isnoneornil(L, arg)) luaL_checktype(L, arg, LUA_TTABLE);
    return arg;
}

/* The face budget keeps a script from filling the machine through C memory,
 * which the Lua memory cap does not see. */
static void check_face_budget(lua_State *L, const nn_mesh *m)
{
    lua_Integer budget = 0;
    if (lua_getfield(L, LUA_REGISTRYINDEX, NN_FACE_BUDGET_KEY) == LUA_TNUMBER) budget = lua_tointeger(L, -1);
    lua_pop(L, 1);
    if (budget > 0 && ((lua_Integer)m->nfaces > budget || (lua_Integer)m->nverts > 4 * budget))
        nn_sandbox_limit_error(L, "face limit of %d per node exceeded (raise it with --max-faces)", (int)budget);
}

/* For the bindings in other files that add to a mesh (mesh:part in nn_lpart.c). */
nn_mesh *nn_check_mesh(lua_State *L, int idx) { return check_mesh(L, idx); }
void nn_check_face_budget(lua_State *L, const nn_mesh *m) { check_face_budget(L, m); }

static int primitive_result(lua_State *L, nn_mesh *m, int material, int status, const nn_error *err)
{
    if (status != 0) return luaL_error(L, "%s", err->msg);
    /* What stands in for other shapes at a level of detail (a merged plate,
     * a plate under a box once it goes) is no shape more in --stats. */
    if (!m->lod || m->lod->rank < NN_LOD_ONLY_LAST) nn_mesh_count_shape(m, material);
    check_face_budget(L, m);
    return 0;
}

/* ---- primitives -------------------------------------------------------- */

/* mesh:plate(rect [, {inset=, depth=, material=}]) */
static int mesh_plate(lua_State *L)
{
    nn_mesh *m = check_mesh(L, 1);
    nn_rect r = nn_check_rect(L, 2);
    int o = nn_check_opts(L, 3);
    double inset = nn_opt_number(L, o, "inset", 0), depth = nn_opt_number(L, o, "depth", 0);
    int mat = nn_opt_material(L, m, o, "plate");
    nn_error err = {{0}};
    return primitive_result(L, m, mat, nn_mesh_plate(m, r, inset, depth, mat, &err), &err);
}

/* mesh:poly_plate(poly [, {inset=, depth=, material=}]): a plate over a Poly
 * (a crossing cell's piece of its node's outline) */
static int mesh_poly_plate(lua_State *L)
{
    nn_mesh *m = check_mesh(L, 1);
    const nn_poly *p = nn_check_poly(L, 2);
    int o = nn_check_opts(L, 3);
    double inset = nn_opt_number(L, o, "inset", 0), depth = nn_opt_number(L, o, "depth", 0);
    int mat = nn_opt_material(L, m, o, "plate");
    nn_error err = {{0}};
    return primitive_result(L, m, mat, nn_mesh_poly_plate(m, p, inset, depth, mat, &err), &err);
}

typedef int (*solid_fn)(nn_mesh *, nn_rect, double, double, int, nn_error *);

static int solid(lua_State *L, solid_fn fn, const char *kind)
{
    nn_mesh *m = check_mesh(L, 1);
    nn_rect r = nn_check_rect(L, 2);
    double h = luaL_checknumber(L, 3);
    int o = nn_check_opts(L, 4);
    double base = nn_opt_number(L, o, "base", 0);
    int mat = nn_opt_material(L, m, o, kind);
    nn_error err = {{0}};
    return primitive_result(L, m, mat, fn(m, r, base, h, mat, &err), &err);
}

/* mesh:cuboid(rect, height [, {base=, material=}]) */
static int mesh_cuboid(lua_State *L) { return solid(L, nn_mesh_cuboid, "cuboid"); }
/* mesh:pyramid(rect, height [, {base=, material=}]) */
static int mesh_pyramid(lua_State *L) { return solid(L, nn_mesh_pyramid, "pyramid"); }

typedef int (*round_fn)(nn_mesh *, nn_rect, double, double, int, int, nn_error *);

static int round_solid(lua_State *L, round_fn fn, const char *kind)
{
    nn_mesh *m = check_mesh(L, 1);
    nn_rect r = nn_check_rect(L, 2);
    double h = luaL_checknumber(L, 3);
    int o = nn_check_opts(L, 4);
    double base = nn_opt_number(L, o, "base", 0);
    double seg = nn_opt_number(L, o, "segments", DEFAULT_SEGMENTS);
    luaL_argcheck(L, seg >= 3 && seg <= 256 && seg == floor(seg), 4, "segments must be an integer from 3 to 256");
    int mat = nn_opt_material(L, m, o, kind);
    nn_error err = {{0}};
    return primitive_result(L, m, mat, fn(m, r, base, h, (int)seg, mat, &err), &err);
}

/* mesh:cylinder(rect, height [, {base=, segments=, material=}]) */
static int mesh_cylinder(lua_State *L) { return round_solid(L, nn_mesh_cylinder, "cylinder"); }
/* mesh:cone(rect, height [, {base=, segments=, material=}]) */
static int mesh_cone(lua_State *L) { return round_solid(L, nn_mesh_cone, "cone"); }

/* mesh:wedge(rect, height, high_side [, {base=, material=}]); high_side is
 * "u0", "u1", "v0" or "v1": the side where the wedge is tallest. */
static int mesh_wedge(lua_State *L)
{
    static const char *const sides[] = {"u0", "u1", "v0", "v1", NULL};
    nn_mesh *m = check_mesh(L, 1);
    nn_rect r = nn_check_rect(L, 2);
    double h = luaL_checknumber(L, 3);
    int side = luaL_checkoption(L, 4, NULL, sides);
    int o = nn_check_opts(L, 5);
    double base = nn_opt_number(L, o, "base", 0);
    int mat = nn_opt_material(L, m, o, "wedge");
    nn_error err = {{0}};
    return primitive_result(L, m, mat, nn_mesh_wedge(m, r, base, h, (enum nn_side)side, mat, &err), &err);
}

/* ---- raw geometry ------------------------------------------------------ */

/* mesh:vertex(s, t, h) -> index (1-based) */
static int mesh_vertex(lua_State *L)
{
    nn_mesh *m = check_mesh(L, 1);
    double s = luaL_checknumber(L, 2), t = luaL_checknumber(L, 3), h = luaL_checknumber(L, 4);
    luaL_argcheck(L, isfinite(s) && isfinite(t) && isfinite(h), 2, "coordinates must be finite");
    long i = nn_mesh_vertex(m, s, t, h);
    if (i < 0) return luaL_error(L, "not enough memory");
    check_face_budget(L, m);
    lua_pushinteger(L, (lua_Integer)i + 1);
    return 1;
}

/* mesh:face(material, a, b, c [, d]): a triangle or quad of 1-based vertex
 * indices, counter-clockwise seen from outside. */
static int mesh_face(lua_State *L)
{
    nn_mesh *m = check_mesh(L, 1);
    luaL_checkstring(L, 2);
    int n = lua_gettop(L) - 2;
    luaL_argcheck(L, n == 3 || n == 4, 2, "a face has 3 or 4 vertices");
    long idx[4];
    for (int i = 0; i < n; i++) {
        lua_Integer v = luaL_checkinteger(L, 3 + i);
        luaL_argcheck(L, v >= 1 && (size_t)v <= m->nverts, 3 + i, "no such vertex");
        idx[i] = (long)v - 1;
    }
    int mat = nn_mesh_material(m, lua_tostring(L, 2));
    if (mat < 0) return luaL_argerror(L, 2, "material names are 1 to 63 of A-Z a-z 0-9 _ . -");
    if (nn_mesh_face(m, mat, n, idx) != 0) return luaL_error(L, "not enough memory");
    check_face_budget(L, m);
    return 0;
}

/* mesh:color(material, {r, g, b}): the material's colour in this chunk (its
 * MTL Kd), each component in [0, 1]. */
static int mesh_color(lua_State *L)
{
    nn_mesh *m = check_mesh(L, 1);
    const char *name = luaL_checkstring(L, 2);
    luaL_checktype(L, 3, LUA_TTABLE);
    float rgb[3];
    for (int k = 0; k < 3; k++) {
        lua_rawgeti(L, 3, k + 1);
        int ok;
        lua_Number x = lua_tonumberx(L, -1, &ok);
        lua_pop(L, 1);
        luaL_argcheck(L, ok && x >= 0 && x <= 1, 3, "a colour is {r, g, b}: three numbers from 0 to 1");
        rgb[k] = (float)x;
    }
    if (nn_mesh_set_color(m, name, rgb) != 0)
        return luaL_argerror(L, 2, "material names are 1 to 63 of A-Z a-z 0-9 _ . -");
    return 0;
}

/* mesh:socket(kind, s, t, h [, {size = 1, dir = {0, 0, 1}}]): a point a game
 * attaches something to (nn_socket), in the node's coordinates. */
static int mesh_socket(lua_State *L)
{
    nn_mesh *m = check_mesh(L, 1);
    const char *kind = luaL_checkstring(L, 2);
    double at[3] = {luaL_checknumber(L, 3), luaL_checknumber(L, 4), luaL_checknumber(L, 5)}, dir[3] = {0, 0, 1};
    if (!lua_isnoneornil(L, 6)) luaL_checktype(L, 6, LUA_TTABLE);
    double size = nn_opt_number(L, 6, "size", 1);
    if (!lua_isnoneornil(L, 6)) {
        lua_getfield(L, 6, "dir");
        if (!lua_isnil(L, -1)) {
            luaL_argcheck(L, lua_istable(L, -1), 6, "dir is {ds, dt, dh}: three finite numbers, not all 0");
            for (int k = 0; k < 3; k++) {
                lua_rawgeti(L, -1, k + 1);
                int ok;
                dir[k] = lua_tonumberx(L, -1, &ok);
                lua_pop(L, 1);
                luaL_argcheck(L, ok && isfinite(dir[k]), 6, "dir is {ds, dt, dh}: three finite numbers, not all 0");
            }
        }
        lua_pop(L, 1);
    }
    int rc = nn_mesh_socket(m, kind, at, dir, size);
    if (rc == -2) return luaL_error(L, "not enough memory");
    if (rc) return luaL_error(L, "mesh:socket: a kind is 1 to 31 of A-Z a-z 0-9 _, the point finite, size > 0, "
                                 "dir not zero (got kind '%s', size %f)", kind, size);
    return 0;
}

/* mesh:counts() -> vertices, faces */
static int mesh_counts(lua_State *L)
{
    nn_mesh *m = check_mesh(L, 1);
    lua_pushinteger(L, (lua_Integer)m->nverts);
    lua_pushinteger(L, (lua_Integer)m->nfaces);
    return 2;
}

/* mesh:name() -> the OBJ object name */
static int mesh_name(lua_State *L)
{
    lua_pushstring(L, check_mesh(L, 1)->name);
    return 1;
}

/* mesh:node_plate(node [, {inset=, depth=, material=}]): one plate over the
 * whole node, its outline or its rectangle: the node's hull in a few faces,
 * for its coarsest level of detail. */
static int mesh_node_plate(lua_State *L)
{
    nn_mesh *m = check_mesh(L, 1);
    const nn_node *n = nn_check_node(L, 2);
    int o = nn_check_opts(L, 3);
    double inset = nn_opt_number(L, o, "inset", 0), depth = nn_opt_number(L, o, "depth", 0);
    int mat = nn_opt_material(L, m, o, "plate");
    nn_error err = {{0}};
    int rc = n->outline ? nn_mesh_poly_plate(m, n->outline, inset, depth, mat, &err)
                        : nn_mesh_plate(m, (nn_rect){0, 0, n->size[0], n->size[1]}, inset, depth, mat, &err);
    return primitive_result(L, m, mat, rc, &err);
}

/* ---- levels of detail (nn_lod.h; the policy is scripts/nurnie/lod.lua) --- */

/* mesh:lod_rank(r): the faces added from now on have rank r, 0 .. 255, or
 * stand in for rank r - 256 (256 .. 511). */
static int mesh_lod_rank(lua_State *L)
{
    nn_mesh *m = check_mesh(L, 1);
    lua_Integer r = luaL_checkinteger(L, 2);
    luaL_argcheck(L, r >= 0 && r < NN_LOD_ALL_RANKS, 2, "a rank is an integer from 0 to 511");
    if (nn_lod_set_rank(m, (int)r) != 0) return luaL_error(L, "not enough memory");
    return 0;
}

/* mesh:lod_histogram() -> {t0, ..., t511}: triangles per rank (rank r at r + 1). */
static int mesh_lod_histogram(lua_State *L)
{
    uint64_t tris[NN_LOD_ALL_RANKS];
    nn_lod_histogram(check_mesh(L, 1), tris);
    lua_createtable(L, NN_LOD_ALL_RANKS, 0);
    for (int r = 0; r < NN_LOD_ALL_RANKS; r++) {
        lua_pushinteger(L, (lua_Integer)tris[r]);
        lua_rawseti(L, -2, r + 1);
    }
    return 1;
}

/* mesh:lod_cuts({c1, ..., cn}): level k keeps the ranks from ck (255: the
 * merged faces alone); never decreasing. */
static int mesh_lod_cuts(lua_State *L)
{
    nn_mesh *m = check_mesh(L, 1);
    luaL_checktype(L, 2, LUA_TTABLE);
    int cut[NN_LOD_MAX], n = (int)lua_rawlen(L, 2);
    luaL_argcheck(L, n >= 1 && n <= NN_LOD_MAX, 2, "one cut per coarser level, 1 to 8 of them");
    for (int k = 0; k < n; k++) {
        lua_rawgeti(L, 2, k + 1);
        int ok;
        lua_Integer c = lua_tointegerx(L, -1, &ok);
        lua_pop(L, 1);
        luaL_argcheck(L, ok && c >= 0 && c < NN_LOD_RANKS, 2, "a cut is an integer from 0 to 255");
        cut[k] = (int)c;
    }
    if (nn_lod_set_cuts(m, cut, n) != 0) return luaL_argerror(L, 2, "a coarser level cannot cut below the level before");
    return 0;
}

/* mesh:lod_triangles(k) -> the triangles level k keeps. */
static int mesh_lod_triangles(lua_State *L)
{
    nn_mesh *m = check_mesh(L, 1);
    lua_Integer k = luaL_checkinteger(L, 2);
    luaL_argcheck(L, k >= 0 && k <= NN_LOD_MAX, 2, "a level is 0 to 8");
    lua_pushinteger(L, (lua_Integer)nn_lod_triangles(m, (int)k));
    return 1;
}

static int mesh_gc(lua_State *L)
{
    lmesh *p = luaL_checkudata(L, 1, NN_MESH_MT);
    nn_mesh_free(p->m);
    p->m = NULL;
    return 0;
}

static int mesh_tostring(lua_State *L)
{
    lmesh *p = luaL_checkudata(L, 1, NN_MESH_MT);
    if (!p->m) lua_pushliteral(L, "nurnie.Mesh (freed)");
    else lua_pushfstring(L, "nurnie.Mesh '%s' (%d vertices, %d faces)", p->m->name, (int)p->m->nverts, (int)p->m->nfaces);
    return 1;
}

static const luaL_Reg mesh_methods[] = {
    {"plate", mesh_plate},   {"poly_plate", mesh_poly_plate}, {"cuboid", mesh_cuboid}, {"wedge", mesh_wedge},
    {"cylinder", mesh_cylinder}, {"cone", mesh_cone}, {"pyramid", mesh_pyramid},
    {"vertex", mesh_vertex}, {"face", mesh_face},     {"counts", mesh_counts},
    {"name", mesh_name},     {"color", mesh_color},
    {"node_plate", mesh_node_plate}, {"lod_rank", mesh_lod_rank}, {"lod_histogram", mesh_lod_histogram}, {"lod_cuts", mesh_lod_cuts},
    {"lod_triangles", mesh_lod_triangles}, {"socket", mesh_socket}, {NULL, NULL},
};

static const luaL_Reg mesh_meta[] = {
    {"__gc", mesh_gc}, {"__close", mesh_gc}, {"__tostring", mesh_tostring}, {NULL, NULL},
};

void nn_open_mesh(lua_State *L)
{
    luaL_newmetatable(L, NN_MESH_MT);
    luaL_setfuncs(L, mesh_meta, 0);
    luaL_newlib(L, mesh_methods);
    lua_setfield(L, -2, "__index");
    lua_pop(L, 1);
}
