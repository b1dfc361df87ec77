/* nn_bench: what `make bench` prints. Generates frames in memory, runs the
 * engine's jobs on them in this process with no output, and prints figures
 * beside a baseline measured in the same run. Asserts nothing. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <time.h>

#include "nn_chunks.h"
#include "nn_frame.h"
#include "nn_framescript.h"
#include "nn_job.h"
#include "nn_part.h"
#include "nn_planar.h"
#include "nn_rng.h"
#include "nn_split.h"
#include "nn_node_tiles.h"

#ifndef NN_SOURCE_DIR
#define NN_SOURCE_DIR "."
#endif

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* A frame of `count` square nodes of side `side` facing +y, in pairs mirrored
 * across x = 0 (one node alone when count is 1), as JSON text. */
static char *grid_frame(int count, double side)
{
    size_t cap = (size_t)count * 160 + 128, n = 0;
    char *buf = malloc(cap);
    if (!buf) return NULL;
    n += (size_t)snprintf(buf + n, cap - n, "{\"nurnie_frame\": 1, \"symmetry\": \"%s\", \"nodes\": [",
                          count > 1 ? "x" : "none");
    for (int i = 0; i < count; i++) {
        double x = i % 2 ? -0.5 - side : 0.5, z = (double)(i / 2) * (side + 1);
        n += (size_t)snprintf(buf + n, cap - n,
                              "%s{\"name\": \"n%d\", \"origin\": [%g, 0, %g], \"u\": [0, 0, 1], \"v\": [1, 0, 0], "
                              "\"size\": [%g, %g]}",
                              i ? ", " : "", i, x, z, side, side);
    }
    snprintf(buf + n, cap - n, "]}");
    return buf;
}

typedef struct figures {
    double seconds;
    size_t panels, nodes;
} figures;

static int run_frame(const nn_run_config *cfg, const nn_frame *f, figures *out)
{
    double t0 = now();
    memset(out, 0, sizeof *out);
    for (int i = 0; i < f->nnodes; i++) {
        if (!f->nodes[i].primary) continue;
        nn_job_result r;
        nn_error err = {{0}};
        char *trace = NULL;
        if (nn_job_run(cfg, f, i, &r, &err, &trace) != 0) {
            fprintf(stderr, "nn_bench: %s\n%s\n", err.msg, trace ? trace : "");
            free(trace);
            return -1;
        }
        for (int k = 0; k < 2; k++) out->panels += r.layout[k] ? r.layout[k]->npanels : 0;
        nn_job_result_free(&r);
    }
    out->seconds = now() - t0;
    out->nodes = (size_t)f->nnodes;
    return 0;
}

/* The baseline: allocating and filling as many rectangles, nothing else. */
static double baseline(size_t count)
{
    double t0 = now();
    nn_panels p = {0};
    for (size_t i = 0; i < count; i++) {
        if (p.n == p.cap) {
            p.cap = p.cap ? p.cap * 2 : 16;
            p.r = realloc(p.r, p.cap * sizeof *p.r);
            if (!p.r) return -1;
        }
        p.r[p.n++] = (nn_rect){(double)i, 0, (double)i + 1, 1};
    }
    volatile double sink = p.r[count / 2].u0;
    (void)sink;
    nn_panels_free(&p);
    return now() - t0;
}

static void layout_row(const nn_run_config *cfg, const char *label, int count, double side)
{
    char *text = grid_frame(count, side);
    nn_error err = {{0}};
    /* Cut into tiles as `nurnie run` does by default: a node in one piece
     * (--tile 0) is bound by memory, its Lua heap far beyond the caches. */
    nn_frame *f = text ? nn_frame_parse_tiled(text, strlen(text), label, NN_DEFAULT_TILE, &err) : NULL;
    free(text);
    if (!f) {
        fprintf(stderr, "nn_bench: %s: %s\n", label, text ? err.msg : "out of memory");
        return;
    }
    figures fig;
    nn_run_config c = *cfg;
    nn_run_tally tally = {0}; /* each frame a run of its own */
    c.tally = &tally;
    c.chunks = nn_chunks_new(0); /* as nurnie run: the scripts compiled once a run */
    if (run_frame(&c, f, &fig) == 0) {
        double base = baseline(fig.panels);
        printf("%-24s %6zu %10zu %9.3f %12.0f %12.0f %8.0fx\n", label, fig.nodes, fig.panels, fig.seconds,
               fig.panels / fig.seconds, fig.panels / base, fig.seconds / base);
    }
    nn_chunks_free(c.chunks);
    nn_frame_free(f);
}

