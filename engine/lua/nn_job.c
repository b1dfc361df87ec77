#include "nn_job.h"

#include <libgen.h>
#include <limits.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <lauxlib.h>

#include "nn_lgrid.h"
#include "nn_lpart.h"
#include "nn_lua.h"
#include "nn_sandbox.h"

typedef struct job_args {
    const nn_run_config *cfg;
    const nn_frame *f;
    int idx;
} job_args;

/* The style's folder, so that a style can require its own helpers. */
static void dir_of(const char *path, char *out, size_t n)
{
    char tmp[PATH_MAX];
    snprintf(tmp, sizeof tmp, "%s", path);
    snprintf(out, n, "%s", dirname(tmp));
}

static lua_State *new_state(const nn_run_config *cfg, const char *script, nn_error *err)
{
    char script_dir[PATH_MAX];
    dir_of(script, script_dir, sizeof script_dir);
    const char *dirs[64];
    int n = 0;
    dirs[n++] = cfg->scripts_dir;
    dirs[n++] = script_dir;
    for (int i = 0; i < cfg->npacks && n < 64; i++) dirs[n++] = cfg->pack_dirs[i];
    nn_sandbox_config sc = {.dirs = dirs, .ndirs = n, .max_steps = cfg->max_steps, .max_memory = cfg->max_memory,
                            .max_seconds = cfg->max_seconds, .chunks = cfg->chunks};
    return nn_sandbox_new(&sc, err);
}

static void push_new_mesh(lua_State *L, const nn_node *node, nn_xform xf)
{
    nn_mesh_set_xform(nn_push_new_mesh(L, node->name), xf);
}

static void push_sets(lua_State *L, const nn_run_config *cfg)
{
    lua_createtable(L, cfg->nsets, 0);
    for (int i = 0; i < cfg->nsets; i++) {
        lua_pushstring(L, cfg->sets[i]);
        lua_rawseti(L, -2, i + 1);
    }
}

static void set_string(lua_State *L, const char *key, const char *value)
{
    lua_pushstring(L, value);
    lua_setfield(L, -2, key);
}

static void set_limits(lua_State *L, const nn_run_config *cfg)
{
    lua_pushinteger(L, cfg->max_faces > 0 ? cfg->max_faces : NN_DEFAULT_MAX_FACES);
    lua_setfield(L, LUA_REGISTRYINDEX, NN_FACE_BUDGET_KEY);
    lua_pushinteger(L, cfg->max_cells > 0 ? cfg->max_cells : NN_DEFAULT_MAX_CELLS);
    lua_setfield(L, LUA_REGISTRYINDEX, NN_CELL_BUDGET_KEY);
}

/* What a job hands back: the node's mesh and layout, and its partner's (or
 * nil), the partner's in the node's own coordinates; then the rule counts. */
#define JOB_RESULTS 5

/* JOB_RESULTS counts the rule table too; the userdata come first. */
#define JOB_USERDATA 4

static void push_results(lua_State *L, const job_args *a)
{
    const nn_node *node = &a->f->nodes[a->idx];
    int partner = node->partner;
    push_new_mesh(L, node, nn_xform_node(node, -1));
    if (partner >= 0) {
        /* The mirror plane is axis = symmetry_at: a reflection through the
         * origin's plane, moved along the axis by twice that. */
        nn_xform xf = nn_xform_node(node, a->f->symmetry);
        double shift = 2 * a->f->symmetry_at;
        if (shift == 0) (void)0; /* -0 stays -0: version 1 bytes */
        else if (a->f->symmetry == NN_SYM_X) xf.o.x += shift;
        else if (a->f->symmetry == NN_SYM_Y) xf.o.y += shift;
        else if (a->f->symmetry == NN_SYM_Z) xf.o.z += shift;
        push_new_mesh(L, &a->f->nodes[partner], xf);
    } else lua_pushnil(L);
    nn_push_new_layout(L, a->idx);
    if (partner >= 0) nn_push_new_layout(L, a->idx);
    else lua_pushnil(L);
}

static void set_result(lua_State *L, int result, const char *key)
{
    lua_pushvalue(L, result);
    lua_setfield(L, -2, key);
}

