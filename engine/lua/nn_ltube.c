/* mesh:tube and mesh:collar: the pipes of nn_tube on nurnie.Mesh. */
#include "nn_ltube.h"

#include <limits.h>
#include <math.h>

#include <lauxlib.h>

#include "nn_lua.h"
#include "nn_tube.h"

#define DEFAULT_SEGMENTS 10
#define DEFAULT_MATERIAL "pipe"

static int opt_segments(lua_State *L, int opts)
{
    lua_Number seg = nn_opt_number(L, opts, "segments", DEFAULT_SEGMENTS);
    if (seg < NN_TUBE_SEGMENTS_MIN || seg > NN_TUBE_SEGMENTS_MAX || seg != floor(seg))
        luaL_error(L, "option 'segments' must be an integer from %d to %d", NN_TUBE_SEGMENTS_MIN,
                   NN_TUBE_SEGMENTS_MAX);
    return (int)seg;
}

/* Like the primitives of nn_lmesh.c: raise the core's message, or count the
 * shape and hold the mesh to the face budget. */
static int result(lua_State *L, nn_mesh *m, int material, int status, const nn_error *err)
{
    if (status != 0) return luaL_error(L, "%s", err->msg);
    nn_mesh_count_shape(m, material);
    nn_check_face_budget(L, m);
    return 0;
}

/* ---- points -------------------------------------------------------------- */

static void bad_point(lua_State *L, int arg, lua_Integer i)
{
    luaL_argerror(L, arg, lua_pushfstring(L, "points[%I] must be {s, t}: two numbers", (LUAI_UACINT)i));
}

static lua_Number point_coord(lua_State *L, int arg, lua_Integer i, int j)
{
    lua_rawgeti(L, -1, j);
    int ok;
    lua_Number x = lua_tonumberx(L, -1, &ok);
    lua_pop(L, 1);
    if (!ok) bad_point(L, arg, i);
    return x;
}

/* The list {{s, t}, ...} at arg as 2n doubles in a userdata left on the stack,
 * so that the buffer is collected even when a later check raises. */
static double *check_points(lua_State *L, int arg, int *npts)
{
    luaL_checktype(L, arg, LUA_TTABLE);
    lua_Unsigned n = lua_rawlen(L, arg);
    luaL_argcheck(L, n <= (lua_Unsigned)(INT_MAX / 2), arg, "too many points");
    double *p = lua_newuserdatauv(L, (n ? n : 1) * 2 * sizeof *p, 0);
    for (lua_Integer i = 1; i <= (lua_Integer)n; i++) {
        if (lua_rawgeti(L, arg, i) != LUA_TTABLE)
            bad_point(L, arg, i);
        p[2 * (i - 1)] = point_coord(L, arg, i, 1);
        p[2 * (i - 1) + 1] = point_coord(L, arg, i, 2);
        lua_pop(L, 1);
    }
    *npts = (int)n;
    return p;
}

/* ---- methods ------------------------------------------------------------- */

/* mesh:tube(points, radius [, {height=, segments=, material=}]) */
static int mesh_tube(lua_State *L)
{
    nn_mesh *m = nn_check_mesh(L, 1);
    double radius = luaL_checknumber(L, 3);
    int o = nn_check_opts(L, 4);
    double height = nn_opt_number(L, o, "height", radius);
    int segments = opt_segments(L, o);
    int mat = nn_opt_material(L, m, o, DEFAULT_MATERIAL);
    int npts;
    const double *pts = check_points(L, 2, &npts);
    nn_error err = {{0}};
    return result(L, m, mat, nn_mesh_tube(m, pts, npts, height, radius, segments, mat, &err), &err);
}

/* mesh:collar(s, t, dir_s, dir_t, radius, length [, {height=, segments=, material=}]) */
static int mesh_collar(lua_State *L)
{
    nn_mesh *m = nn_check_mesh(L, 1);
    double s = luaL_checknumber(L, 2), t = luaL_checknumber(L, 3);
    double ds = luaL_checknumber(L, 4), dt = luaL_checknumber(L, 5);
    double radius = luaL_checknumber(L, 6), length = luaL_checknumber(L, 7);
    int o = nn_check_opts(L, 8);
    double height = nn_opt_number(L, o, "height", radius);
    int segments = opt_segments(L, o);
    int mat = nn_opt_material(L, m, o, DEFAULT_MATERIAL);
    nn_error err = {{0}};
    int status = nn_mesh_collar(m, s, t, ds, dt, height, radius, length, segments, mat, &err);
    return result(L, m, mat, status, &err);
}

void nn_ltube_register(lua_State *L)
{
    if (luaL_getmetatable(L, NN_MESH_MT) != LUA_TTABLE || lua_getfield(L, -1, "__index") != LUA_TTABLE)
        luaL_error(L, "nn_ltube_register: %s must be registered first", NN_MESH_MT);
    lua_pushcfunction(L, mesh_tube);
    lua_setfield(L, -2, "tube");
    lua_pushcfunction(L, mesh_collar);
    lua_setfield(L, -2, "collar");
    lua_pop(L, 2);
}
