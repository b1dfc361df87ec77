/* nurnie.Grid: a node's grid of cells and its pattern cells, seen from Lua;
 * and nurnie.shared_sides, which sub-panels of the grid meet along a whole side.
 * Indices are 1-based here and 0-based in the core; rects are {u0, v0, u1, v1}. */
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>

#include "nn_cover.h"
#include "nn_grid.h"
#include "nn_lgrid.h"
#include "nn_lpoly.h"
#include "nn_lua.h"
#include "nn_sandbox.h"

#define MAX_SHAPE 64
#define EDGES_BOX_MT "nurnie.EdgesBox"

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

/* Lengths this close are equal, for a node: as the frame's tolerance, from its own extent. */
static double node_tolerance(const nn_node *n)
{
    double m = fmax(fabs(n->origin.x), fmax(fabs(n->origin.y), fabs(n->origin.z))) + n->size[0] + n->size[1];
    return 1e-6 * (1 + m);
}

/* nurnie.grid(width, height, cell [, node]) -> Grid; with a node that has an
 * outline, every cell learns how the outline covers it (grid:cover). */
static int nurnie_grid(lua_State *L)
{
    double w = luaL_checknumber(L, 1), h = luaL_checknumber(L, 2), cell = luaL_checknumber(L, 3);
    const nn_node *node = lua_isnoneornil(L, 4) ? NULL : nn_check_node(L, 4);
    check_cell_budget(L, w, h, cell);
    /* The userdata exists (empty) before the grid does, so no failure below
     * can leave the grid without an owner. */
    lgrid *p = lua_newuserdatauv(L, sizeof *p, 0);
    p->g = NULL;
    luaL_setmetatable(L, NN_GRID_MT);
    nn_error err = {{0}};
    p->g = nn_grid_new(w, h, cell, &err);
    if (!p->g) return luaL_error(L, "%s", err.msg);
    if (node && node->outline && nn_cover_classify(p->g, node->outline, node_tolerance(node), &err))
        return luaL_error(L, "%s", err.msg);
    return 1;
}

/* grid:cover(i, j) -> "inside", "crossing" or "outside": how the node's
 * outline covers the cell ("inside" everywhere on a plain node) */
static int grid_cover(lua_State *L)
{
    static const char *const names[] = {"inside", "crossing", "outside"};
    nn_grid *g = check_grid(L, 1);
    int i, j;
    check_cell(L, g, 2, &i, &j);
    lua_pushstring(L, names[nn_grid_cover(g, i, j)]);
    return 1;
}

