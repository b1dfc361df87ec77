#include "nn_packdir.h"

#include <dirent.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "nn_paths.h"
#include "nn_text.h"

static int is_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

static int is_dir(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

static int ends_with(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a >= b && strcmp(s + a - b, suffix) == 0;
}

/* ---- the search path ----------------------------------------------------- */

static int push(nn_search *s, const char *dir, nn_origin from, nn_error *err)
{
    if (s->n == NN_SEARCH_MAX) return nn_error_set(err, "too many pack folders (at most %d)", NN_SEARCH_MAX);
    if (!(s->dirs[s->n] = strdup(dir))) return nn_error_set(err, "out of memory");
    s->from[s->n++] = from;
    return 0;
}

int nn_search_init(nn_search *s, const char *data_dir, const char *const *flags, int nflags, nn_error *err)
{
    memset(s, 0, sizeof *s);
    for (int i = 0; i < nflags; i++) {
        if (!is_dir(flags[i])) return nn_search_free(s), nn_error_set(err, "--pack %s: no such folder", flags[i]);
        if (push(s, flags[i], NN_FROM_FLAG, err)) return nn_search_free(s), -1;
    }
    const char *env = getenv("NURNIE_PATH");
    char *copy = strdup(env ? env : "");
    if (!copy) return nn_error_set(err, "out of memory");
    int rc = 0;
    for (char *save = NULL, *d = strtok_r(copy, ":", &save); d && !rc; d = strtok_r(NULL, ":", &save))
        rc = push(s, d, NN_FROM_ENV, err);
    free(copy);
    char rules[PATH_MAX];
    snprintf(rules, sizeof rules, "%s/rules", data_dir);
    if (!rc) rc = push(s, rules, NN_FROM_BUILTIN, err);
    if (rc) nn_search_free(s);
    return rc;
}

int nn_search_prepend(nn_search *s, const char *dir, nn_origin from, nn_error *err)
{
    if (push(s, dir, from, err)) return -1;
    char *d = s->dirs[s->n - 1];
    memmove(s->dirs + 1, s->dirs, sizeof *s->dirs * (size_t)(s->n - 1));
    memmove(s->from + 1, s->from, sizeof *s->from * (size_t)(s->n - 1));
    s->dirs[0] = d;
    s->from[0] = from;
    return 0;
}

void nn_search_free(nn_search *s)
{
    for (int i = 0; i < s->n; i++) free(s->dirs[i]);
    s->n = 0;
}

const char *nn_origin_name(nn_origin o)
{
    switch (o) {
    case NN_FROM_FLAG: return "--pack";
    case NN_FROM_ENV: return "NURNIE_PATH";
    case NN_FROM_BUILTIN: return "built-in";
    default: return "given";
    }
}

/* ---- packs in the search folders ----------------------------------------- */

int nn_pack_name_ok(const char *name)
{
    size_t n = strlen(name);
    if (n == 0 || n > 63) return 0;
    for (const char *p = name; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') || *p == '_' ||
              *p == '-'))
            return 0;
    return 1;
}

static int holds_pack(const char *dir, const char *name)
{
    char probe[PATH_MAX];
    snprintf(probe, sizeof probe, "%s/%s/pack.lua", dir, name);
    return is_file(probe);
}

/* The subfolders of dir holding pack.lua, sorted; bad names go to skipped. */
static int packs_in(const char *dir, nn_strs *names, nn_strs *skipped)
{
    DIR *d = opendir(dir);
    if (!d) return 0;
    int rc = 0;
    for (struct dirent *e; !rc && (e = readdir(d));) {
        if (e->d_name[0] == '.' || !holds_pack(dir, e->d_name)) continue;
        if (nn_pack_name_ok(e->d_name)) rc = nn_strs_add(names, e->d_name);
        else if (skipped) rc = nn_strs_addf(skipped, "%s/%s", dir, e->d_name);
    }
    closedir(d);
    nn_strs_sort(names);
    return rc;
}

