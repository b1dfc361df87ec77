/* getrandom */
#define _GNU_SOURCE
#include "nn_serve.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <limits.h>
#include <pthread.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "nn_framesrc.h"
#include "nn_packdir.h"
#include "nn_paths.h"
#include "nn_plan.h"
#include "nn_progress.h"
#include "nn_serve_gen.h"
#include "nn_serve_http.h"
#include "nn_serve_params.h"
#include "nn_signal.h"
#include "nn_strs.h"
#include "nn_text.h"

enum { EXIT_BAD_INPUT = 2, EXIT_INTERNAL = 1 };

#define MAX_PASS 64      /* flags handed on to every run */
#define MAX_PACKS 32
#define TICK_MS 50       /* the main loop's wait: how soon a request starts */
#define WATCH_EVERY 6    /* ticks between looks at the watched files */
#define DEFAULT_PORT 8023
#define THREE_DIR "/usr/share/javascript/three"

static const char SERVE_USAGE[] =
    "usage: nurnie serve STYLE FRAME [--port N] [--listen ADDR] [--open] [--seed N] [options of run]\n"
    "The studio: a local web page with an orbit view of the ship, a panel of the style's\n"
    "parameters that runs it again on every change, the layout, the statistics, the\n"
    "style's errors and downloads (docs/studio.md). It prints the page's address, which\n"
    "holds a random token every request must carry; Ctrl-C stops it.\n"
    "  --port N       the port (default 8023; 0: any free one)\n"
    "  --listen ADDR  the address to listen on (default 127.0.0.1: this machine only)\n"
    "  --open         open the page in the desktop's browser (xdg-open)\n"
    "  --seed N       the first ship's seed (default 1)\n"
    "  -q, --quiet    print the address only\n"
    "Every run also takes --pack, --kitbash, --threads, --tile, --precision, the limits\n"
    "(--max-steps, --max-memory, --max-faces, --max-cells, --max-seconds, --max-panels,\n"
    "--max-triangles) and a hull's --angle, --symmetry and --scale, as nurnie run does.\n";

/* The flags of run a studio hands on to every run it starts, each with a value. */
static const char *const PASS_FLAGS[] = {
    "--pack", "--kitbash", "--threads", "--tile", "--precision", "--max-steps", "--max-memory",
    "--max-faces", "--max-cells", "--max-seconds", "--max-panels", "--max-triangles", "--angle",
    "--symmetry", "--scale",
};

/* What a generation makes: the view (an instanced glb for the page, the
 * layout, the statistics) or one format of the shown ship for download. */
enum gen_kind { GEN_NONE, GEN_VIEW, GEN_OBJ, GEN_GLB, GEN_PLY };
static const struct {
    const char *name, *ext;
} KIND[] = {
    [GEN_VIEW] = {"view", "glb"},
    [GEN_OBJ] = {"obj", "obj"},
    [GEN_GLB] = {"glb", "glb"},
    [GEN_PLY] = {"ply", "ply"},
};

/* The files the page may ask for (nn_serve_http's output routes): in the
 * folder of the shown ship; `of`: the export that makes it (GEN_VIEW: the
 * view). `suffix` names the download. */
static const struct {
    const char *name;
    enum gen_kind of;
    const char *suffix;
} OUTPUTS[] = {
    {"view.glb", GEN_VIEW, "-instanced.glb"}, {"layout.svg", GEN_VIEW, "-layout.svg"},
    {"stats.json", GEN_VIEW, "-stats.json"},  {"ship.obj", GEN_OBJ, ".obj"},
    {"ship.mtl", GEN_OBJ, ".mtl"},            {"ship.glb", GEN_GLB, ".glb"},
    {"ship.ply", GEN_PLY, ".ply"},
};

/* A run asked for: its seed and the page's values (the JSON object, kept to
 * be checked again when the style changes). */
typedef struct ask {
    enum gen_kind kind;
    uint64_t id, seed;
    char *values; /* JSON text of the params object, or NULL */
} ask;

