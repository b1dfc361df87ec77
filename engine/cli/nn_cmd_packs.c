#include "nn_cmd_packs.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_packcmd.h"

enum { EXIT_INTERNAL = 1 };

static const char PACKS_USAGE[] =
    "usage: nurnie packs [--pack DIR]...\n"
    "Lists the rule packs on the search path (--pack folders, then $NURNIE_PATH, then the\n"
    "built-in rules/): name, version, description, folder and what each provides, and\n"
    "the name clashes between them. `nurnie check FOLDER` lists every problem of one.\n";

typedef struct listing {
    const char *data;
    nn_search search;
    nn_pack_dirs dirs;
    nn_pack_info *info;
} listing;

static const char *first(const nn_strs *s, const char *none)
{
    return s->n ? s->v[0] : none;
}

static void print_list(const char *label, const nn_strs *s)
{
    if (!s->n) return;
    printf("    %-8s", label);
    for (int i = 0; i < s->n; i++) printf(" %s", s->v[i]);
    putchar('\n');
}

static void print_parts(const nn_pack_dir *d, const nn_pack_info *info)
{
    if (!info->parts.n) return;
    char folder[PATH_MAX + 64];
    snprintf(folder, sizeof folder, "%s/%s", d->folder, info->parts.v[0]);
    const char *dirs[] = {folder};
    nn_error err = {{0}};
    nn_kitbash *kb = nn_kitbash_load(dirs, 1, &err);
    if (kb) printf("    parts:   %s/ (%d parts)\n", info->parts.v[0], nn_kitbash_count(kb));
    else printf("    parts:   %s/ cannot be loaded: %s\n", info->parts.v[0], err.msg);
    nn_kitbash_free(kb);
}

static void print_pack(const listing *l, int i)
{
    const nn_pack_dir *d = &l->dirs.v[i];
    const nn_pack_info *info = &l->info[i];
    printf("%s %s: %s\n", d->name, first(&info->version, "?"), first(&info->description, "(no description)"));
    printf("    folder:  %s (%s)\n", d->folder, nn_origin_name(l->search.from[d->dir]));
    if (d->hidden_by >= 0) {
        const nn_pack_dir *w = &l->dirs.v[d->hidden_by];
        printf("    hidden:  by %s (%s), earlier on the search path\n", w->folder,
               nn_origin_name(l->search.from[w->dir]));
    }
    if (info->error.n) {
        printf("    broken:  %s (`nurnie check %s` lists every problem)\n", info->error.v[0], d->folder);
        return;
    }
    if (info->engine.n) printf("    needs:   nurnie %s or newer\n", info->engine.v[0]);
    print_list("rules:", &info->rules);
    if (info->styles.n) {
        printf("    styles: ");
        for (int k = 0; k < info->styles.n; k++) printf(" %s.%s", d->name, info->styles.v[k]);
        putchar('\n');
    }
    print_parts(d, info);
}

/* ---- clashes -------------------------------------------------------------- */

static const nn_pack_info *winner(const listing *l, const char *name)
{
    for (int i = 0; i < l->dirs.n; i++)
        if (l->dirs.v[i].hidden_by < 0 && !strcmp(l->dirs.v[i].name, name)) return &l->info[i];
    return NULL;
}

/* Rule names given by two of the packs a style lists. */
static void rule_clashes(const listing *l, const char *style_name, const nn_style_info *si, nn_strs *out)
{
    nn_strs seen = {0}, from = {0};
    for (int p = 0; p < si->packs.n; p++) {
        char pack[128];
        const char *entry = si->packs.v[p], *dot = strchr(entry, '.');
        snprintf(pack, sizeof pack, "%.*s", dot ? (int)(dot - entry) : (int)strlen(entry), entry);
        const nn_pack_info *info = winner(l, pack);
        for (int r = 0; info && r < info->rules.n; r++) {
            const char *rule = info->rules.v[r];
            if (dot && strcmp(dot + 1, rule) != 0) continue;
            int k = 0;
            while (k < seen.n && strcmp(seen.v[k], rule) != 0) k++;
            if (k == seen.n) {
                nn_strs_add(&seen, rule);
                nn_strs_add(&from, pack);
            } else if (strcmp(from.v[k], pack) != 0) {
                char line[1024];
                snprintf(line, sizeof line,
                         "clash: style '%s' uses packs '%s' and '%s', which both have a rule '%s' (both apply, "
                         "as %s.%s and %s.%s; list \"%s.%s\" to take one alone)",
                         style_name, from.v[k], pack, rule, from.v[k], rule, pack, rule, from.v[k], rule);
                if (!nn_strs_has(out, line)) nn_strs_add(out, line);
            }
        }
    }
    nn_strs_free(&seen);
    nn_strs_free(&from);
}

