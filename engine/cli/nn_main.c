/* nurnie: the command line. Parses arguments, finds the style and the engine's
 * scripts, loads the frame, runs one job per node or mirror pair, and streams
 * the chunks to the writer. Exit codes: 0 done, 2 bad input, 1 internal. */
#include <errno.h>
#include <limits.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nn_bake.h"
#include "nn_cmd_check.h"
#include "nn_cmd_frame.h"
#include "nn_cmd_frames.h"
#include "nn_cmd_packs.h"
#include "nn_cmd_styles.h"
#include "nn_frame.h"
#include "nn_fleet.h"
#include "nn_framesrc.h"
#include "nn_job.h"
#include "nn_layout.h"
#include "nn_out.h"
#include "nn_packdir.h"
#include "nn_paths.h"
#include "nn_plan.h"
#include "nn_pool.h"
#include "nn_preview.h"
#include "nn_render.h"
#include "nn_render_cmd.h"
#include "nn_runner.h"
#include "nn_seeds.h"
#include "nn_serve.h"
#include "nn_sheet.h"
#include "nn_stats.h"
#include "nn_node_tiles.h"
#include "nn_signal.h"
#include "nn_watch.h"

#ifndef NN_VERSION
#define NN_VERSION "0"
#endif

enum { EXIT_BAD_INPUT = 2, EXIT_INTERNAL = 1 };

#define MAX_SETS 256
#define MAX_KITBASH 16
#define MAX_PACK_DIRS 32

static const char USAGE[] =
    "usage: nurnie run STYLE FRAME.json [options]   grow detail on a frame, write a mesh\n"
    "       nurnie frame FRAME.lua|GENERATOR|HULL.obj [--seed N] [-o OUT.json]\n"
    "                    [--angle DEG] [--symmetry auto|x|y|z|none] [--scale S]\n"
    "                                              write the frame a script or a hull mesh makes\n"
    "       nurnie frames                          list the built-in frame generators\n"
    "       nurnie test SCRIPT.lua ...             run Lua test scripts in the sandbox\n"
    "       nurnie render MESH.obj -o OUT.png [--size WxH] [--view iso|top|front|side|closeup]\n"
    "                     [--samples N] [--level N]  an ambient-occlusion preview of a mesh\n"
    "       nurnie bake SRC_DIR OUT_DIR            bake kitbash part scripts into OBJ parts\n"
    "                                              and OUT_DIR/manifest.json (make kitbash)\n"
    "       nurnie styles [--pack DIR]             list the styles that run by name\n"
    "       nurnie packs [--pack DIR]              list the rule packs on the search path\n"
    "       nurnie check PACK_OR_STYLE [--pack DIR]\n"
    "                                              report every problem of a pack or a style\n"
    "       nurnie serve STYLE FRAME [--port N] [--listen ADDR] [--open]\n"
    "                                              the studio: a web page that shows the ship\n"
    "                                              and runs it again as its parameters change\n"
    "                                              (nurnie serve --help; docs/studio.md)\n"
    "       nurnie --help | --version\n"
    "\n"
    "STYLE is a style file (path/to/style.lua), the name of a built-in style (imperial,\n"
    "plates, ...) or of a style a pack provides (PACK.STYLE, or STYLE when no other has\n"
    "the name; see nurnie styles). FRAME.json is a frame file (see docs/frames.md); FRAME\n"
    "may also be a hull mesh (.obj, .glb, .ply) made into a frame as nurnie frame does,\n"
    "with its --angle, --symmetry and --scale (docs/hulls.md); a frame script, FRAME.lua,\n"
    "or the name of a built-in generator (destroyer, ...; see nurnie frames), which build\n"
    "a new frame from each seed (docs/frame-scripts.md).\n"
    "\n"
    "options of run:\n"
    "  -o, --output OUT       where to write, in the format of OUT's extension (default:\n"
    "                         the frame's name with that of --format, in the current\n"
    "                         folder; HULL-ship.obj for a hull mesh); every format has UVs:\n"
    "@FORMATS@"
    "  @FORMATFLAG@ the format when there is no -o (default @FIRST@); with -o it\n"
    "                         must agree with the extension\n"
    "  --seed N               random seed, a non-negative integer (default 1)\n"
    "  --set KEY=VALUE        override a style parameter (repeatable); lists as 1,2\n"
    "  --precision N          decimals of the coordinates written, 0 to 9 (default 4)\n"
    "  --instances            @INSTANCES@ only: keep every solid (box, wedge, cylinder, part) as an\n"
    "                         instance of its shape (EXT_mesh_gpu_instancing), for ships\n"
    "                         too big as plain meshes; scripts/blender imports them\n"
    "  --lod N                also N coarser levels of detail (1 to 8), each with at most a\n"
    "                         quarter of the triangles of the level before, the last one\n"
    "                         plate per node: in a glb, nodes NODE_LOD0 .. NODE_LODN (MSFT_lod)\n"
    "  --lod-files            the levels in files of their own, OUT_LOD0.EXT .. OUT_LODN.EXT\n"
    "                         (any format)\n"
    "  --budget N             one level only: the finest of --lod's (3 unless given) with at\n"
    "                         most N triangles\n"
    "  --compress             @COMPRESS@ only: quantized positions and normals\n"
    "                         (KHR_mesh_quantization), welded vertices in cache order,\n"
    "                         meshopt-compressed buffers (EXT_meshopt_compression): a\n"
    "                         fraction of the size, for game engines; with --instances too\n"
    "  --layout OUT.svg       also draw every node's cells, sub-panels and pipes\n"
    "  --dump-layout OUT.json also write the same as data (node-local coordinates)\n"
    "  --pack DIR             look for rule packs in DIR too (repeatable), before\n"
    "                         $NURNIE_PATH (folders separated by ':') and the built-in rules/\n"
    "  --kitbash DIR          also use the OBJ parts in DIR (repeatable; a DIR with a\n"
    "                         manifest.json lists its parts, else every *.obj is one)\n"
    "  --preview OUT.png      also render the result (as nurnie render, iso view)\n"
    "  --watch                run again whenever the style, a pack it uses or the frame\n"
    "                         changes (and re-render the preview), until Ctrl-C\n"
    "  --sheet OUT.png        instead of a mesh, a contact sheet: one labelled thumbnail\n"
    "                         per seed, to choose a seed by eye\n"
    "  --seeds LIST           the sheet's seeds, e.g. 1-16 (the default) or 3,7,20-23\n"
    "  --out-dir DIR          instead of one mesh, a fleet: a ship per seed of --seeds,\n"
    "                         DIR/FRAME-SEED.glb (or --format's); a ship already there\n"
    "                         is skipped, so the same command resumes (docs/fleets.md)\n"
    "  --stats                print what was made: triangles, sub-panels, shapes by kind\n"
    "  --stats-json OUT.json  write the same, and per node, as JSON\n"
    "  --max-steps N          Lua instructions a job may run (default 500000000)\n"
    "  --max-memory MB        memory a job's Lua state may use (default 512)\n"
    "  --max-faces N          faces one node's mesh may reach (default 20000000)\n"
    "  --max-cells N          cells one node's grid may have (default 1000000)\n"
    "  --max-seconds N        wall-clock seconds a job's script may run (default 600)\n"
    "  --max-panels N         sub-panels the whole run may make (default 10000000)\n"
    "  --max-triangles N      triangles the whole run may write (default 500000000)\n"
    "  --threads N            jobs run at once (default: every core); the output is the\n"
    "                         same bytes whatever N is\n"
    "  --tile N               cut a node with a side longer than N (frame units) into\n"
    "                         tiles of at most N a side, named NODE.I.J, each a job\n"
    "                         (default 128; 0 never cuts)\n"
    "  -q, --quiet            print nothing but errors (and no progress bar)\n"
    "  -h, --help             this text\n"
    "\n"
    "exit status: 0 success, 2 bad input (frame, style, arguments), 1 internal failure\n";

