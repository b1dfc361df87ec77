#include "nn_packcmd.h"

#include <errno.h>
#include <libgen.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_packlua.h"
#include "nn_paths.h"

enum { EXIT_BAD_INPUT = 2, EXIT_INTERNAL = 1 };

static const char *flag_value(int argc, char **argv, int *i, const char *name)
{
    const char *arg = argv[*i];
    size_t n = strlen(name);
    if (strncmp(arg, name, n) != 0) return NULL;
    if (arg[n] == '=') return arg + n + 1;
    if (arg[n] != '\0') return NULL;
    if (*i + 1 >= argc) return "";
    return argv[++*i];
}

static int bad(const char *fmt, const char *arg)
{
    fprintf(stderr, "nurnie: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, " (see nurnie --help)\n");
    return EXIT_BAD_INPUT;
}

int nn_packcmd_parse(int argc, char **argv, int with_kitbash, int maxpos, const char *usage, nn_packcmd_args *a)
{
    memset(a, 0, sizeof *a);
    for (int i = 2; i < argc; i++) {
        const char *arg = argv[i], *v;
        if (!strcmp(arg, "-h") || !strcmp(arg, "--help")) {
            fputs(usage, stdout);
            exit(0);
        }
        if ((v = flag_value(argc, argv, &i, "--pack"))) {
            if (!*v) return bad("%s needs a folder", "--pack");
            if (a->npacks == NN_PACKCMD_MAX_FLAGS) return bad("%s: too many folders", "--pack");
            a->packs[a->npacks++] = v;
        } else if (with_kitbash && (v = flag_value(argc, argv, &i, "--kitbash"))) {
            if (!*v) return bad("%s needs a folder", "--kitbash");
            if (a->nkitbash == NN_PACKCMD_MAX_FLAGS) return bad("%s: too many folders", "--kitbash");
            a->kitbash[a->nkitbash++] = v;
        } else if (with_kitbash && ((v = flag_value(argc, argv, &i, "--max-steps")) ||
                                    (v = flag_value(argc, argv, &i, "--max-memory")) ||
                                    (v = flag_value(argc, argv, &i, "--max-seconds")))) {
            char *end;
            errno = 0;
            unsigned long long x = strtoull(v, &end, 10);
            if (!*v || *end || *v == '-' || errno || x == 0) return bad("'%s' is not a positive integer", v);
            if (!strncmp(arg, "--max-steps", 11)) a->max_steps = x;
            else if (!strncmp(arg, "--max-seconds", 13)) a->max_seconds = x;
            else a->max_memory_mb = x;
        } else if (arg[0] == '-' && arg[1]) {
            return bad("unknown option '%s'", arg);
        } else if (a->npos < maxpos && a->npos < 4) {
            a->pos[a->npos++] = arg;
        } else {
            return bad("unexpected argument '%s'", arg);
        }
    }
    return 0;
}

int nn_packcmd_setup(const nn_packcmd_args *a, char *data, size_t n, nn_search *s)
{
    if (nn_find_data_dir(data, n) != 0) {
        fprintf(stderr, "nurnie: cannot find the engine's scripts (set NURNIE_HOME to the folder holding scripts/)\n");
        return EXIT_INTERNAL;
    }
    nn_error err = {{0}};
    if (nn_search_init(s, data, a->packs, a->npacks, &err) != 0) {
        fprintf(stderr, "nurnie: %s\n", err.msg);
        return EXIT_BAD_INPUT;
    }
    return 0;
}

const char **nn_packcmd_path(const nn_search *s, const char *first, int *n)
{
    return nn_packlua_dirs(first, (const char *const *)s->dirs, s->n, n);
}

/* ---- what packs and styles say of themselves ------------------------------ */

int nn_pack_info_load(const char *data_dir, const nn_search *s, const nn_pack_dir *d, nn_pack_info *info)
{
    memset(info, 0, sizeof *info);
    char scripts[PATH_MAX];
    snprintf(scripts, sizeof scripts, "%s/scripts", data_dir);
    int n;
    const char **path = nn_packcmd_path(s, s->dirs[d->dir], &n);
    if (!path) return EXIT_INTERNAL;
    const char *args[] = {d->name};
    nn_packlua c = {.scripts_dir = scripts, .dirs = path, .ndirs = n, .module = "nurnie.packs", .fn = "describe",
                    .args = args, .nargs = 1};
    nn_packlua_field fields[] = {
        {"name", &info->name},       {"version", &info->version}, {"description", &info->description},
        {"engine", &info->engine},   {"parts", &info->parts},     {"rules", &info->rules},
        {"styles", &info->styles},   {"error", &info->error},
    };
    nn_error err = {{0}};
    int rc = nn_packlua_call(&c, fields, (int)(sizeof fields / sizeof fields[0]), &err, NULL);
    free(path);
    if (rc == 2) rc = nn_strs_add(&info->error, err.msg) ? EXIT_INTERNAL : 0;
    return rc;
}

void nn_pack_info_free(nn_pack_info *info)
{
    nn_strs *all[] = {&info->name,  &info->version, &info->description, &info->engine,
                      &info->parts, &info->rules,   &info->styles,      &info->error};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) nn_strs_free(all[i]);
}

int nn_style_info_load(const char *data_dir, const nn_search *s, const char *file, nn_style_info *info)
{
    memset(info, 0, sizeof *info);
    char scripts[PATH_MAX], tmp[PATH_MAX];
    snprintf(scripts, sizeof scripts, "%s/scripts", data_dir);
    snprintf(tmp, sizeof tmp, "%s", file);
    int n;
    const char **path = nn_packcmd_path(s, dirname(tmp), &n);
    if (!path) return EXIT_INTERNAL;
    nn_packlua c = {.scripts_dir = scripts, .dirs = path, .ndirs = n, .module = "nurnie.packs", .fn = "style_info",
                    .chunk = file};
    nn_packlua_field fields[] = {
        {"name", &info->name}, {"description", &info->description}, {"packs", &info->packs}, {"error", &info->error},
    };
    nn_error err = {{0}};
    int rc = nn_packlua_call(&c, fields, 4, &err, NULL);
    free(path);
    if (rc == 2) rc = nn_strs_add(&info->error, err.msg) ? EXIT_INTERNAL : 0;
    return rc;
}

void nn_style_info_free(nn_style_info *info)
{
    nn_strs_free(&info->name);
    nn_strs_free(&info->description);
    nn_strs_free(&info->packs);
    nn_strs_free(&info->error);
}
