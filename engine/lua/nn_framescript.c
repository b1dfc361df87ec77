#include "nn_framescript.h"

#include <libgen.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>

#include "nn_lua.h"
#include "nn_sandbox.h"

/* As nn_frame's own limits: a frame file holds at most this many nodes, its
 * params nested at most this deep (the frame, nodes, a node, params, ...). */
#define MAX_NODES 100000
#define MAX_PARAM_DEPTH 3
#define MAX_TAGS 64
#define MAX_NAME 63

typedef struct text {
    char *p;
    size_t n, cap;
    int full; /* past NN_FRAMESCRIPT_MAX_TEXT, or out of memory */
} text;

typedef struct script_args {
    const char *path;
    char base[128]; /* the script's file name without ".lua" */
    uint64_t seed;
    text out;
} script_args;

/* ---- the text ------------------------------------------------------------ */

static void put(text *t, const char *s, size_t n)
{
    if (t->full) return;
    if (t->n + n + 1 > NN_FRAMESCRIPT_MAX_TEXT) {
        t->full = 1;
        return;
    }
    if (t->n + n + 1 > t->cap) {
        size_t cap = t->cap ? t->cap : 4096;
        while (cap < t->n + n + 1) cap *= 2;
        char *p = realloc(t->p, cap);
        if (!p) {
            t->full = 1;
            return;
        }
        t->p = p, t->cap = cap;
    }
    memcpy(t->p + t->n, s, n);
    t->n += n;
    t->p[t->n] = '\0';
}

static void puts_(text *t, const char *s) { put(t, s, strlen(s)); }

/* The shortest of %.15g, %.16g, %.17g that reads back as x: the same double
 * whichever way it was computed, so mirror images stay exact mirror images. */
static void put_number(text *t, double x)
{
    char buf[40];
    if (x == 0) x = 0; /* no "-0" */
    if (x == floor(x) && fabs(x) < 1e15) snprintf(buf, sizeof buf, "%.0f", x);
    else
        for (int prec = 15; prec <= 17; prec++) {
            snprintf(buf, sizeof buf, "%.*g", prec, x);
            if (strtod(buf, NULL) == x) break;
        }
    puts_(t, buf);
}

static void put_string(text *t, const char *s, size_t n)
{
    put(t, "\"", 1);
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        char esc[8];
        if (c == '"' || c == '\\') esc[0] = '\\', esc[1] = (char)c, put(t, esc, 2);
        else if (c < 0x20) snprintf(esc, sizeof esc, "\\u%04x", c), put(t, esc, 6);
        else put(t, (const char *)&c, 1);
    }
    put(t, "\"", 1);
}

/* ---- checking the frame table --------------------------------------------- */

/* Raised while a node is read: the node as the script wrote it, nodes[i]
 * (1-based) and its name, then the field. */
static int node_error(lua_State *L, int i, const char *name, const char *field, const char *what)
{
    if (name) return luaL_error(L, "nodes[%d] '%s': %s: %s", i, name, field, what);
    return luaL_error(L, "nodes[%d]: %s: %s", i, field, what);
}

/* t[key] of the table at idx without metamethods: a script's __index runs
 * no code here. Pushes the value; returns its type. */
static int rawfield(lua_State *L, int idx, const char *key)
{
    idx = lua_absindex(L, idx);
    lua_pushstring(L, key);
    return lua_rawget(L, idx);
}

/* The smallest key of the table at idx not in `known` (NULL-terminated), or
 * NULL: the smallest, so that the message is the same whatever the order of
 * the table's keys. A key that is not a string is reported as "(a number)". */
static const char *unknown_key(lua_State *L, int idx, const char *const *known, char *buf, size_t n)
{
    const char *worst = NULL;
    idx = lua_absindex(L, idx);
    for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1)) {
        const char *k = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : NULL;
        if (!k) {
            snprintf(buf, n, "(a %s)", luaL_typename(L, -2));
            lua_pop(L, 2);
            return buf;
        }
        int ok = 0;
        for (int i = 0; known[i]; i++) ok |= !strcmp(k, known[i]);
        if (!ok && (!worst || strcmp(k, worst) < 0)) snprintf(buf, n, "%s", k), worst = buf;
    }
    return worst;
}

static const char *valid_name(const char *s, size_t n)
{
    if (n < 1 || n > MAX_NAME) return "must be 1 to 63 characters";
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
              c == '-'))
            return "may hold only A-Z a-z 0-9 _ . -";
    }
    return NULL;
}

/* A list of `count` finite numbers of at most NN_FRAMESCRIPT_MAX_COORD, at
 * the top of the stack, written as a JSON array. */
