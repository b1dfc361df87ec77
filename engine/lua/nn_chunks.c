#include "nn_chunks.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>

#include "nn_sandbox.h"

typedef struct entry {
    char *name; /* "@path", the chunk name luaL_loadfilex would give */
    char *bytes;
    size_t len;
} entry;

struct nn_chunks {
    pthread_mutex_t mu;
    size_t max_memory;
    entry *v;
    int n, cap;
};

/* What lua_dump writes: malloc'd, outside every Lua state, so that it
 * outlives the state that compiled it. */
typedef struct dump_buf {
    char *p;
    size_t n, cap;
} dump_buf;

typedef struct scratch {
    size_t used, max;
} scratch;

typedef struct compile_args {
    const char *path;
    dump_buf *out;
} compile_args;

nn_chunks *nn_chunks_new(size_t max_memory)
{
    nn_chunks *c = calloc(1, sizeof *c);
    if (!c) return NULL;
    if (pthread_mutex_init(&c->mu, NULL) != 0) return free(c), NULL;
    c->max_memory = max_memory ? max_memory : NN_DEFAULT_MAX_MEMORY;
    return c;
}

void nn_chunks_free(nn_chunks *c)
{
    if (!c) return;
    for (int i = 0; i < c->n; i++) {
        free(c->v[i].name);
        free(c->v[i].bytes);
    }
    free(c->v);
    pthread_mutex_destroy(&c->mu);
    free(c);
}

/* ---- the text path: what every load did before the cache ---------------- */

/* Lua names the file in a syntax error, but not when it refuses a binary
 * chunk: the message then gets the path in front. */
static int name_the_file(lua_State *L, const char *path, int status)
{
    const char *msg = status == LUA_OK || status == LUA_ERRMEM ? NULL : lua_tostring(L, -1);
    const char *base = strrchr(path, '/');
    if (msg && !strstr(msg, base ? base + 1 : path)) {
        lua_pushfstring(L, "%s: %s", path, msg);
        lua_remove(L, -2);
    }
    return status;
}

static int load_text(lua_State *L, const char *path)
{
    return name_the_file(L, path, luaL_loadfilex(L, path, "t"));
}

/* ---- compiling once ------------------------------------------------------ */

/* A script far too big must fail here as it would in a job's state, not
 * take the host's memory: the same cap as a job's. */
static void *scratch_alloc(void *ud, void *ptr, size_t osize, size_t nsize)
{
    scratch *s = ud;
    if (!ptr) osize = 0;
    if (nsize == 0) {
        free(ptr);
        s->used -= osize;
        return NULL;
    }
    if (nsize > osize && nsize - osize > s->max - s->used) return NULL;
    void *p = realloc(ptr, nsize);
    if (p) s->used += nsize - osize;
    return p;
}

static int dump_writer(lua_State *L, const void *p, size_t sz, void *ud)
{
    (void)L;
    dump_buf *b = ud;
    if (sz == 0) return 0;
    if (sz > b->cap - b->n) {
        size_t cap = b->cap ? b->cap : 4096;
        while (sz > cap - b->n) cap *= 2;
        char *q = realloc(b->p, cap);
        if (!q) return 1;
        b->p = q;
        b->cap = cap;
    }
    memcpy(b->p + b->n, p, sz);
    b->n += sz;
    return 0;
}

/* Protected: luaL_loadfilex itself can raise (out of memory naming the chunk). */
static int compile_main(lua_State *S)
{
    const compile_args *a = lua_touserdata(S, 1);
    if (luaL_loadfilex(S, a->path, "t") != LUA_OK) return lua_error(S);
    /* strip = 0: messages and tracebacks name the file and lines as before */
    if (lua_dump(S, dump_writer, a->out, 0) != 0) return luaL_error(S, "out of memory");
    return 0;
}

/* 0 with the file's bytecode in *out; -1 when it does not compile (the
 * caller lets L say why, so the message is L's own). */
static int compile(size_t max_memory, const char *path, dump_buf *out)
{
    scratch s = {0, max_memory};
    lua_State *S = lua_newstate(scratch_alloc, &s);
    if (!S) return -1;
    compile_args a = {path, out};
    lua_pushcfunction(S, compile_main);
    lua_pushlightuserdata(S, &a);
    int status = lua_pcall(S, 1, 0, 0);
    lua_close(S);
    if (status == LUA_OK) return 0;
    free(out->p);
    memset(out, 0, sizeof *out);
    return -1;
}

/* ---- the table ----------------------------------------------------------- */

/* A run requires a few dozen files: a linear search costs nothing beside
 * loading one. The caller holds the mutex. */
static const entry *find(const nn_chunks *c, const char *path)
{
    for (int i = 0; i < c->n; i++)
        if (strcmp(c->v[i].name + 1, path) == 0) return &c->v[i];
    return NULL;
}

static int lookup(nn_chunks *c, const char *path, entry *out)
{
    pthread_mutex_lock(&c->mu);
    const entry *e = find(c, path);
    if (e) *out = *e; /* the strings stay put until nn_chunks_free */
    pthread_mutex_unlock(&c->mu);
    return e != NULL;
}

static int append(nn_chunks *c, entry e)
{
    if (c->n == c->cap) {
        int cap = c->cap ? c->cap * 2 : 32;
        entry *v = realloc(c->v, sizeof *v * (size_t)cap);
        if (!v) return -1;
        c->v = v;
        c->cap = cap;
    }
    c->v[c->n++] = e;
    return 0;
}

/* Stores bytes as path's unless another thread stored it first (then its
 * bytes win, so that every job loads the same ones); *out: the stored entry. */
static int store(nn_chunks *c, const char *path, dump_buf *b, entry *out)
{
    size_t n = strlen(path);
    entry e = {malloc(n + 2), b->p, b->n};
    if (!e.name) return free(b->p), -1;
    e.name[0] = '@';
    memcpy(e.name + 1, path, n + 1);
    pthread_mutex_lock(&c->mu);
    const entry *old = find(c, path);
    int rc = 0;
    if (old) *out = *old;
    else if ((rc = append(c, e)) == 0) *out = e;
    pthread_mutex_unlock(&c->mu);
    if (old || rc) {
        free(e.name);
        free(e.bytes);
    }
    return rc;
}

/* Compiled outside the mutex: one thread's long compile does not stop the
 * others loading what is already there. */
static int cache_file(nn_chunks *c, const char *path, entry *out)
{
    dump_buf b = {0};
    if (compile(c->max_memory, path, &b) != 0) return -1;
    return store(c, path, &b, out);
}

int nn_chunks_load(nn_chunks *c, lua_State *L, const char *path)
{
    entry e;
    /* A file that does not compile, or no room to keep it: L compiles it,
     * and so gives the error (or the chunk) it always did. */
    if (!c || (!lookup(c, path, &e) && cache_file(c, path, &e) != 0)) return load_text(L, path);
    /* binary is safe here only because these bytes are our dump of text */
    return name_the_file(L, path, luaL_loadbufferx(L, e.bytes, e.len, e.name, "b"));
}