static void style_clashes(const listing *l, const char *name, const char *file, nn_strs *out)
{
    nn_style_info si;
    if (nn_style_info_load(l->data, &l->search, file, &si) == 0) rule_clashes(l, name, &si, out);
    nn_style_info_free(&si);
}

static void print_clashes(const listing *l)
{
    nn_strs out = {0}, builtin = {0};
    for (int i = 0; i < l->dirs.n; i++) {
        const nn_pack_dir *d = &l->dirs.v[i];
        if (d->hidden_by < 0) continue;
        const nn_pack_dir *w = &l->dirs.v[d->hidden_by];
        nn_strs_addf(&out, "clash: pack '%s' is in %s (%s) and in %s (%s): the first wins", d->name, w->folder,
                     nn_origin_name(l->search.from[w->dir]), d->folder, nn_origin_name(l->search.from[d->dir]));
    }
    char folder[PATH_MAX], file[PATH_MAX + 300];
    snprintf(folder, sizeof folder, "%s/scripts/styles", l->data);
    nn_lua_files(folder, &builtin);
    for (int i = 0; i < builtin.n; i++) {
        snprintf(file, sizeof file, "%s/%s.lua", folder, builtin.v[i]);
        style_clashes(l, builtin.v[i], file, &out);
    }
    for (int i = 0; i < l->dirs.n; i++) {
        const nn_pack_dir *d = &l->dirs.v[i];
        for (int k = 0; d->hidden_by < 0 && k < l->info[i].styles.n; k++) {
            char name[300];
            snprintf(file, sizeof file, "%s/styles/%s.lua", d->folder, l->info[i].styles.v[k]);
            snprintf(name, sizeof name, "%s.%s", d->name, l->info[i].styles.v[k]);
            style_clashes(l, name, file, &out);
        }
    }
    if (out.n) putchar('\n');
    for (int i = 0; i < out.n; i++) puts(out.v[i]);
    nn_strs_free(&out);
    nn_strs_free(&builtin);
}

static void print_search(const listing *l, const nn_strs *skipped)
{
    printf("pack search path:");
    for (int i = 0; i < l->search.n; i++)
        printf("%s %s (%s)", i ? "," : "", l->search.dirs[i], nn_origin_name(l->search.from[i]));
    printf("\n\n");
    for (int i = 0; i < skipped->n; i++)
        printf("skipped: %s holds pack.lua, but a pack name is 1-63 of A-Z a-z 0-9 _ -\n", skipped->v[i]);
    if (!l->dirs.n) printf("no packs on the search path\n");
}

int nn_cmd_packs(int argc, char **argv)
{
    nn_packcmd_args a;
    char data[PATH_MAX];
    listing l;
    memset(&l, 0, sizeof l);
    int rc = nn_packcmd_parse(argc, argv, 0, 0, PACKS_USAGE, &a);
    if (rc || (rc = nn_packcmd_setup(&a, data, sizeof data, &l.search))) return rc;
    l.data = data;
    nn_strs skipped = {0};
    nn_error err = {{0}};
    if (nn_pack_dirs_scan(&l.search, &l.dirs, &skipped, &err) != 0 ||
        !(l.info = calloc((size_t)l.dirs.n + 1, sizeof *l.info))) {
        fprintf(stderr, "nurnie: out of memory\n");
        rc = EXIT_INTERNAL;
    }
    for (int i = 0; !rc && i < l.dirs.n; i++) rc = nn_pack_info_load(data, &l.search, &l.dirs.v[i], &l.info[i]);
    if (!rc) {
        print_search(&l, &skipped);
        for (int i = 0; i < l.dirs.n; i++) print_pack(&l, i);
        print_clashes(&l);
    }
    for (int i = 0; l.info && i < l.dirs.n; i++) nn_pack_info_free(&l.info[i]);
    free(l.info);
    nn_strs_free(&skipped);
    nn_pack_dirs_free(&l.dirs);
    nn_search_free(&l.search);
    return rc;
}