struct nn_studio {
    pthread_mutex_t lock;
    /* the command */
    const char *style, *frame, *data;
    char scripts[PATH_MAX + 16];
    const char *packs[MAX_PACKS + 2];
    int npacks;
    const char *pass[2 * MAX_PASS];
    int npass;
    char tmp[1024], base[128];
    /* the style */
    nn_sparams params;
    char *style_error; /* the style does not load (its params unknown) */
    unsigned style_version;
    nn_strs watched;
    /* the runs */
    uint64_t next_id;
    ask pending;       /* kind GEN_NONE: nothing waits */
    ask last;          /* the last view asked for (for a re-run on a save) */
    ask running;
    nn_gen gen;
    double progress;
    double started;    /* when the running run started (monotonic seconds) */
    ask shown;         /* the ship on the page; id 0: none yet */
    double shown_seconds; /* how long its run took, for the page's timings */
    char shown_dir[PATH_MAX];
    int exported[GEN_PLY + 1];
    uint64_t error_id;
    char *error;       /* the last failed run's stderr, cleaned */
    enum gen_kind error_kind;
};

static void ask_free(ask *a)
{
    free(a->values);
    memset(a, 0, sizeof *a);
}

static int ask_copy(ask *to, const ask *from)
{
    ask_free(to);
    *to = *from;
    to->values = from->values ? strdup(from->values) : NULL;
    return from->values && !to->values ? -1 : 0;
}

static char *json_of(cJSON *j)
{
    char *s = j ? cJSON_PrintUnformatted(j) : NULL;
    cJSON_Delete(j);
    return s;
}

/* ---- the HTTP side's calls (nn_serve.h) ---- */

nn_answer nn_studio_style(nn_studio *s)
{
    pthread_mutex_lock(&s->lock);
    nn_answer a = {200, NULL};
    if (s->params.json) {
        cJSON *j = cJSON_Parse(s->params.json);
        cJSON_AddNumberToObject(j, "version", s->style_version);
        if (s->style_error) cJSON_AddStringToObject(j, "error", s->style_error);
        a.body = json_of(j);
    } else {
        cJSON *j = cJSON_CreateObject();
        cJSON_AddItemToObject(j, "params", cJSON_CreateArray());
        cJSON_AddNumberToObject(j, "version", s->style_version);
        cJSON_AddStringToObject(j, "error", s->style_error ? s->style_error : "no parameters");
        a.body = json_of(j);
    }
    pthread_mutex_unlock(&s->lock);
    return a;
}

nn_answer nn_studio_state(nn_studio *s)
{
    pthread_mutex_lock(&s->lock);
    cJSON *j = cJSON_CreateObject();
    cJSON_AddNumberToObject(j, "request", (double)s->last.id);
    cJSON_AddNumberToObject(j, "seed", (double)s->last.seed);
    cJSON_AddItemToObject(j, "values", s->last.values ? cJSON_Parse(s->last.values) : cJSON_CreateObject());
    cJSON_AddNumberToObject(j, "running", (double)s->running.id);
    cJSON_AddStringToObject(j, "kind", s->running.kind ? KIND[s->running.kind].name : "");
    cJSON_AddNumberToObject(j, "progress", s->progress);
    cJSON_AddNumberToObject(j, "waiting", (double)s->pending.id);
    cJSON_AddNumberToObject(j, "shown", (double)s->shown.id);
    cJSON_AddNumberToObject(j, "shown_seed", (double)s->shown.seed);
    cJSON_AddNumberToObject(j, "shown_seconds", s->shown_seconds);
    cJSON_AddNumberToObject(j, "style", s->style_version);
    if (s->error) {
        cJSON *e = cJSON_AddObjectToObject(j, "error");
        cJSON_AddNumberToObject(e, "gen", (double)s->error_id);
        cJSON_AddStringToObject(e, "kind", KIND[s->error_kind].name);
        cJSON_AddStringToObject(e, "text", s->error);
    } else cJSON_AddNullToObject(j, "error");
    cJSON *ex = cJSON_AddObjectToObject(j, "exports");
    for (int k = GEN_OBJ; k <= GEN_PLY; k++) cJSON_AddBoolToObject(ex, KIND[k].name, s->exported[k]);
    pthread_mutex_unlock(&s->lock);
    return (nn_answer){200, json_of(j)};
}

static nn_answer refuse(int status, const char *msg)
{
    cJSON *j = cJSON_CreateObject();
    cJSON_AddStringToObject(j, "error", msg);
    return (nn_answer){status, json_of(j)};
}

/* Queues a, replacing whatever waited; a view also cancels the running run
 * (the main loop kills it: here only the wish is recorded). Under the lock. */
