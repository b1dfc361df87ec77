#include "nn_fleet.h"

#include <errno.h>
#include <inttypes.h>
#include <limits.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "nn_progress.h"

int nn_fleet_path(const nn_fleet_opts *o, uint64_t seed, char *out, size_t n)
{
    size_t len = strlen(o->dir);
    const char *sep = len && o->dir[len - 1] == '/' ? "" : "/";
    int k = snprintf(out, n, "%s%s%s-%" PRIu64 "%s", o->dir, sep, o->name, seed, o->ext);
    return k < 0 || (size_t)k >= n ? -1 : 0;
}

/* Done when the output is there as a file: it can only have come whole. An
 * OBJ is done when its MTL is there too (it is installed first). */
static int done(const char *path, const char *ext)
{
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISREG(st.st_mode)) return 0;
    if (strcmp(ext, ".obj") != 0) return 1;
    char mtl[PATH_MAX];
    int k = snprintf(mtl, sizeof mtl, "%.*s.mtl", (int)(strlen(path) - 4), path);
    return k > 0 && (size_t)k < sizeof mtl && stat(mtl, &st) == 0 && S_ISREG(st.st_mode);
}

static int make_dir(const char *dir)
{
    struct stat st;
    if (stat(dir, &st) == 0) {
        if (S_ISDIR(st.st_mode)) return 0;
        fprintf(stderr, "nurnie: --out-dir %s: is not a folder\n", dir);
        return 2;
    }
    /* A scheduler's many tasks may race to make it: EEXIST is success. */
    if (mkdir(dir, 0777) == 0 || errno == EEXIST) return 0;
    int e = errno;
    fprintf(stderr, "nurnie: --out-dir %s: cannot make it: %s\n", dir, strerror(e));
    return e == ENOENT || e == ENOTDIR ? 2 : 1;
}

int nn_fleet_run(const nn_fleet_opts *o, nn_fleet_ship_fn fn, void *arg)
{
    int rc = make_dir(o->dir);
    if (rc) return rc;
    nn_progress bar;
    nn_progress_start(&bar, "fleet", o->quiet);
    size_t made = 0, there = 0;
    for (size_t i = 0; i < o->nseeds && rc == 0; i++) {
        char path[PATH_MAX], detail[64];
        if (nn_fleet_path(o, o->seeds[i], path, sizeof path) != 0) {
            fprintf(stderr, "nurnie: --out-dir %s: the ships' file names are too long\n", o->dir);
            rc = 2;
            break;
        }
        if (done(path, o->ext)) there++;
        else if ((rc = fn(arg, o->seeds[i], path)) == 0) made++;
        snprintf(detail, sizeof detail, "%zu of %zu ships", i + 1, o->nseeds);
        nn_progress_update(&bar, (double)(i + 1) / (double)o->nseeds, detail);
    }
    nn_progress_end(&bar);
    if (!o->quiet)
        fprintf(stderr, "nurnie: fleet in %s: %zu ship%s made, %zu already there%s\n", o->dir, made,
                made == 1 ? "" : "s", there, rc ? ", stopped at the first failure" : "");
    return rc;
}
