/* libFuzzer harness: a style run with parameters chosen by the fuzzer.
 *
 * The input is text, so that a crash it finds reads as a command line:
 *   line 1: STYLE FRAME SEED [W H]  (a built-in style: imperial, plates, ...;
 *                               one of the small frames below; a seed; for
 *                               "plate", the node's size, as the frame would
 *                               give it)
 *   lines:  KEY=VALUE          (each one --set, as the command line passes it)
 * Up to three jobs of the frame are run through nn_job_run, with limits small
 * enough that a runaway parameter meets one within a second or so. Each job
 * must end in 0 (a mesh with finite vertices and faces in range, a layout
 * inside its node) or 2 (one clean line saying what is wrong); 1, a crash, a
 * hang or a leak is a bug. */
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fuzz_check.h"
#include "nn_frame.h"
#include "nn_job.h"
#include "nn_part.h"

#ifndef NN_SOURCE_DIR
#error "NN_SOURCE_DIR must be defined"
#endif

#define MAX_SETS 16
#define MAX_LINE 256
#define MAX_JOBS 3

static const char *const frame_names[] = {"plate", "pair", "box", "tags"};
static const char *const frame_texts[] = {
    /* one node */
    "{\"nurnie_frame\": 1, \"nodes\": [{\"name\": \"plate\", \"origin\": [0, 0, 0], \"u\": [1, 0, 0], "
    "\"v\": [0, 0, -1], \"size\": [24, 16]}]}",
    /* a mirror pair, and a node the plane cuts in two */
    "{\"nurnie_frame\": 1, \"symmetry\": \"x\", \"nodes\": ["
    "{\"name\": \"l\", \"origin\": [2, 0, 0], \"u\": [1, 0, 0], \"v\": [0, 1, 0], \"size\": [12, 12]},"
    "{\"name\": \"r\", \"origin\": [-14, 0, 0], \"u\": [1, 0, 0], \"v\": [0, 1, 0], \"size\": [12, 12]},"
    "{\"name\": \"mid\", \"origin\": [-8, 0, 4], \"u\": [1, 0, 0], \"v\": [0, 0, 1], \"size\": [16, 8]}]}",
    /* a valley and a ridge: seams of both kinds */
    "{\"nurnie_frame\": 1, \"nodes\": ["
    "{\"name\": \"floor\", \"origin\": [0, 0, 0], \"u\": [1, 0, 0], \"v\": [0, 0, 1], \"size\": [16, 16]},"
    "{\"name\": \"wall\", \"origin\": [0, 0, 0], \"u\": [0, 1, 0], \"v\": [0, 0, 1], \"size\": [10, 16]},"
    "{\"name\": \"top\", \"origin\": [16, 0, 0], \"u\": [0, -1, 0], \"v\": [0, 0, 1], \"size\": [8, 16]}]}",
    /* the tags the built-in styles steer by, and per-node params */
    "{\"nurnie_frame\": 1, \"nodes\": ["
    "{\"name\": \"eng\", \"origin\": [0, 0, 0], \"u\": [1, 0, 0], \"v\": [0, 1, 0], \"size\": [16, 12], "
    "\"tags\": [\"engine\"]},"
    "{\"name\": \"bridge\", \"origin\": [0, 20, 0], \"u\": [1, 0, 0], \"v\": [0, 1, 0], \"size\": [16, 8], "
    "\"tags\": [\"bridge\"], \"params\": {\"cell\": 4}},"
    "{\"name\": \"calm\", \"origin\": [0, 40, 0], \"u\": [1, 0, 0], \"v\": [0, 1, 0], \"size\": [12, 12], "
    "\"tags\": [\"quiet\"]}]}",
};
#define NFRAMES ((int)(sizeof frame_names / sizeof frame_names[0]))

static nn_frame *frames[NFRAMES];
static nn_kitbash *kitbash;
static char scripts[PATH_MAX], rules[PATH_MAX];

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    char parts[PATH_MAX];
    snprintf(scripts, sizeof scripts, "%s/scripts", NN_SOURCE_DIR);
    snprintf(rules, sizeof rules, "%s/rules", NN_SOURCE_DIR);
    snprintf(parts, sizeof parts, "%s/kitbash", NN_SOURCE_DIR);
    nn_error err;
    for (int i = 0; i < NFRAMES; i++) {
        frames[i] = nn_frame_parse(frame_texts[i], strlen(frame_texts[i]), frame_names[i], &err);
        FUZZ_REQUIRE(frames[i] != NULL, "frame %s: %s", frame_names[i], err.msg);
    }
    const char *dirs[] = {parts};
    kitbash = nn_kitbash_load(dirs, 1, &err);
    FUZZ_REQUIRE(kitbash != NULL, "%s", err.msg);
    return 0;
}

typedef struct input {
    char style[PATH_MAX];
    int frame;
    double w, h; /* 0: the frame's own size */
    uint64_t seed;
    char lines[MAX_SETS][MAX_LINE];
    const char *sets[MAX_SETS];
    int nsets;
} input;

/* A built-in style by name; imperial for anything else. */
static void pick_style(const char *name, char *out, size_t n)
{
    struct stat st;
    int plain = name[0] != '\0';
    for (const char *p = name; *p; p++) plain = plain && ((*p >= 'a' && *p <= 'z') || *p == '_');
    snprintf(out, n, "%s/scripts/styles/%s.lua", NN_SOURCE_DIR, plain ? name : "imperial");
    if (stat(out, &st) != 0) snprintf(out, n, "%s/scripts/styles/imperial.lua", NN_SOURCE_DIR);
}

