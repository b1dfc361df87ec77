#include "nn_plan.h"

#include <libgen.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "nn_packdir.h"
#include "nn_packlua.h"

#define MAX_PACK_FILES 2000

static int is_dir(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* "pack/folder" relative to the search folder holding the pack. */
static int add_parts(const char *const *dirs, int ndirs, const char *rel, nn_plan *plan, nn_error *err)
{
    char pack[128], folder[PATH_MAX], parts[PATH_MAX + 130];
    const char *slash = strchr(rel, '/');
    if (!slash) return 0;
    snprintf(pack, sizeof pack, "%.*s", (int)(slash - rel), rel);
    if (!nn_pack_folder(dirs, ndirs, pack, folder, sizeof folder)) return 0;
    snprintf(parts, sizeof parts, "%s/%s", folder, slash + 1);
    if (!is_dir(parts)) {
        nn_error_set(err, "%s/pack.lua: parts: no folder '%s' in the pack", folder, slash + 1);
        return 2;
    }
    return nn_strs_add(&plan->parts, parts) ? 1 : 0;
}

static int add_files(const char *scripts, const char *const *dirs, int ndirs, const nn_strs *modules,
                     const nn_strs *used, nn_plan *plan)
{
    const char *all[NN_SEARCH_MAX + 1];
    int n = 0;
    all[n++] = scripts;
    for (int i = 0; i < ndirs && n <= NN_SEARCH_MAX; i++) all[n++] = dirs[i];
    int rc = 0;
    for (int i = 0; i < modules->n && !rc; i++) {
        char path[PATH_MAX];
        if (nn_find_module(all, n, modules->v[i], path, sizeof path) && !nn_strs_has(&plan->files, path))
            rc = nn_strs_add(&plan->files, path);
    }
    for (int i = 0; i < used->n && !rc; i++) {
        char folder[PATH_MAX];
        if (nn_pack_folder(dirs, ndirs, used->v[i], folder, sizeof folder))
            rc = nn_files_under(folder, MAX_PACK_FILES, &plan->files);
    }
    return rc;
}

int nn_plan_style(const char *data_dir, const char *style, const char *const *dirs, int ndirs,
                  uint64_t max_steps, size_t max_memory, double max_seconds, nn_plan *plan, nn_error *err,
                  char **trace)
{
    if (trace) *trace = NULL;
    memset(plan, 0, sizeof *plan);
    err->msg[0] = '\0';
    char scripts[PATH_MAX], tmp[PATH_MAX];
    snprintf(scripts, sizeof scripts, "%s/scripts", data_dir);
    snprintf(tmp, sizeof tmp, "%s", style);
    int n;
    const char **path = nn_packlua_dirs(dirname(tmp), dirs, ndirs, &n);
    if (!path || nn_strs_add(&plan->files, style)) return free(path), nn_error_set(err, "out of memory"), 1;
    nn_strs modules = {0}, used = {0}, parts = {0};
    nn_packlua c = {.scripts_dir = scripts, .dirs = path, .ndirs = n, .module = "nurnie.packs", .fn = "plan",
                    .chunk = style, .max_steps = max_steps, .max_memory = max_memory, .max_seconds = max_seconds};
    nn_packlua_field fields[] = {{"modules", &modules}, {"packs", &used}, {"parts", &parts}};
    nn_error lua_err;
    char *lua_trace = NULL;
    int rc = nn_packlua_call(&c, fields, 3, &lua_err, &lua_trace);
    if (rc == 2 && strstr(lua_err.msg, "(raise it with")) {
        *err = lua_err;
        if (trace) *trace = lua_trace, lua_trace = NULL;
    } else if (rc == 2) rc = 0; /* the run reports it */
    free(lua_trace);
    for (int i = 0; i < parts.n && !rc; i++) rc = add_parts(path, n, parts.v[i], plan, err);
    if (!rc && add_files(scripts, path, n, &modules, &used, plan)) rc = 1;
    if (rc == 1 && !err->msg[0]) nn_error_set(err, "out of memory");
    nn_strs_free(&modules);
    nn_strs_free(&used);
    nn_strs_free(&parts);
    free(path);
    return rc;
}

void nn_plan_free(nn_plan *plan)
{
    nn_strs_free(&plan->parts);
    nn_strs_free(&plan->files);
}
