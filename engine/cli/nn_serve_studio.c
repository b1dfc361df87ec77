#include "nn_serve_studio.h"

#include <cjson/cJSON.h>
#include <fcntl.h>
#include <ftw.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nn_plan.h"
#include "nn_progress.h"
#include "nn_text.h"

/* The kinds of run: their names (the page's) and their outputs' extensions. */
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




void nn_studio_ask_free(ask *a)
{
    free(a->values);
    memset(a, 0, sizeof *a);
}

int nn_studio_ask_copy(ask *to, const ask *from)
{
    nn_studio_ask_free(to);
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
void nn_studio_queue(nn_studio *s, ask *a)
{
    nn_studio_ask_free(&s->pending);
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
        nn_studio_ask_copy(&s->last, &q);
        nn_studio_queue(s, &q);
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
        nn_studio_queue(s, &q);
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
void nn_studio_start_pending(nn_studio *s, const char *cwd)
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
        nn_studio_ask_free(&a);
        return;
    }
    s->running = a;
    s->progress = 0;
    s->started = nn_progress_now();
}

/* The running run has ended with status. Under the lock. */
void nn_studio_finish(nn_studio *s, int status)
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
        nn_studio_ask_free(&a);
        return;
    }
    if (a.kind == GEN_VIEW) {
        /* the new ship replaces the old one; a file the page is downloading
         * stays readable through its open descriptor */
        rm_tree(s->shown_dir);
        snprintf(s->shown_dir, sizeof s->shown_dir, "%s", dir);
        nn_studio_ask_free(&s->shown);
        s->shown = a;
        s->shown_seconds = nn_progress_now() - s->started;
        memset(s->exported, 0, sizeof s->exported);
        if (s->error_id < a.id) free(s->error), s->error = NULL;
    } else {
        s->exported[a.kind] = 1;
        nn_studio_ask_free(&a);
    }
}

/* A newer view cancels the run: the page wants the new ship, not the old. */
void nn_studio_cancel_superseded(nn_studio *s)
{
    if (s->gen.pid && s->pending.kind == GEN_VIEW) {
        nn_gen_kill(&s->gen);
        if (s->running.kind == GEN_VIEW) {
            char dir[PATH_MAX];
            snprintf(dir, sizeof dir, "%s/g%llu", s->tmp, (unsigned long long)s->running.id);
            rm_tree(dir);
        }
        nn_studio_ask_free(&s->running);
    }
}

void nn_studio_rerun(nn_studio *s)
{
    ask q = {0};
    if (nn_studio_ask_copy(&q, &s->last) != 0) return;
    q.kind = GEN_VIEW;
    q.id = ++s->next_id;
    s->last.id = q.id;
    nn_studio_queue(s, &q);
}

/* The style's parameters and the files to watch, read again (at the start,
 * and after a save). Not under the lock: the Lua runs first, then the swap. */
void nn_studio_load_style(nn_studio *s)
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

void nn_studio_free(nn_studio *s)
{
    nn_gen_kill(&s->gen);
    rm_tree(s->tmp);
    nn_studio_ask_free(&s->pending), nn_studio_ask_free(&s->last), nn_studio_ask_free(&s->running);
    nn_studio_ask_free(&s->shown);
    free(s->error), free(s->style_error);
    nn_sparams_free(&s->params);
    nn_strs_free(&s->watched);
    pthread_mutex_destroy(&s->lock);
}
