/* memmem */
#define _GNU_SOURCE
#include "nn_serve_http.h"

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <microhttpd.h>
#include <netinet/in.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Bounds of the connections: enough for a page and a test's flood, few
 * enough that a flood cannot exhaust descriptors or memory. A connection idle
 * for IDLE_SECONDS is closed, which is what ends a slow client. */
#define MAX_CONNECTIONS 200
#define IDLE_SECONDS 10
#define CONN_MEMORY (32 * 1024)
#define ASSET_MAX (16u << 20)

enum kind { ASSET, API, OUTPUT };
enum api { API_STYLE, API_STATE, API_RUN, API_EXPORT };
enum root { WEB, THREE };

/* The page's files, read once at the start: a request names a row, never a
 * file. The index has the token put in where it says @TOKEN@. */
static const struct asset {
    enum root root;
    const char *file, *type;
    int with_token;
} ASSETS[] = {
    {WEB, "index.html", "text/html; charset=utf-8", 1},
    {WEB, "studio.js", "text/javascript; charset=utf-8", 0},
    {WEB, "studio.css", "text/css; charset=utf-8", 0},
    {THREE, "build/three.min.js", "text/javascript; charset=utf-8", 0},
    {THREE, "examples/js/loaders/GLTFLoader.js", "text/javascript; charset=utf-8", 0},
    {THREE, "examples/js/controls/OrbitControls.js", "text/javascript; charset=utf-8", 0},
};
#define NASSETS (sizeof ASSETS / sizeof ASSETS[0])

static const struct route {
    const char *path, *method;
    enum kind kind;
    int which;        /* ASSETS row or enum api */
    const char *file; /* OUTPUT: the studio's name of it */
    const char *type;
} ROUTES[] = {
    {"/", "GET", ASSET, 0, NULL, NULL},
    {"/studio.js", "GET", ASSET, 1, NULL, NULL},
    {"/studio.css", "GET", ASSET, 2, NULL, NULL},
    {"/three/three.min.js", "GET", ASSET, 3, NULL, NULL},
    {"/three/GLTFLoader.js", "GET", ASSET, 4, NULL, NULL},
    {"/three/OrbitControls.js", "GET", ASSET, 5, NULL, NULL},
    {"/api/style", "GET", API, API_STYLE, NULL, NULL},
    {"/api/state", "GET", API, API_STATE, NULL, NULL},
    {"/api/run", "POST", API, API_RUN, NULL, NULL},
    {"/api/export", "POST", API, API_EXPORT, NULL, NULL},
    {"/out/view.glb", "GET", OUTPUT, 0, "view.glb", "model/gltf-binary"},
    {"/out/layout.svg", "GET", OUTPUT, 0, "layout.svg", "image/svg+xml"},
    {"/out/stats.json", "GET", OUTPUT, 0, "stats.json", "application/json"},
    {"/out/ship.obj", "GET", OUTPUT, 0, "ship.obj", "model/obj"},
    {"/out/ship.mtl", "GET", OUTPUT, 0, "ship.mtl", "model/mtl"},
    {"/out/ship.glb", "GET", OUTPUT, 0, "ship.glb", "model/gltf-binary"},
    {"/out/ship.ply", "GET", OUTPUT, 0, "ship.ply", "application/octet-stream"},
};

struct nn_http {
    struct MHD_Daemon *d;
    char token[NN_HTTP_TOKEN_LEN + 1];
    nn_studio *studio;
    char *data[NASSETS];
    size_t size[NASSETS];
};

/* A request in progress: its body so far, or why it will be refused. */
typedef struct request {
    char *body;
    size_t n;
    int too_big;
} request;