/* A random tiling of the unit square by n rectangles: the split step of the
 * layout, repeated on a random panel, gives the T junctions pipes meet. */
static nn_rect *random_tiling(int n)
{
    nn_rect *r = malloc(sizeof *r * (size_t)n);
    if (!r) return NULL;
    nn_rng rng;
    nn_rng_init(&rng, 7, "bench", "tiling");
    r[0] = (nn_rect){0, 0, 1000, 1000};
    for (int k = 1; k < n; k++) {
        int i = (int)nn_rng_int(&rng, 0, k - 1);
        nn_rect a = r[i];
        int vertical = nn_rect_w(a) > nn_rect_h(a) ? 1 : nn_rect_w(a) < nn_rect_h(a) ? 0 : (int)nn_rng_int(&rng, 0, 1);
        double f = 0.3 + 0.4 * nn_rng_float(&rng);
        if (vertical) {
            double x = a.u0 + f * nn_rect_w(a);
            r[i].u1 = x;
            r[k] = (nn_rect){x, a.v0, a.u1, a.v1};
        } else {
            double y = a.v0 + f * nn_rect_h(a);
            r[i].v1 = y;
            r[k] = (nn_rect){a.u0, y, a.u1, a.v1};
        }
    }
    return r;
}

/* Seconds to build the planar map of n panels and route a tree to 8 destinations. */
static double pipes_time(int n, int *edges)
{
    nn_rect *r = random_tiling(n);
    if (!r) return -1;
    nn_error err = {{0}};
    double t0 = now();
    nn_planar *m = nn_planar_build(r, n, &err);
    double t = -1;
    if (m) {
        int dest[8];
        for (int i = 0; i < 8; i++) dest[i] = (int)((long)m->nedges * (i + 1) / 9);
        nn_pipe_tree *tree = nn_planar_pipe_tree(m, 0, dest, 8, 6.0, &err);
        t = now() - t0;
        *edges = m->nedges;
        nn_pipe_tree_free(tree);
        nn_planar_free(m);
    } else fprintf(stderr, "nn_bench: %s\n", err.msg);
    free(r);
    return t;
}

static void pipes_rows(int quick)
{
    int small = quick ? 1000 : 10000, large = small * 10, e1 = 0, e2 = 0;
    double t1 = pipes_time(small, &e1), t2 = pipes_time(large, &e2);
    printf("\npipes (planar map + spanning tree to 8 destinations), 1 thread\n");
    printf("%-24s %10s %10s %9s\n", "sub-panels", "edges", "", "seconds");
    printf("%-24d %10d %10s %9.3f\n", small, e1, "", t1);
    printf("%-24d %10d %10s %9.3f\n", large, e2, "", t2);
    double nlogn = 10.0 * log((double)large) / log((double)small);
    printf("time ratio %.2f for 10x the sub-panels (n log n predicts %.2f, linear 10)\n", t2 / t1, nlogn);
}

static void print_header(void)
{
    printf("%-24s %6s %10s %9s %12s %12s %9s\n", "frame", "nodes", "sub-panels", "seconds", "panels/s",
           "baseline/s", "ratio");
}

/* The same frames through layout and placement (cuboids, wedges, kitbash and
 * primitive fill) with the built-in parts, each job's output discarded. */