static void queue(nn_studio *s, ask *a)
{
    ask_free(&s->pending);
    s->pending = *a;
    memset(a, 0, sizeof *a);
}

static int parse_seed(const cJSON *seed, uint64_t *out)
{
    if (!seed) return 0;
    /* exact integers only: a double holds them up to 2^53 */
    if (!cJSON_IsNumber(seed) || seed->valuedouble < 0 || seed->valuedouble > 9007199254740992.0 ||
        seed->valuedouble != (double)(uint64_t)seed->valuedouble)
        return -1;
    *out = (uint64_t)seed->valuedouble;
    return 0;
}

nn_answer nn_studio_run(nn_studio *s, const char *body, size_t n)
{
    cJSON *j = cJSON_ParseWithLength(body, n);
    if (!cJSON_IsObject(j)) {
        cJSON_Delete(j);
        return refuse(400, "the body must be a JSON object {\"seed\": N, \"params\": {...}}");
    }
    cJSON *k;
    cJSON_ArrayForEach(k, j) if (!k->string || (strcmp(k->string, "seed") && strcmp(k->string, "params")))
    {
        cJSON_Delete(j);
        return refuse(400, "the body may hold only \"seed\" and \"params\"");
    }
    uint64_t seed = 1;
    nn_strs sets = {0};
    nn_error err = {{0}};
    const cJSON *values = cJSON_GetObjectItemCaseSensitive(j, "params");
    pthread_mutex_lock(&s->lock);
    seed = s->last.seed;
    int bad = parse_seed(cJSON_GetObjectItemCaseSensitive(j, "seed"), &seed) != 0;
    if (bad) snprintf(err.msg, sizeof err.msg, "seed: must be a whole number from 0 to 2^53");
    else bad = nn_sparams_sets(&s->params, values, &sets, &err) != 0;
    nn_strs_free(&sets);
    nn_answer a;
    if (bad) a = refuse(400, err.msg);
    else {
        ask q = {.kind = GEN_VIEW, .id = ++s->next_id, .seed = seed,
                 .values = values ? cJSON_PrintUnformatted(values) : NULL};
        ask_copy(&s->last, &q);
        queue(s, &q);
        cJSON *r = cJSON_CreateObject();
        cJSON_AddNumberToObject(r, "gen", (double)s->last.id);
        a = (nn_answer){200, json_of(r)};
    }
    pthread_mutex_unlock(&s->lock);
    cJSON_Delete(j);
    return a;
}

nn_answer nn_studio_export(nn_studio *s, const char *body, size_t n)
{
    cJSON *j = cJSON_ParseWithLength(body, n);
    const cJSON *f = cJSON_GetObjectItemCaseSensitive(j, "format");
    enum gen_kind kind = GEN_NONE;
    for (int k = GEN_OBJ; k <= GEN_PLY; k++)
        if (cJSON_IsString(f) && !strcmp(f->valuestring, KIND[k].name)) kind = (enum gen_kind)k;
    cJSON_Delete(j);
    if (!kind) return refuse(400, "format: must be \"obj\", \"glb\" or \"ply\"");
    pthread_mutex_lock(&s->lock);
    nn_answer a;
    if (!s->shown.id) a = refuse(409, "no ship yet");
    else if (s->exported[kind]) a = (nn_answer){200, strdup("{\"ready\":true}")};
    else if (s->pending.kind == GEN_VIEW || s->running.kind == GEN_VIEW || s->running.kind == kind)
        a = (nn_answer){202, strdup("{\"ready\":false}")}; /* after the view; or on its way */
    else {
        ask q = {.kind = kind, .id = ++s->next_id};
        queue(s, &q);
        a = (nn_answer){202, strdup("{\"ready\":false}")};
    }
    pthread_mutex_unlock(&s->lock);
    return a;
}