static char *read_all(const char *path, size_t *size, nn_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f) return nn_error_set(err, "%s: %s", path, strerror(errno)), NULL;
    char *buf = NULL;
    size_t n = 0, cap = 0;
    for (;;) {
        if (n + 65536 > cap) {
            char *b = cap + 65536 > ASSET_MAX ? NULL : realloc(buf, cap += 65536 * 4);
            if (!b) {
                free(buf), fclose(f);
                return nn_error_set(err, "%s: too large or out of memory", path), NULL;
            }
            buf = b;
        }
        size_t k = fread(buf + n, 1, cap - n, f);
        n += k;
        if (k == 0) break;
    }
    int bad = ferror(f);
    fclose(f);
    if (bad) {
        free(buf);
        return nn_error_set(err, "%s: cannot read", path), NULL;
    }
    *size = n;
    return buf;
}

/* The text with every @TOKEN@ replaced by the token. */
static char *with_token(char *text, size_t *n, const char *token)
{
    const char *mark = "@TOKEN@";
    size_t m = strlen(mark), t = strlen(token), count = 0;
    for (char *p = text; (p = memmem(p, *n - (size_t)(p - text), mark, m)); p += m) count++;
    char *out = malloc(*n + count * t + 1), *o = out;
    if (!out) return NULL;
    for (size_t i = 0; i < *n;) {
        if (i + m <= *n && !memcmp(text + i, mark, m)) {
            memcpy(o, token, t), o += t, i += m;
        } else *o++ = text[i++];
    }
    *n = (size_t)(o - out);
    return out;
}

static int load_assets(nn_http *h, const nn_http_config *cfg, nn_error *err)
{
    for (size_t i = 0; i < NASSETS; i++) {
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", ASSETS[i].root == WEB ? cfg->web_dir : cfg->three_dir, ASSETS[i].file);
        h->data[i] = read_all(path, &h->size[i], err);
        if (!h->data[i]) return -1;
        if (ASSETS[i].with_token) {
            char *t = with_token(h->data[i], &h->size[i], h->token);
            free(h->data[i]);
            if (!(h->data[i] = t)) return nn_error_set(err, "out of memory");
        }
    }
    return 0;
}

/* Compared in time that does not depend on where they differ; by length
 * too, so that a token followed by %00 is not taken for it. */
static int token_ok(const nn_http *h, const char *given, size_t n)
{
    if (!given || n != NN_HTTP_TOKEN_LEN) return 0;
    unsigned char diff = 0;
    for (int i = 0; i < NN_HTTP_TOKEN_LEN; i++) diff |= (unsigned char)(given[i] ^ h->token[i]);
    return diff == 0;
}

static enum MHD_Result reply(struct MHD_Connection *c, int status, struct MHD_Response *r, const char *type)
{
    if (!r) return MHD_NO;
    if (type) MHD_add_response_header(r, MHD_HTTP_HEADER_CONTENT_TYPE, type);
    MHD_add_response_header(r, "X-Content-Type-Options", "nosniff");
    MHD_add_response_header(r, MHD_HTTP_HEADER_CACHE_CONTROL, "no-store");
    enum MHD_Result ret = MHD_queue_response(c, (unsigned)status, r);
    MHD_destroy_response(r);
    return ret;
}

/* A short answer of our own: {"error": "..."} (the text is ours or checked,
 * but escaped all the same). */
static enum MHD_Result send_error(struct MHD_Connection *c, int status, const char *msg)
{
    char body[1200];
    size_t o = (size_t)snprintf(body, sizeof body, "{\"error\":\"");
    for (const char *p = msg; *p && o < sizeof body - 16; p++) {
        unsigned char ch = (unsigned char)*p;
        if (ch == '"' || ch == '\\') body[o++] = '\\', body[o++] = (char)ch;
        else if (ch < 0x20) o += (size_t)snprintf(body + o, sizeof body - o, "\\u%04x", ch);
        else body[o++] = (char)ch;
    }
    o += (size_t)snprintf(body + o, sizeof body - o, "\"}\n");
    return reply(c, status, MHD_create_response_from_buffer(o, body, MHD_RESPMEM_MUST_COPY), "application/json");
}