/* The job thread's CPU seconds; only job.lua sees it, and only when timings
 * are asked for, so that no style can make its output depend on time. CPU
 * time, not the wall's: the phases never wait on a file, and on a shared
 * machine the wall also counts whatever else held the core, which made a
 * phase's share of a run vary several times over from run to run. */
static int job_clock(lua_State *L)
{
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    lua_pushnumber(L, (double)t.tv_sec + 1e-9 * (double)t.tv_nsec);
    return 1;
}

/* The job table handed to scripts/nurnie/job.lua, above the results. */
static void push_job(lua_State *L, const job_args *a)
{
    const nn_node *node = &a->f->nodes[a->idx];
    int partner = node->partner;
    int results = lua_gettop(L) - JOB_USERDATA + 1;
    lua_createtable(L, 0, 16);
    set_string(L, "style", a->cfg->style_path);
    set_string(L, "frame", a->f->path);
    lua_pushinteger(L, (lua_Integer)a->cfg->seed);
    lua_setfield(L, -2, "seed");
    nn_push_node(L, a->f, a->idx);
    lua_setfield(L, -2, "node");
    if (partner >= 0) {
        nn_push_node(L, a->f, partner);
        lua_setfield(L, -2, "partner");
    }
    set_result(L, results, "mesh");
    set_result(L, results + 1, "partner_mesh");
    set_result(L, results + 2, "layout");
    set_result(L, results + 3, "partner_layout");
    nn_push_rng(L, a->cfg->seed, node->name, "style");
    nn_bind_math_random(L, -1);
    lua_setfield(L, -2, "rng");
    push_sets(L, a->cfg);
    lua_setfield(L, -2, "sets");
    if (a->cfg->lod_levels > 0) {
        lua_pushinteger(L, a->cfg->lod_levels);
        lua_setfield(L, -2, "levels");
    }
    if (a->cfg->time_phases) {
        lua_pushcfunction(L, job_clock);
        lua_setfield(L, -2, "clock");
    }
    if (nn_sandbox_loadfile(L, a->cfg->style_path) != LUA_OK) lua_error(L);
    lua_setfield(L, -2, "style_chunk");
}

/* Everything that can raise runs in here, under the protected call. */
static int job_main(lua_State *L)
{
    const job_args *a = lua_touserdata(L, 1);
    lua_settop(L, 0);
    set_limits(L, a->cfg);
    nn_open_nurnie(L);
    nn_lpart_bind(L, -1, a->cfg->kitbash);
    lua_pop(L, 1);
    lua_getglobal(L, "require");
    lua_pushliteral(L, "nurnie.job");
    lua_call(L, 1, 1);
    lua_getfield(L, -1, "run");
    lua_remove(L, -2);
    if (!lua_isfunction(L, -1)) return luaL_error(L, "scripts/nurnie/job.lua has no 'run' function");
    push_results(L, a);         /* run, meshes and layouts */
    push_job(L, a);             /* run, meshes and layouts, job */
    lua_rotate(L, 1, -1);       /* meshes and layouts, job, run */
    lua_insert(L, -2);          /* meshes and layouts, run, job */
    lua_call(L, 1, 1);          /* meshes and layouts, ctx */
    if (!lua_istable(L, -1)) return luaL_error(L, "scripts/nurnie/job.lua: run returned no context");
    return JOB_RESULTS;
}

static int run_protected(lua_State *L, lua_CFunction fn, void *arg, int nres, nn_error *err, char **trace)
{
    lua_pushcfunction(L, fn);
    lua_pushlightuserdata(L, arg);
    return nn_sandbox_pcall(L, 1, nres, err, trace);
}

static int compare_counts(const void *a, const void *b)
{
    return strcmp(((const nn_count *)a)->name, ((const nn_count *)b)->name);
}