/* The next line of data, NUL-terminated into out (cut at MAX_LINE - 1 bytes). */
static size_t next_line(const uint8_t *d, size_t n, size_t at, char *out)
{
    size_t k = 0;
    for (; at < n && d[at] != '\n'; at++)
        if (k < MAX_LINE - 1 && d[at] != '\0') out[k++] = (char)d[at];
    out[k] = '\0';
    return at < n ? at + 1 : at;
}

static void parse_input(const uint8_t *d, size_t n, input *in)
{
    char head[MAX_LINE], style[64] = "", frame[64] = "";
    unsigned long long seed = 1;
    size_t at = next_line(d, n, 0, head);
    in->w = in->h = 0;
    sscanf(head, "%63s %63s %llu %lf %lf", style, frame, &seed, &in->w, &in->h);
    pick_style(style, in->style, sizeof in->style);
    in->frame = 0;
    for (int i = 0; i < NFRAMES; i++)
        if (!strcmp(frame, frame_names[i])) in->frame = i;
    in->seed = seed;
    in->nsets = 0;
    while (at < n && in->nsets < MAX_SETS) {
        char *line = in->lines[in->nsets];
        at = next_line(d, n, at, line);
        /* what the command line itself refuses never reaches a job */
        if (line[0] == '\0' || line[0] == '=' || !strchr(line, '=')) continue;
        in->sets[in->nsets] = line;
        in->nsets++;
    }
}

static void check_result(const nn_frame *f, int idx, const nn_job_result *r)
{
    for (int k = 0; k < 2; k++) {
        const nn_mesh *m = r->mesh[k];
        if (m) {
            for (size_t i = 0; i < 3 * m->nverts; i++) FUZZ_REQUIRE(isfinite(m->pos[i]), "a non-finite vertex");
            for (size_t i = 0; i < m->nindex; i++) FUZZ_REQUIRE(m->index[i] < m->nverts, "an index out of range");
            for (size_t i = 0; i < m->nfaces; i++)
                FUZZ_REQUIRE(m->faces[i].count == 3 || m->faces[i].count == 4, "a face of %d corners",
                             m->faces[i].count);
        }
        const nn_layout *l = r->layout[k];
        const nn_node *node = &f->nodes[idx];
        double tol = 1e-6 * (1 + node->size[0] + node->size[1]);
        for (size_t i = 0; l && i < l->npanels; i++) {
            nn_rect p = l->panels[i].r;
            FUZZ_REQUIRE(p.u0 >= -tol && p.v0 >= -tol && p.u1 <= node->size[0] + tol && p.v1 <= node->size[1] + tol,
                         "panel %zu [%g, %g] x [%g, %g] leaves node '%s'", i, p.u0, p.u1, p.v0, p.v1, node->name);
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static input in;
    parse_input(data, size, &in);
    const nn_frame *f = frames[in.frame];
    nn_frame *sized = NULL;
    if (in.frame == 0 && in.w != 0 && in.h != 0) {
        /* what the loader refuses (a bad size) never reaches a job */
        char text[512];
        nn_error ferr;
        snprintf(text, sizeof text, "{\"nurnie_frame\": 1, \"nodes\": [{\"name\": \"plate\", \"origin\": [0, 0, 0], "
                 "\"u\": [1, 0, 0], \"v\": [0, 0, -1], \"size\": [%.17g, %.17g]}]}", in.w, in.h);
        sized = nn_frame_parse(text, strlen(text), "plate", &ferr);
        if (!sized) return 0;
        f = sized;
    }
    const char *packs[] = {rules};
    nn_run_config cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.style_path = in.style;
    cfg.scripts_dir = scripts;
    cfg.pack_dirs = packs;
    cfg.npacks = 1;
    cfg.seed = in.seed;
    cfg.sets = in.sets;
    cfg.nsets = in.nsets;
    cfg.kitbash = kitbash;
    /* small limits: what would run away meets one quickly */
    cfg.max_steps = 20000000;
    cfg.max_memory = 96u << 20;
    cfg.max_faces = 400000;
    cfg.max_cells = 20000;
    cfg.max_panels = 200000;
    cfg.max_triangles = 1000000;
    for (int i = 0, jobs = 0; i < f->nnodes && jobs < MAX_JOBS; i++) {
        if (!f->nodes[i].primary) continue;
        jobs++;
        nn_job_result r;
        nn_error err = {{0}};
        char *trace = NULL;
        int rc = nn_job_run(&cfg, f, i, &r, &err, &trace);
        if (getenv("NURNIE_FUZZ_VERBOSE")) fprintf(stderr, "job %d: %d %s\n", i, rc, rc ? err.msg : "");
        FUZZ_REQUIRE(rc == 0 || rc == 2, "job %d ended in %d: %s", i, rc, err.msg);
        if (rc == 0) check_result(f, i, &r);
        else fuzz_check_message(err.msg, NULL, 1);
        free(trace);
        nn_job_result_free(&r);
        if (rc) break;
    }
    nn_frame_free(sized);
    return 0;
}