/* grid:piece(i, j) -> Poly: the part of the outline in a crossing cell, or nil */
static int grid_piece(lua_State *L)
{
    nn_grid *g = check_grid(L, 1);
    int i, j;
    check_cell(L, g, 2, &i, &j);
    const nn_poly *p = g->piece ? g->piece[(size_t)j * (size_t)g->nu + (size_t)i] : NULL;
    if (p) nn_push_poly(L, p);
    else lua_pushnil(L);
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
    nn_push_rect(L, nn_grid_cell(g, i, j));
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

/* The optional rule after the anchor: "apart" (the default, so that a
 * script written before the rule existed stamps as it did), "touch", "free". */
static enum nn_stamp_rule check_rule(lua_State *L, int arg)
{
    const char *name = luaL_optstring(L, arg, "apart");
    int rule = nn_stamp_rule_from_name(name);
    if (rule < 0) luaL_argerror(L, arg, lua_pushfstring(L, "stamp rule must be \"apart\", \"touch\" or \"free\", got \"%s\"", name));
    return (enum nn_stamp_rule)rule;
}

static int stamp_args(lua_State *L, nn_grid **g, int offsets[2 * MAX_SHAPE], int *i, int *j, enum nn_stamp_rule *rule)
{
    *g = check_grid(L, 1);
    int n = check_shape(L, 2, offsets);
    check_cell(L, *g, 3, i, j);
    *rule = check_rule(L, 5);
    return n;
}

/* grid:can_stamp(shape, i, j [, rule]) -> how many cells a stamp there would
 * mark, or false when it does not fit */
static int grid_can_stamp(lua_State *L)
{
    nn_grid *g;
    int offsets[2 * MAX_SHAPE], i, j;
    enum nn_stamp_rule rule;
    int n = stamp_args(L, &g, offsets, &i, &j, &rule);
    int fresh = nn_grid_can_stamp(g, offsets, n, i, j, rule);
    if (fresh > 0) lua_pushinteger(L, fresh);
    else lua_pushboolean(L, 0);
    return 1;
}

/* grid:stamp(shape, i, j [, rule]) -> how many cells it marked, or false
 * (marking nothing) when the shape does not fit there */
static int grid_stamp(lua_State *L)
{
    nn_grid *g;
    int offsets[2 * MAX_SHAPE], i, j;
    enum nn_stamp_rule rule;
    int n = stamp_args(L, &g, offsets, &i, &j, &rule);
    int fresh = nn_grid_stamp(g, offsets, n, i, j, rule);
    if (fresh > 0) lua_pushinteger(L, fresh);
    else lua_pushboolean(L, 0);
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
    lua_pushstring(L, nn_pattern_class_name(nn_pattern_classify(nn_grid_mask(g, i, j), &rotation)));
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

/* ---- sub-panels that share a whole side --------------------------------- */

/* Two edges meet when their coordinates round to the same millionth of a unit
 * (so that rounding in the split cannot part them); a rect shares a whole side
 * of another when its span along that side covers the other's to SPAN_EPS. */
#define EDGE_STEPS 1e6
#define SPAN_EPS 1e-7
#define MAX_COORD 1e12 /* keys stay integers that a double and an int64 hold exactly */

/* The sides u0, u1, v0, v1 of a rect (slots 0..3 of {u0, v0, u1, v1}): the
 * slot of the side's coordinate, the slot the edge of a rect across it has
 * there, and the slots of the span along it. */
static const int SIDE_AT[4] = {0, 2, 1, 3}, SIDE_FACING[4] = {2, 0, 3, 1};
static const int SIDE_LO[4] = {1, 1, 0, 0}, SIDE_HI[4] = {3, 3, 2, 2};

/* Every edge of every rect (edge e = slot * n + rect), chained by slot and
 * key in a hash table, each chain in rect order. The arrays are one block,
 * which a to-be-closed box owns while Lua reads the rects and takes the
 * answers (either can raise). */
typedef struct edge_table {
    int n;
    double *r;     /* r[4 * i + slot]: the rects' coordinates */
    double *key;   /* key[e]: the edge's coordinate in millionths, rounded */
    int *next;     /* next[e]: the chain's next edge + 1, or 0 */
    int *head;     /* head[b]: the first edge + 1 of the chain in bucket b, or 0 */
    uint32_t mask; /* buckets - 1 (a power of two, more than the edges) */
} edge_table;

static int edges_box_close(lua_State *L)
{
    void **box = luaL_checkudata(L, 1, EDGES_BOX_MT);
    free(*box); /* idempotent: __close and then __gc both come here */
    *box = NULL;
    return 0;
}

static double edge_key(double x)
{
    return floor(x * EDGE_STEPS + 0.5);
}

/* The bucket of the chain of edges of `slot` with `key` (empty if none). */
static uint32_t edge_bucket(const edge_table *t, int slot, double key)
{
    uint64_t h = ((uint64_t)(int64_t)key * 4 + (uint64_t)slot) * UINT64_C(0x9E3779B97F4A7C15);
    uint32_t b = (uint32_t)(h >> 32) & t->mask;
    int first = slot * t->n, end = first + t->n; /* the edges of `slot` */
    while (t->head[b]) {
        int e = t->head[b] - 1;
        if (e >= first && e < end && t->key[e] == key) break;
        b = (b + 1) & t->mask;
    }
    return b;
}

/* Rect k of the list at arg into q (as nn_check_rect, but read in one go:
 * this runs for every sub-panel of a ship). */
static void read_rect(lua_State *L, int arg, lua_Integer k, double q[4])
{
    int ok = lua_rawgeti(L, arg, k) == LUA_TTABLE;
    for (int i = 0; i < 4 && ok; i++) {
        lua_rawgeti(L, -1 - i, i + 1);
        q[i] = lua_tonumberx(L, -1, &ok);
        ok = ok && fabs(q[i]) <= MAX_COORD;
    }
    if (!ok || !(q[0] < q[2] && q[1] < q[3]))
        luaL_argerror(L, arg, lua_pushfstring(L, "rect %I must be {u0, v0, u1, v1} with u0 < u1 and v0 < v1, "
                                                 "four numbers within 1e12", k));
    lua_pop(L, 5);
}

/* The rects of the list at arg, their edges chained; the box that owns the
 * arrays is left on the stack, to be closed. */
static void edge_table_build(lua_State *L, int arg, edge_table *t)
{
    luaL_checktype(L, arg, LUA_TTABLE);
    lua_Unsigned n = lua_rawlen(L, arg);
    luaL_argcheck(L, n <= INT_MAX / 16, arg, "too many rects");
    size_t buckets = 16; /* more than the edges, so that a probe always ends */
    while (buckets < 8 * n) buckets *= 2;
    size_t edges = 4 * (size_t)n;
    void **box = lua_newuserdatauv(L, sizeof *box, 0);
    *box = NULL;
    luaL_setmetatable(L, EDGES_BOX_MT);
    lua_toclose(L, -1);
    char *p = *box = malloc(edges * (2 * sizeof(double) + sizeof(int)) + buckets * sizeof(int));
    if (!p) luaL_error(L, "not enough memory");
    t->n = (int)n;
    t->r = (double *)p;
    t->key = t->r + edges;
    t->next = (int *)(t->key + edges);
    t->head = t->next + edges;
    t->mask = (uint32_t)(buckets - 1);
    memset(t->head, 0, buckets * sizeof(int));
    for (int i = 0; i < t->n; i++) {
        double *q = t->r + 4 * (size_t)i;
        read_rect(L, arg, i + 1, q);
        for (int slot = 0; slot < 4; slot++) t->key[(size_t)slot * n + (size_t)i] = edge_key(q[slot]);
    }
    /* Pushed at the front from the last rect down, each chain runs in rect order. */
    for (int slot = 0; slot < 4; slot++)
        for (int i = t->n - 1; i >= 0; i--) {
            int e = slot * t->n + i;
            uint32_t b = edge_bucket(t, slot, t->key[e]);
            t->next[e] = t->head[b];
            t->head[b] = e + 1;
        }
}

/* The first rect (0-based) across side s of rect i that spans that whole side, or -1. */
static int edge_across(const edge_table *t, int i, int s)
{
    int facing = SIDE_FACING[s], lo = SIDE_LO[s], hi = SIDE_HI[s];
    const double *a = t->r + 4 * (size_t)i;
    uint32_t b = edge_bucket(t, facing, t->key[SIDE_AT[s] * t->n + i]);
    for (int c = t->head[b]; c; c = t->next[c - 1]) {
        int j = c - 1 - facing * t->n;
        const double *q = t->r + 4 * (size_t)j;
        if (q[lo] <= a[lo] + SPAN_EPS && q[hi] >= a[hi] - SPAN_EPS) return j;
    }
    return -1;
}

/* Query m of the optional list of indices at arg (0-based), or m itself. */
static int query_index(lua_State *L, int arg, int m, int n)
{
    if (lua_isnil(L, arg)) return m;
    lua_rawgeti(L, arg, m + 1);
    int ok;
    lua_Integer i = lua_tointegerx(L, -1, &ok);
    lua_pop(L, 1);
    if (!ok || i < 1 || i > n)
        luaL_argerror(L, arg, lua_pushfstring(L, "entry %d must be an index of rects, 1 to %d", m + 1, n));
    return (int)(i - 1);
}

/* nurnie.shared_sides(rects [, which]) -> four lists, for the sides u0, u1, v0,
 * v1: entry m of list s is the index of the first rect whose opposite edge lies
 * along side s of rect which[m] (of rects[m] without `which`) and that spans
 * all of it, or false. */
static int nurnie_shared_sides(lua_State *L)
{
    lua_settop(L, 2); /* the box goes above the arguments */
    if (!lua_isnil(L, 2)) luaL_checktype(L, 2, LUA_TTABLE);
    edge_table t;
    edge_table_build(L, 1, &t);
    lua_Unsigned nq = lua_isnil(L, 2) ? (lua_Unsigned)t.n : lua_rawlen(L, 2);
    luaL_argcheck(L, nq <= INT_MAX / 4, 2, "too many indices");
    int queries = (int)nq;
    nn_sandbox_charge(L, 16 * ((uint64_t)t.n + (uint64_t)queries));
    lua_createtable(L, 4, 0);
    for (int s = 0; s < 4; s++) lua_createtable(L, queries, 0);
    for (int m = 0; m < queries; m++) {
        int i = query_index(L, 2, m, t.n);
        for (int s = 0; s < 4; s++) {
            int j = edge_across(&t, i, s);
            if (j >= 0) lua_pushinteger(L, j + 1);
            else lua_pushboolean(L, 0);
            lua_rawseti(L, -5 + s, m + 1);
        }
    }
    for (int s = 3; s >= 0; s--) lua_rawseti(L, -2 - s, s + 1);
    return 1;
}

/* grid:mirror(bits): the directions (bit 0 +u, 1 +v, 2 -u, 3 -v) beyond
 * whose border lies the grid's mirror image (node.cut on a half); masks,
 * classes and the "apart" rule count a cell's image there as its neighbour.
 * Returns the grid. */
static int grid_mirror(lua_State *L)
{
    nn_grid *g = check_grid(L, 1);
    lua_Integer m = luaL_checkinteger(L, 2);
    luaL_argcheck(L, m >= 0 && m <= 15, 2, "must be a mask of directions, 0 to 15");
    g->mirror = (int)m;
    lua_settop(L, 1);
    return 1;
}

static const luaL_Reg grid_methods[] = {
    {"size", grid_size},           {"cell_size", grid_cell_size}, {"cell", grid_cell},
    {"is_edge", grid_is_edge},     {"is_pattern", grid_is_pattern}, {"can_stamp", grid_can_stamp},
    {"stamp", grid_stamp},         {"mask", grid_mask},           {"class", grid_class},
    {"cover", grid_cover},         {"piece", grid_piece},         {"mirror", grid_mirror},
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
    luaL_newmetatable(L, EDGES_BOX_MT);
    lua_pushcfunction(L, edges_box_close);
    lua_setfield(L, -2, "__close");
    lua_pushcfunction(L, edges_box_close);
    lua_setfield(L, -2, "__gc");
    lua_pop(L, 1);
    lua_pushcfunction(L, nurnie_grid);
    lua_setfield(L, module_index, "grid");
    lua_pushcfunction(L, nurnie_shared_sides);
    lua_setfield(L, module_index, "shared_sides");
}
