#include "nn_packlua.h"

#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>

#include "nn_job.h"
#include "nn_lpart.h"
#include "nn_lua.h"
#include "nn_sandbox.h"

#define MAX_DIRS 80

typedef struct call {
    const nn_packlua *c;
    const nn_packlua_field *fields;
    int nfields;
    int oom;
} call;

static void push_args(lua_State *L, const nn_packlua *c)
{
    if (c->chunk) {
        if (nn_sandbox_loadfile(L, c->chunk) == LUA_OK) lua_pushnil(L);
        else {
            lua_pushnil(L);
            lua_insert(L, -2); /* nil, message */
        }
    }
    for (int i = 0; i < c->nargs; i++) lua_pushstring(L, c->args[i]);
}

/* result[key]: every string of the list, copied out. */
static void read_field(lua_State *L, int result, const nn_packlua_field *f, call *a)
{
    if (lua_getfield(L, result, f->key) == LUA_TTABLE) {
        lua_Integer n = luaL_len(L, -1);
        for (lua_Integer i = 1; i <= n && !a->oom; i++) {
            if (lua_rawgeti(L, -1, i) == LUA_TSTRING && nn_strs_add(f->out, lua_tostring(L, -1)) != 0) a->oom = 1;
            lua_pop(L, 1);
        }
    }
    lua_pop(L, 1);
}

static int call_main(lua_State *L)
{
    call *a = lua_touserdata(L, 1);
    const nn_packlua *c = a->c;
    lua_settop(L, 0);
    lua_pushinteger(L, NN_DEFAULT_MAX_FACES);
    lua_setfield(L, LUA_REGISTRYINDEX, NN_FACE_BUDGET_KEY);
    nn_open_nurnie(L);
    nn_lpart_bind(L, -1, c->kitbash);
    nn_push_rng(L, 1, "check", "style");
    nn_bind_math_random(L, -1);
    lua_settop(L, 0);
    lua_getglobal(L, "require");
    lua_pushstring(L, c->module);
    lua_call(L, 1, 1);
    lua_getfield(L, -1, c->fn);
    if (!lua_isfunction(L, -1)) return luaL_error(L, "%s has no function '%s'", c->module, c->fn);
    int base = lua_gettop(L);
    push_args(L, c);
    lua_call(L, lua_gettop(L) - base, 1);
    if (!lua_istable(L, -1)) return luaL_error(L, "%s.%s returned no table", c->module, c->fn);
    int result = lua_gettop(L);
    for (int i = 0; i < a->nfields; i++) read_field(L, result, &a->fields[i], a);
    return 0;
}

int nn_packlua_call(const nn_packlua *c, const nn_packlua_field *fields, int nfields, nn_error *err, char **trace)
{
    if (trace) *trace = NULL;
    const char *dirs[MAX_DIRS];
    int n = 0;
    dirs[n++] = c->scripts_dir;
    for (int i = 0; i < c->ndirs && n < MAX_DIRS; i++) dirs[n++] = c->dirs[i];
    nn_sandbox_config sc = {.dirs = dirs, .ndirs = n, .max_steps = c->max_steps, .max_memory = c->max_memory,
                            .max_seconds = c->max_seconds};
    lua_State *L = nn_sandbox_new(&sc, err);
    if (!L) return 1;
    call a = {c, fields, nfields, 0};
    lua_pushcfunction(L, call_main);
    lua_pushlightuserdata(L, &a);
    int status = nn_sandbox_pcall(L, 1, 0, err, trace);
    nn_sandbox_close(L);
    if (a.oom) return nn_error_set(err, "out of memory"), 1;
    return status == LUA_OK ? 0 : 2;
}

const char **nn_packlua_dirs(const char *first, const char *const *dirs, int ndirs, int *n)
{
    const char **out = malloc(sizeof *out * (size_t)(ndirs + 1));
    if (!out) return NULL;
    *n = 0;
    if (first) out[(*n)++] = first;
    for (int i = 0; i < ndirs; i++) out[(*n)++] = dirs[i];
    return out;
}