static int add_entry(nn_pack_dirs *out, const char *dir, const char *name, int index)
{
    nn_pack_dir *v = realloc(out->v, sizeof *v * (size_t)(out->n + 1));
    if (!v) return -1;
    out->v = v;
    nn_pack_dir *e = &v[out->n];
    e->name = strdup(name);
    size_t len = strlen(dir) + strlen(name) + 2;
    e->folder = malloc(len);
    if (!e->name || !e->folder) return free(e->name), free(e->folder), -1;
    snprintf(e->folder, len, "%s/%s", dir, name);
    e->dir = index;
    e->hidden_by = -1;
    for (int i = 0; i < out->n && e->hidden_by < 0; i++)
        if (strcmp(out->v[i].name, name) == 0) e->hidden_by = i;
    out->n++;
    return 0;
}

int nn_pack_dirs_scan(const nn_search *s, nn_pack_dirs *out, nn_strs *skipped, nn_error *err)
{
    memset(out, 0, sizeof *out);
    for (int i = 0; i < s->n; i++) {
        nn_strs names = {0};
        int rc = packs_in(s->dirs[i], &names, skipped);
        for (int k = 0; !rc && k < names.n; k++) rc = add_entry(out, s->dirs[i], names.v[k], i);
        nn_strs_free(&names);
        if (rc) return nn_pack_dirs_free(out), nn_error_set(err, "out of memory");
    }
    return 0;
}

void nn_pack_dirs_free(nn_pack_dirs *l)
{
    for (int i = 0; i < l->n; i++) free(l->v[i].name), free(l->v[i].folder);
    free(l->v);
    l->v = NULL;
    l->n = 0;
}

int nn_pack_folder(const char *const *dirs, int ndirs, const char *name, char *out, size_t n)
{
    if (!nn_pack_name_ok(name)) return 0;
    for (int i = 0; i < ndirs; i++) {
        if (!holds_pack(dirs[i], name)) continue;
        snprintf(out, n, "%s/%s", dirs[i], name);
        return 1;
    }
    return 0;
}

/* ---- styles by name ------------------------------------------------------- */

int nn_lua_files(const char *folder, nn_strs *out)
{
    DIR *d = opendir(folder);
    if (!d) return 0;
    nn_strs found = {0};
    int rc = 0;
    for (struct dirent *e; !rc && (e = readdir(d));) {
        char path[PATH_MAX];
        size_t len = strlen(e->d_name);
        if (e->d_name[0] == '.' || !ends_with(e->d_name, ".lua")) continue;
        snprintf(path, sizeof path, "%s/%s", folder, e->d_name);
        if (is_file(path)) rc = nn_strs_addf(&found, "%.*s", (int)(len - 4), e->d_name);
    }
    closedir(d);
    nn_strs_sort(&found);
    if (!rc) rc = nn_strs_extend(out, &found);
    nn_strs_free(&found);
    return rc;
}

static int pack_style(const char *folder, const char *style, char *out, size_t n)
{
    if (!nn_pack_name_ok(style)) return 0;
    snprintf(out, n, "%s/styles/%s.lua", folder, style);
    return is_file(out);
}

/* Every style the path offers, "pack.style" for the packs' ones. */
static void known_styles(const char *data_dir, const char *const *dirs, int ndirs, nn_strs *all)
{
    char folder[PATH_MAX];
    snprintf(folder, sizeof folder, "%s/scripts/styles", data_dir);
    nn_lua_files(folder, all);
    for (int i = 0; i < ndirs; i++) {
        nn_strs names = {0};
        packs_in(dirs[i], &names, NULL);
        for (int k = 0; k < names.n; k++) {
            nn_strs styles = {0};
            snprintf(folder, sizeof folder, "%s/%s/styles", dirs[i], names.v[k]);
            nn_lua_files(folder, &styles);
            for (int j = 0; j < styles.n; j++) nn_strs_addf(all, "%s.%s", names.v[k], styles.v[j]);
            nn_strs_free(&styles);
        }
        nn_strs_free(&names);
    }
}


/* A style name near enough arg to be a typo of it ("pack.style" also matches
 * on its style part), as params.closest judges it for parameters. */
static const char *closest(const nn_strs *all, const char *arg)
{
    const char *best = NULL;
    size_t limit = strlen(arg) / 3 > 2 ? strlen(arg) / 3 : 2, best_d = 0;
    for (int i = 0; i < all->n; i++) {
        const char *dot = strchr(all->v[i], '.');
        size_t d = (size_t)nn_text_distance(arg, all->v[i]);
        if (dot && (size_t)nn_text_distance(arg, dot + 1) < d) d = (size_t)nn_text_distance(arg, dot + 1);
        if (d <= limit && (!best || d < best_d)) best = all->v[i], best_d = d;
    }
    return best;
}