/* 1 when the n bytes at s are the mark `name` (between its @s in USAGE). */
static int is_mark(const char *s, size_t n, const char *name) { return strlen(name) == n && !memcmp(s, name, n); }

/* USAGE with the format table's words in place of its @MARKS@. */
static void print_usage(FILE *out)
{
    char list[128], flag[160];
    for (const char *s = USAGE; *s;) {
        const char *at = strchr(s, '@');
        const char *end = at ? strchr(at + 1, '@') : NULL;
        if (!end) {
            fputs(s, out);
            break;
        }
        fwrite(s, 1, (size_t)(at - s), out);
        const char *mark = at + 1;
        size_t n = (size_t)(end - mark);
        if (is_mark(mark, n, "FORMATS")) {
            for (int i = 0; i < nn_format_count(); i++)
                fprintf(out, "%27s%-5s %s\n", "", nn_format_at(i)->ext, nn_format_at(i)->help);
        } else if (is_mark(mark, n, "FIRST")) {
            fputs(nn_format_at(0)->name, out);
        } else if (is_mark(mark, n, "FORMATFLAG")) {
            snprintf(flag, sizeof flag, "--format %s", nn_format_list(list, sizeof list, NN_LIST_BAR, 0));
            fprintf(out, "%-22s", flag);
        } else if (is_mark(mark, n, "COMPRESS")) {
            fputs(nn_format_list_compress(list, sizeof list, NN_LIST_OR), out);
        } else if (is_mark(mark, n, "INSTANCES")) {
            fputs(nn_format_list(list, sizeof list, NN_LIST_OR, 1), out);
        } else {
            fwrite(at, 1, (size_t)(end - at + 1), out);
        }
        s = end + 1;
    }
}

typedef struct options {
    const char *style, *frame, *output, *layout_svg, *layout_json, *stats_json, *preview, *sheet, *seeds;
    const char *out_dir; /* --out-dir: a fleet, a ship per seed */
    const char *sets[MAX_SETS];
    const char *kitbash[MAX_KITBASH];
    const char *packs[MAX_PACK_DIRS];
    const char *format; /* --format, or NULL: by the output's extension */
    int lod, lod_files;          /* --lod N, --lod-files */
    unsigned long long budget;   /* --budget N; 0: none */
    int nsets, nkitbash, npacks, precision, quiet, stats, watch, instances, compress;
    unsigned long long seed, max_steps, max_memory_mb, max_faces, threads, tile;
    unsigned long long max_cells, max_panels, max_triangles, max_seconds;
    nn_hull_opts hull; /* for a hull mesh given as the frame */
} options;

static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "nurnie: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, " (see nurnie --help)\n");
    return EXIT_BAD_INPUT;
}

static int parse_count(const char *flag, const char *text, unsigned long long lo, unsigned long long hi,
                       unsigned long long *out)
{
    char *end;
    errno = 0;
    unsigned long long x = strtoull(text, &end, 10);
    if (!*text || *end || *text == '-' || errno || x < lo || x > hi) {
        fprintf(stderr, "nurnie: %s: '%s' is not an integer from %llu to %llu (see nurnie --help)\n", flag, text,
                lo, hi);
        return -1;
    }
    *out = x;
    return 0;
}

/* The value of a flag that takes one, from "--flag VALUE" or "--flag=VALUE". */
static const char *flag_value(int argc, char **argv, int *i, const char *arg, const char *name)
{
    size_t n = strlen(name);
    if (strncmp(arg, name, n) != 0) return NULL;
    if (arg[n] == '=') return arg + n + 1;
    if (arg[n] != '\0') return NULL;
    if (*i + 1 >= argc) return "";
    return argv[++*i];
}

static int parse_numeric_flag(int argc, char **argv, int *i, options *o, int *matched)
{
    static const struct {
        const char *name;
        unsigned long long lo, hi;
        size_t offset;
    } flags[] = {
        {"--seed", 0, ~0ULL, offsetof(options, seed)},
        {"--max-steps", 1, ~0ULL, offsetof(options, max_steps)},
        {"--max-memory", 1, 1u << 20, offsetof(options, max_memory_mb)},
        {"--max-faces", 1, 1ULL << 31, offsetof(options, max_faces)},
        {"--max-cells", 1, 1ULL << 31, offsetof(options, max_cells)},
        {"--max-seconds", 1, 1000000, offsetof(options, max_seconds)},
        {"--max-panels", 1, 1ULL << 62, offsetof(options, max_panels)},
        {"--max-triangles", 1, 1ULL << 62, offsetof(options, max_triangles)},
        {"--threads", 1, 1024, offsetof(options, threads)},
        {"--tile", 0, 1000000000, offsetof(options, tile)},
        {"--budget", 1, 1ULL << 62, offsetof(options, budget)},
    };
    for (size_t k = 0; k < sizeof flags / sizeof flags[0]; k++) {
        const char *v = flag_value(argc, argv, i, argv[*i], flags[k].name);
        if (!v) continue;
        *matched = 1;
        return parse_count(flags[k].name, v, flags[k].lo, flags[k].hi,
                           (unsigned long long *)((char *)o + flags[k].offset));
    }
    return 0;
}

