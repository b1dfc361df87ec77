#include "nn_sandbox.h"

#include <ctype.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include <lauxlib.h>
#include <lualib.h>

#include "nn_chunks.h"
#include "nn_lcost.h"
#include "nn_progress.h"
#include "nn_text.h"

/* How often the count hook fires; small enough that a runaway loop stops in
 * microseconds once over budget, large enough to cost nothing. */
#define HOOK_PERIOD 1000
/* A hook call this long after the last one means instructions are slow (a
 * long string compared at each): the period drops to SLOW_PERIOD, so that
 * the time limit is still seen soon after it passes. */
#define SLOW_GAP 0.01
#define SLOW_PERIOD 16

#define LOADED_KEY "nurnie.loaded"

/* Which limit was hit first: that one is the run's message, whatever the
 * script did after it. */
enum { HIT_NONE, HIT_STEPS, HIT_MEMORY, HIT_OTHER, HIT_TIME };

typedef struct sandbox {
    size_t used, max_memory;
    uint64_t steps, max_steps;
    int steps_hit, memory_hit, time_hit, first_hit;
    double max_seconds, deadline, last_hook; /* a deadline of 0: none */
    int period;                              /* instructions between hook calls */
    char limit_msg[NN_ERROR_MAX]; /* a limit of the bindings' (faces, cells), once hit */
    char **dirs; /* real paths */
    int ndirs;
    nn_chunks *chunks; /* the run's compiled files (shared, not owned); NULL: none */
} sandbox;

static sandbox *get_sandbox(lua_State *L)
{
    return *(sandbox **)lua_getextraspace(L);
}

/* Adds steps to the budget; 1 when it is now spent (the first time, the step
 * limit becomes the one that was hit). */
static int add_steps(sandbox *sb, uint64_t steps)
{
    sb->steps = steps > UINT64_MAX - sb->steps ? UINT64_MAX : sb->steps + steps;
    if (sb->steps <= sb->max_steps) return 0;
    sb->steps_hit = 1;
    if (!sb->first_hit) sb->first_hit = HIT_STEPS;
    return 1;
}

/* The allocator enforces the memory cap; once it refuses, the state is
 * poisoned and the hook keeps raising, so a pcall in the script cannot carry on.
 * Growing also costs steps (NN_SANDBOX_BYTES_PER_STEP): a C function that
 * makes a big string in one call (string.rep, upper, ..) must not be free;
 * and so does every new object (NN_SANDBOX_STEPS_PER_OBJECT), whose making
 * and collecting take far longer than the instruction that asked for it
 * (tostring({}) in a loop). */
static void *sandbox_alloc(void *ud, void *ptr, size_t osize, size_t nsize)
{
    sandbox *sb = ud;
    if (!ptr) osize = 0;
    if (nsize == 0) {
        free(ptr);
        sb->used -= osize;
        return NULL;
    }
    if (nsize > osize && (sb->memory_hit || nsize - osize > sb->max_memory - sb->used)) {
        sb->memory_hit = 1;
        if (!sb->first_hit) sb->first_hit = HIT_MEMORY;
        return NULL;
    }
    /* The growth that spends the budget fails; later ones may go on (the
     * error's message and traceback need them), as the hook raises anyway. */
    if (nsize > osize && !sb->steps_hit &&
        add_steps(sb, (nsize - osize) / NN_SANDBOX_BYTES_PER_STEP + (ptr ? 0 : NN_SANDBOX_STEPS_PER_OBJECT)))
        return NULL;
    void *p = realloc(ptr, nsize);
    if (p) sb->used += nsize - osize;
    return p;
}

