/* The built-in frame generators (scripts/frames/NAME.lua) over many seeds: each
 * frame reads back through nn_frame_parse, every node off the mirror plane
 * pairs with its image, no two nodes overlap in a plane, the bounding box
 * keeps the proportions the generator states in its header, the tags the
 * styles use are there, and a seed gives the same bytes every time while
 * different seeds give different frames. Then frame tables refused by the
 * checks of nn_framescript, from scripts written on the fly. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nn_frame.h"
#include "nn_framescript.h"

#ifndef NN_TEST_DATA
#define NN_TEST_DATA "tests/data"
#endif

static const char *const GENERATORS[] = {"destroyer", "corvette", "freighter", "station", "fighter"};

/* Fewer seeds under the sanitizers, where Lua runs several times slower. */
static int seed_count(void)
{
    const char *s = getenv("NN_FRAME_SEEDS");
    return s && atoi(s) > 0 ? atoi(s) : 50;
}

static void scripts_dir(char *out, size_t n) { snprintf(out, n, "%s/../../scripts", NN_TEST_DATA); }

static void generator_path(const char *gen, char *out, size_t n)
{
    snprintf(out, n, "%s/../../scripts/frames/%s.lua", NN_TEST_DATA, gen);
}

static char *build(const char *path, uint64_t seed, size_t *len, nn_error *err)
{
    char scripts[4096];
    scripts_dir(scripts, sizeof scripts);
    nn_framescript_opts o = {.scripts_dir = scripts};
    char *json = NULL;
    int rc = nn_framescript_frame(path, seed, &o, &json, len, err);
    return rc == 0 ? json : NULL;
}

typedef struct range {
    double lo, hi;
} range;

/* "-- proportions: x/z 0.30-0.60 y/z 0.12-0.40" from the generator's header. */
static int proportions(const char *path, range *xz, range *yz)
{
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    char line[512];
    int found = 0;
    while (!found && fgets(line, sizeof line, f))
        found = sscanf(line, "-- proportions: x/z %lf-%lf y/z %lf-%lf", &xz->lo, &xz->hi, &yz->lo, &yz->hi) == 4;
    fclose(f);
    return found ? 0 : -1;
}

static int has_tag(const nn_node *n, const char *tag)
{
    for (int i = 0; i < n->ntags; i++)
        if (!strcmp(n->tags[i], tag)) return 1;
    return 0;
}

static double dot(nn_vec3 a, nn_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

/* The interval node b covers along direction d, relative to point o. */
static void span(const nn_node *b, nn_vec3 o, nn_vec3 d, double *lo, double *hi)
{
    *lo = INFINITY, *hi = -INFINITY;
    for (int k = 0; k < 4; k++) {
        nn_vec3 p = nn_node_point(b, (k & 1) ? b->size[0] : 0, (k & 2) ? b->size[1] : 0, 0);
        nn_vec3 r = {p.x - o.x, p.y - o.y, p.z - o.z};
        double s = dot(r, d);
        if (s < *lo) *lo = s;
        if (s > *hi) *hi = s;
    }
}

/* Two nodes in one plane whose rectangles share more than an edge. */
static int overlap(const nn_node *a, const nn_node *b)
{
    if (fabs(fabs(dot(a->n, b->n)) - 1) > 1e-9) return 0;
    nn_vec3 d = {b->origin.x - a->origin.x, b->origin.y - a->origin.y, b->origin.z - a->origin.z};
    if (fabs(dot(d, a->n)) > 1e-9) return 0;
    double lo, hi;
    span(b, a->origin, a->u, &lo, &hi);
    if (hi <= 1e-9 || lo >= a->size[0] - 1e-9) return 0;
    span(b, a->origin, a->v, &lo, &hi);
    return !(hi <= 1e-9 || lo >= a->size[1] - 1e-9);
}

static int in_plane(const nn_node *n)
{
    return fabs(n->origin.x) < 1e-12 && fabs(n->u.x) < 1e-12 && fabs(n->v.x) < 1e-12;
}

/* Everything one frame must be; a message for the first thing it is not. */
static void check_frame(const char *gen, uint64_t seed, const nn_frame *f, range xz, range yz)
{
    int tags[3] = {0};
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int i = 0; i < f->nnodes; i++) {
        const nn_node *n = &f->nodes[i];
        ck_assert_msg(n->partner >= 0 || in_plane(n), "%s seed %llu: node '%s' has no mirror partner", gen,
                      (unsigned long long)seed, n->name);
        tags[0] |= has_tag(n, "engine"), tags[1] |= has_tag(n, "bridge"), tags[2] |= has_tag(n, "quiet");
        for (int k = 0; k < 4; k++) {
            nn_vec3 p = nn_node_point(n, (k & 1) ? n->size[0] : 0, (k & 2) ? n->size[1] : 0, 0);
            double c[3] = {p.x, p.y, p.z};
            for (int a = 0; a < 3; a++) lo[a] = fmin(lo[a], c[a]), hi[a] = fmax(hi[a], c[a]);
        }
        for (int j = i + 1; j < f->nnodes; j++)
            ck_assert_msg(!overlap(n, &f->nodes[j]), "%s seed %llu: nodes '%s' and '%s' overlap in one plane", gen,
                          (unsigned long long)seed, n->name, f->nodes[j].name);
    }
    ck_assert_msg(tags[0] && tags[1] && tags[2], "%s seed %llu: tags engine %d, bridge %d, quiet %d", gen,
                  (unsigned long long)seed, tags[0], tags[1], tags[2]);
    ck_assert_msg(fabs(lo[0] + hi[0]) < 1e-9, "%s seed %llu: not centred on x = 0", gen, (unsigned long long)seed);
    double rx = (hi[0] - lo[0]) / (hi[2] - lo[2]), ry = (hi[1] - lo[1]) / (hi[2] - lo[2]);
    ck_assert_msg(rx >= xz.lo && rx <= xz.hi && ry >= yz.lo && ry <= yz.hi,
                  "%s seed %llu: proportions x/z %.3f, y/z %.3f out of the stated x/z %g-%g, y/z %g-%g", gen,
                  (unsigned long long)seed, rx, ry, xz.lo, xz.hi, yz.lo, yz.hi);
}

