#include "nn_cmd_check.h"

#include <libgen.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "nn_packcmd.h"
#include "nn_packlua.h"
#include "nn_plan.h"

enum { EXIT_BAD_INPUT = 2, EXIT_INTERNAL = 1 };

static const char CHECK_USAGE[] =
    "usage: nurnie check PACK_OR_STYLE [--pack DIR]... [--kitbash DIR]... [--max-steps N] [--max-memory MB]\n"
    "       [--max-seconds N]\n"
    "Loads a pack (a folder holding pack.lua, or a pack's name) or a style (a .lua file,\n"
    "or a style's name) in the sandbox and reports every problem it finds, one line each:\n"
    "the manifest's fields, missing rule files, rules that fail on test shapes, a style\n"
    "table the engine would refuse, packs it cannot load, parameters nothing reads, and\n"
    "a style that fails on a small test frame (run in memory: nothing is written).\n"
    "Exit status: 0 and an \"ok\" line when clean, 2 when there are problems.\n";

typedef struct checker {
    char data[PATH_MAX], scripts[PATH_MAX + 16];
    nn_search search;
    const nn_packcmd_args *args;
    nn_strs problems, warnings;
    int oom;
} checker;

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

static void problem(checker *c, const char *fmt, ...) NN_PRINTF(2, 3);
static void problem(checker *c, const char *fmt, ...)
{
    char line[2 * PATH_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    if (nn_strs_add(&c->problems, line)) c->oom = 1;
}

/* The built-in parts, the given folders (that exist), then --kitbash. */
static nn_kitbash *kitbash(checker *c, const nn_strs *extra)
{
    const char *dirs[NN_PACKCMD_MAX_FLAGS + 64];
    char builtin[PATH_MAX + 16];
    int n = 0;
    snprintf(builtin, sizeof builtin, "%s/kitbash", c->data);
    dirs[n++] = builtin;
    for (int i = 0; extra && i < extra->n && n < 64; i++)
        if (is_dir(extra->v[i])) dirs[n++] = extra->v[i];
    for (int i = 0; i < c->args->nkitbash; i++) {
        if (!is_dir(c->args->kitbash[i])) {
            problem(c, "--kitbash %s: no such folder", c->args->kitbash[i]);
            continue;
        }
        dirs[n++] = c->args->kitbash[i];
    }
    nn_error err = {{0}};
    nn_kitbash *kb = nn_kitbash_load(dirs, n, &err);
    if (!kb) problem(c, "%s", err.msg);
    return kb;
}

/* One call into scripts/nurnie/check.lua; its lines join the report. */
static int call_check(checker *c, const char *fn, const char *chunk, const char *const *args, int nargs,
                      const char *first_dir, const nn_kitbash *kb, nn_strs *styles, nn_strs *parts)
{
    int n;
    const char **dirs = nn_packcmd_path(&c->search, first_dir, &n);
    if (!dirs) return c->oom = 1, EXIT_INTERNAL;
    nn_strs none = {0};
    nn_packlua call = {.scripts_dir = c->scripts,
                       .dirs = dirs,
                       .ndirs = n,
                       .kitbash = kb,
                       .module = "nurnie.check",
                       .fn = fn,
                       .chunk = chunk,
                       .args = args,
                       .nargs = nargs,
                       .max_steps = c->args->max_steps,
                       .max_memory = (size_t)c->args->max_memory_mb << 20,
                       .max_seconds = (double)c->args->max_seconds};
    nn_packlua_field fields[] = {
        {"problems", &c->problems}, {"warnings", &c->warnings}, {"styles", styles ? styles : &none},
        {"parts", parts ? parts : &none},
    };
    nn_error err = {{0}};
    char *trace = NULL;
    int rc = nn_packlua_call(&call, fields, 4, &err, &trace);
    if (rc == 2) problem(c, "%s: %s", chunk ? chunk : args[1], err.msg);
    if (rc == 1) c->oom = 1;
    free(trace);
    free(dirs);
    nn_strs_free(&none);
    return rc;
}

static void check_style(checker *c, const char *path)
{
    nn_plan plan;
    nn_error err = {{0}};
    int n;
    const char **dirs = nn_packcmd_path(&c->search, NULL, &n);
    char *trace = NULL;
    if (!dirs) {
        c->oom = 1;
        return;
    }
    int rc = nn_plan_style(c->data, path, dirs, n, c->args->max_steps, (size_t)c->args->max_memory_mb << 20,
                           (double)c->args->max_seconds, &plan, &err, &trace);
    free(trace);
    free(dirs);
    if (rc == 2 && strstr(err.msg, "(raise it with")) { /* the check would hit it again */
        problem(c, "%s: %s", path, err.msg);
        nn_plan_free(&plan);
        return;
    }
    if (rc) problem(c, "%s", err.msg);
    nn_kitbash *kb = kitbash(c, &plan.parts);
    char tmp[PATH_MAX];
    snprintf(tmp, sizeof tmp, "%s", path);
    const char *args[] = {path};
    if (kb) call_check(c, "style", path, args, 1, dirname(tmp), kb, NULL, NULL);
    nn_kitbash_free(kb);
    nn_plan_free(&plan);
}

/* ---- packs ---------------------------------------------------------------- */

static void check_parts(checker *c, const char *folder, const char *rel)
{
    char dir[PATH_MAX + 300];
    snprintf(dir, sizeof dir, "%s/%s", folder, rel);
    if (!is_dir(dir)) return problem(c, "%s/pack.lua: parts: no folder '%s' in the pack", folder, rel);
    const char *dirs[] = {dir};
    nn_error err = {{0}};
    nn_kitbash *kb = nn_kitbash_load(dirs, 1, &err);
    if (!kb) problem(c, "%s/pack.lua: parts: %s", folder, err.msg);
    else if (nn_kitbash_count(kb) == 0)
        problem(c, "%s/pack.lua: parts: '%s' holds no parts (*.obj files, or a manifest.json listing them)",
                folder, rel);
    nn_kitbash_free(kb);
}

static void check_pack_styles(checker *c, const char *folder, const nn_strs *declared)
{
    char dir[PATH_MAX + 16], file[PATH_MAX + 400];
    snprintf(dir, sizeof dir, "%s/styles", folder);
    for (int i = 0; i < declared->n; i++) {
        snprintf(file, sizeof file, "%s/%s.lua", dir, declared->v[i]);
        if (!is_file(file)) problem(c, "%s/pack.lua: styles: no file styles/%s.lua in the pack", folder, declared->v[i]);
        else check_style(c, file);
    }
    nn_strs files = {0};
    nn_lua_files(dir, &files);
    for (int i = 0; i < files.n; i++)
        if (!nn_strs_has(declared, files.v[i]) &&
            nn_strs_addf(&c->warnings, "warning: %s/styles/%s.lua: not listed in pack.lua's styles", folder,
                         files.v[i]))
            c->oom = 1;
    nn_strs_free(&files);
}

static void check_pack(checker *c, const char *folder)
{
    char tmp[PATH_MAX], tmp2[PATH_MAX], name[PATH_MAX], parent[PATH_MAX];
    snprintf(tmp, sizeof tmp, "%s", folder);
    snprintf(tmp2, sizeof tmp2, "%s", folder);
    snprintf(name, sizeof name, "%s", basename(tmp));
    snprintf(parent, sizeof parent, "%s", dirname(tmp2));
    if (!nn_pack_name_ok(name)) {
        problem(c, "%s: '%s' cannot be a pack name (1-63 of A-Z a-z 0-9 _ -): rename the folder", folder, name);
        return;
    }
    nn_error err = {{0}};
    if (nn_search_prepend(&c->search, parent, NN_FROM_HERE, &err)) {
        problem(c, "%s", err.msg);
        return;
    }
    nn_strs styles = {0}, parts = {0};
    nn_kitbash *kb = kitbash(c, NULL);
    const char *args[] = {name, folder};
    if (kb) call_check(c, "pack", NULL, args, 2, NULL, kb, &styles, &parts);
    nn_kitbash_free(kb);
    for (int i = 0; i < parts.n; i++) check_parts(c, folder, parts.v[i]);
    check_pack_styles(c, folder, &styles);
    nn_strs_free(&styles);
    nn_strs_free(&parts);
}

/* ---- what was asked ------------------------------------------------------- */

static void strip_slashes(char *s)
{
    size_t n = strlen(s);
    while (n > 1 && s[n - 1] == '/') s[--n] = '\0';
}

/* A pack folder, a pack.lua, a style file, a pack's name or a style's name. */
static int check_target(checker *c, const char *arg)
{
    char target[PATH_MAX], file[PATH_MAX + 16];
    snprintf(target, sizeof target, "%s", arg);
    strip_slashes(target);
    snprintf(file, sizeof file, "%s/pack.lua", target);
    if (is_dir(target)) {
        if (!is_file(file)) return fprintf(stderr, "nurnie: %s: a folder without pack.lua is not a pack\n", arg), 2;
        check_pack(c, target);
        return 0;
    }
    const char *base = strrchr(target, '/');
    if (is_file(target) && !strcmp(base ? base + 1 : target, "pack.lua")) {
        snprintf(file, sizeof file, "%s", target);
        check_pack(c, dirname(file));
        return 0;
    }
    char folder[PATH_MAX];
    int n;
    const char **dirs = nn_packcmd_path(&c->search, NULL, &n);
    if (!dirs) return c->oom = 1, 1;
    /* a name may be a pack's and a style's at once (steampunk): both are checked */
    int pack = !strchr(target, '/') && nn_pack_folder(dirs, n, target, folder, sizeof folder);
    char style[PATH_MAX];
    nn_error err = {{0}};
    int found_style = nn_find_style(c->data, dirs, n, target, style, sizeof style, &err) == 0;
    free(dirs);
    if (!pack && !found_style) return fprintf(stderr, "nurnie: %s\n", err.msg), 2;
    if (pack) check_pack(c, folder);
    if (found_style) check_style(c, style);
    return 0;
}

static int summarise(checker *c, const char *arg)
{
    if (c->oom) return fprintf(stderr, "nurnie: out of memory\n"), EXIT_INTERNAL;
    for (int i = 0; i < c->problems.n; i++) printf("%s\n", c->problems.v[i]);
    for (int i = 0; i < c->warnings.n; i++) printf("%s\n", c->warnings.v[i]);
    int nw = c->warnings.n;
    if (c->problems.n) {
        printf("%s: %d problem%s\n", arg, c->problems.n, c->problems.n == 1 ? "" : "s");
        return EXIT_BAD_INPUT;
    }
    if (nw) printf("%s: ok (%d warning%s)\n", arg, nw, nw == 1 ? "" : "s");
    else printf("%s: ok\n", arg);
    return 0;
}

int nn_cmd_check(int argc, char **argv)
{
    nn_packcmd_args a;
    checker c;
    memset(&c, 0, sizeof c);
    int rc = nn_packcmd_parse(argc, argv, 1, 1, CHECK_USAGE, &a);
    if (rc) return rc;
    if (a.npos != 1) return fprintf(stderr, "nurnie: check needs a PACK_OR_STYLE (see nurnie check --help)\n"), 2;
    if ((rc = nn_packcmd_setup(&a, c.data, sizeof c.data, &c.search))) return rc;
    c.args = &a;
    snprintf(c.scripts, sizeof c.scripts, "%s/scripts", c.data);
    rc = check_target(&c, a.pos[0]);
    if (!rc) rc = summarise(&c, a.pos[0]);
    nn_strs_free(&c.problems);
    nn_strs_free(&c.warnings);
    nn_search_free(&c.search);
    return rc;
}