/* The message of the limit that was hit first, into buf. */
static const char *limit_text(const sandbox *sb, char *buf, size_t n)
{
    if (sb->first_hit == HIT_OTHER) snprintf(buf, n, "%s", sb->limit_msg);
    else if (sb->first_hit == HIT_TIME)
        snprintf(buf, n, "time limit of %g s exceeded (raise it with --max-seconds)", sb->max_seconds);
    else if (sb->first_hit == HIT_MEMORY)
        snprintf(buf, n, "memory limit of %d MB exceeded (raise it with --max-memory)", (int)(sb->max_memory >> 20));
    else
        snprintf(buf, n, "step limit of %llu exceeded: an endless loop? (raise it with --max-steps)",
                 (unsigned long long)sb->max_steps);
    return buf;
}

static int limit_message(lua_State *L, const sandbox *sb)
{
    char buf[NN_ERROR_MAX];
    return luaL_error(L, "%s", limit_text(sb, buf, sizeof buf));
}

static int any_hit(const sandbox *sb) { return sb->steps_hit || sb->memory_hit || sb->time_hit || sb->first_hit; }

static void step_hook(lua_State *L, lua_Debug *ar);

/* The wall clock, checked at each hook call: steps bound the instructions,
 * but not what one instruction costs. */
static void check_time(lua_State *L, sandbox *sb)
{
    if (sb->deadline <= 0 || any_hit(sb)) return; /* a hit keeps the every-instruction hook */
    double now = nn_progress_now();
    if (now > sb->deadline) {
        sb->time_hit = 1;
        if (!sb->first_hit) sb->first_hit = HIT_TIME;
    } else {
        /* Slow instructions: a hook call every few; fast again: back to the
         * usual period, so a one-off slow call costs nothing lasting. */
        double gap = now - sb->last_hook;
        int period = gap > SLOW_GAP ? SLOW_PERIOD : gap < SLOW_GAP / 100 && sb->period < HOOK_PERIOD ? sb->period * 10 : sb->period;
        if (period > HOOK_PERIOD) period = HOOK_PERIOD;
        if (period != sb->period) lua_sethook(L, step_hook, LUA_MASKCOUNT, sb->period = period);
    }
    sb->last_hook = now;
}

static void step_hook(lua_State *L, lua_Debug *ar)
{
    (void)ar;
    sandbox *sb = get_sandbox(L);
    add_steps(sb, (uint64_t)sb->period);
    check_time(L, sb);
    if (any_hit(sb)) {
        lua_sethook(L, step_hook, LUA_MASKCOUNT, 1); /* from now on, every instruction raises */
        limit_message(L, sb);
    }
}

void nn_sandbox_charge(lua_State *L, uint64_t steps)
{
    sandbox *sb = get_sandbox(L);
    if (add_steps(sb, steps) || any_hit(sb)) {
        lua_sethook(L, step_hook, LUA_MASKCOUNT, 1);
        limit_message(L, sb);
    }
}

int nn_sandbox_limit_error(lua_State *L, const char *fmt, ...)
{
    sandbox *sb = get_sandbox(L);
    if (!sb->first_hit) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(sb->limit_msg, sizeof sb->limit_msg, fmt, ap);
        va_end(ap);
        sb->first_hit = HIT_OTHER;
    }
    lua_sethook(L, step_hook, LUA_MASKCOUNT, 1);
    return limit_message(L, sb);
}

/* ---- the safe library ---------------------------------------------------- */

static int safe_load(lua_State *L)
{
    size_t len;
    const char *s = luaL_checklstring(L, 1, &len);
    const char *chunkname = luaL_optstring(L, 2, "=(load)");
    const char *mode = luaL_optstring(L, 3, "t");
    int has_env = !lua_isnone(L, 4);
    if (strcmp(mode, "t") != 0)
        return luaL_argerror(L, 3, "only text chunks may be loaded ('t')");
    nn_sandbox_charge(L, len / NN_SANDBOX_BYTES_PER_STEP); /* the parser reads it all */
    if (luaL_loadbufferx(L, s, len, chunkname, "t") != LUA_OK) {
        luaL_pushfail(L);
        lua_insert(L, -2);
        return 2;
    }
    if (has_env) {
        lua_pushvalue(L, 4);
        if (!lua_setupvalue(L, -2, 1)) lua_pop(L, 1);
    }
    return 1;
}