int nn_studio_open(nn_studio *s, const char *file, uint64_t *size, char *download, size_t n)
{
    int fd = -1;
    pthread_mutex_lock(&s->lock);
    for (size_t i = 0; i < sizeof OUTPUTS / sizeof OUTPUTS[0]; i++) {
        if (strcmp(OUTPUTS[i].name, file) || !s->shown.id) continue;
        if (OUTPUTS[i].of != GEN_VIEW && !s->exported[OUTPUTS[i].of]) break;
        char path[PATH_MAX + 300];
        const char *dot = strrchr(file, '.');
        if (OUTPUTS[i].of == GEN_VIEW) snprintf(path, sizeof path, "%s/%s", s->shown_dir, file);
        else snprintf(path, sizeof path, "%s/%s-%llu%s", s->shown_dir, s->base, (unsigned long long)s->shown.seed, dot);
        snprintf(download, n, "%s-%llu%s", s->base, (unsigned long long)s->shown.seed, OUTPUTS[i].suffix);
        fd = open(path, O_RDONLY | O_CLOEXEC);
        struct stat st;
        if (fd >= 0 && (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))) close(fd), fd = -1;
        if (fd >= 0) *size = (uint64_t)st.st_size;
        break;
    }
    pthread_mutex_unlock(&s->lock);
    return fd;
}

/* ---- the main loop's side ---- */

static int rm_one(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st, (void)ftw;
    return flag == FTW_DP ? rmdir(path) : unlink(path);
}

static void rm_tree(const char *dir)
{
    if (dir[0]) nftw(dir, rm_one, 16, FTW_DEPTH | FTW_PHYS);
}

/* The run's arguments: nurnie run STYLE FRAME, the outputs of its kind, the
 * seed, the handed-on flags and the values' --set. */
static int build_argv(nn_studio *s, const ask *a, const char *dir, nn_strs *args, nn_error *err)
{
    nn_strs sets = {0};
    if (a->values) {
        cJSON *v = cJSON_Parse(a->values);
        int rc = nn_sparams_sets(&s->params, v, &sets, err);
        cJSON_Delete(v);
        if (rc) {
            nn_strs_free(&sets); /* a save dropped or changed a parameter: run with the rest */
            sets = (nn_strs){0};
        }
    }
    int rc = nn_strs_add(args, "nurnie") || nn_strs_add(args, "run") || nn_strs_add(args, s->style) ||
             nn_strs_add(args, s->frame);
    rc = rc || nn_strs_add(args, "-o");
    if (a->kind == GEN_VIEW)
        rc = rc || nn_strs_addf(args, "%s/view.glb", dir) || nn_strs_add(args, "--instances") ||
             nn_strs_add(args, "--layout") || nn_strs_addf(args, "%s/layout.svg", dir) ||
             nn_strs_add(args, "--stats-json") || nn_strs_addf(args, "%s/stats.json", dir);
    else
        rc = rc || nn_strs_addf(args, "%s/%s-%llu.%s", dir, s->base, (unsigned long long)a->seed, KIND[a->kind].ext);
    rc = rc || nn_strs_add(args, "--seed") || nn_strs_addf(args, "%llu", (unsigned long long)a->seed);
    for (int i = 0; i < s->npass; i++) rc = rc || nn_strs_add(args, s->pass[i]);
    for (int i = 0; i < sets.n; i++) rc = rc || nn_strs_add(args, "--set") || nn_strs_add(args, sets.v[i]);
    nn_strs_free(&sets);
    if (rc) return nn_error_set(err, "out of memory");
    return 0;
}

static void set_error(nn_studio *s, uint64_t id, enum gen_kind kind, const char *text, size_t n)
{
    free(s->error);
    s->error = malloc(n * 4 + 1);
    if (s->error) nn_text_clean(s->error, n * 4 + 1, text, n, 1);
    s->error_id = id;
    s->error_kind = kind;
}

/* Starts what waits, if nothing runs. Under the lock. */
static void start_pending(nn_studio *s, const char *cwd)
{
    if (!s->pending.kind || s->gen.pid) return;
    ask a = s->pending;
    memset(&s->pending, 0, sizeof s->pending);
    char dir[PATH_MAX];
    if (a.kind == GEN_VIEW) {
        snprintf(dir, sizeof dir, "%s/g%llu", s->tmp, (unsigned long long)a.id);
        mkdir(dir, 0700);
    } else {
        /* an export is of the shown ship: its seed and values, into its folder */
        a.seed = s->shown.seed;
        free(a.values);
        a.values = s->shown.values ? strdup(s->shown.values) : NULL;
        snprintf(dir, sizeof dir, "%s", s->shown_dir);
    }
    nn_strs args = {0};
    nn_error err = {{0}};
    int rc = build_argv(s, &a, dir, &args, &err);
    if (rc == 0) {
        const char **argv = calloc((size_t)args.n + 1, sizeof *argv);
        for (int i = 0; argv && i < args.n; i++) argv[i] = args.v[i];
        rc = argv ? nn_gen_start(&s->gen, argv, cwd, &err) : nn_error_set(&err, "out of memory");
        free(argv);
    }
    nn_strs_free(&args);
    if (rc) {
        set_error(s, a.id, a.kind, err.msg, strlen(err.msg));
        if (a.kind == GEN_VIEW) rm_tree(dir);
        ask_free(&a);
        return;
    }
    s->running = a;
    s->progress = 0;
    s->started = nn_progress_now();
}