START_TEST(generator_seeds)
{
    const char *gen = GENERATORS[_i];
    char path[4096];
    generator_path(gen, path, sizeof path);
    range xz, yz;
    ck_assert_msg(proportions(path, &xz, &yz) == 0, "%s: no '-- proportions: x/z A-B y/z C-D' line", gen);
    int n = seed_count(), distinct = 0;
    char *prev = NULL;
    for (int s = 1; s <= n; s++) {
        nn_error err = {{0}};
        size_t len = 0, len2 = 0;
        char *a = build(path, (uint64_t)s, &len, &err);
        ck_assert_msg(a != NULL, "%s seed %d: %s", gen, s, err.msg);
        char *b = build(path, (uint64_t)s, &len2, &err);
        ck_assert_msg(b && len == len2 && !memcmp(a, b, len), "%s seed %d: two runs differ", gen, s);
        free(b);
        nn_frame *f = nn_frame_parse(a, len, path, &err);
        ck_assert_msg(f != NULL, "%s seed %d: %s", gen, s, err.msg);
        check_frame(gen, (uint64_t)s, f, xz, yz);
        nn_frame_free(f);
        /* the name holds the seed: compare what follows it */
        const char *na = strstr(a, "\"symmetry\""), *np = prev ? strstr(prev, "\"symmetry\"") : NULL;
        if (!np || strcmp(na, np)) distinct++;
        free(prev);
        prev = a;
    }
    free(prev);
    ck_assert_msg(distinct == n, "%s: only %d of %d seeds give a frame unlike the seed before", gen, distinct, n);
}
END_TEST

/* A script written to a temporary folder as ship.lua; its path in out. */
static void script(const char *text, char *out, size_t n)
{
    char dir[] = "/tmp/nn_framescript_XXXXXX";
    ck_assert_ptr_nonnull(mkdtemp(dir));
    snprintf(out, n, "%s/ship.lua", dir);
    FILE *f = fopen(out, "w");
    ck_assert_ptr_nonnull(f);
    fputs(text, f);
    fclose(f);
}

static void unscript(const char *path)
{
    char dir[128];
    snprintf(dir, sizeof dir, "%s", path);
    remove(path);
    *strrchr(dir, '/') = '\0';
    rmdir(dir);
}

static void refused(const char *text, const char *want)
{
    char path[96], scripts[4096];
    script(text, path, sizeof path);
    scripts_dir(scripts, sizeof scripts);
    nn_framescript_opts o = {.scripts_dir = scripts, .max_steps = 50000000};
    nn_error err = {{0}};
    char *json = NULL;
    size_t len;
    int rc = nn_framescript_frame(path, 1, &o, &json, &len, &err);
    unscript(path);
    ck_assert_int_eq(rc, 2);
    ck_assert_ptr_null(json);
    ck_assert_msg(strstr(err.msg, want) != NULL, "wanted '%s' in: %s", want, err.msg);
    ck_assert_msg(!strncmp(err.msg, path, strlen(path)), "the message does not name the script: %s", err.msg);
    ck_assert_msg(!strchr(err.msg, '\n'), "more than one line: %s", err.msg);
}