/* A finalizer runs with the count hook off (Lua stops hooks during GC
 * metamethods), so a loop in one would never meet the step limit: a script's
 * tables may not have one. Only a __gc present when setmetatable is called
 * marks a table for finalization, so this check is enough. */
static int safe_setmetatable(lua_State *L)
{
    if (lua_type(L, 2) == LUA_TTABLE && lua_getfield(L, 2, "__gc") != LUA_TNIL)
        return luaL_argerror(L, 2, "a __gc metamethod is not allowed (finalizers run where no limit can stop them)");
    lua_settop(L, 2);
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_insert(L, 1);
    lua_call(L, 2, 1);
    return 1;
}

static int safe_collectgarbage(lua_State *L)
{
    static const char *const opts[] = {"collect", "count", "step", "isrunning", NULL};
    int o = luaL_checkoption(L, 1, "collect", opts);
    lua_settop(L, 1);
    if (o == 1) {
        lua_pushnumber(L, (lua_Number)lua_gc(L, LUA_GCCOUNT) + lua_gc(L, LUA_GCCOUNTB) / 1024.0);
        return 1;
    }
    if (o == 3) {
        lua_pushboolean(L, lua_gc(L, LUA_GCISRUNNING));
        return 1;
    }
    /* a collection walks the heap without running an instruction */
    nn_sandbox_charge(L, get_sandbox(L)->used / NN_SANDBOX_BYTES_PER_STEP);
    lua_gc(L, o == 0 ? LUA_GCCOLLECT : LUA_GCSTEP, 0);
    lua_pushinteger(L, 0);
    return 1;
}

static int os_clock(lua_State *L)
{
    lua_pushnumber(L, (lua_Number)clock() / (lua_Number)CLOCKS_PER_SEC);
    return 1;
}

static void open_lib(lua_State *L, const char *name, lua_CFunction open)
{
    luaL_requiref(L, name, open, 1);
    lua_pop(L, 1);
}

static void set_field_nil(lua_State *L, int table, const char *name)
{
    lua_pushnil(L);
    lua_setfield(L, table, name);
}

static void strip_base(lua_State *L)
{
    lua_pushglobaltable(L);
    int g = lua_gettop(L);
    set_field_nil(L, g, "dofile");
    set_field_nil(L, g, "loadfile");
    lua_pushcfunction(L, safe_load);
    lua_setfield(L, g, "load");
    lua_pushcfunction(L, safe_collectgarbage);
    lua_setfield(L, g, "collectgarbage");
    lua_getfield(L, g, "setmetatable");
    lua_pushcclosure(L, safe_setmetatable, 1);
    lua_setfield(L, g, "setmetatable");
    lua_newtable(L);
    lua_pushcfunction(L, os_clock);
    lua_setfield(L, -2, "clock");
    lua_setfield(L, g, "os");
    lua_getfield(L, g, "string");
    set_field_nil(L, lua_gettop(L), "dump");
    lua_pop(L, 2);
}

/* Scripts could otherwise replace string methods for every other script. */
static void lock_string_metatable(lua_State *L)
{
    lua_pushliteral(L, "");
    lua_getmetatable(L, -1);
    lua_pushliteral(L, "locked");
    lua_setfield(L, -2, "__metatable");
    lua_pop(L, 2);
}

/* ---- require over the search folders ------------------------------------ */

static int valid_module_name(const char *name)
{
    if (!*name || *name == '.') return 0;
    for (const char *p = name; *p; p++) {
        if (!(isalnum((unsigned char)*p) || *p == '_' || *p == '-' || *p == '.')) return 0;
        if (p[0] == '.' && (p[1] == '.' || p[1] == '\0')) return 0;
    }
    return 1;
}

static int is_inside(const char *path, const char *dir)
{
    size_t n = strlen(dir);
    return strncmp(path, dir, n) == 0 && (path[n] == '/' || (n > 0 && dir[n - 1] == '/'));
}