/* The running run has ended with status. Under the lock. */
static void finish(nn_studio *s, int status)
{
    ask a = s->running;
    memset(&s->running, 0, sizeof s->running);
    char dir[PATH_MAX];
    snprintf(dir, sizeof dir, "%s/g%llu", s->tmp, (unsigned long long)a.id);
    if (status != 0) {
        /* a run killed from outside (the OOM killer) or never started says
         * nothing itself */
        char why[96];
        if (s->gen.nerr) set_error(s, a.id, a.kind, s->gen.err, s->gen.nerr);
        else {
            snprintf(why, sizeof why, status == 127 ? "the run could not start (status %d)" : "the run ended with status %d",
                     status);
            set_error(s, a.id, a.kind, why, strlen(why));
        }
        if (a.kind == GEN_VIEW) rm_tree(dir);
        ask_free(&a);
        return;
    }
    if (a.kind == GEN_VIEW) {
        /* the new ship replaces the old one; a file the page is downloading
         * stays readable through its open descriptor */
        rm_tree(s->shown_dir);
        snprintf(s->shown_dir, sizeof s->shown_dir, "%s", dir);
        ask_free(&s->shown);
        s->shown = a;
        s->shown_seconds = nn_progress_now() - s->started;
        memset(s->exported, 0, sizeof s->exported);
        if (s->error_id < a.id) free(s->error), s->error = NULL;
    } else {
        s->exported[a.kind] = 1;
        ask_free(&a);
    }
}

/* A newer view cancels the run: the page wants the new ship, not the old. */
static void cancel_if_superseded(nn_studio *s)
{
    if (s->gen.pid && s->pending.kind == GEN_VIEW) {
        nn_gen_kill(&s->gen);
        if (s->running.kind == GEN_VIEW) {
            char dir[PATH_MAX];
            snprintf(dir, sizeof dir, "%s/g%llu", s->tmp, (unsigned long long)s->running.id);
            rm_tree(dir);
        }
        ask_free(&s->running);
    }
}

/* ---- watching the style, its packs and the frame ---- */

typedef struct stamps {
    struct stat *v;
    int n;
} stamps;

static void stamp_all(const nn_strs *files, stamps *st)
{
    free(st->v);
    st->n = files->n;
    st->v = calloc((size_t)files->n + 1, sizeof *st->v);
    for (int i = 0; st->v && i < files->n; i++)
        if (stat(files->v[i], &st->v[i]) != 0) memset(&st->v[i], 0, sizeof st->v[i]);
}

static int stamps_differ(const nn_strs *files, const stamps *st)
{
    if (!st->v) return 0;
    for (int i = 0; i < files->n; i++) {
        struct stat now;
        if (stat(files->v[i], &now) != 0) memset(&now, 0, sizeof now);
        const struct stat *was = &st->v[i];
        if (now.st_ino != was->st_ino || now.st_dev != was->st_dev || now.st_size != was->st_size ||
            now.st_mtim.tv_sec != was->st_mtim.tv_sec || now.st_mtim.tv_nsec != was->st_mtim.tv_nsec)
            return 1;
    }
    return 0;
}

/* The style's parameters and the files to watch, read again (at the start,
 * and after a save). Not under the lock: the Lua runs first, then the swap. */