#define NODE "{ name = 'a', origin = {0, 0, 0}, u = {1, 0, 0}, v = {0, 1, 0}, size = {4, 4} }"

START_TEST(bad_tables)
{
    refused("return 7", "must return a frame table");
    refused("return {}", "nodes: must be a list");
    refused("return { nodes = {} }", "no nodes");
    refused("return { nodes = { " NODE " }, colour = 1 }", "unknown key 'colour'");
    refused("return { symmetry = 'w', nodes = { " NODE " } }", "symmetry");
    refused("return { nodes = { 5 } }", "nodes[1]: must be a table");
    refused("return { nodes = { { name = 'a b', origin = {0,0,0}, u = {1,0,0}, v = {0,1,0}, size = {1,1} } } }",
            "nodes[1]: name");
    refused("return { nodes = { { name = 'a', origin = {0,0}, u = {1,0,0}, v = {0,1,0}, size = {1,1} } } }",
            "nodes[1] 'a': origin: must be a list of 3 numbers");
    refused("return { nodes = { { name = 'a', origin = {0,0,0}, u = {1,0,0}, v = {0,1,0}, size = {1e12,1} } } }",
            "nodes[1] 'a': size: 1e+12 is beyond the limit of 1e+06");
    refused("return { nodes = { { name = 'a', origin = {0,0/0,0}, u = {1,0,0}, v = {0,1,0}, size = {1,1} } } }",
            "origin");
    refused("return { nodes = { { name = 'a', origin = {0,0,0}, u = {1,0,0}, v = {0,1,0}, size = {1,1}, tags = {1} } } }",
            "tags: must be strings");
    refused("return { nodes = { { name = 'a', origin = {0,0,0}, u = {1,0,0}, v = {0,1,0}, size = {1,1}, "
            "params = { f = print } } } }",
            "params");
    refused("return { nodes = { { name = 'a', origin = {0,0,0}, u = {1,0,0}, v = {0,1,0}, size = {1,1}, hue = 2 } } }",
            "unknown key 'hue'");
    /* 10^7 of one node: refused by the count, before a node is read */
    refused("local n, t = " NODE ", {}\nfor i = 1, 1e7 do t[i] = n end\nreturn { nodes = t }",
            "10000000 nodes is more than the limit of 100000");
    refused("local x = nil\nreturn function(seed, rng) return x.y end", ":2: attempt to index");
    refused("return function(seed, rng) while true do end end", "step limit of 50000000");
}
END_TEST

START_TEST(params_sorted)
{
    char path[96], scripts[4096];
    script("return { nodes = { { name = 'a', origin = {0,0,0}, u = {1,0,0}, v = {0,1,0}, size = {4,4}, "
           "params = { zeta = 1, alpha = 0.1, mid = { 1, 2 } }, tags = { 'quiet' } } } }",
           path, sizeof path);
    scripts_dir(scripts, sizeof scripts);
    nn_framescript_opts o = {.scripts_dir = scripts};
    nn_error err = {{0}};
    char *json = NULL;
    size_t len;
    ck_assert_int_eq(nn_framescript_frame(path, 9, &o, &json, &len, &err), 0);
    unscript(path);
    ck_assert_msg(strstr(json, "\"params\": {\"alpha\": 0.1, \"mid\": [1, 2], \"zeta\": 1}") != NULL, "%s", json);
    ck_assert_msg(strstr(json, "\"name\": \"ship-9\"") != NULL, "%s", json);
    free(json);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("framescript");
    TCase *tc = tcase_create("generators");
    tcase_set_timeout(tc, 600);
    tcase_add_loop_test(tc, generator_seeds, 0, (int)(sizeof GENERATORS / sizeof GENERATORS[0]));
    suite_add_tcase(s, tc);
    TCase *bad = tcase_create("refused");
    tcase_set_timeout(bad, 300); /* 10^7 nodes are made before they are refused */
    tcase_add_test(bad, bad_tables);
    tcase_add_test(bad, params_sorted);
    suite_add_tcase(s, bad);
    SRunner *r = srunner_create(s);
    srunner_run_all(r, CK_NORMAL);
    int failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed ? 1 : 0;
}