static void put_vector(lua_State *L, text *t, int i, const char *name, const char *field, int count)
{
    char what[96];
    snprintf(what, sizeof what, "must be a list of %d numbers", count);
    if (!lua_istable(L, -1) || lua_rawlen(L, -1) != (lua_Unsigned)count) node_error(L, i, name, field, what);
    put(t, "[", 1);
    for (int k = 1; k <= count; k++) {
        int type = lua_rawgeti(L, -1, k);
        double x = lua_tonumber(L, -1);
        lua_pop(L, 1);
        if (type != LUA_TNUMBER) node_error(L, i, name, field, what);
        if (!isfinite(x)) node_error(L, i, name, field, "must be finite numbers");
        if (fabs(x) > NN_FRAMESCRIPT_MAX_COORD) {
            snprintf(what, sizeof what, "%g is beyond the limit of %g", x, NN_FRAMESCRIPT_MAX_COORD);
            node_error(L, i, name, field, what);
        }
        if (k > 1) put(t, ", ", 2);
        put_number(t, x);
    }
    put(t, "]", 1);
}

static int compare_strings(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

static void put_value(lua_State *L, text *t, int i, const char *name, int depth);

/* A table of params: a list when its keys are 1..n, else an object whose
 * keys are strings, written in sorted order (never in the table's own order,
 * which changes from run to run). */
static void put_table(lua_State *L, text *t, int i, const char *name, int depth)
{
    int idx = lua_gettop(L);
    lua_Unsigned len = lua_rawlen(L, idx), count = 0;
    int strings = 1;
    for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1)) {
        count++;
        if (lua_type(L, -2) != LUA_TSTRING) strings = 0;
        if (count > 4096) node_error(L, i, name, "params", "a table of more than 4096 entries");
    }
    if (count > 0 && count == len) {
        put(t, "[", 1);
        for (lua_Unsigned k = 1; k <= len; k++) {
            if (k > 1) put(t, ", ", 2);
            lua_rawgeti(L, idx, (lua_Integer)k);
            put_value(L, t, i, name, depth + 1);
            lua_pop(L, 1);
        }
        put(t, "]", 1);
        return;
    }
    if (!strings) node_error(L, i, name, "params", "a table must be a list or have only string keys");
    const char **keys = lua_newuserdatauv(L, sizeof *keys * (size_t)(count ? count : 1), 0);
    size_t n = 0;
    for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1)) keys[n++] = lua_tostring(L, -2);
    qsort(keys, n, sizeof *keys, compare_strings);
    put(t, "{", 1);
    for (size_t k = 0; k < n; k++) {
        if (k) put(t, ", ", 2);
        put_string(t, keys[k], strlen(keys[k]));
        put(t, ": ", 2);
        rawfield(L, idx, keys[k]);
        put_value(L, t, i, name, depth + 1);
        lua_pop(L, 1);
    }
    put(t, "}", 1);
    lua_pop(L, 1); /* the keys; the strings they point to are held by the table */
}

static void put_value(lua_State *L, text *t, int i, const char *name, int depth)
{
    size_t n;
    /* Every value writes a byte or more: the text's cap bounds the walk,
     * however often one table is shared. */
    if (t->full) luaL_error(L, "the frame's text is more than the limit of %d MiB", (int)(NN_FRAMESCRIPT_MAX_TEXT >> 20));
    switch (lua_type(L, -1)) {
    case LUA_TBOOLEAN: puts_(t, lua_toboolean(L, -1) ? "true" : "false"); return;
    case LUA_TNUMBER: {
        double x = lua_tonumber(L, -1);
        if (!isfinite(x)) node_error(L, i, name, "params", "a number is not finite");
        put_number(t, x);
        return;
    }
    case LUA_TSTRING: {
        const char *s = lua_tolstring(L, -1, &n);
        put_string(t, s, n);
        return;
    }
    case LUA_TTABLE:
        if (depth >= MAX_PARAM_DEPTH) node_error(L, i, name, "params", "nested too deep");
        put_table(L, t, i, name, depth);
        return;
    default: node_error(L, i, name, "params", "values must be numbers, booleans, strings or tables");
    }
}