static int parse_flag(int argc, char **argv, int *i, options *o)
{
    const char *arg = argv[*i], *v;
    int matched = 0;
    if (!strcmp(arg, "-q") || !strcmp(arg, "--quiet")) o->quiet = 1;
    else if (!strcmp(arg, "--stats")) o->stats = 1;
    else if (!strcmp(arg, "--instances")) o->instances = 1;
    else if (!strcmp(arg, "--lod-files")) o->lod_files = 1;
    else if ((v = flag_value(argc, argv, i, arg, "--lod"))) {
        unsigned long long n;
        if (parse_count("--lod", v, 1, NN_LOD_MAX, &n)) return EXIT_BAD_INPUT;
        o->lod = (int)n;
    }
    else if (!strcmp(arg, "--compress")) o->compress = 1;
    else if (!strcmp(arg, "--watch")) o->watch = 1;
    else if ((v = flag_value(argc, argv, i, arg, "--pack"))) {
        if (!*v) return usage_error("%s needs a folder", arg);
        if (o->npacks == MAX_PACK_DIRS / 2) return usage_error("%s: too many --pack folders", arg);
        o->packs[o->npacks++] = v;
    } else if ((v = flag_value(argc, argv, i, arg, "--kitbash"))) {
        if (!*v) return usage_error("%s needs a folder", arg);
        if (o->nkitbash == MAX_KITBASH) return usage_error("%s: too many --kitbash folders", arg);
        o->kitbash[o->nkitbash++] = v;
    } else if ((v = flag_value(argc, argv, i, arg, "--sheet"))) {
        if (!*v) return usage_error("%s needs a file name", arg);
        o->sheet = v;
    } else if ((v = flag_value(argc, argv, i, arg, "--out-dir"))) {
        if (!*v) return usage_error("%s needs a folder", arg);
        o->out_dir = v;
    } else if ((v = flag_value(argc, argv, i, arg, "--seeds"))) {
        if (!*v) return usage_error("%s needs seeds, such as 1-16", arg);
        o->seeds = v;
    } else if ((v = flag_value(argc, argv, i, arg, "--format"))) {
        char list[128], msg[192];
        snprintf(msg, sizeof msg, "--format: '%%s' is not %s", nn_format_list(list, sizeof list, NN_LIST_OR, 0));
        if (!nn_format_by_name(v)) return usage_error(msg, v);
        o->format = v;
    } else if ((v = flag_value(argc, argv, i, arg, "--preview"))) {
        if (!*v) return usage_error("%s needs a file name", arg);
        o->preview = v;
    } else if ((v = flag_value(argc, argv, i, arg, "--stats-json"))) {
        if (!*v) return usage_error("%s needs a file name", arg);
        o->stats_json = v;
    }
    else if ((v = flag_value(argc, argv, i, arg, "-o")) || (v = flag_value(argc, argv, i, arg, "--output"))) {
        if (!*v) return usage_error("%s needs a file name", arg);
        o->output = v;
    } else if ((v = flag_value(argc, argv, i, arg, "--layout"))) {
        if (!*v) return usage_error("%s needs a file name", arg);
        o->layout_svg = v;
    } else if ((v = flag_value(argc, argv, i, arg, "--dump-layout"))) {
        if (!*v) return usage_error("%s needs a file name", arg);
        o->layout_json = v;
    } else if ((v = flag_value(argc, argv, i, arg, "--set"))) {
        if (!strchr(v, '=') || *v == '=') return usage_error("--set needs KEY=VALUE, got '%s'", v);
        if (o->nsets == MAX_SETS) return usage_error("%s: too many --set options", arg);
        o->sets[o->nsets++] = v;
    } else if ((v = flag_value(argc, argv, i, arg, "--precision"))) {
        unsigned long long p;
        if (parse_count("--precision", v, 0, 9, &p)) return EXIT_BAD_INPUT;
        o->precision = (int)p;
    } else if (parse_numeric_flag(argc, argv, i, o, &matched) != 0) return EXIT_BAD_INPUT;
    else if (!matched && nn_hull_flag(argc, argv, i, &o->hull, &matched) != 0) return EXIT_BAD_INPUT;
    else if (!matched) return usage_error("unknown option '%s'", arg);
    return 0;
}

static int parse_run(int argc, char **argv, options *o)
{
    memset(o, 0, sizeof *o);
    o->seed = 1;
    o->tile = (unsigned long long)NN_DEFAULT_TILE;
    o->precision = 4;
    int npos = 0;
    for (int i = 2; i < argc; i++) {
        const char *arg = argv[i];
        if (!strcmp(arg, "-h") || !strcmp(arg, "--help")) {
            print_usage(stdout);
            exit(0);
        }
        if (arg[0] == '-' && arg[1] != '\0') {
            int rc = parse_flag(argc, argv, &i, o);
            if (rc) return rc;
        } else if (npos == 0) o->style = arg, npos++;
        else if (npos == 1) o->frame = arg, npos++;
        else return usage_error("unexpected argument '%s'", arg);
    }
    if (npos < 2) return usage_error("%s", "run needs a STYLE and a FRAME.json");
    if (o->seeds && !o->sheet && !o->out_dir) return usage_error("%s", "--seeds needs --sheet OUT.png or --out-dir DIR");
    if (o->out_dir && !o->seeds) return usage_error("%s", "--out-dir needs --seeds, such as 1-100");
    if (o->out_dir && (o->sheet || o->output || o->preview || o->layout_svg || o->layout_json || o->stats_json || o->watch))
        return usage_error("%s", "--out-dir writes only the fleet's ships (drop -o, --sheet, --preview, --layout, "
                                 "--dump-layout, --stats-json, --watch; --format picks their format)");
    if (o->lod_files && !o->lod) return usage_error("%s", "--lod-files needs --lod N");
    if (o->budget && o->lod_files) return usage_error("%s", "--budget writes one level, --lod-files every level: drop one");
    if ((o->sheet || o->out_dir) && (o->lod || o->budget))
        return usage_error("%s", "--lod and --budget are for one ship (drop them, or --sheet and --out-dir)");
    if (o->sheet && (o->output || o->preview || o->layout_svg || o->layout_json || o->stats_json))
        return usage_error("%s", "--sheet writes only the contact sheet (drop -o, --preview, --layout, --dump-layout, --stats-json)");
    return 0;
}

