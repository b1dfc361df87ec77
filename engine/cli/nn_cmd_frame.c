#include "nn_cmd_frame.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_file.h"
#include "nn_node_tiles.h"

enum { EXIT_BAD_INPUT = 2, EXIT_INTERNAL = 1 };

static const char FRAME_USAGE[] =
    "usage: nurnie frame HULL.obj|HULL.glb|HULL.ply -o FRAME.json [--angle DEG]\n"
    "                    [--symmetry auto|x|y|z|none] [--scale S]\n"
    "Makes a hull mesh into a frame (docs/frames.md, version 2): its flat regions become\n"
    "nodes, outlined where they are not rectangles; curved and small parts are kept as\n"
    "the plain surface. `nurnie run STYLE HULL.obj` does the same in memory.\n"
    "  -o, --output FRAME.json  where to write the frame\n"
    "  --angle DEG              faces within DEG degrees are one flat region (default 1)\n"
    "  --symmetry WHICH         the mirror plane through the bounding box's centre: auto\n"
    "                           (the default: x, y or z when the mesh matches), or none\n"
    "  --scale S                every coordinate multiplied by S first (default 1)\n";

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

nn_frame *nn_cli_frame_load(const char *path, double tile, const nn_hull_opts *opts, nn_error *err)
{
    if (!nn_hull_is_mesh(path)) return nn_frame_load_tiled(path, tile, err);
    char *json = NULL;
    size_t len = 0;
    if (nn_hull_frame(path, opts, &json, &len, err)) return NULL;
    nn_frame *f = nn_frame_parse_tiled(json, len, path, tile, err);
    free(json);
    return f;
}

int nn_cmd_frame(int argc, char **argv)
{
    nn_hull_opts o = {0};
    const char *in = NULL, *out = NULL;
    for (int i = 2; i < argc; i++) {
        const char *arg = argv[i], *v;
        int matched = 0;
        if (!strcmp(arg, "-h") || !strcmp(arg, "--help")) {
            fputs(FRAME_USAGE, stdout);
            return 0;
        }
        if ((v = value_of(argc, argv, &i, "-o")) || (v = value_of(argc, argv, &i, "--output"))) {
            if (!*v) return fprintf(stderr, "nurnie: -o needs a file name (see nurnie frame --help)\n"), EXIT_BAD_INPUT;
            out = v;
            continue;
        }
        if (arg[0] == '-' && arg[1]) {
            int rc = nn_hull_flag(argc, argv, &i, &o, &matched);
            if (rc) return rc;
            if (!matched) return fprintf(stderr, "nurnie: unknown option '%s' (see nurnie frame --help)\n", arg), EXIT_BAD_INPUT;
            continue;
        }
        if (in) return fprintf(stderr, "nurnie: unexpected argument '%s' (see nurnie frame --help)\n", arg), EXIT_BAD_INPUT;
        in = arg;
    }
    if (!in || !out) return fprintf(stderr, "nurnie: frame needs a HULL mesh and -o FRAME.json (see nurnie frame --help)\n"), EXIT_BAD_INPUT;
    if (!nn_hull_is_mesh(in))
        return fprintf(stderr, "nurnie: %s: not a hull mesh (.obj, .glb or .ply)\n", in), EXIT_BAD_INPUT;
    nn_error err = {{0}};
    char *json = NULL;
    size_t len = 0;
    if (nn_hull_frame(in, &o, &json, &len, &err)) return fprintf(stderr, "nurnie: %s\n", err.msg), EXIT_BAD_INPUT;
    nn_file *file = nn_file_open(out, &err);
    int rc = 0;
    if (!file) rc = EXIT_BAD_INPUT;
    else {
        nn_file_put(file, json, len);
        if (nn_file_commit(file, &err)) rc = EXIT_BAD_INPUT;
    }
    free(json);
    if (rc) return fprintf(stderr, "nurnie: %s\n", err.msg), rc;
    return 0;
}