/* ctx.pipe_stats = {count =, length =}, if the pipes phase ran. */
static void take_pipe_stats(lua_State *L, int ctx, nn_job_result *out)
{
    lua_pushliteral(L, "pipe_stats");
    if (lua_rawget(L, ctx) == LUA_TTABLE) {
        lua_pushliteral(L, "count");
        lua_rawget(L, -2);
        lua_pushliteral(L, "length");
        lua_rawget(L, -3);
        out->pipes = lua_isinteger(L, -2) ? (size_t)lua_tointeger(L, -2) : 0;
        out->pipe_length = lua_isnumber(L, -1) ? lua_tonumber(L, -1) : 0;
        lua_pop(L, 2);
    }
    lua_pop(L, 1);
}

/* ctx.phase_times = {{name, seconds}, ...}, when the job was timed. */
static int take_phase_times(lua_State *L, int ctx, nn_job_result *out)
{
    lua_pushliteral(L, "phase_times");
    if (lua_rawget(L, ctx) != LUA_TTABLE) return lua_pop(L, 1), 0;
    int n = (int)lua_rawlen(L, -1);
    if (n > 0 && !(out->phases = calloc((size_t)n, sizeof *out->phases))) return lua_pop(L, 1), -1;
    for (int i = 1; i <= n; i++) {
        int top = lua_gettop(L);
        lua_rawgeti(L, -1, i);
        if (lua_istable(L, -1) && lua_rawgeti(L, -1, 1) == LUA_TSTRING && lua_rawgeti(L, -2, 2) == LUA_TNUMBER) {
            nn_timing *t = &out->phases[out->nphases];
            if (!(t->name = strdup(lua_tostring(L, -2)))) return lua_settop(L, top - 1), -1;
            t->seconds = lua_tonumber(L, -1);
            out->nphases++;
        }
        lua_settop(L, top);
    }
    lua_pop(L, 1);
    return 0;
}

/* ctx.rule_counts = {["pack.rule"] = n}, copied out before the state closes. */
static int take_counts(lua_State *L, int ctx, nn_job_result *out)
{
    ctx = lua_absindex(L, ctx);
    take_pipe_stats(L, ctx, out);
    if (take_phase_times(L, ctx, out) != 0) return -1;
    lua_pushliteral(L, "rule_counts");
    if (lua_rawget(L, ctx) != LUA_TTABLE) return lua_pop(L, 1), 0;
    int idx = lua_gettop(L);
    int n = 0;
    for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1)) n++;
    if (n == 0) return lua_pop(L, 1), 0;
    out->rules = calloc((size_t)n, sizeof *out->rules);
    if (!out->rules) return lua_pop(L, 1), -1;
    for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1)) {
        if (lua_type(L, -2) != LUA_TSTRING || !lua_isinteger(L, -1)) continue;
        nn_count *c = &out->rules[out->nrules];
        if (!(c->name = strdup(lua_tostring(L, -2)))) return lua_pop(L, 3), -1;
        c->n = (size_t)lua_tointeger(L, -1);
        out->nrules++;
    }
    lua_pop(L, 1);
    qsort(out->rules, (size_t)out->nrules, sizeof *out->rules, compare_counts);
    return 0;
}

static long long triangles_of(const nn_mesh *m)
{
    long long n = 0;
    for (size_t i = 0; m && i < m->nfaces; i++) n += m->faces[i].count - 2;
    return n;
}

static long long panels_of(const nn_layout *l) { return l ? (long long)l->npanels : 0; }

/* The limits per run: the job's sub-panels and triangles join the run's
 * totals, and the job that takes a total over its limit fails. Whichever job
 * that is, the run fails exactly when the whole ship would be over the limit. */
static int check_run_limits(const nn_run_config *cfg, const nn_job_result *r, nn_error *err)
{
    long long panels = panels_of(r->layout[0]) + panels_of(r->layout[1]);
    long long tris = triangles_of(r->mesh[0]) + triangles_of(r->mesh[1]);
    long long max_panels = cfg->max_panels > 0 ? cfg->max_panels : NN_DEFAULT_MAX_PANELS;
    long long max_tris = cfg->max_triangles > 0 ? cfg->max_triangles : NN_DEFAULT_MAX_TRIANGLES;
    if (cfg->tally) {
        panels += atomic_fetch_add(&cfg->tally->panels, panels);
        tris += atomic_fetch_add(&cfg->tally->triangles, tris);
    }
    if (panels > max_panels)
        return nn_error_set(err, "sub-panel limit of %lld per run exceeded (raise it with --max-panels)",
                            max_panels);
    if (tris > max_tris)
        return nn_error_set(err, "triangle limit of %lld per run exceeded (raise it with --max-triangles)",
                            max_tris);
    return 0;
}