static void load_style(nn_studio *s)
{
    nn_sparams p;
    nn_error err = {{0}};
    int rc = nn_sparams_load(s->scripts, s->packs, s->npacks, s->style, &p, &err);
    nn_plan plan;
    nn_error perr = {{0}};
    char *trace = NULL;
    nn_plan_style(s->data, s->style, s->packs, s->npacks, 0, 0, 0, &plan, &perr, &trace);
    free(trace);
    nn_strs files = {0};
    nn_strs_add(&files, s->style);
    nn_strs_add(&files, s->frame);
    for (int i = 0; i < plan.files.n; i++)
        if (!nn_strs_has(&files, plan.files.v[i])) nn_strs_add(&files, plan.files.v[i]);
    nn_plan_free(&plan);
    pthread_mutex_lock(&s->lock);
    free(s->style_error);
    s->style_error = NULL;
    if (rc == 0) {
        nn_sparams_free(&s->params);
        s->params = p;
    } else s->style_error = strdup(err.msg); /* the page keeps the panel it has */
    s->style_version++;
    nn_strs_free(&s->watched);
    s->watched = files;
    pthread_mutex_unlock(&s->lock);
}

/* ---- the command ---- */

typedef struct serve_opts {
    const char *style, *frame, *listen;
    int port, open, quiet;
    uint64_t seed;
    const char *pass[2 * MAX_PASS];
    int npass;
    const char *packs[MAX_PACKS];
    int npacks;
} serve_opts;

static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "nurnie: serve: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, " (see nurnie serve --help)\n");
    return EXIT_BAD_INPUT;
}

/* "--flag VALUE" or "--flag=VALUE": the value, or NULL when arg is not flag. */
static const char *value_of(int argc, char **argv, int *i, const char *flag)
{
    size_t n = strlen(flag);
    const char *arg = argv[*i];
    if (strncmp(arg, flag, n)) return NULL;
    if (arg[n] == '=') return arg + n + 1;
    if (arg[n]) return NULL;
    return *i + 1 < argc ? argv[++*i] : "";
}

static int parse_uint(const char *flag, const char *v, unsigned long long hi, unsigned long long *out)
{
    char *end;
    errno = 0;
    unsigned long long x = strtoull(v, &end, 10);
    if (!*v || *end || *v == '-' || errno || x > hi) {
        fprintf(stderr, "nurnie: serve: %s: '%s' is not an integer from 0 to %llu\n", flag, v, hi);
        return -1;
    }
    *out = x;
    return 0;
}

static int parse_pass(int argc, char **argv, int *i, serve_opts *o, int *matched)
{
    for (size_t k = 0; k < sizeof PASS_FLAGS / sizeof PASS_FLAGS[0]; k++) {
        const char *v = value_of(argc, argv, i, PASS_FLAGS[k]);
        if (!v) continue;
        *matched = 1;
        if (!*v) return usage_error("%s needs a value", PASS_FLAGS[k]);
        if (o->npass + 2 > 2 * MAX_PASS) return usage_error("%s", "too many options");
        if (!strcmp(PASS_FLAGS[k], "--pack")) {
            if (o->npacks == MAX_PACKS) return usage_error("%s", "too many --pack folders");
            o->packs[o->npacks++] = v;
        }
        o->pass[o->npass++] = PASS_FLAGS[k];
        o->pass[o->npass++] = v;
        return 0;
    }
    return 0;
}

static int parse_serve(int argc, char **argv, serve_opts *o)
{
    memset(o, 0, sizeof *o);
    o->port = DEFAULT_PORT;
    o->seed = 1;
    int npos = 0;
    for (int i = 2; i < argc; i++) {
        const char *arg = argv[i], *v;
        unsigned long long x;
        int matched = 0;
        if (!strcmp(arg, "-h") || !strcmp(arg, "--help")) {
            fputs(SERVE_USAGE, stdout);
            exit(0);
        }
        if (arg[0] != '-' || !arg[1]) {
            if (npos == 2) return usage_error("unexpected argument '%s'", arg);
            *(npos++ ? &o->frame : &o->style) = arg;
        } else if (!strcmp(arg, "--open")) o->open = 1;
        else if (!strcmp(arg, "-q") || !strcmp(arg, "--quiet")) o->quiet = 1;
        else if ((v = value_of(argc, argv, &i, "--port"))) {
            if (parse_uint("--port", v, 65535, &x)) return EXIT_BAD_INPUT;
            o->port = (int)x;
        } else if ((v = value_of(argc, argv, &i, "--seed"))) {
            if (parse_uint("--seed", v, 9007199254740992ULL, &x)) return EXIT_BAD_INPUT;
            o->seed = x;
        } else if ((v = value_of(argc, argv, &i, "--listen"))) {
            if (!*v) return usage_error("%s needs an address", "--listen");
            o->listen = v;
        } else if (parse_pass(argc, argv, &i, o, &matched)) return EXIT_BAD_INPUT;
        else if (!matched) return usage_error("unknown option '%s'", arg);
    }
    if (npos < 2) return usage_error("%s", "needs STYLE and FRAME");
    return 0;
}