static int is_dir(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* A style is a path, a built-in name, PACK.STYLE or a style a pack provides. */
static int resolve_style(const char *data_dir, const char *const *packs, int npacks, const char *arg, char *out,
                         size_t n)
{
    nn_error err = {{0}};
    if (nn_find_style(data_dir, packs, npacks, arg, out, n, &err) == 0) return 0;
    fprintf(stderr, "nurnie: %s\n", err.msg);
    return EXIT_BAD_INPUT;
}

static int ends_with(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a >= b && strcmp(s + a - b, suffix) == 0;
}

/* Without -o: the frame's base name with the format's extension, in the
 * current folder. */
static void default_output(const char *frame, const char *ext, char *out, size_t n)
{
    const char *base = strrchr(frame, '/');
    base = base ? base + 1 : frame;
    size_t len = strlen(base);
    if (ends_with(base, ".json")) len -= 5;
    else if (ends_with(base, ".lua")) len -= 4;
    /* A hull mesh's ship is not written over the hull: hull.obj gives hull-ship.obj. */
    const char *dot = strrchr(base, '.');
    if (nn_hull_is_mesh(base) && dot) {
        snprintf(out, n, "%.*s-ship%s", (int)(dot - base), base, ext);
        return;
    }
    snprintf(out, n, "%.*s%s", (int)len, base, ext);
}

/* The output's name, which says its format from then on: -o as given (an
 * explicit --format must agree with its extension: a .obj name holding glb
 * bytes would fool every tool), else the frame's name with --format's
 * extension, .obj by default. */
static int resolve_output(const options *o, char *out, size_t n)
{
    const nn_format *want = o->format ? nn_format_by_name(o->format) : NULL;
    if (!o->output) {
        default_output(o->frame, (want ? want : nn_format_at(0))->ext, out, n);
        return 0;
    }
    snprintf(out, n, "%s", o->output);
    const nn_format *got = nn_format_by_path(out);
    if (!got) {
        char list[128];
        fprintf(stderr, "nurnie: %s: the output must be a %s file\n", out,
                nn_format_list(list, sizeof list, NN_LIST_EXTS, 0));
        return EXIT_BAD_INPUT;
    }
    if (want && want != got) {
        fprintf(stderr, "nurnie: %s: --format %s writes a %s file (name the output so, or drop --format)\n", out,
                o->format, want->ext);
        return EXIT_BAD_INPUT;
    }
    return 0;
}

/* Where an output goes must be there before the run, not found missing after
 * minutes of work. */
static int check_place(const char *path)
{
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        fprintf(stderr, "nurnie: %s: is a directory\n", path);
        return EXIT_BAD_INPUT;
    }
    char dir[PATH_MAX];
    const char *slash = strrchr(path, '/');
    size_t n = slash ? (size_t)(slash - path) : 0;
    if (n >= sizeof dir) n = sizeof dir - 1;
    if (slash && n == 0) n = 1; /* "/x.obj": the root */
    memcpy(dir, slash ? path : ".", slash ? n : 1);
    dir[slash ? n : 1] = '\0';
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        fprintf(stderr, "nurnie: %s: there is no folder %s\n", path, dir);
        return EXIT_BAD_INPUT;
    }
    /* A folder that is there but takes no files (read-only, not ours) is the
     * machine's failure, as a full disk is, not the input's. */
    if (access(dir, W_OK | X_OK) != 0) {
        fprintf(stderr, "nurnie: %s: cannot write in %s: %s\n", path, dir, strerror(errno));
        return EXIT_INTERNAL;
    }
    return 0;
}

static int check_one_output(const options *o, const char *path, const char *ext, const char *style)
{
    if (!path) return 0;
    if (!ends_with(path, ext)) {
        fprintf(stderr, "nurnie: %s: this output must be a %s file\n", path, ext);
        return EXIT_BAD_INPUT;
    }
    if (nn_same_file(path, o->frame) || nn_same_file(path, style)) {
        fprintf(stderr, "nurnie: %s: refusing to overwrite an input file\n", path);
        return EXIT_BAD_INPUT;
    }
    return check_place(path);
}

static int check_output(const options *o, const char *output, const char *style)
{
    const nn_format *f = nn_format_by_path(output);
    if (o->lod && !o->lod_files && !o->budget && !f->levels) {
        fprintf(stderr, "nurnie: %s: --lod writes every level in one file as glb only (add --lod-files for "
                        "one %s file per level)\n", output, f->ext);
        return EXIT_BAD_INPUT;
    }
    int rc = check_one_output(o, output, f->ext, style);
    if (!rc) rc = check_one_output(o, o->layout_svg, ".svg", style);
    if (!rc) rc = check_one_output(o, o->layout_json, ".json", style);
    if (!rc) rc = check_one_output(o, o->stats_json, ".json", style);
    if (!rc) rc = check_one_output(o, o->preview, ".png", style);
    if (!rc) rc = check_one_output(o, o->sheet, ".png", style);
    return rc;
}

/* A Lua error with a position ("file:12: ...") or a limit gets its traceback. */
static void report(const nn_error *err, const char *trace)
{
    fprintf(stderr, "nurnie: %s\n", err->msg);
    const char *colon = strchr(err->msg, ':');
    int positioned = colon && colon[1] >= '0' && colon[1] <= '9';
    if (trace && *trace && (positioned || strstr(err->msg, "(raise it with"))) fprintf(stderr, "%s\n", trace);
}

