/* getrandom */
#define _GNU_SOURCE
#include "nn_serve.h"

#include <errno.h>
#include <limits.h>
#include <pthread.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nn_framesrc.h"
#include "nn_packdir.h"
#include "nn_paths.h"
#include "nn_serve_http.h"
#include "nn_serve_studio.h"
#include "nn_signal.h"
#include "nn_stamps.h"

enum { EXIT_BAD_INPUT = 2, EXIT_INTERNAL = 1 };

#define MAX_PASS NN_STUDIO_MAX_PASS
#define MAX_PACKS NN_STUDIO_MAX_PACKS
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

/* ---- watching the style, its packs and the frame ---- */

typedef struct stamps {
    nn_stamp *v;
    int n;
} stamps;

static void stamp_all(const nn_strs *files, stamps *st)
{
    free(st->v);
    st->n = files->n;
    if ((st->v = calloc((size_t)files->n + 1, sizeof *st->v))) nn_stamps_take(files, st->v);
}

static int stamps_differ(const nn_strs *files, stamps *st) { return st->v && nn_stamps_changed(files, st->v) >= 0; }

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
        if (ended) nn_studio_finish(s, status);
        nn_studio_cancel_superseded(s);
        nn_studio_start_pending(s, cwd);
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
        nn_studio_load_style(s);
        pthread_mutex_lock(&s->lock);
        stamp_all(&s->watched, &st);
        nn_studio_rerun(s);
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
    nn_studio_load_style(&s);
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
    nn_studio_free(&s);
    return rc;
}