static enum MHD_Result send_answer(struct MHD_Connection *c, nn_answer a)
{
    if (!a.body) return send_error(c, a.status ? a.status : 500, "out of memory");
    struct MHD_Response *r = MHD_create_response_from_buffer(strlen(a.body), a.body, MHD_RESPMEM_MUST_FREE);
    if (!r) free(a.body);
    return reply(c, a.status, r, "application/json");
}

static enum MHD_Result send_output(nn_http *h, struct MHD_Connection *c, const struct route *rt)
{
    uint64_t size;
    char download[256] = "";
    int fd = nn_studio_open(h->studio, rt->file, &size, download, sizeof download);
    if (fd < 0) return send_error(c, 404, "not made yet");
    struct MHD_Response *r = MHD_create_response_from_fd64(size, fd); /* closes fd */
    if (!r) {
        close(fd);
        return MHD_NO;
    }
    if (download[0]) {
        char cd[320];
        snprintf(cd, sizeof cd, "attachment; filename=\"%s\"", download);
        MHD_add_response_header(r, "Content-Disposition", cd);
    }
    return reply(c, 200, r, rt->type);
}

static const struct route *find_route(const char *url)
{
    for (size_t i = 0; i < sizeof ROUTES / sizeof ROUTES[0]; i++)
        if (!strcmp(ROUTES[i].path, url)) return &ROUTES[i];
    return NULL;
}

static enum MHD_Result answer(nn_http *h, struct MHD_Connection *c, const struct route *rt, request *rq)
{
    if (rt->kind == ASSET) {
        struct MHD_Response *r = MHD_create_response_from_buffer(h->size[rt->which], h->data[rt->which],
                                                                 MHD_RESPMEM_PERSISTENT);
        return reply(c, 200, r, ASSETS[rt->which].type);
    }
    if (rt->kind == OUTPUT) return send_output(h, c, rt);
    switch ((enum api)rt->which) {
    case API_STYLE: return send_answer(c, nn_studio_style(h->studio));
    case API_STATE: return send_answer(c, nn_studio_state(h->studio));
    case API_RUN: return send_answer(c, nn_studio_run(h->studio, rq->body ? rq->body : "", rq->n));
    case API_EXPORT: return send_answer(c, nn_studio_export(h->studio, rq->body ? rq->body : "", rq->n));
    }
    return send_error(c, 500, "no such route");
}

/* The Content-Length a request declares, or -1 (none, or not a number). */
static long long declared_length(struct MHD_Connection *c)
{
    const char *v = MHD_lookup_connection_value(c, MHD_HEADER_KIND, MHD_HTTP_HEADER_CONTENT_LENGTH);
    if (!v) return -1;
    char *end;
    errno = 0;
    long long n = strtoll(v, &end, 10);
    return *v && !*end && !errno && n >= 0 ? n : -1;
}

static enum MHD_Result on_request(void *cls, struct MHD_Connection *c, const char *url, const char *method,
                                  const char *version, const char *upload, size_t *upload_size, void **con_cls)
{
    (void)version;
    nn_http *h = cls;
    request *rq = *con_cls;
    if (!rq) {
        /* The first call, with the headers only: refuse at once what will be
         * refused, so that a refused body is never read. */
        const char *t = NULL;
        size_t tn = 0;
        if (MHD_lookup_connection_value_n(c, MHD_GET_ARGUMENT_KIND, "t", 1, &t, &tn) != MHD_YES)
            MHD_lookup_connection_value_n(c, MHD_HEADER_KIND, "X-Nurnie-Token", 14, &t, &tn);
        if (!token_ok(h, t, tn)) return send_error(c, 403, "no token, or not this studio's");
        const struct route *rt = find_route(url);
        if (!rt) return send_error(c, 404, "no such page");
        if (strcmp(method, rt->method)) return send_error(c, 405, "method not allowed");
        if (declared_length(c) > NN_HTTP_BODY_MAX) return send_error(c, 413, "request body too large");
        if (!(rq = calloc(1, sizeof *rq))) return MHD_NO;
        *con_cls = rq;
        return MHD_YES;
    }
    if (*upload_size) {
        /* A body without a Content-Length (chunked) that grows too large is
         * read and dropped, then refused. */
        if (!rq->too_big && rq->n + *upload_size <= NN_HTTP_BODY_MAX) {
            char *b = realloc(rq->body, rq->n + *upload_size + 1);
            if (!b) return MHD_NO;
            memcpy(b + rq->n, upload, *upload_size);
            rq->body = b;
            rq->n += *upload_size;
            rq->body[rq->n] = 0;
        } else rq->too_big = 1;
        *upload_size = 0;
        return MHD_YES;
    }
    if (rq->too_big) return send_error(c, 413, "request body too large");
    return answer(h, c, find_route(url), rq);
}

