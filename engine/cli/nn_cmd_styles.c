#include "nn_cmd_styles.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_packcmd.h"

enum { EXIT_INTERNAL = 1 };

static const char STYLES_USAGE[] =
    "usage: nurnie styles [--pack DIR]...\n"
    "Lists every style that runs by name: the built-in ones, then those the packs on the\n"
    "search path provide (run them as PACK.STYLE, or by STYLE alone when no other style\n"
    "has the name), each with its description and where it came from.\n";

typedef struct entry {
    char name[300], file[PATH_MAX + 300], from[PATH_MAX + 64];
} entry;

typedef struct entries {
    entry *v;
    int n;
} entries;

static entry *add(entries *e)
{
    entry *v = realloc(e->v, sizeof *v * (size_t)(e->n + 1));
    if (!v) return NULL;
    e->v = v;
    memset(&v[e->n], 0, sizeof v[e->n]);
    return &v[e->n++];
}

static int builtin_styles(const char *data, entries *out)
{
    nn_strs names = {0};
    char folder[PATH_MAX + 16];
    snprintf(folder, sizeof folder, "%s/scripts/styles", data);
    int rc = nn_lua_files(folder, &names);
    for (int i = 0; !rc && i < names.n; i++) {
        entry *e = add(out);
        if (!e) rc = -1;
        else {
            snprintf(e->name, sizeof e->name, "%s", names.v[i]);
            snprintf(e->file, sizeof e->file, "%s/%s.lua", folder, names.v[i]);
            snprintf(e->from, sizeof e->from, "built-in");
        }
    }
    nn_strs_free(&names);
    return rc;
}

/* The name that runs it: the style's own when that finds this file, else PACK.STYLE. */
static void run_name(const char *data, const nn_search *s, const nn_pack_dir *d, const char *style, entry *e)
{
    char found[PATH_MAX];
    nn_error err = {{0}};
    snprintf(e->file, sizeof e->file, "%s/styles/%s.lua", d->folder, style);
    if (nn_find_style(data, (const char *const *)s->dirs, s->n, style, found, sizeof found, &err) == 0 &&
        !strcmp(found, e->file))
        snprintf(e->name, sizeof e->name, "%s", style);
    else snprintf(e->name, sizeof e->name, "%s.%s", d->name, style);
    snprintf(e->from, sizeof e->from, "pack %s, %s, %s", d->name, d->folder, nn_origin_name(s->from[d->dir]));
}

static int pack_styles(const char *data, const nn_search *s, entries *out)
{
    nn_pack_dirs dirs;
    nn_error err = {{0}};
    if (nn_pack_dirs_scan(s, &dirs, NULL, &err) != 0) return -1;
    int rc = 0;
    for (int i = 0; !rc && i < dirs.n; i++) {
        if (dirs.v[i].hidden_by >= 0) continue;
        nn_pack_info info;
        rc = nn_pack_info_load(data, s, &dirs.v[i], &info);
        for (int k = 0; !rc && k < info.styles.n; k++) {
            entry *e = add(out);
            if (!e) rc = -1;
            else run_name(data, s, &dirs.v[i], info.styles.v[k], e);
        }
        nn_pack_info_free(&info);
    }
    nn_pack_dirs_free(&dirs);
    return rc;
}

static void print(const char *data, const nn_search *s, const entries *all)
{
    int width = 0;
    for (int i = 0; i < all->n; i++)
        if ((int)strlen(all->v[i].name) > width) width = (int)strlen(all->v[i].name);
    for (int i = 0; i < all->n; i++) {
        const entry *e = &all->v[i];
        nn_style_info si;
        nn_style_info_load(data, s, e->file, &si);
        if (si.error.n) printf("%-*s  (cannot load: %s)  [%s]\n", width, e->name, si.error.v[0], e->from);
        else printf("%-*s  %s  [%s]\n", width, e->name, si.description.n ? si.description.v[0] : "(no description)",
                    e->from);
        nn_style_info_free(&si);
    }
}

int nn_cmd_styles(int argc, char **argv)
{
    nn_packcmd_args a;
    char data[PATH_MAX];
    nn_search s;
    int rc = nn_packcmd_parse(argc, argv, 0, 0, STYLES_USAGE, &a);
    if (rc || (rc = nn_packcmd_setup(&a, data, sizeof data, &s))) return rc;
    entries all = {0};
    if (builtin_styles(data, &all) != 0 || pack_styles(data, &s, &all) != 0) {
        fprintf(stderr, "nurnie: out of memory\n");
        rc = EXIT_INTERNAL;
    } else print(data, &s, &all);
    free(all.v);
    nn_search_free(&s);
    return rc;
}
