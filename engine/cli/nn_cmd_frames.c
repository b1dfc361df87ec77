#include "nn_cmd_frames.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "nn_file.h"
#include "nn_framesrc.h"
#include "nn_packdir.h"
#include "nn_paths.h"

enum { EXIT_BAD_INPUT = 2, EXIT_INTERNAL = 1 };

static const char FRAMES_USAGE[] =
    "usage: nurnie frames\n"
    "Lists the built-in frame generators (scripts/frames/NAME.lua), each with what it\n"
    "makes. Run one by name: nurnie run imperial destroyer --seed 3.\n";

static const char FRAME_USAGE[] =
    "usage: nurnie frame FRAME.lua|GENERATOR [--seed N] [-o OUT.json]\n"
    "                    [--max-steps N] [--max-memory MB] [--max-seconds N]\n"
    "Runs a frame script (or a built-in generator, see nurnie frames) for the seed\n"
    "(default 1) and writes the frame it builds as a frame file: to OUT.json, or to\n"
    "the standard output. The limits are those of a style (see nurnie --help).\n";

/* The text after "-- KEY: " on the first such line of a generator's header
 * (its comment lines at the top), into out; 0 when it has none. */
static int header_field(const char *path, const char *key, char *out, size_t n)
{
    FILE *f = fopen(path, "r");
    if (!f) return 0;
    char line[512], want[64];
    snprintf(want, sizeof want, "-- %s: ", key);
    int found = 0;
    while (!found && fgets(line, sizeof line, f) && !strncmp(line, "--", 2)) {
        if (strncmp(line, want, strlen(want))) continue;
        snprintf(out, n, "%s", line + strlen(want));
        out[strcspn(out, "\r\n")] = '\0';
        found = 1;
    }
    fclose(f);
    return found;
}

int nn_cmd_frames(int argc, char **argv)
{
    if (argc > 2 && (!strcmp(argv[2], "-h") || !strcmp(argv[2], "--help"))) return fputs(FRAMES_USAGE, stdout), 0;
    if (argc > 2) return fprintf(stderr, "nurnie: frames takes no arguments (see nurnie frames --help)\n"), 2;
    char data[PATH_MAX], folder[PATH_MAX + 16];
    if (nn_find_data_dir(data, sizeof data) != 0)
        return fprintf(stderr, "nurnie: cannot find the engine's scripts (set NURNIE_HOME)\n"), EXIT_INTERNAL;
    snprintf(folder, sizeof folder, "%s/scripts/frames", data);
    nn_strs names = {0};
    if (nn_lua_files(folder, &names) != 0) return fprintf(stderr, "nurnie: out of memory\n"), EXIT_INTERNAL;
    int width = 0;
    for (int i = 0; i < names.n; i++)
        if ((int)strlen(names.v[i]) > width) width = (int)strlen(names.v[i]);
    for (int i = 0; i < names.n; i++) {
        char path[PATH_MAX + 300], what[512];
        snprintf(path, sizeof path, "%s/%s.lua", folder, names.v[i]);
        if (!header_field(path, "description", what, sizeof what)) snprintf(what, sizeof what, "(no description)");
        printf("%-*s  %s\n", width, names.v[i], what);
    }
    nn_strs_free(&names);
    return 0;
}

static int parse_number(const char *flag, const char *v, unsigned long long hi, unsigned long long *out)
{
    char *end;
    errno = 0;
    unsigned long long x = v ? strtoull(v, &end, 10) : 0;
    if (!v || !*v || *end || *v == '-' || errno || x > hi) {
        fprintf(stderr, "nurnie: %s: '%s' is not an integer from 0 to %llu (see nurnie frame --help)\n", flag,
                v ? v : "", hi);
        return -1;
    }
    *out = x;
    return 0;
}

typedef struct frame_args {
    const char *frame, *output;
    unsigned long long seed, max_steps, max_memory_mb, max_seconds;
} frame_args;

static int parse_frame(int argc, char **argv, frame_args *a)
{
    memset(a, 0, sizeof *a);
    a->seed = 1;
    for (int i = 2; i < argc; i++) {
        const char *arg = argv[i], *next = i + 1 < argc ? argv[i + 1] : NULL;
        unsigned long long *num = NULL, hi = ~0ULL;
        if (!strcmp(arg, "-h") || !strcmp(arg, "--help")) exit((fputs(FRAME_USAGE, stdout), 0));
        if (!strcmp(arg, "-o") || !strcmp(arg, "--output")) {
            if (!next || !*next) return fprintf(stderr, "nurnie: %s needs a file name\n", arg), -1;
            a->output = argv[++i];
            continue;
        }
        if (!strcmp(arg, "--seed")) num = &a->seed;
        else if (!strcmp(arg, "--max-steps")) num = &a->max_steps;
        else if (!strcmp(arg, "--max-memory")) num = &a->max_memory_mb, hi = 1u << 20;
        else if (!strcmp(arg, "--max-seconds")) num = &a->max_seconds, hi = 1000000;
        if (num) {
            if (parse_number(arg, next, hi, num) != 0) return -1;
            i++;
        } else if (arg[0] == '-' && arg[1]) {
            return fprintf(stderr, "nurnie: unknown option '%s' (see nurnie frame --help)\n", arg), -1;
        } else if (!a->frame) a->frame = arg;
        else return fprintf(stderr, "nurnie: unexpected argument '%s' (see nurnie frame --help)\n", arg), -1;
    }
    if (!a->frame) return fprintf(stderr, "nurnie: frame needs a FRAME.lua or a GENERATOR (see nurnie frames)\n"), -1;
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

static int same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    return stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

int nn_cmd_frame(int argc, char **argv)
{
    frame_args a;
    if (parse_frame(argc, argv, &a) != 0) return EXIT_BAD_INPUT;
    char data[PATH_MAX], scripts[PATH_MAX + 16], path[PATH_MAX];
    if (nn_find_data_dir(data, sizeof data) != 0)
        return fprintf(stderr, "nurnie: cannot find the engine's scripts (set NURNIE_HOME)\n"), EXIT_INTERNAL;
    snprintf(scripts, sizeof scripts, "%s/scripts", data);
    nn_framesrc_resolve(data, a.frame, path, sizeof path);
    nn_framesrc src = {.path = path, .scripts_dir = scripts, .max_steps = a.max_steps,
                       .max_memory = (size_t)a.max_memory_mb << 20, .max_seconds = (double)a.max_seconds};
    if (!nn_framesrc_is_script(&src))
        return fprintf(stderr, "nurnie: %s: not a frame script (FRAME.lua) or a generator (see nurnie frames)\n",
                       a.frame),
               EXIT_BAD_INPUT;
    if (a.output && same_file(a.output, path))
        return fprintf(stderr, "nurnie: %s: refusing to overwrite an input file\n", a.output), EXIT_BAD_INPUT;
    nn_error err = {{0}};
    char *text = NULL;
    size_t len = 0;
    int rc = nn_framesrc_text(&src, a.seed, &text, &len, &err);
    /* what is written must read back as a frame: the same check as a run's */
    nn_frame *f = rc ? NULL : nn_frame_parse(text, len, path, &err);
    if (!rc && !f) rc = EXIT_BAD_INPUT;
    nn_frame_free(f);
    if (!rc) rc = write_text(a.output, text, len, &err);
    if (rc) fprintf(stderr, "nurnie: %s\n", err.msg);
    free(text);
    return rc;
}