static void place_rows(nn_run_config *cfg, int quick)
{
    char style[4096], parts[4096];
    snprintf(style, sizeof style, "%s/bench/place.lua", NN_SOURCE_DIR);
    snprintf(parts, sizeof parts, "%s/kitbash", NN_SOURCE_DIR);
    const char *dirs[] = {parts};
    nn_error err = {{0}};
    nn_kitbash *kb = nn_kitbash_load(dirs, 1, &err);
    if (!kb) {
        fprintf(stderr, "nn_bench: %s\n", err.msg);
        return;
    }
    nn_run_config c = *cfg;
    c.style_path = style;
    c.kitbash = kb;
    printf("\nlayout and placement (the above, then cuboids, wedges, fill), 1 thread\n");
    print_header();
    layout_row(&c, "one large node, tiled", 1, quick ? 400 : 1600);
    layout_row(&c, "many nodes (pairs)", quick ? 40 : 400, 96);
    nn_kitbash_free(kb);
}

/* Building each generator's frame (the script in a fresh sandbox, the frame
 * table checked and written as JSON text) over many seeds, beside the
 * baseline of reading the same texts back as a frame file is read. */
static void frame_script_rows(int quick)
{
    static const char *const gens[] = {"destroyer", "corvette", "freighter", "station", "fighter"};
    char scripts[4096];
    snprintf(scripts, sizeof scripts, "%s/scripts", NN_SOURCE_DIR);
    int seeds = quick ? 5 : 50;
    printf("\nframe scripts: building a generator's frame, %d seeds, 1 thread; baseline: parsing its text\n", seeds);
    printf("%-24s %6s %10s %12s %12s %8s\n", "generator", "nodes", "seconds", "ms/frame", "parse ms", "ratio");
    for (size_t g = 0; g < sizeof gens / sizeof gens[0]; g++) {
        char path[4200];
        snprintf(path, sizeof path, "%s/frames/%s.lua", scripts, gens[g]);
        nn_framescript_opts o = {.scripts_dir = scripts};
        double build = 0, parse = 0;
        long nodes = 0;
        for (int s = 1; s <= seeds; s++) {
            nn_error err = {{0}};
            char *json = NULL;
            size_t len = 0;
            double t0 = now();
            if (nn_framescript_frame(path, (uint64_t)s, &o, &json, &len, &err) != 0) {
                fprintf(stderr, "nn_bench: %s\n", err.msg);
                return;
            }
            double t1 = now();
            nn_frame *f = nn_frame_parse(json, len, path, &err);
            parse += now() - t1;
            build += t1 - t0;
            nodes += f ? f->nnodes : 0;
            nn_frame_free(f);
            free(json);
        }
        printf("%-24s %6ld %10.3f %12.2f %12.2f %7.1fx\n", gens[g], nodes / seeds, build, 1e3 * build / seeds,
               1e3 * parse / seeds, build / parse);
    }
}

int main(int argc, char **argv)
{
    int quick = 0, place_only = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--quick")) quick = 1;
        if (!strcmp(argv[i], "--place")) place_only = 1; /* the layout and placement rows alone */
    }
    if (argc > 1 && !strcmp(argv[1], "--frames")) { /* the frame scripts' rows alone */
        frame_script_rows(0);
        return 0;
    }
    char style[4096], scripts[4096], rules[4096];
    snprintf(style, sizeof style, "%s/bench/layout.lua", NN_SOURCE_DIR);
    snprintf(scripts, sizeof scripts, "%s/scripts", NN_SOURCE_DIR);
    snprintf(rules, sizeof rules, "%s/rules", NN_SOURCE_DIR);
    const char *packs[] = {rules};
    nn_run_config cfg = {.style_path = style, .scripts_dir = scripts, .pack_dirs = packs, .npacks = 1, .seed = 1};
    if (place_only) {
        place_rows(&cfg, quick);
        return 0;
    }
    printf("layout (grid, pattern cells, sub-panels, seams), 1 thread; baseline: allocating as many rectangles\n");
    print_header();
    layout_row(&cfg, "one large node, tiled", 1, quick ? 400 : 1600);
    layout_row(&cfg, "many nodes (pairs)", quick ? 40 : 400, 96);
    place_rows(&cfg, quick);
    pipes_rows(quick);
    frame_script_rows(quick);
    return 0;
}