static void put_tags(lua_State *L, text *t, int i, const char *name)
{
    lua_Unsigned n = lua_istable(L, -1) ? lua_rawlen(L, -1) : 0;
    if (!lua_istable(L, -1) || n > MAX_TAGS) node_error(L, i, name, "tags", "must be a list of at most 64 strings");
    put(t, "[", 1);
    for (lua_Unsigned k = 1; k <= n; k++) {
        size_t len;
        if (lua_rawgeti(L, -1, (lua_Integer)k) != LUA_TSTRING) node_error(L, i, name, "tags", "must be strings");
        const char *s = lua_tolstring(L, -1, &len);
        if (len == 0 || len > 64) node_error(L, i, name, "tags", "a tag is 1 to 64 bytes");
        if (k > 1) put(t, ", ", 2);
        put_string(t, s, len);
        lua_pop(L, 1);
    }
    put(t, "]", 1);
}

static const char *const NODE_KEYS[] = {"name", "origin", "u", "v", "size", "params", "tags", NULL};
static const char *const FRAME_KEYS[] = {"nurnie_frame", "symmetry", "nodes", NULL};

/* Node i (1-based) at the top of the stack, as one line of the frame. */
static void put_node(lua_State *L, text *t, int i)
{
    char key[80];
    if (!lua_istable(L, -1)) luaL_error(L, "nodes[%d]: must be a table, got %s", i, luaL_typename(L, -1));
    size_t n;
    const char *name = rawfield(L, -1, "name") == LUA_TSTRING ? lua_tolstring(L, -1, &n) : NULL;
    lua_pop(L, 1); /* the node table holds the string */
    if (!name) node_error(L, i, NULL, "name", "must be a string");
    const char *bad = valid_name(name, n);
    if (bad) node_error(L, i, NULL, "name", bad);
    const char *unknown = unknown_key(L, -1, NODE_KEYS, key, sizeof key);
    if (unknown) luaL_error(L, "nodes[%d] '%s': unknown key '%s'", i, name, unknown);
    puts_(t, i > 1 ? ",\n    {\"name\": " : "\n    {\"name\": ");
    put_string(t, name, n);
    static const struct {
        const char *key;
        int count;
    } vectors[] = {{"origin", 3}, {"u", 3}, {"v", 3}, {"size", 2}};
    for (int k = 0; k < 4; k++) {
        rawfield(L, -1, vectors[k].key);
        put(t, ", \"", 3), puts_(t, vectors[k].key), put(t, "\": ", 3);
        put_vector(L, t, i, name, vectors[k].key, vectors[k].count);
        lua_pop(L, 1);
    }
    if (rawfield(L, -1, "params") != LUA_TNIL) {
        if (!lua_istable(L, -1)) node_error(L, i, name, "params", "must be a table");
        puts_(t, ", \"params\": ");
        put_value(L, t, i, name, 0);
    }
    lua_pop(L, 1);
    if (rawfield(L, -1, "tags") != LUA_TNIL) {
        puts_(t, ", \"tags\": ");
        put_tags(L, t, i, name);
    }
    lua_pop(L, 1);
    put(t, "}", 1);
}

/* The frame table at the top of the stack, as frame JSON text. */
static void put_frame(lua_State *L, script_args *a)
{
    text *t = &a->out;
    char key[80];
    if (!lua_istable(L, -1))
        luaL_error(L, "a frame script must return a frame table or a function(seed, rng) returning one, got %s",
                   luaL_typename(L, -1));
    const char *unknown = unknown_key(L, -1, FRAME_KEYS, key, sizeof key);
    if (unknown) luaL_error(L, "unknown key '%s' in the frame table", unknown);
    if (rawfield(L, -1, "nurnie_frame") != LUA_TNIL && !(lua_isinteger(L, -1) && lua_tointeger(L, -1) == 1))
        luaL_error(L, "nurnie_frame: a frame script makes version 1 frames");
    lua_pop(L, 1);
    const char *sym = "none";
    if (rawfield(L, -1, "symmetry") != LUA_TNIL) {
        sym = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "?";
        if (strcmp(sym, "x") && strcmp(sym, "y") && strcmp(sym, "z") && strcmp(sym, "none"))
            luaL_error(L, "symmetry: must be \"x\", \"y\", \"z\" or \"none\"");
    }
    lua_pushstring(L, sym);
    lua_replace(L, -2); /* kept on the stack while it is written */
    if (rawfield(L, -2, "nodes") != LUA_TTABLE) luaL_error(L, "nodes: must be a list of nodes");
    lua_Unsigned n = lua_rawlen(L, -1);
    /* Counted before a single node is read: a list of 10^7 is refused here. */
    if (n > MAX_NODES) luaL_error(L, "nodes: %I nodes is more than the limit of %d", (lua_Integer)n, MAX_NODES);
    if (n == 0) luaL_error(L, "nodes: the frame has no nodes");
    char name[160];
    snprintf(name, sizeof name, "%s-%llu", a->base, (unsigned long long)a->seed);
    puts_(t, "{\n  \"nurnie_frame\": 1,\n  \"name\": ");
    put_string(t, name, strlen(name));
    puts_(t, ",\n  \"symmetry\": ");
    put_string(t, sym, strlen(sym));
    /* VERSION 2: once frames of version 2 are read, "nurnie_frame" above
     * becomes 2 and the one place for the record of where the frame came
     * from is here:  "source": {"script": <the script's name>, "seed": N}. */
    puts_(t, ",\n  \"nodes\": [");
    for (lua_Unsigned i = 1; i <= n; i++) {
        lua_rawgeti(L, -1, (lua_Integer)i);
        put_node(L, t, (int)i);
        lua_pop(L, 1);
        if (t->full) break;
    }
    puts_(t, "\n  ]\n}\n");
    if (t->full && t->n + 16 > NN_FRAMESCRIPT_MAX_TEXT)
        luaL_error(L, "the frame's text is more than the limit of %zu MiB", NN_FRAMESCRIPT_MAX_TEXT >> 20);
    if (t->full) luaL_error(L, "out of memory writing the frame");
    lua_pop(L, 2);
}