static int make_token(char *out)
{
    unsigned char r[NN_HTTP_TOKEN_LEN / 2];
    size_t got = 0;
    while (got < sizeof r) {
        ssize_t n = getrandom(r + got, sizeof r - got, 0);
        if (n < 0 && errno != EINTR) return -1;
        if (n > 0) got += (size_t)n;
    }
    for (size_t i = 0; i < sizeof r; i++) sprintf(out + 2 * i, "%02x", r[i]);
    return 0;
}

static void open_browser(const char *url)
{
    extern char **environ;
    pid_t pid;
    char *const argv[] = {"xdg-open", (char *)url, NULL};
    if (posix_spawnp(&pid, "xdg-open", NULL, NULL, argv, environ) != 0)
        fprintf(stderr, "nurnie: --open: no xdg-open; open the address above yourself\n");
}

static void loop(nn_studio *s, const char *cwd)
{
    stamps st = {0};
    int settle = 0;
    pthread_mutex_lock(&s->lock);
    stamp_all(&s->watched, &st);
    pthread_mutex_unlock(&s->lock);
    for (unsigned tick = 0; !nn_signal_caught(); tick++) {
        int status;
        int ended = nn_gen_poll(&s->gen, TICK_MS, &status);
        pthread_mutex_lock(&s->lock);
        s->progress = s->gen.progress;
        if (ended) finish(s, status);
        cancel_if_superseded(s);
        start_pending(s, cwd);
        int look = tick % WATCH_EVERY == 0;
        int moved = look && stamps_differ(&s->watched, &st);
        pthread_mutex_unlock(&s->lock);
        if (!look) continue;
        /* a save may come in several writes: wait until a look finds no change */
        if (moved) {
            settle = 1;
            pthread_mutex_lock(&s->lock);
            stamp_all(&s->watched, &st);
            pthread_mutex_unlock(&s->lock);
            continue;
        }
        if (!settle) continue;
        settle = 0;
        load_style(s);
        pthread_mutex_lock(&s->lock);
        stamp_all(&s->watched, &st);
        ask q = {0};
        if (ask_copy(&q, &s->last) == 0) {
            q.kind = GEN_VIEW;
            q.id = ++s->next_id;
            s->last.id = q.id;
            queue(s, &q);
        }
        pthread_mutex_unlock(&s->lock);
    }
    free(st.v);
}

static int find_style(const char *data, const char *const *packs, int npacks, const char *arg, char *out, size_t n)
{
    nn_error err = {{0}};
    if (nn_find_style(data, packs, npacks, arg, out, n, &err) == 0) return 0;
    fprintf(stderr, "nurnie: %s\n", err.msg);
    return EXIT_BAD_INPUT;
}

static void frame_base(const char *frame, char *out, size_t n)
{
    const char *b = strrchr(frame, '/');
    snprintf(out, n, "%.100s", b ? b + 1 : frame);
    char *dot = strrchr(out, '.');
    if (dot && dot != out) *dot = 0;
    for (char *p = out; *p; p++) /* a download's name: plain characters only */
        if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') || *p == '-' ||
              *p == '_'))
            *p = '_';
}

static int check_frame(const char *frame)
{
    struct stat st;
    if (stat(frame, &st) == 0 && S_ISREG(st.st_mode)) return 0;
    fprintf(stderr, "nurnie: %s: no such frame file, script or generator (see nurnie frames)\n", frame);
    return EXIT_BAD_INPUT;
}