/* A limit names the node it stopped, as the frame's own messages do. */
static void name_node(const nn_frame *f, int idx, nn_error *err)
{
    char msg[NN_ERROR_MAX];
    const nn_node *n = &f->nodes[idx];
    snprintf(msg, sizeof msg, "%s", err->msg);
    nn_error_set(err, "%s: node %d '%s': %s", f->path, n->src_index, n->name, msg);
}

int nn_job_run(const nn_run_config *cfg, const nn_frame *f, int idx, nn_job_result *out,
               nn_error *err, char **trace)
{
    memset(out, 0, sizeof *out);
    if (trace) *trace = NULL;
    lua_State *L = new_state(cfg, cfg->style_path, err);
    if (!L) return 1;
    /* A job's heap only grows (ctx keeps every panel, nurnie and shape to the
     * end), so the incremental collector's cycles, each a walk of the whole
     * heap, fall in whichever phase crosses the next doubling: a larger tile
     * moved one from connectors to paint and made paint look superlinear.
     * Generational collection mostly walks what was just made, so each
     * phase pays for its own garbage. */
    lua_gc(L, LUA_GCGEN, 0, 0);
    job_args a = {cfg, f, idx};
    int status = run_protected(L, job_main, &a, JOB_RESULTS, err, trace);
    if (status == LUA_OK) {
        out->mesh[0] = nn_take_mesh(L, -5);
        out->mesh[1] = nn_take_mesh(L, -4);
        out->layout[0] = nn_take_layout(L, -3);
        out->layout[1] = nn_take_layout(L, -2);
        if (take_counts(L, -1, out) != 0) {
            nn_error_set(err, "out of memory");
            status = LUA_ERRMEM;
        }
    }
    /* a limit can surface as a failed allocation (LUA_ERRMEM): still the input's fault */
    int limit = status != LUA_OK && nn_sandbox_limit_hit(L);
    if (limit) name_node(f, idx, err);
    nn_sandbox_close(L);
    if (status == LUA_ERRMEM && !limit) return 1;
    if (status == LUA_OK && check_run_limits(cfg, out, err) != 0) return 2;
    return status == LUA_OK ? 0 : 2;
}

void nn_job_result_free(nn_job_result *r)
{
    for (int i = 0; i < r->nrules; i++) free(r->rules[i].name);
    free(r->rules);
    r->rules = NULL;
    for (int i = 0; i < r->nphases; i++) free(r->phases[i].name);
    free(r->phases);
    r->phases = NULL;
    r->nphases = 0;
    r->nrules = 0;
    for (int k = 0; k < 2; k++) {
        nn_mesh_free(r->mesh[k]);
        nn_layout_free(r->layout[k]);
        r->mesh[k] = NULL;
        r->layout[k] = NULL;
    }
}

typedef struct test_args {
    const nn_run_config *cfg;
    const char *path;
} test_args;

static int test_main(lua_State *L)
{
    const test_args *a = lua_touserdata(L, 1);
    const char *path = a->path;
    lua_settop(L, 0);
    set_limits(L, a->cfg);
    nn_open_nurnie(L);
    nn_lpart_bind(L, -1, a->cfg->kitbash);
    nn_push_rng(L, 1, "test", "test");
    nn_bind_math_random(L, -1);
    if (nn_sandbox_loadfile(L, path) != LUA_OK) return lua_error(L);
    lua_call(L, 0, 0);
    return 0;
}

int nn_run_lua_test(const nn_run_config *cfg, const char *path, nn_error *err, char **trace)
{
    if (trace) *trace = NULL;
    lua_State *L = new_state(cfg, path, err);
    if (!L) return 1;
    test_args a = {cfg, path};
    int status = run_protected(L, test_main, &a, 0, err, trace);
    nn_sandbox_close(L);
    return status == LUA_OK ? 0 : 2;
}