/* ---- running the script -------------------------------------------------- */

/* Everything that can raise runs in here, under the protected call. */
static int script_main(lua_State *L)
{
    script_args *a = lua_touserdata(L, 1);
    lua_settop(L, 0);
    nn_open_rng(L);
    nn_push_rng(L, a->seed, "frame", a->base);
    nn_bind_math_random(L, -1);
    if (nn_sandbox_loadfile(L, a->path) != LUA_OK) return lua_error(L);
    lua_call(L, 0, 1);
    if (lua_isfunction(L, -1)) {
        lua_pushinteger(L, (lua_Integer)a->seed);
        lua_pushvalue(L, 1);
        lua_call(L, 2, 1);
    }
    put_frame(L, a);
    return 0;
}

int nn_framescript_is_script(const char *path)
{
    size_t n = strlen(path);
    return n > 4 && !strcmp(path + n - 4, ".lua");
}

static void base_of(const char *path, char *out, size_t n)
{
    const char *slash = strrchr(path, '/');
    const char *b = slash ? slash + 1 : path;
    size_t len = strlen(b);
    if (len > 4 && !strcmp(b + len - 4, ".lua")) len -= 4;
    /* the frame's name is the base name: what a name may not hold becomes '_' */
    if (len > 40) len = 40;
    for (size_t i = 0; i < len && i + 1 < n; i++) {
        char c = b[i];
        out[i] = valid_name(&c, 1) ? '_' : c;
        out[i + 1] = '\0';
    }
    if (len == 0) snprintf(out, n, "frame");
}

/* Every message names the script; a Lua error already does, with its line. */
static void name_script(const char *path, nn_error *err)
{
    size_t n = strlen(path);
    if (!strncmp(err->msg, path, n) && err->msg[n] == ':') return;
    if (!strncmp(err->msg, "...", 3)) return; /* a long path, shortened by Lua */
    char msg[NN_ERROR_MAX];
    snprintf(msg, sizeof msg, "%s", err->msg);
    nn_error_set(err, "%s: %s", path, msg);
}

int nn_framescript_frame(const char *path, uint64_t seed, const nn_framescript_opts *o, char **json, size_t *len,
                         nn_error *err)
{
    *json = NULL;
    if (len) *len = 0;
    char dir[PATH_MAX];
    snprintf(dir, sizeof dir, "%s", path);
    const char *dirs[] = {o->scripts_dir, dirname(dir)};
    nn_sandbox_config sc = {.dirs = dirs, .ndirs = 2, .max_steps = o->max_steps, .max_memory = o->max_memory,
                            .max_seconds = o->max_seconds};
    lua_State *L = nn_sandbox_new(&sc, err);
    if (!L) return 1;
    script_args *a = calloc(1, sizeof *a);
    if (!a) return nn_sandbox_close(L), nn_error_set(err, "out of memory"), 1;
    a->path = path;
    a->seed = seed;
    base_of(path, a->base, sizeof a->base);
    lua_pushcfunction(L, script_main);
    lua_pushlightuserdata(L, a);
    int status = nn_sandbox_pcall(L, 1, 0, err, NULL);
    int limit = status != LUA_OK && nn_sandbox_limit_hit(L);
    nn_sandbox_close(L);
    if (status != LUA_OK) {
        free(a->out.p);
        free(a);
        name_script(path, err);
        return status == LUA_ERRMEM && !limit ? 1 : 2;
    }
    *json = a->out.p;
    if (len) *len = a->out.n;
    free(a);
    return 0;
}