static int not_found(const char *data_dir, const char *const *dirs, int ndirs, const char *arg, nn_error *err)
{
    nn_strs all = {0};
    known_styles(data_dir, dirs, ndirs, &all);
    const char *near = closest(&all, arg);
    if (near)
        nn_error_set(err, "%s: no such style (did you mean '%s'? `nurnie styles` lists them all)", arg, near);
    else
        nn_error_set(err, "%s: no such style (give a path to a .lua file, a built-in name such as 'plates' or "
                          "PACK.STYLE; `nurnie styles` lists them all)", arg);
    nn_strs_free(&all);
    return -1;
}

static int qualified_style(const char *const *dirs, int ndirs, const char *arg, const char *dot, char *out,
                           size_t n, nn_error *err)
{
    char pack[128], folder[PATH_MAX];
    snprintf(pack, sizeof pack, "%.*s", (int)(dot - arg), arg);
    if (!nn_pack_folder(dirs, ndirs, pack, folder, sizeof folder))
        return nn_error_set(err, "%s: no pack '%s' on the pack search path (see nurnie packs)", arg, pack);
    if (pack_style(folder, dot + 1, out, n)) return 0;
    return nn_error_set(err, "%s: pack '%s' (%s) has no style '%s' (no styles/%s.lua)", arg, pack, folder, dot + 1,
                        dot + 1);
}

int nn_find_style(const char *data_dir, const char *const *dirs, int ndirs, const char *arg, char *out, size_t n,
                  nn_error *err)
{
    if (strchr(arg, '/') || ends_with(arg, ".lua")) {
        if (!is_file(arg)) return nn_error_set(err, "%s: no such style file", arg);
        snprintf(out, n, "%s", arg);
        return 0;
    }
    const char *dot = strchr(arg, '.');
    if (dot) return qualified_style(dirs, ndirs, arg, dot, out, n, err);
    if (nn_builtin_style(data_dir, arg, out, n)) return 0;
    for (int i = 0; i < ndirs; i++) {
        nn_strs names = {0};
        packs_in(dirs[i], &names, NULL);
        int found = 0;
        for (int k = 0; k < names.n && !found; k++) {
            char folder[PATH_MAX];
            snprintf(folder, sizeof folder, "%s/%s", dirs[i], names.v[k]);
            /* only the pack that wins its name offers styles */
            char winner[PATH_MAX];
            if (nn_pack_folder(dirs, ndirs, names.v[k], winner, sizeof winner) && !strcmp(winner, folder))
                found = pack_style(folder, arg, out, n);
        }
        nn_strs_free(&names);
        if (found) return 0;
    }
    return not_found(data_dir, dirs, ndirs, arg, err);
}

/* ---- files, for --watch -------------------------------------------------- */

int nn_find_module(const char *const *dirs, int ndirs, const char *name, char *out, size_t n)
{
    char rel[PATH_MAX];
    snprintf(rel, sizeof rel, "%s", name);
    for (char *p = rel; *p; p++)
        if (*p == '.') *p = '/';
    for (int i = 0; i < ndirs; i++) {
        snprintf(out, n, "%s/%s.lua", dirs[i], rel);
        if (is_file(out)) return 1;
        snprintf(out, n, "%s/%s/init.lua", dirs[i], rel);
        if (is_file(out)) return 1;
    }
    return 0;
}

static int walk(const char *folder, int depth, int max, nn_strs *out)
{
    DIR *d = opendir(folder);
    if (!d) return 0;
    int rc = 0;
    for (struct dirent *e; !rc && out->n < max && (e = readdir(d));) {
        if (e->d_name[0] == '.') continue;
        char path[PATH_MAX];
        snprintf(path, sizeof path, "%s/%s", folder, e->d_name);
        if (is_file(path)) rc = nn_strs_add(out, path);
        else if (depth > 0 && is_dir(path)) rc = walk(path, depth - 1, max, out);
    }
    closedir(d);
    return rc;
}

int nn_files_under(const char *folder, int max, nn_strs *out)
{
    return walk(folder, 4, out->n + max, out);
}
