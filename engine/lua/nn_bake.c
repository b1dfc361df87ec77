#include "nn_bake.h"

#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <lauxlib.h>

#include "nn_file.h"
#include "nn_lua.h"
#include "nn_obj.h"
#include "nn_sandbox.h"

typedef struct bake_args {
    const char *path, *name;
} bake_args;

typedef struct baked {
    nn_mesh *mesh;
    char *tags, *tops; /* JSON */
} baked;

static int compare_names(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static void free_names(char **names, int n)
{
    for (int i = 0; i < n; i++) free(names[i]);
    free(names);
}

/* The part scripts of a folder, sorted, so the manifest's order is stable. */
static char **list_scripts(const char *dir, int *count, nn_error *err)
{
    DIR *d = opendir(dir);
    if (!d) return nn_file_error(err, dir, errno), NULL;
    char **names = NULL;
    int n = 0, cap = 0;
    for (struct dirent *e; (e = readdir(d));) {
        size_t len = strlen(e->d_name);
        if (len < 5 || strcmp(e->d_name + len - 4, ".lua") != 0 || e->d_name[0] == '.') continue;
        if (n == cap) {
            char **grown = realloc(names, sizeof *names * (size_t)(cap = cap ? cap * 2 : 64));
            if (!grown) break;
            names = grown;
        }
        if (!(names[n] = strndup(e->d_name, len - 4))) break;
        n++;
    }
    closedir(d);
    qsort(names, (size_t)n, sizeof *names, compare_names);
    *count = n;
    return names;
}

/* Parts are Y-up, as OBJ files usually are: local (s, t, h) = (x, -z, y). */
static nn_xform y_up(void)
{
    nn_xform xf = {nn_v3(0, 0, 0), nn_v3(1, 0, 0), nn_v3(0, 0, -1), nn_v3(0, 1, 0), 0};
    return xf;
}

static int bake_main(lua_State *L)
{
    const bake_args *a = lua_touserdata(L, 1);
    lua_settop(L, 0);
    nn_open_nurnie(L);
    lua_pop(L, 1);
    nn_mesh_set_xform(nn_push_new_mesh(L, a->name), y_up()); /* at 1 */
    lua_getglobal(L, "require");
    lua_pushliteral(L, "nurnie.bake");
    lua_call(L, 1, 1);
    lua_getfield(L, -1, "run");
    if (nn_sandbox_loadfile(L, a->path) != LUA_OK) return lua_error(L);
    lua_call(L, 0, 1);     /* mesh, bake, run, part */
    lua_pushvalue(L, 1);
    nn_push_rng(L, 1, a->name, "bake");
    lua_pushstring(L, a->path);
    lua_pushstring(L, a->name);
    lua_call(L, 5, 2);     /* mesh, bake, tags, tops */
    lua_remove(L, 2);
    return 3;
}

static int bake_one(const nn_run_config *cfg, const char *dir, const char *name, baked *out, nn_error *err,
                    char **trace)
{
    char path[PATH_MAX];
    snprintf(path, sizeof path, "%s/%s.lua", dir, name);
    const char *dirs[] = {cfg->scripts_dir, dir};
    nn_sandbox_config sc = {.dirs = dirs, .ndirs = 2, .max_steps = cfg->max_steps, .max_memory = cfg->max_memory,
                            .max_seconds = cfg->max_seconds, .chunks = cfg->chunks};
    lua_State *L = nn_sandbox_new(&sc, err);
    if (!L) return 1;
    bake_args a = {path, name};
    lua_pushcfunction(L, bake_main);
    lua_pushlightuserdata(L, &a);
    int status = nn_sandbox_pcall(L, 1, 3, err, trace);
    if (status == LUA_OK) {
        out->tags = strdup(lua_tostring(L, -2));
        out->tops = strdup(lua_tostring(L, -1));
        out->mesh = nn_take_mesh(L, -3);
    }
    nn_sandbox_close(L);
    if (status != LUA_OK) return 2;
    return out->tags && out->tops && out->mesh ? 0 : (nn_error_set(err, "out of memory"), 1);
}

static void bounds(const nn_mesh *m, float lo[3], float hi[3])
{
    for (int k = 0; k < 3; k++) lo[k] = hi[k] = m->nverts ? m->pos[k] : 0;
    for (size_t i = 0; i < m->nverts; i++)
        for (int k = 0; k < 3; k++) {
            float x = m->pos[3 * i + k];
            if (x < lo[k]) lo[k] = x;
            if (x > hi[k]) hi[k] = x;
        }
}

static int write_part(const char *out_dir, const baked *b, nn_file *manifest, int first, nn_error *err)
{
    char path[PATH_MAX], entry[8192];
    if (b->mesh->nfaces == 0) return nn_error_set(err, "%s: the part has no faces", b->mesh->name);
    snprintf(path, sizeof path, "%s/parts/%s.obj", out_dir, b->mesh->name);
    nn_obj_writer *w = nn_obj_open(path, 5, err);
    if (!w) return -1;
    if (nn_obj_write_mesh(w, b->mesh, err) != 0) return nn_obj_abort(w), -1;
    if (nn_obj_commit(w, err) != 0) return -1;
    float lo[3], hi[3];
    bounds(b->mesh, lo, hi);
    snprintf(entry, sizeof entry,
             "%s\n    {\"name\": \"%s\", \"file\": \"parts/%s.obj\", \"tags\": %s, \"footprint\": [%.4f, %.4f], "
             "\"height\": %.4f, \"tops\": %s}",
             first ? "" : ",", b->mesh->name, b->mesh->name, b->tags, hi[0] - lo[0], hi[2] - lo[2], hi[1] - lo[1],
             b->tops);
    nn_file_puts(manifest, entry);
    return 0;
}

static void free_baked(baked *b)
{
    nn_mesh_free(b->mesh);
    free(b->tags);
    free(b->tops);
}

static int bake_all(const nn_run_config *cfg, const char *src_dir, const char *out_dir, char **names, int n,
                    nn_file *manifest, nn_error *err, char **trace)
{
    for (int i = 0; i < n; i++) {
        baked b = {NULL, NULL, NULL};
        int rc = bake_one(cfg, src_dir, names[i], &b, err, trace);
        if (rc == 0 && write_part(out_dir, &b, manifest, i == 0, err) != 0) rc = 1;
        free_baked(&b);
        if (rc) return rc;
    }
    return 0;
}

int nn_bake_parts(const nn_run_config *cfg, const char *src_dir, const char *out_dir, nn_error *err, char **trace)
{
    char path[PATH_MAX];
    int n = 0;
    if (trace) *trace = NULL;
    char **names = list_scripts(src_dir, &n, err);
    if (!names) return 2;
    snprintf(path, sizeof path, "%s/parts", out_dir);
    if ((mkdir(out_dir, 0777) != 0 && errno != EEXIST) || (mkdir(path, 0777) != 0 && errno != EEXIST))
        return free_names(names, n), nn_file_error(err, path, errno), 1;
    snprintf(path, sizeof path, "%s/manifest.json", out_dir);
    nn_file *manifest = nn_file_open(path, err);
    if (!manifest) return free_names(names, n), 1;
    nn_file_puts(manifest, "{\"nurnie_kitbash\": 1, \"parts\": [");
    int rc = bake_all(cfg, src_dir, out_dir, names, n, manifest, err, trace);
    free_names(names, n);
    if (rc) return nn_file_abort(manifest), rc;
    nn_file_puts(manifest, "\n]}\n");
    return nn_file_commit(manifest, err) == 0 ? 0 : 1;
}