int nn_cmd_serve(int argc, char **argv)
{
    serve_opts o;
    int rc = parse_serve(argc, argv, &o);
    if (rc) return rc;
    static nn_studio s; /* one studio per process; the handlers' threads see it */
    memset(&s, 0, sizeof s);
    pthread_mutex_init(&s.lock, NULL);
    char data[PATH_MAX], style[PATH_MAX], frame[PATH_MAX], rules[PATH_MAX + 16], cwd[PATH_MAX];
    char web[PATH_MAX + 16], token[NN_HTTP_TOKEN_LEN + 1];
    if (nn_find_data_dir(data, sizeof data) != 0) {
        fprintf(stderr, "nurnie: cannot find the engine's scripts (set NURNIE_HOME to the folder holding scripts/)\n");
        return EXIT_INTERNAL;
    }
    if (!getcwd(cwd, sizeof cwd)) return fprintf(stderr, "nurnie: serve: cannot tell the current folder\n"), 1;
    snprintf(s.scripts, sizeof s.scripts, "%s/scripts", data);
    snprintf(rules, sizeof rules, "%s/rules", data);
    snprintf(web, sizeof web, "%s/web", data);
    for (int i = 0; i < o.npacks; i++) s.packs[s.npacks++] = o.packs[i];
    /* $NURNIE_PATH as run reads it, then the built-in rules */
    char path_copy[4096];
    const char *env = getenv("NURNIE_PATH");
    snprintf(path_copy, sizeof path_copy, "%s", env ? env : "");
    for (char *save = NULL, *d = strtok_r(path_copy, ":", &save); d && s.npacks < MAX_PACKS;
         d = strtok_r(NULL, ":", &save))
        s.packs[s.npacks++] = d;
    s.packs[s.npacks++] = rules;
    if ((rc = find_style(data, s.packs, s.npacks, o.style, style, sizeof style))) return rc;
    nn_framesrc_resolve(data, o.frame, frame, sizeof frame);
    if ((rc = check_frame(frame))) return rc;
    s.style = style, s.frame = frame, s.data = data;
    memcpy(s.pass, o.pass, sizeof o.pass);
    s.npass = o.npass;
    frame_base(frame, s.base, sizeof s.base);
    const char *three = getenv("NURNIE_THREE_DIR");
    three = three && *three ? three : THREE_DIR;
    if (make_token(token) != 0) return fprintf(stderr, "nurnie: serve: no random numbers for the token\n"), 1;
    const char *tmpdir = getenv("TMPDIR");
    snprintf(s.tmp, sizeof s.tmp, "%s/nurnie-serve.XXXXXX", tmpdir && *tmpdir ? tmpdir : "/tmp");
    if (!mkdtemp(s.tmp)) return fprintf(stderr, "nurnie: serve: %s: %s\n", s.tmp, strerror(errno)), 1;
    nn_signal_soft(1); /* Ctrl-C ends the loop below, which cleans up */
    load_style(&s);
    s.last = (ask){.kind = GEN_VIEW, .id = ++s.next_id, .seed = o.seed};
    s.pending = s.last;
    nn_error err = {{0}};
    nn_http_config hc = {.listen = o.listen, .port = o.port, .web_dir = web, .three_dir = three, .token = token,
                         .studio = &s};
    nn_http *h = nn_http_start(&hc, &err);
    if (!h) {
        fprintf(stderr, "nurnie: serve: %s\n", err.msg);
        if (strstr(err.msg, three)) fprintf(stderr, "nurnie: serve: three.js comes from libjs-three (apt-get install libjs-three)\n");
        rc = EXIT_INTERNAL;
    } else {
        char url[512];
        const char *host = o.listen ? o.listen : "127.0.0.1";
        int v6 = strchr(host, ':') != NULL;
        snprintf(url, sizeof url, "http://%s%s%s:%d/?t=%s", v6 ? "[" : "", host, v6 ? "]" : "", nn_http_port(h), token);
        printf("nurnie: the studio is at %s\n", url);
        fflush(stdout);
        if (!o.quiet) fprintf(stderr, "nurnie: serving %s on %s (Ctrl-C to stop)\n", style, frame);
        if (o.open) open_browser(url);
        loop(&s, cwd);
        if (!o.quiet) fprintf(stderr, "nurnie: stopping the studio\n");
    }
    nn_http_stop(h);
    nn_gen_kill(&s.gen);
    rm_tree(s.tmp);
    ask_free(&s.pending), ask_free(&s.last), ask_free(&s.running), ask_free(&s.shown);
    free(s.error), free(s.style_error);
    nn_sparams_free(&s.params);
    nn_strs_free(&s.watched);
    pthread_mutex_destroy(&s.lock);
    return rc;
}
