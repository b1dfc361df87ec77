/* nurnie.Node: a read-only view of one frame node. The frame outlives every
 * Lua state, so the userdata holds a pointer and an index, nothing to free. */
#include <math.h>
#include <string.h>

#include <cjson/cJSON.h>
#include <lauxlib.h>

#include "nn_clip.h"
#include "nn_lpoly.h"
#include "nn_lua.h"
#include "nn_vec.h"

typedef struct lnode {
    const nn_frame *f;
    int idx;
} lnode;

static const nn_node *check_node(lua_State *L, int i, const nn_frame **f)
{
    lnode *p = luaL_checkudata(L, i, NN_NODE_MT);
    if (f) *f = p->f;
    return &p->f->nodes[p->idx];
}

const nn_node *nn_check_node(lua_State *L, int idx) { return check_node(L, idx, NULL); }

void nn_push_node(lua_State *L, const nn_frame *f, int idx)
{
    lnode *p = lua_newuserdatauv(L, sizeof *p, 1); /* the uservalue keeps a script's frame alive */
    p->f = f;
    p->idx = idx;
    luaL_setmetatable(L, NN_NODE_MT);
}

static void push_vec(lua_State *L, nn_vec3 v)
{
    lua_createtable(L, 3, 0);
    lua_pushnumber(L, v.x);
    lua_rawseti(L, -2, 1);
    lua_pushnumber(L, v.y);
    lua_rawseti(L, -2, 2);
    lua_pushnumber(L, v.z);
    lua_rawseti(L, -2, 3);
}

static void push_numbers(lua_State *L, const double *x, int n)
{
    lua_createtable(L, n, 0);
    for (int i = 0; i < n; i++) {
        lua_pushnumber(L, x[i]);
        lua_rawseti(L, -2, i + 1);
    }
}

void nn_push_json(lua_State *L, const cJSON *j)
{
    luaL_checkstack(L, 4, "JSON too deep");
    if (cJSON_IsNumber(j)) {
        double x = j->valuedouble;
        if (x == (double)(lua_Integer)x && x > -9007199254740992.0 && x < 9007199254740992.0)
            lua_pushinteger(L, (lua_Integer)x);
        else lua_pushnumber(L, x);
    } else if (cJSON_IsString(j)) lua_pushstring(L, j->valuestring);
    else if (cJSON_IsBool(j)) lua_pushboolean(L, cJSON_IsTrue(j));
    else if (cJSON_IsArray(j)) {
        lua_newtable(L);
        int i = 1;
        for (const cJSON *e = j->child; e; e = e->next, i++) {
            nn_push_json(L, e);
            lua_rawseti(L, -2, i);
        }
    } else if (cJSON_IsObject(j)) {
        lua_newtable(L);
        for (const cJSON *e = j->child; e; e = e->next) {
            nn_push_json(L, e);
            lua_setfield(L, -2, e->string);
        }
    } else lua_pushnil(L);
}

/* node:has_tag(tag) -> boolean */
static int node_has_tag(lua_State *L)
{
    const nn_node *n = check_node(L, 1, NULL);
    const char *tag = luaL_checkstring(L, 2);
    int found = 0;
    for (int i = 0; i < n->ntags && !found; i++) found = strcmp(n->tags[i], tag) == 0;
    lua_pushboolean(L, found);
    return 1;
}

/* node:point(s, t [, h]) -> x, y, z: world position of a node-local point */
static int node_point(lua_State *L)
{
    const nn_node *n = check_node(L, 1, NULL);
    nn_vec3 p = nn_node_point(n, luaL_checknumber(L, 2), luaL_checknumber(L, 3), luaL_optnumber(L, 4, 0));
    lua_pushnumber(L, p.x);
    lua_pushnumber(L, p.y);
    lua_pushnumber(L, p.z);
    return 3;
}

/* node:mirror_point(s, t) -> s', t': where the mirror image of a local point
 * lies in the partner's local coordinates (the point itself when unpaired). */