static void on_done(void *cls, struct MHD_Connection *c, void **con_cls, enum MHD_RequestTerminationCode toe)
{
    (void)cls, (void)c, (void)toe;
    request *rq = *con_cls;
    if (rq) free(rq->body);
    free(rq);
    *con_cls = NULL;
}

/* MHD's own messages (a client that misbehaves) are of no use on the terminal. */
static void quiet_log(void *cls, const char *fmt, va_list ap) { (void)cls, (void)fmt, (void)ap; }

nn_http *nn_http_start(const nn_http_config *cfg, nn_error *err)
{
    nn_http *h = calloc(1, sizeof *h);
    if (!h) return nn_error_set(err, "out of memory"), NULL;
    snprintf(h->token, sizeof h->token, "%s", cfg->token);
    h->studio = cfg->studio;
    if (load_assets(h, cfg, err) != 0) {
        nn_http_stop(h);
        return NULL;
    }
    const char *host = cfg->listen ? cfg->listen : "127.0.0.1";
    struct sockaddr_in a4 = {.sin_family = AF_INET, .sin_port = htons((uint16_t)cfg->port)};
    struct sockaddr_in6 a6 = {.sin6_family = AF_INET6, .sin6_port = htons((uint16_t)cfg->port)};
    unsigned flags = MHD_USE_AUTO_INTERNAL_THREAD | MHD_USE_ERROR_LOG;
    struct sockaddr *addr = (struct sockaddr *)&a4;
    if (inet_pton(AF_INET, host, &a4.sin_addr) != 1) {
        if (inet_pton(AF_INET6, host, &a6.sin6_addr) != 1) {
            nn_http_stop(h);
            return nn_error_set(err, "--listen: '%s' is not an IPv4 or IPv6 address", host), NULL;
        }
        addr = (struct sockaddr *)&a6;
        flags |= MHD_USE_IPv6;
    }
    h->d = MHD_start_daemon(flags, (uint16_t)cfg->port, NULL, NULL, on_request, h,
                            MHD_OPTION_SOCK_ADDR, addr,
                            MHD_OPTION_CONNECTION_LIMIT, (unsigned)MAX_CONNECTIONS,
                            MHD_OPTION_CONNECTION_TIMEOUT, (unsigned)IDLE_SECONDS,
                            MHD_OPTION_CONNECTION_MEMORY_LIMIT, (size_t)CONN_MEMORY,
                            MHD_OPTION_NOTIFY_COMPLETED, on_done, h,
                            MHD_OPTION_EXTERNAL_LOGGER, quiet_log, NULL,
                            MHD_OPTION_END);
    if (!h->d) {
        nn_http_stop(h);
        return nn_error_set(err, "cannot listen on %s port %d (in use?)", host, cfg->port), NULL;
    }
    return h;
}

int nn_http_port(const nn_http *h)
{
    const union MHD_DaemonInfo *i = MHD_get_daemon_info(h->d, MHD_DAEMON_INFO_BIND_PORT);
    return i ? i->port : 0;
}

void nn_http_stop(nn_http *h)
{
    if (!h) return;
    if (h->d) MHD_stop_daemon(h->d);
    for (size_t i = 0; i < NASSETS; i++) free(h->data[i]);
    free(h);
}