static void fill_config(nn_run_config *cfg, const options *o, const char *style, const char *scripts,
                        const char *const *packs, int npacks)
{
    memset(cfg, 0, sizeof *cfg);
    cfg->style_path = style;
    cfg->scripts_dir = scripts;
    cfg->pack_dirs = packs;
    cfg->npacks = npacks;
    cfg->seed = o->seed;
    cfg->sets = o->sets;
    cfg->nsets = o->nsets;
    cfg->max_steps = o->max_steps;
    cfg->max_memory = (size_t)o->max_memory_mb << 20;
    cfg->max_faces = (long)o->max_faces;
    cfg->time_phases = o->stats;
    cfg->max_cells = (long)o->max_cells;
    cfg->max_seconds = (double)o->max_seconds;
    cfg->max_panels = (long long)o->max_panels;
    cfg->max_triangles = (long long)o->max_triangles;
}

/* The frame: a file, a hull mesh made into one with the run's --angle,
 * --symmetry and --scale, or a frame script run under the run's limits. */
static nn_framesrc frame_source(const options *o, const nn_run_config *cfg)
{
    return (nn_framesrc){.path = o->frame, .scripts_dir = cfg->scripts_dir, .max_steps = cfg->max_steps,
                         .max_memory = cfg->max_memory, .max_seconds = cfg->max_seconds, .tile = (double)o->tile,
                         .hull = o->hull};
}

static nn_frame *frame_of_seed(void *src, uint64_t seed, nn_error *err) { return nn_framesrc_load(src, seed, err); }

/* The layouts of the nodes that have one, in frame order. */
static int write_layouts(const options *o, const nn_frame *f, nn_layout **layouts, nn_error *err)
{
    nn_layout **list = malloc(sizeof *list * (size_t)f->nnodes);
    if (!list) return nn_error_set(err, "out of memory");
    int n = 0;
    for (int i = 0; i < f->nnodes; i++)
        if (layouts[i]) list[n++] = layouts[i];
    int rc = 0;
    if (o->layout_json) rc = nn_layout_write_json(o->layout_json, f, list, n, err);
    if (!rc && o->layout_svg) rc = nn_layout_write_svg(o->layout_svg, f, list, n, err);
    free(list);
    return rc;
}

static void free_layouts(nn_layout **layouts, int n)
{
    if (!layouts) return;
    for (int i = 0; i < n; i++) nn_layout_free(layouts[i]);
    free(layouts);
}

/* The side outputs (layout drawing and dump, statistics), once every job is done. */
static int write_extras(const options *o, const nn_frame *f, nn_layout **layouts, const nn_stats *st,
                        nn_error *err)
{
    if (layouts && write_layouts(o, f, layouts, err) != 0) return -1;
    if (o->stats_json && nn_stats_write_json(st, f, o->stats_json, err) != 0) return -1;
    return 0;
}

/* OUT_LODk.EXT beside OUT.EXT. */
static void level_path(const char *output, int k, char *out, size_t n)
{
    const char *dot = strrchr(output, '.');
    snprintf(out, n, "%.*s_LOD%d%s", (int)(dot - output), output, k, dot);
}

/* --lod, once the run's levels are counted: the levels written are those
 * that keep to the quarter rule, each at most a quarter of the triangles of
 * the one before (a level that cannot is left out, with the ones after it,
 * and said); --budget then picks the finest under it. 0, or exit 2 when
 * no level is under the budget (nothing is written). */
static int choose_levels(const options *o, nn_stats *st, nn_out_writer *w, int *picked)
{
    const size_t *t = st->level_triangles;
    int n = st->levels, kept = 0;
    *picked = -1;
    if (!n) return 0;
    while (kept < n && t[kept] > 0 && 4 * t[kept + 1] <= t[kept]) kept++;
    if (kept < n && !o->quiet)
        fprintf(stderr, "nurnie: --lod %d: level %d would have %zu triangles, more than a quarter of level %d's %zu: "
                        "%d coarser levels written\n", n, kept + 1, t[kept + 1], kept, t[kept], kept);
    st->levels_kept = kept;
    if (!o->budget) return nn_out_keep_levels(w, 0, kept), 0;
    for (int k = 0; k <= kept && *picked < 0; k++)
        if (t[k] <= o->budget) *picked = k;
    if (*picked < 0) {
        fprintf(stderr, "nurnie: --budget %llu: the coarsest level, LOD%d, has %zu triangles (nothing written)\n",
                o->budget, kept, t[kept]);
        return EXIT_BAD_INPUT;
    }
    nn_out_keep_levels(w, *picked, *picked);
    return 0;
}

static void report_done(const options *o, const char *output, const nn_stats *st, int picked)
{
    if (o->quiet) return;
    char first[PATH_MAX + 16], last[PATH_MAX + 16];
    if (o->lod_files) {
        level_path(output, 0, first, sizeof first);
        level_path(output, st->levels_kept, last, sizeof last);
        fprintf(stderr, "nurnie: wrote %s .. %s: %zu objects, %zu triangles at level 0\n", first, last, st->objects,
                st->triangles);
    } else if (picked >= 0) {
        fprintf(stderr, "nurnie: wrote %s: level %d of %d, %zu triangles (--budget %llu)\n", output, picked,
                st->levels_kept, st->level_triangles[picked], o->budget);
    } else {
        fprintf(stderr, "nurnie: wrote %s: %zu objects, %zu vertices, %zu faces\n", output, st->objects,
                st->vertices, st->faces);
    }
    if (o->stats) nn_stats_print(st, stderr);
}