static int node_mirror_point(lua_State *L)
{
    const nn_node *n = check_node(L, 1, NULL);
    double s = luaL_checknumber(L, 2), t = luaL_checknumber(L, 3);
    const double *m = n->mirror_map;
    if (n->partner < 0) {
        lua_pushnumber(L, s);
        lua_pushnumber(L, t);
    } else {
        lua_pushnumber(L, m[0] * s + m[1] * t + m[2]);
        lua_pushnumber(L, m[3] * s + m[4] * t + m[5]);
    }
    return 2;
}

/* A half's side on the mirror plane, as a grid direction (0 +u, 1 +v, 2 -u,
 * 3 -v; grid:mask's bits): of its four edges, the one whose corners lie
 * nearest the plane, when they lie on it (up to rounding). -1 for a node
 * that is not a half, or a tile of one away from the plane. */
static int cut_side(const nn_frame *f, const nn_node *n)
{
    if (!n->half || f->symmetry == NN_SYM_NONE) return -1;
    int axis = f->symmetry;
    double o = nn_v3_get(n->origin, axis) - f->symmetry_at, du = n->size[0] * nn_v3_get(n->u, axis),
           dv = n->size[1] * nn_v3_get(n->v, axis);
    /* the corners at (s, t) = (0, 0), (w, 0), (0, h), (w, h), along the axis */
    double c00 = fabs(o), c10 = fabs(o + du), c01 = fabs(o + dv), c11 = fabs(o + du + dv);
    double far[4] = {c10 + c11, c01 + c11, c00 + c01, c00 + c10};
    int best = 0;
    for (int d = 1; d < 4; d++)
        if (far[d] < far[best]) best = d;
    /* A tile of a half copies its half-ness but may not reach the plane. */
    double scale = 1 + fabs(o) + fabs(du) + fabs(dv);
    return far[best] <= 1e-9 * scale ? best : -1;
}

/* The lower of a node's order and its mirror partner's (its own order when
 * unpaired): the same for both nodes of a pair, so that a rule comparing these
 * decides the same on both sides of the mirror plane. */
static lua_Integer pair_order(const nn_frame *f, int idx)
{
    int partner = f->nodes[idx].partner;
    return (lua_Integer)(partner >= 0 && partner < idx ? partner : idx) + 1;
}

static void push_seam(lua_State *L, const nn_frame *f, const nn_seam *s, int self)
{
    int mine_a = s->a == self;
    int other = mine_a ? s->b : s->a;
    lua_createtable(L, 0, 5);
    lua_pushstring(L, f->nodes[other].name);
    lua_setfield(L, -2, "other");
    lua_pushinteger(L, other + 1);
    lua_setfield(L, -2, "other_order");
    lua_pushinteger(L, pair_order(f, other));
    lua_setfield(L, -2, "other_pair_order");
    lua_pushnumber(L, s->angle);
    lua_setfield(L, -2, "angle");
    push_numbers(L, mine_a ? s->a_seg : s->b_seg, 4);
    lua_setfield(L, -2, "segment");
}

/* node:seams() -> { {other=name, other_order=, other_pair_order=, angle=degrees, segment={s0, t0, s1, t1}}, ... }
 * in this node's local coordinates. */
static int node_seams(lua_State *L)
{
    const nn_frame *f;
    const nn_node *n = check_node(L, 1, &f);
    int self = (int)(n - f->nodes), k = 0;
    lua_newtable(L);
    for (int i = 0; i < f->nseams; i++) {
        if (f->seams[i].a != self && f->seams[i].b != self) continue;
        push_seam(L, f, &f->seams[i], self);
        lua_rawseti(L, -2, ++k);
    }
    return 1;
}

/* node:outline() -> { {s1, t1, s2, t2, ...}, ... }: the outline's rings (outer
 * counter-clockwise, holes clockwise), or nil for a plain rectangle */
static int node_outline(lua_State *L)
{
    const nn_node *n = check_node(L, 1, NULL);
    const nn_poly *p = n->outline;
    if (!p) {
        lua_pushnil(L);
        return 1;
    }
    nn_push_poly_rings(L, p);
    return 1;
}