/* Finds "a.b" as <dir>/a/b.lua or <dir>/a/b/init.lua; pushes the real path. */
static int find_module(lua_State *L, const sandbox *sb, const char *name)
{
    char rel[PATH_MAX], full[PATH_MAX], real[PATH_MAX];
    snprintf(rel, sizeof rel, "%s", name);
    for (char *p = rel; *p; p++)
        if (*p == '.') *p = '/';
    for (int i = 0; i < sb->ndirs; i++) {
        static const char *const forms[] = {"%s/%s.lua", "%s/%s/init.lua"};
        for (int f = 0; f < 2; f++) {
            snprintf(full, sizeof full, forms[f], sb->dirs[i], rel);
            struct stat st;
            if (stat(full, &st) != 0 || !S_ISREG(st.st_mode)) continue;
            if (!realpath(full, real) || !is_inside(real, sb->dirs[i])) continue;
            lua_pushstring(L, full);
            return 1;
        }
    }
    return 0;
}

static int sandbox_require(lua_State *L)
{
    const char *name = luaL_checkstring(L, 1);
    lua_settop(L, 1);
    lua_getfield(L, LUA_REGISTRYINDEX, LOADED_KEY);
    if (lua_getfield(L, 2, name) != LUA_TNIL) return 1;
    lua_pop(L, 1);
    if (!valid_module_name(name))
        return luaL_error(L, "module name '%s' is not allowed (letters, digits, '_', '-' and single dots only)", name);
    sandbox *sb = get_sandbox(L);
    if (!find_module(L, sb, name))
        return luaL_error(L, "module '%s' not found in the script folders and rule packs", name);
    const char *path = lua_tostring(L, -1);
    if (nn_sandbox_loadfile(L, path) != LUA_OK) return lua_error(L);
    lua_pushstring(L, name);
    lua_pushvalue(L, 3); /* path */
    lua_call(L, 2, 1);
    if (lua_isnil(L, -1)) {
        lua_pop(L, 1);
        lua_pushboolean(L, 1);
    }
    lua_pushvalue(L, -1);
    lua_setfield(L, 2, name);
    return 1;
}

void nn_sandbox_preload(lua_State *L, const char *name)
{
    lua_getfield(L, LUA_REGISTRYINDEX, LOADED_KEY);
    lua_insert(L, -2);
    lua_setfield(L, -2, name);
    lua_pop(L, 1);
}

/* Through the run's cache when it has one: the same chunk, compiled once. */
int nn_sandbox_loadfile(lua_State *L, const char *path)
{
    return nn_chunks_load(get_sandbox(L)->chunks, L, path);
}

/* ---- the state ---------------------------------------------------------- */

static void free_sandbox(sandbox *sb)
{
    if (!sb) return;
    for (int i = 0; i < sb->ndirs; i++) free(sb->dirs[i]);
    free(sb->dirs);
    free(sb);
}

static sandbox *new_sandbox(const nn_sandbox_config *cfg)
{
    sandbox *sb = calloc(1, sizeof *sb);
    if (!sb) return NULL;
    sb->max_memory = cfg->max_memory ? cfg->max_memory : NN_DEFAULT_MAX_MEMORY;
    sb->max_steps = cfg->max_steps ? cfg->max_steps : NN_DEFAULT_MAX_STEPS;
    sb->max_seconds = cfg->max_seconds > 0 ? cfg->max_seconds : NN_DEFAULT_MAX_SECONDS;
    sb->last_hook = nn_progress_now();
    sb->deadline = sb->last_hook + sb->max_seconds;
    sb->period = HOOK_PERIOD;
    sb->chunks = cfg->chunks;
    sb->dirs = calloc((size_t)cfg->ndirs + 1, sizeof *sb->dirs);
    if (!sb->dirs) return free_sandbox(sb), NULL;
    for (int i = 0; i < cfg->ndirs; i++) {
        char real[PATH_MAX];
        if (!realpath(cfg->dirs[i], real)) continue; /* a folder that isn't there holds nothing */
        if (!(sb->dirs[sb->ndirs] = strdup(real))) return free_sandbox(sb), NULL;
        sb->ndirs++;
    }
    return sb;
}