/* Runs every job into the open writer, then commits it, or aborts on failure. */
static int generate_into(const options *o, const nn_run_config *cfg, const nn_frame *f, nn_out_writer *w,
                         const char *output)
{
    nn_error err = {{0}};
    nn_stats st;
    nn_layout **layouts = NULL;
    int want_layouts = o->layout_svg || o->layout_json;
    if (nn_stats_init(&st, f->nnodes) != 0 ||
        (want_layouts && !(layouts = calloc((size_t)f->nnodes, sizeof *layouts)))) {
        nn_stats_free(&st);
        nn_out_abort(w);
        fprintf(stderr, "nurnie: out of memory\n");
        return EXIT_INTERNAL;
    }
    nn_stats_set_levels(&st, cfg->lod_levels);
    nn_runner_opts ro = {.threads = o->threads ? (int)o->threads : nn_pool_cores(), .quiet = o->quiet, .report = report};
    int picked = -1;
    int rc = nn_run_jobs(cfg, f, w, layouts, &st, &ro);
    if (rc == 0) rc = choose_levels(o, &st, w, &picked);
    for (int k = 0; k <= st.levels; k++) st.level_write_seconds[k] = nn_out_level_seconds(w, k);
    if (rc == 0 && write_extras(o, f, layouts, &st, &err) != 0) rc = EXIT_INTERNAL;
    else if (rc == 0 && nn_out_commit(w, &err) != 0) rc = EXIT_INTERNAL, w = NULL;
    else if (rc == 0) report_done(o, output, &st, picked), w = NULL;
    if (rc == EXIT_INTERNAL && err.msg[0]) fprintf(stderr, "nurnie: %s\n", err.msg);
    if (w) nn_out_abort(w);
    free_layouts(layouts, f->nnodes);
    nn_stats_free(&st);
    return rc;
}

/* --preview: the written mesh, rendered as `nurnie render` would render the
 * file: from what was kept as it was written (kept: the solids as placements
 * of their shapes, the other faces as the file gives them back, so the same
 * image but for float rounding), else from the file read back. Rendered after
 * the commit, so the output is in place first, on --threads threads. */
static int preview(const options *o, const char *output, const nn_tris *kept)
{
    nn_render_opts ro = {.width = 1200, .height = 800, .samples = 16, .view = "iso", .threads = (int)o->threads,
                         .quiet = o->quiet};
    nn_error err = {{0}};
    int rc = kept ? nn_render_tris(kept, o->preview, &ro, &err) : nn_preview_file(output, o->preview, &ro, &err);
    if (rc == 0) {
        if (!o->quiet) fprintf(stderr, "nurnie: wrote %s\n", o->preview);
        return 0;
    }
    fprintf(stderr, "nurnie: %s\n", err.msg);
    return EXIT_INTERNAL;
}

/* --budget without --lod: the levels it picks from. */
#define BUDGET_LEVELS 3

static int generate(const options *o, const nn_run_config *cfg, const char *output)
{
    nn_error err = {{0}};
    nn_framesrc src = frame_source(o, cfg);
    nn_frame *f = nn_framesrc_load(&src, cfg->seed, &err);
    if (!f) {
        fprintf(stderr, "nurnie: %s\n", err.msg);
        return EXIT_BAD_INPUT;
    }
    nn_run_config lcfg = *cfg;
    lcfg.lod_levels = o->lod ? o->lod : o->budget ? BUDGET_LEVELS : 0;
    nn_format_opts fo = {.precision = o->precision, .instances = o->instances, .compress = o->compress};
    nn_out_writer *w;
    char paths[NN_LOD_MAX + 1][PATH_MAX + 16], shown[PATH_MAX + 16];
    snprintf(shown, sizeof shown, "%s", output);
    if (o->lod_files || o->budget) {
        const char *list[NN_LOD_MAX + 1];
        for (int k = 0; k <= lcfg.lod_levels; k++) {
            if (o->lod_files) level_path(output, k, paths[k], sizeof paths[k]);
            list[k] = o->lod_files ? paths[k] : output; /* --budget: one of them is committed */
        }
        if (o->lod_files) snprintf(shown, sizeof shown, "%s", paths[0]);
        w = nn_out_open_levels(list, lcfg.lod_levels + 1, nn_format_by_path(output), &fo, &err);
    } else {
        fo.levels = lcfg.lod_levels;
        w = nn_out_open(output, nn_format_by_path(output), &fo, &err);
    }
    nn_tris_acc kept = {0};
    int keeping = w && o->preview && nn_out_keep_tris(w, &kept) == 0;
    int rc = w ? generate_into(o, &lcfg, f, w, output) : EXIT_BAD_INPUT;
    if (!w) fprintf(stderr, "nurnie: %s\n", err.msg);
    nn_frame_free(f);
    if (rc == 0 && o->preview) rc = preview(o, shown, keeping ? &kept.t : NULL);
    nn_tris_acc_free(&kept);
    return rc;
}

/* --sheet: one thumbnail per seed, and no mesh written. */
static int contact_sheet(const options *o, const nn_run_config *cfg)
{
    static uint64_t seeds[NN_SHEET_MAX_SEEDS];
    nn_error err = {{0}};
    int n = nn_sheet_parse_seeds(o->seeds ? o->seeds : "1-16", seeds, &err);
    if (n < 0) return fprintf(stderr, "nurnie: %s (see nurnie --help)\n", err.msg), EXIT_BAD_INPUT;
    nn_framesrc src = frame_source(o, cfg);
    int scripted = nn_framesrc_is_script(&src); /* then each seed builds its own frame */
    nn_frame *f = scripted ? NULL : nn_framesrc_load(&src, cfg->seed, &err);
    if (!f && !scripted) return fprintf(stderr, "nurnie: %s\n", err.msg), EXIT_BAD_INPUT;
    nn_sheet_opts so = {.threads = o->threads ? (int)o->threads : nn_pool_cores(),
                        .quiet = o->quiet,
                        .thumb_w = 320,
                        .thumb_h = 240,
                        .samples = 8,
                        .report = report,
                        .frame_for = scripted ? frame_of_seed : NULL,
                        .frame_ctx = &src};
    int rc = nn_sheet_run(cfg, f, seeds, n, o->sheet, &so);
    nn_frame_free(f);
    if (rc == 0 && !o->quiet) fprintf(stderr, "nurnie: wrote %s: %d seeds\n", o->sheet, n);
    return rc;
}

static int find_data(char *data, size_t n)
{
    if (nn_find_data_dir(data, n) == 0) return 0;
    fprintf(stderr, "nurnie: cannot find the engine's scripts (set NURNIE_HOME to the folder holding scripts/)\n");
    return EXIT_INTERNAL;
}

/* Where rule packs are looked for: --pack folders, then $NURNIE_PATH, then the
 * built-in rules/. */
