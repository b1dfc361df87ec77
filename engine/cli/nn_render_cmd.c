/* nurnie render MESH.obj -o OUT.png [--size WxH] [--view NAME] [--samples N]
 *
 * Only argument handling lives here; nn_render does the work and names the
 * file in its messages. Like `run`, every failure (arguments, the OBJ, the
 * output) is bad input: exit 2 with one line. */
#include "nn_render_cmd.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nn_preview.h"
#include "nn_render.h"

enum { EXIT_BAD_INPUT = 2 };

static const char RENDER_USAGE[] =
    "usage: nurnie render MESH -o OUT.png [--size WxH] [--view NAME] [--samples N]\n"
    "  MESH                   a .obj, or a .glb or .ply that nurnie wrote\n"
    "  -o, --output OUT.png   where to write the preview (required)\n"
    "  --size WxH             image size in pixels (default 1200x800)\n"
    "  --view NAME            iso (default), top, front, side or closeup\n"
    "  --samples N            occlusion samples per pixel (default 16)\n"
    "  --threads N            threads shading the image (default: every core)\n"
    "  --level N              the level of detail N of a glb written with --lod (default 0)\n"
    "  -q, --quiet            no progress bar\n";

static int bad(const char *fmt, const char *arg)
{
    fprintf(stderr, "nurnie: ");
    fprintf(stderr, fmt, arg);
    fputc('\n', stderr);
    return EXIT_BAD_INPUT;
}

/* A whole decimal integer in [lo, hi], followed by `stop` (0: end of text). */
static int parse_int(const char *text, char stop, int lo, int hi, int *out, const char **rest)
{
    char *end;
    errno = 0;
    long x = strtol(text, &end, 10);
    if (end == text || *text == '-' || *text == '+' || *end != stop || errno || x < lo || x > hi) return -1;
    *out = (int)x;
    if (rest) *rest = end;
    return 0;
}

static int parse_size(const char *text, nn_render_opts *o)
{
    const char *rest;
    if (parse_int(text, 'x', 1, NN_RENDER_MAX_SIZE, &o->width, &rest)) return -1;
    return parse_int(rest + 1, 0, 1, NN_RENDER_MAX_SIZE, &o->height, NULL);
}

/* The value of "--flag VALUE" or "--flag=VALUE"; NULL when arg is not `name`,
 * "" when the value is missing. */
static const char *flag_value(int argc, char **argv, int *i, const char *name)
{
    const char *arg = argv[*i];
    size_t n = strlen(name);
    if (strncmp(arg, name, n) != 0) return NULL;
    if (arg[n] == '=') return arg + n + 1;
    if (arg[n] != '\0') return NULL;
    return *i + 1 < argc ? argv[++*i] : "";
}

typedef struct render_args {
    const char *obj, *png;
    nn_render_opts o;
} render_args;

/* 0 parsed, 1 help shown, else the exit status of a bad argument. */
static int parse_flag(int argc, char **argv, int *i, render_args *a)
{
    const char *v;
    if ((v = flag_value(argc, argv, i, "-o")) || (v = flag_value(argc, argv, i, "--output"))) {
        if (!*v) return bad("%s: needs a file name", "-o");
        a->png = v;
    } else if ((v = flag_value(argc, argv, i, "--size"))) {
        if (parse_size(v, &a->o)) return bad("--size: '%s' is not WxH (1 to 16384 each, e.g. 1200x800)", v);
    } else if ((v = flag_value(argc, argv, i, "--samples"))) {
        if (parse_int(v, 0, 1, NN_RENDER_MAX_SAMPLES, &a->o.samples, NULL))
            return bad("--samples: '%s' is not an integer from 1 to 4096", v);
    } else if ((v = flag_value(argc, argv, i, "--view"))) {
        if (!nn_render_view_ok(v) || !*v) {
            fprintf(stderr, "nurnie: --view: unknown view '%s' (valid: %s)\n", v, nn_render_views());
            return EXIT_BAD_INPUT;
        }
        a->o.view = v;
    } else if ((v = flag_value(argc, argv, i, "--level"))) {
        if (parse_int(v, 0, 0, 8, &a->o.level, NULL)) return bad("--level: '%s' is not an integer from 0 to 8", v);
    } else if ((v = flag_value(argc, argv, i, "--threads"))) {
        if (parse_int(v, 0, 1, 1024, &a->o.threads, NULL))
            return bad("--threads: '%s' is not an integer from 1 to 1024", v);
    } else if (!strcmp(argv[*i], "-q") || !strcmp(argv[*i], "--quiet")) {
        a->o.quiet = 1;
    } else if (!strcmp(argv[*i], "-h") || !strcmp(argv[*i], "--help")) {
        fputs(RENDER_USAGE, stdout);
        return 1;
    } else {
        return bad("render: unknown option '%s' (see nurnie render --help)", argv[*i]);
    }
    return 0;
}

static int parse_args(int argc, char **argv, render_args *a)
{
    for (int i = 2; i < argc; i++) {
        if (argv[i][0] == '-' && argv[i][1]) {
            int rc = parse_flag(argc, argv, &i, a);
            if (rc) return rc;
        } else if (!a->obj) {
            a->obj = argv[i];
        } else {
            return bad("render: unexpected argument '%s' (one MESH.obj)", argv[i]);
        }
    }
    if (!a->obj) return bad("render: %s (see nurnie render --help)", "no MESH.obj given");
    if (!a->png) return bad("render: %s (see nurnie render --help)", "no output given (-o OUT.png)");
    return 0;
}

int nn_cmd_render(int argc, char **argv)
{
    render_args a;
    memset(&a, 0, sizeof a);
    int rc = parse_args(argc, argv, &a);
    if (rc) return rc == 1 ? 0 : rc;
    nn_error err = {{0}};
    if (nn_preview_file(a.obj, a.png, &a.o, &err)) {
        fprintf(stderr, "nurnie: %s\n", err.msg);
        return EXIT_BAD_INPUT;
    }
    return 0;
}
