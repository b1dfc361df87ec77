#include "nn_cmd_frame.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <stddef.h>
#include <string.h>
#include <limits.h>
#include <sys/stat.h>

#include "nn_file.h"
#include "nn_framesrc.h"
#include "nn_paths.h"

enum { EXIT_BAD_INPUT = 2, EXIT_INTERNAL = 1 };

static const char FRAME_USAGE[] =
    "usage: nurnie frame FRAME.lua|GENERATOR|HULL.obj [-o OUT.json] [--seed N]\n"
    "                    [--angle DEG] [--symmetry auto|x|y|z|none] [--scale S]\n"
    "                    [--max-steps N] [--max-memory MB] [--max-seconds N]\n"
    "Writes the frame a frame script or a built-in generator (see nurnie frames) builds\n"
    "for the seed (default 1), or the frame a hull mesh (.obj, .glb, .ply) makes, as a\n"
    "frame file: to OUT.json, or to the standard output. `nurnie run STYLE FRAME` runs\n"
    "the same frame in memory.\n"
    "  -o, --output OUT.json  where to write the frame (default: the standard output)\n"
    "  --seed N               the seed a frame script builds for (default 1)\n"
    "  --angle DEG            a mesh's faces within DEG degrees are one flat region\n"
    "                         (default 1)\n"
    "  --symmetry WHICH       a mesh's mirror plane through its bounding box's centre:\n"
    "                         auto (the default: x, y or z when the mesh matches), or none\n"
    "  --scale S              a mesh's coordinates multiplied by S first (default 1)\n"
    "  --max-steps, --max-memory, --max-seconds   a script's limits, as a style's\n"
    "                         (see nurnie --help)\n";

static const char *value_of(int argc, char **argv, int *i, const char *name)
{
    const char *arg = argv[*i];
    size_t n = strlen(name);
    if (strncmp(arg, name, n)) return NULL;
    if (arg[n] == '=') return arg + n + 1;
    if (arg[n]) return NULL;
    return *i + 1 < argc ? argv[++*i] : "";
}

static int bad(const char *flag, const char *v, const char *want)
{
    fprintf(stderr, "nurnie: %s: '%s' is not %s (see nurnie --help)\n", flag, v, want);
    return EXIT_BAD_INPUT;
}

int nn_hull_flag(int argc, char **argv, int *i, nn_hull_opts *o, int *matched)
{
    const char *v;
    *matched = 1;
    if ((v = value_of(argc, argv, i, "--angle"))) {
        char *e;
        errno = 0;
        double a = strtod(v, &e);
        if (!*v || *e || errno || !(a > 0 && a < 90)) return bad("--angle", v, "a number of degrees above 0 and below 90");
        o->angle = a;
    } else if ((v = value_of(argc, argv, i, "--scale"))) {
        char *e;
        errno = 0;
        double s = strtod(v, &e);
        if (!*v || *e || errno || !(s > 0) || !isfinite(s)) return bad("--scale", v, "a positive number");
        o->scale = s;
    } else if ((v = value_of(argc, argv, i, "--symmetry"))) {
        static const char *W[] = {"auto", "x", "y", "z", "none"};
        int k = 0;
        while (k < 5 && strcmp(v, W[k])) k++;
        if (k == 5) return bad("--symmetry", v, "auto, x, y, z or none");
        o->symmetry = k;
    } else {
        *matched = 0;
    }
    return 0;
}

static int parse_count(const char *flag, const char *v, unsigned long long hi, unsigned long long *out)
{
    char *end;
    errno = 0;
    unsigned long long x = *v ? strtoull(v, &end, 10) : 0;
    if (!*v || *end || *v == '-' || errno || x > hi) {
        fprintf(stderr, "nurnie: %s: '%s' is not an integer from 0 to %llu (see nurnie frame --help)\n", flag, v, hi);
        return EXIT_BAD_INPUT;
    }
    *out = x;
    return 0;
}

typedef struct frame_args {
    const char *frame, *output;
    unsigned long long seed, max_steps, max_memory_mb, max_seconds;
    nn_hull_opts hull;
} frame_args;