static int pack_path(const options *o, const char *builtin, char *buf, size_t n, const char **dirs, int *rc)
{
    int count = 0;
    for (int i = 0; i < o->npacks; i++) {
        if (!is_dir(o->packs[i])) {
            fprintf(stderr, "nurnie: --pack %s: no such folder\n", o->packs[i]);
            *rc = EXIT_BAD_INPUT;
            return 0;
        }
        dirs[count++] = o->packs[i];
    }
    const char *env = getenv("NURNIE_PATH");
    snprintf(buf, n, "%s", env ? env : "");
    for (char *save = NULL, *d = strtok_r(buf, ":", &save); d && count < MAX_PACK_DIRS; d = strtok_r(NULL, ":", &save))
        dirs[count++] = d;
    dirs[count++] = builtin;
    *rc = 0;
    return count;
}

/* The run's kitbash library: the built-in parts, the parts of the packs the
 * style uses, then each --kitbash folder (a later part replaces an earlier one). */
static nn_kitbash *load_kitbash(const char *data, const nn_strs *pack_parts, const char *const *extra, int nextra,
                                int *rc)
{
    char builtin[PATH_MAX + 16];
    int nparts = pack_parts ? pack_parts->n : 0;
    const char **dirs = malloc(sizeof *dirs * (size_t)(1 + nparts + nextra));
    if (!dirs) return fprintf(stderr, "nurnie: out of memory\n"), *rc = EXIT_INTERNAL, NULL;
    snprintf(builtin, sizeof builtin, "%s/kitbash", data);
    dirs[0] = builtin;
    for (int i = 0; i < nparts; i++) dirs[1 + i] = pack_parts->v[i];
    for (int i = 0; i < nextra; i++) {
        if (!is_dir(extra[i])) {
            fprintf(stderr, "nurnie: --kitbash %s: no such folder\n", extra[i]);
            *rc = EXIT_BAD_INPUT;
            free(dirs);
            return NULL;
        }
        dirs[1 + nparts + i] = extra[i];
    }
    nn_error err = {{0}};
    nn_kitbash *kb = nn_kitbash_load(dirs, 1 + nparts + nextra, &err);
    free(dirs);
    if (!kb) {
        fprintf(stderr, "nurnie: %s\n", err.msg);
        *rc = EXIT_BAD_INPUT;
    }
    return kb;
}

/* What one run needs, for run_once and --watch. */
/* A fleet: generate() once per seed into the fleet's folder, each ship with
 * a tally of its own and its own seed; nothing else of the run changes. */
typedef struct fleet_ship {
    const options *o;
    const nn_run_config *cfg;
} fleet_ship;

static int make_ship(void *arg, uint64_t seed, const char *output)
{
    const fleet_ship *fs = arg;
    options o = *fs->o;
    o.quiet = 1; /* the fleet's bar and summary speak for the ships */
    nn_run_config cfg = *fs->cfg;
    nn_run_tally tally = {0};
    cfg.seed = seed;
    cfg.tally = &tally;
    return generate(&o, &cfg, output);
}

static int fleet(const options *o, const nn_run_config *cfg)
{
    nn_error err = {{0}};
    uint64_t *seeds = NULL;
    long n = nn_seeds_parse(o->seeds, 0, &seeds, &err);
    if (n < 0) return fprintf(stderr, "nurnie: %s (see nurnie --help)\n", err.msg), EXIT_BAD_INPUT;
    const nn_format *fmt = o->format ? nn_format_by_name(o->format) : nn_format_by_name("glb");
    if ((o->compress && !fmt->compress) || (o->instances && !fmt->instances)) {
        char list[64];
        fprintf(stderr, "nurnie: --format %s: only %s output is %s (see nurnie --help)\n", fmt->name,
                o->compress && !fmt->compress ? nn_format_list_compress(list, sizeof list, NN_LIST_OR)
                                              : nn_format_list(list, sizeof list, NN_LIST_OR, 1),
                o->compress && !fmt->compress ? "compressed" : "instanced");
        free(seeds);
        return EXIT_BAD_INPUT;
    }
    char name[256];
    const char *base = strrchr(o->frame, '/');
    snprintf(name, sizeof name, "%s", base ? base + 1 : o->frame);
    char *dot = strrchr(name, '.');
    if (dot && dot != name) *dot = '\0';
    nn_fleet_opts fo = {.dir = o->out_dir, .name = name, .ext = fmt->ext, .seeds = seeds, .nseeds = (size_t)n,
                        .quiet = o->quiet};
    fleet_ship fs = {.o = o, .cfg = cfg};
    int rc = nn_fleet_run(&fo, make_ship, &fs);
    free(seeds);
    return rc;
}

typedef struct run_args {
    options *o;
    const char *data, *style, *output, *scripts;
    const char *const *packs;
    int npacks;
} run_args;

/* One run: the style's plan (the parts of its packs), the kitbash library,
 * the jobs. With files, also what the run read, for --watch. */
static int run_once(const run_args *r, nn_strs *files)
{
    options *o = r->o;
    nn_plan plan;
    nn_error err = {{0}};
    char *trace = NULL;
    int rc = nn_plan_style(r->data, r->style, r->packs, r->npacks, o->max_steps, (size_t)o->max_memory_mb << 20,
                           (double)o->max_seconds, &plan, &err, &trace);
    if (files && (nn_strs_add(files, o->frame) || nn_strs_extend(files, &plan.files))) rc = EXIT_INTERNAL;
    if (rc) report(&err, trace);
    free(trace);
    nn_kitbash *kb = rc ? NULL : load_kitbash(r->data, &plan.parts, o->kitbash, o->nkitbash, &rc);
    /* New each run: a --watch re-run sees the edits; within a run every job
     * runs the same code. */
    nn_chunks *chunks = kb ? nn_chunks_new((size_t)o->max_memory_mb << 20) : NULL;
    if (kb && !chunks) {
        fprintf(stderr, "nurnie: out of memory\n");
        rc = EXIT_INTERNAL;
    }
    if (chunks) {
        nn_run_config cfg;
        nn_run_tally tally = {0};
        fill_config(&cfg, o, r->style, r->scripts, r->packs, r->npacks);
        cfg.kitbash = kb;
        cfg.chunks = chunks;
        cfg.tally = &tally;
        rc = o->sheet ? contact_sheet(o, &cfg) : o->out_dir ? fleet(o, &cfg) : generate(o, &cfg, r->output);
    }
    nn_chunks_free(chunks);
    nn_kitbash_free(kb);
    nn_plan_free(&plan);
    return rc;
}