/* node:params() -> the frame's params for this node, as a fresh table */
static int node_params(lua_State *L)
{
    const nn_node *n = check_node(L, 1, NULL);
    if (n->params) nn_push_json(L, n->params);
    else lua_newtable(L);
    return 1;
}

static int push_field(lua_State *L, const nn_frame *f, const nn_node *n, const char *key)
{
    if (!strcmp(key, "name")) lua_pushstring(L, n->name);
    else if (!strcmp(key, "index")) lua_pushinteger(L, n->src_index + 1);
    else if (!strcmp(key, "order")) lua_pushinteger(L, (lua_Integer)(n - f->nodes) + 1);
    else if (!strcmp(key, "pair_order")) lua_pushinteger(L, pair_order(f, (int)(n - f->nodes)));
    else if (!strcmp(key, "width")) lua_pushnumber(L, n->size[0]);
    else if (!strcmp(key, "height")) lua_pushnumber(L, n->size[1]);
    else if (!strcmp(key, "size")) push_numbers(L, n->size, 2);
    else if (!strcmp(key, "origin")) push_vec(L, n->origin);
    else if (!strcmp(key, "u")) push_vec(L, n->u);
    else if (!strcmp(key, "v")) push_vec(L, n->v);
    else if (!strcmp(key, "normal")) push_vec(L, n->n);
    else if (!strcmp(key, "half")) lua_pushinteger(L, n->half);
    else if (!strcmp(key, "cut")) {
        int d = cut_side(f, n);
        if (d >= 0) lua_pushinteger(L, d);
        else lua_pushnil(L);
    }
    else if (!strcmp(key, "primary")) lua_pushboolean(L, n->primary);
    else if (!strcmp(key, "outlined")) lua_pushboolean(L, n->outline != NULL);
    else if (!strcmp(key, "hull")) lua_pushboolean(L, n->hull_only);
    else if (!strcmp(key, "partner")) {
        if (n->partner >= 0) lua_pushstring(L, f->nodes[n->partner].name);
        else lua_pushnil(L);
    } else if (!strcmp(key, "tags")) {
        lua_createtable(L, n->ntags, 0);
        for (int i = 0; i < n->ntags; i++) {
            lua_pushstring(L, n->tags[i]);
            lua_rawseti(L, -2, i + 1);
        }
    } else return 0;
    return 1;
}

static int node_index(lua_State *L)
{
    const nn_frame *f;
    const nn_node *n = check_node(L, 1, &f);
    const char *key = luaL_checkstring(L, 2);
    if (push_field(L, f, n, key)) return 1;
    lua_getmetatable(L, 1);
    lua_getfield(L, -1, "methods");
    lua_getfield(L, -1, key);
    return 1;
}

static int node_newindex(lua_State *L)
{
    return luaL_error(L, "a node is read-only (tried to set '%s')", luaL_checkstring(L, 2));
}

static int node_tostring(lua_State *L)
{
    const nn_node *n = check_node(L, 1, NULL);
    lua_pushfstring(L, "nurnie.Node '%s' (%f x %f)", n->name, n->size[0], n->size[1]);
    return 1;
}

static int node_eq(lua_State *L)
{
    lnode *a = luaL_checkudata(L, 1, NN_NODE_MT), *b = luaL_checkudata(L, 2, NN_NODE_MT);
    lua_pushboolean(L, a->f == b->f && a->idx == b->idx);
    return 1;
}

static const luaL_Reg node_methods[] = {
    {"has_tag", node_has_tag}, {"point", node_point}, {"seams", node_seams},
    {"params", node_params},   {"mirror_point", node_mirror_point}, {"outline", node_outline}, {NULL, NULL},
};

static const luaL_Reg node_meta[] = {
    {"__index", node_index}, {"__newindex", node_newindex}, {"__tostring", node_tostring},
    {"__eq", node_eq},       {NULL, NULL},
};

void nn_open_node(lua_State *L)
{
    luaL_newmetatable(L, NN_NODE_MT);
    luaL_setfuncs(L, node_meta, 0);
    luaL_newlib(L, node_methods);
    lua_setfield(L, -2, "methods");
    lua_pop(L, 1);
}