static int parse_args(int argc, char **argv, frame_args *a)
{
    *a = (frame_args){.seed = 1};
    for (int i = 2; i < argc; i++) {
        const char *arg = argv[i], *v;
        if (!strcmp(arg, "-h") || !strcmp(arg, "--help")) return fputs(FRAME_USAGE, stdout), -1;
        if ((v = value_of(argc, argv, &i, "-o")) || (v = value_of(argc, argv, &i, "--output"))) {
            if (!*v) return fprintf(stderr, "nurnie: -o needs a file name (see nurnie frame --help)\n"), EXIT_BAD_INPUT;
            a->output = v;
            continue;
        }
        static const struct {
            const char *flag;
            size_t at;
            unsigned long long hi;
        } counts[] = {
            {"--seed", offsetof(frame_args, seed), ~0ULL},
            {"--max-steps", offsetof(frame_args, max_steps), ~0ULL},
            {"--max-memory", offsetof(frame_args, max_memory_mb), 1u << 20},
            {"--max-seconds", offsetof(frame_args, max_seconds), 1000000},
        };
        int matched = 0;
        for (size_t k = 0; k < sizeof counts / sizeof counts[0] && !matched; k++) {
            if (!(v = value_of(argc, argv, &i, counts[k].flag))) continue;
            matched = 1;
            int rc = parse_count(counts[k].flag, v, counts[k].hi, (unsigned long long *)((char *)a + counts[k].at));
            if (rc) return rc;
        }
        if (matched) continue;
        if (arg[0] == '-' && arg[1]) {
            int rc = nn_hull_flag(argc, argv, &i, &a->hull, &matched);
            if (rc) return rc;
            if (!matched)
                return fprintf(stderr, "nurnie: unknown option '%s' (see nurnie frame --help)\n", arg), EXIT_BAD_INPUT;
            continue;
        }
        if (a->frame)
            return fprintf(stderr, "nurnie: unexpected argument '%s' (see nurnie frame --help)\n", arg), EXIT_BAD_INPUT;
        a->frame = arg;
    }
    if (!a->frame)
        return fprintf(stderr, "nurnie: frame needs a FRAME.lua, a GENERATOR (see nurnie frames) or a HULL mesh\n"),
               EXIT_BAD_INPUT;
    return 0;
}

/* 0 written; 2 the output cannot be made there (bad input, as for a run's
 * outputs); 1 it failed on the way. */
static int write_text(const char *path, const char *text, size_t len, nn_error *err)
{
    if (!path) {
        fwrite(text, 1, len, stdout);
        return fflush(stdout) == 0 ? 0 : (nn_error_set(err, "cannot write the standard output"), EXIT_INTERNAL);
    }
    nn_file *f = nn_file_open(path, err);
    if (!f) return EXIT_BAD_INPUT;
    nn_file_put(f, text, len);
    return nn_file_commit(f, err) ? EXIT_INTERNAL : 0;
}

int nn_cmd_frame(int argc, char **argv)
{
    frame_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc) return rc < 0 ? 0 : rc;
    char data[PATH_MAX], scripts[PATH_MAX + 16], path[PATH_MAX];
    if (nn_find_data_dir(data, sizeof data) != 0)
        return fprintf(stderr, "nurnie: cannot find the engine's scripts (set NURNIE_HOME)\n"), EXIT_INTERNAL;
    snprintf(scripts, sizeof scripts, "%s/scripts", data);
    nn_framesrc_resolve(data, a.frame, path, sizeof path);
    nn_framesrc src = {.path = path, .scripts_dir = scripts, .max_steps = a.max_steps,
                       .max_memory = (size_t)a.max_memory_mb << 20, .max_seconds = (double)a.max_seconds,
                       .hull = a.hull};
    if (!strcmp(nn_framesrc_kind(&src), "frame file"))
        return fprintf(stderr, "nurnie: %s: not a frame script (FRAME.lua), a generator (see nurnie frames) or a "
                               "hull mesh (.obj, .glb, .ply)\n", a.frame),
               EXIT_BAD_INPUT;
    if (a.output && nn_same_file(a.output, path))
        return fprintf(stderr, "nurnie: %s: refusing to overwrite an input file\n", a.output), EXIT_BAD_INPUT;
    nn_error err = {{0}};
    char *text = NULL;
    size_t len = 0;
    rc = nn_framesrc_text(&src, a.seed, &text, &len, &err);
    /* What is written must read back as a frame: the same check as a run's. */
    nn_frame *f = rc ? NULL : nn_frame_parse(text, len, path, &err);
    if (!rc && !f) rc = EXIT_BAD_INPUT;
    nn_frame_free(f);
    if (!rc) rc = write_text(a.output, text, len, &err);
    if (rc) fprintf(stderr, "nurnie: %s\n", err.msg);
    free(text);
    return rc;
}