static int run_watched(void *arg, nn_strs *files)
{
    return run_once(arg, files);
}

static int cmd_run(int argc, char **argv)
{
    options o;
    char data[PATH_MAX], style[PATH_MAX], output[PATH_MAX], scripts[PATH_MAX + 16], rules[PATH_MAX + 16];
    char frame[PATH_MAX];
    int rc = parse_run(argc, argv, &o);
    if (rc || (rc = find_data(data, sizeof data))) return rc;
    nn_framesrc_resolve(data, o.frame, frame, sizeof frame); /* a generator's name: its script */
    o.frame = frame;
    snprintf(scripts, sizeof scripts, "%s/scripts", data);
    snprintf(rules, sizeof rules, "%s/rules", data);
    char path_copy[4096];
    const char *packs[MAX_PACK_DIRS + 1];
    int npacks = pack_path(&o, rules, path_copy, sizeof path_copy, packs, &rc);
    if (rc || (rc = resolve_style(data, packs, npacks, o.style, style, sizeof style))) return rc;
    if ((rc = resolve_output(&o, output, sizeof output)) || (!o.out_dir && (rc = check_output(&o, output, style))))
        return rc;
    run_args r = {.o = &o,
                  .data = data,
                  .style = style,
                  .output = output,
                  .scripts = scripts,
                  .packs = packs,
                  .npacks = npacks};
    return o.watch ? nn_watch(run_watched, &r, o.quiet) : run_once(&r, NULL);
}

static int cmd_test(int argc, char **argv)
{
    char data[PATH_MAX], scripts[PATH_MAX + 16], rules[PATH_MAX + 16];
    int rc = find_data(data, sizeof data);
    if (rc) return rc;
    if (argc < 3) return usage_error("%s", "test needs one or more SCRIPT.lua");
    snprintf(scripts, sizeof scripts, "%s/scripts", data);
    snprintf(rules, sizeof rules, "%s/rules", data);
    const char *packs[] = {rules};
    nn_kitbash *kb = load_kitbash(data, NULL, NULL, 0, &rc);
    if (!kb) return rc;
    nn_run_config cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.scripts_dir = scripts;
    cfg.pack_dirs = packs;
    cfg.npacks = 1;
    cfg.kitbash = kb;
    cfg.chunks = nn_chunks_new(0); /* NULL (out of memory): each test compiles its own */
    for (int i = 2; i < argc; i++) {
        nn_error err = {{0}};
        char *trace = NULL;
        int status = nn_run_lua_test(&cfg, argv[i], &err, &trace);
        if (status) {
            fprintf(stderr, "nurnie: %s\n%s\n", err.msg, trace ? trace : "");
            rc = status;
        } else printf("%s: ok\n", argv[i]);
        free(trace);
    }
    nn_chunks_free(cfg.chunks);
    nn_kitbash_free(kb);
    return rc;
}

static int cmd_bake(int argc, char **argv)
{
    char data[PATH_MAX], scripts[PATH_MAX + 16];
    int rc = find_data(data, sizeof data);
    if (rc) return rc;
    if (argc != 4) return usage_error("%s", "bake needs SRC_DIR and OUT_DIR");
    snprintf(scripts, sizeof scripts, "%s/scripts", data);
    nn_run_config cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.scripts_dir = scripts;
    cfg.chunks = nn_chunks_new(0); /* NULL (out of memory): each part compiles its own */
    nn_error err = {{0}};
    char *trace = NULL;
    rc = nn_bake_parts(&cfg, argv[2], argv[3], &err, &trace);
    if (rc) report(&err, trace);
    free(trace);
    nn_chunks_free(cfg.chunks);
    return rc;
}

/* Each job builds meshes of tens of MB and frees them at its end. glibc's
 * default (an mmap threshold that follows the largest block freed, and the
 * heap's top given back past twice that) handed every job fresh pages from
 * the kernel, a fault per 4 KB as its arrays grew, so a node's emit took
 * longer per sub-panel the more tiles it had. Fixed thresholds keep the
 * freed heap for the next job: peak memory is the same, reused instead of
 * faulted in again. Blocks past MMAP_AT (a huge untiled node) still get
 * their own mapping, which realloc grows without copying. */
#define MMAP_AT ((size_t)64 << 20)
#define KEEP_FREE ((size_t)256 << 20)

static void tune_malloc(void)
{
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, (int)MMAP_AT);
    mallopt(M_TRIM_THRESHOLD, (int)KEEP_FREE);
#endif
}

int main(int argc, char **argv)
{
    tune_malloc();
    nn_signal_install();
    if (argc < 2) {
        print_usage(stderr);
        return EXIT_BAD_INPUT;
    }
    const char *cmd = argv[1];
    if (!strcmp(cmd, "-h") || !strcmp(cmd, "--help") || !strcmp(cmd, "help")) {
        print_usage(stdout);
        return 0;
    }
    if (!strcmp(cmd, "--version") || !strcmp(cmd, "version")) {
        char data[PATH_MAX];
        printf("nurnie %s\n", NN_VERSION);
        if (nn_find_data_dir(data, sizeof data) == 0) printf("scripts, rules and parts: %s\n", data);
        return 0;
    }
    if (!strcmp(cmd, "run")) return cmd_run(argc, argv);
    if (!strcmp(cmd, "test")) return cmd_test(argc, argv);
    if (!strcmp(cmd, "bake")) return cmd_bake(argc, argv);
    if (!strcmp(cmd, "render")) return nn_cmd_render(argc, argv);
    if (!strcmp(cmd, "styles")) return nn_cmd_styles(argc, argv);
    if (!strcmp(cmd, "packs")) return nn_cmd_packs(argc, argv);
    if (!strcmp(cmd, "check")) return nn_cmd_check(argc, argv);
    if (!strcmp(cmd, "frame")) return nn_cmd_frame(argc, argv);
    if (!strcmp(cmd, "frames")) return nn_cmd_frames(argc, argv);
    if (!strcmp(cmd, "serve")) return nn_cmd_serve(argc, argv);
    return usage_error("unknown command '%s'", cmd);
}