static int open_safe_libs(lua_State *L)
{
    open_lib(L, LUA_GNAME, luaopen_base);
    open_lib(L, LUA_STRLIBNAME, luaopen_string);
    open_lib(L, LUA_TABLIBNAME, luaopen_table);
    open_lib(L, LUA_MATHLIBNAME, luaopen_math);
    open_lib(L, LUA_UTF8LIBNAME, luaopen_utf8);
    open_lib(L, LUA_COLIBNAME, luaopen_coroutine);
    strip_base(L);
    nn_lcost_install(L);
    lock_string_metatable(L);
    lua_newtable(L);
    lua_setfield(L, LUA_REGISTRYINDEX, LOADED_KEY);
    lua_pushcfunction(L, sandbox_require);
    lua_setglobal(L, "require");
    return 0;
}

lua_State *nn_sandbox_new(const nn_sandbox_config *cfg, nn_error *err)
{
    sandbox *sb = new_sandbox(cfg);
    lua_State *L = sb ? lua_newstate(sandbox_alloc, sb) : NULL;
    if (!L) {
        free_sandbox(sb);
        nn_error_set(err, "out of memory creating a Lua state");
        return NULL;
    }
    *(sandbox **)lua_getextraspace(L) = sb;
    lua_pushcfunction(L, open_safe_libs);
    if (lua_pcall(L, 0, 0, 0) != LUA_OK) {
        nn_error_set(err, "cannot set up the Lua sandbox: %s", lua_tostring(L, -1));
        nn_sandbox_close(L);
        return NULL;
    }
    lua_sethook(L, step_hook, LUA_MASKCOUNT, HOOK_PERIOD);
    return L;
}

void nn_sandbox_close(lua_State *L)
{
    if (!L) return;
    sandbox *sb = get_sandbox(L);
    lua_close(L);
    free_sandbox(sb);
}

int nn_sandbox_limit_hit(lua_State *L)
{
    return any_hit(get_sandbox(L));
}

/* ---- protected calls ---------------------------------------------------- */

static int message_handler(lua_State *L)
{
    const char *msg = lua_tostring(L, 1);
    if (!msg) {
        if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) msg = lua_tostring(L, -1);
        else msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
    }
    luaL_traceback(L, L, msg, 1);
    return 1;
}

/* The first line of a message into err; the rest (the traceback) returned,
 * malloc'd. A script can put any bytes in an error: both are cleaned for the
 * terminal (nn_text). */
static char *split_first_line(const char *text, nn_error *err)
{
    const char *nl = strchr(text, '\n');
    size_t n = nl ? (size_t)(nl - text) : strlen(text);
    if (err) nn_text_clean(err->msg, sizeof err->msg, text, n, 0);
    const char *rest = nl ? nl + 1 : "";
    size_t rn = strlen(rest), cap = 4 * rn + 1;
    char *out = malloc(cap);
    if (out) nn_text_clean(out, cap, rest, rn, 1);
    return out;
}

int nn_sandbox_pcall(lua_State *L, int nargs, int nresults, nn_error *err, char **trace)
{
    int base = lua_gettop(L) - nargs;
    lua_pushcfunction(L, message_handler);
    lua_insert(L, base);
    int status = lua_pcall(L, nargs, nresults, base);
    lua_remove(L, base);
    if (status == LUA_OK) return LUA_OK;
    const sandbox *sb = get_sandbox(L);
    const char *text = lua_tostring(L, -1);
    if (!text || status == LUA_ERRMEM) text = "not enough memory";
    char *rest = split_first_line(text, err);
    if (any_hit(sb)) {
        /* whatever the script did after the limit, the limit is the cause */
        char buf[NN_ERROR_MAX];
        nn_error_set(err, "%s", limit_text(sb, buf, sizeof buf));
    }
    if (trace) *trace = rest;
    else free(rest);
    lua_pop(L, 1);
    return status;
}
